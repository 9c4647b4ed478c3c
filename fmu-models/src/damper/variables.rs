//! The variable table of `MRDamper`: the one place that names, describes, ranges and orders the
//! FMU's variables. [`describe`] builds the table and returns the value references the model
//! uses, so the XML and the dispatch cannot disagree. Names, units and ranges of the damper
//! parameters are those of the plant `IsolatedStructure` (see [`crate::plant::variables`]).

use crate::damper_parameters::{self, DamperVrs};
use fmi2_export::{DefaultExperiment, EnumerationType, ModelInfo, Unit, VariableTable};

/// Value references of every variable the model reads or writes.
#[derive(Clone, Debug)]
pub struct Layout {
    pub damper_model: u32,
    /// The damper, voltage-saturation and integrator parameters (the plant's).
    pub damper: DamperVrs,
    pub x: u32,
    pub xd: u32,
    pub v: u32,
    pub f: u32,
    pub z: u32,
    pub y: u32,
    pub u: u32,
}

/// SI units used by this FMU.
pub fn units() -> Vec<Unit> {
    crate::units(&[
        "m",
        "m/s",
        "N",
        "N/m",
        "N.s/m",
        "V",
        "N/(m.V)",
        "N.s/(m.V)",
        "1/m2",
        "1/s",
    ])
}

pub fn damper_model_type() -> EnumerationType {
    EnumerationType {
        name: "MRDamperModel",
        description: "MR damper model",
        items: vec![
            ("lugre", 1, "Modified LuGre model (paper eqs. 5-6)"),
            (
                "boucWen",
                2,
                "Spencer et al. (1997) phenomenological Bouc-Wen model",
            ),
        ],
    }
}

/// The description of `MRDamper` and its value references.
pub fn describe() -> (ModelInfo, Layout) {
    let mut t = VariableTable::new();
    let dm = damper_model_type();

    let damper_model = t.enum_parameter(
        "damperModel",
        &dm,
        1,
        "Damper model: 1 modified LuGre, 2 Spencer Bouc-Wen",
    );
    let damper = damper_parameters::add(&mut t);

    let x = t.input(
        "x",
        Some("m"),
        0.0,
        "Piston displacement; within a step the piston moves from it with the held velocity xd",
    );
    let xd = t.input(
        "xd",
        Some("m/s"),
        0.0,
        "Piston velocity, held over each communication step",
    );
    let v = t.input(
        "v",
        Some("V"),
        0.0,
        "Damper voltage command, held over each communication step; the damper sees it clipped to [0, vMax]",
    );

    // The force feeds through from the inputs: f(t) = F(state(t), x(t), xd(t), v(t)). The
    // internal states are the values at the communication point and do not.
    let f = t.output(
        "f",
        Some("N"),
        vec![x, xd, v],
        "Damper force, positive when it resists a positive xd: from the internal state at the communication point and the inputs set there (direct feedthrough)",
    );
    let z = t.output(
        "z",
        Some("m"),
        vec![],
        "Internal variable z of the damper model (LuGre z, Bouc-Wen z)",
    );
    let y = t.output(
        "y",
        Some("m"),
        vec![],
        "Bouc-Wen: internal displacement y (0 for LuGre)",
    );
    let u = t.output(
        "u",
        Some("V"),
        vec![],
        "Bouc-Wen: filtered voltage u, u' = -eta (u - v) (0 for LuGre)",
    );

    let layout = Layout {
        damper_model,
        damper,
        x,
        xd,
        v,
        f,
        z,
        y,
        u,
    };
    let info = ModelInfo {
        model_name: super::MODEL_IDENTIFIER.to_string(),
        model_identifier: super::MODEL_IDENTIFIER,
        description: "MR damper alone (modified LuGre or Spencer Bouc-Wen), driven by piston displacement, velocity and voltage, for damper characterization".to_string(),
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: concat!("mr-isolation-fmu packer ", env!("CARGO_PKG_VERSION")),
        units: units(),
        enumerations: vec![dm],
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            tolerance: None,
        },
        table: t,
    };
    (info, layout)
}
