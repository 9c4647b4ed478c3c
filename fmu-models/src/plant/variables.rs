//! The variable table of `IsolatedStructure`: the one place that names, describes, ranges and
//! orders the FMU's variables (SPEC section 3). [`describe`] builds the table and returns the
//! value references the model uses, so the XML and the dispatch cannot disagree.

use crate::damper_parameters::{self, DamperVrs};
use fmi2_export::{DefaultExperiment, EnumerationType, ModelInfo, Unit, VariableTable, VrRange};
use semiactive::structure::{StructureFile, MAX_STORIES};

/// Value references of every variable the model reads or writes.
#[derive(Clone, Debug)]
pub struct Layout {
    pub m: VrRange,
    pub k: VrRange,
    pub c: VrRange,
    pub isolation_locked: u32,
    pub damper_model: u32,
    /// The damper, voltage-saturation and integrator parameters.
    pub damper: DamperVrs,
    pub ag: u32,
    pub v: u32,
    pub f_act: u32,
    pub x: VrRange,
    pub xd: VrRange,
    pub a: VrRange,
    pub drift: VrRange,
    pub f: u32,
    pub z: u32,
    pub base_shear: u32,
}

/// SI units used by this FMU.
pub fn units() -> Vec<Unit> {
    crate::units(&[
        "m",
        "m/s",
        "m/s2",
        "kg",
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
        name: "DamperModel",
        description: "MR damper model between the ground and floor 1",
        items: vec![
            ("none", 0, "No damper (f = 0)"),
            ("lugre", 1, "Modified LuGre model (paper eqs. 5-6)"),
            (
                "boucWen",
                2,
                "Spencer et al. (1997) phenomenological Bouc-Wen model",
            ),
        ],
    }
}

const POS: (Option<f64>, Option<f64>) = (Some(0.0), None);

/// The description of `IsolatedStructure` for a structure, and its value references.
pub fn describe(structure: &StructureFile) -> (ModelInfo, Layout) {
    let n = structure.m.len();
    assert!((1..=MAX_STORIES).contains(&n));
    let mut t = VariableTable::new();
    let dm = damper_model_type();

    let m = t.parameter_array("m", Some("kg"), &structure.m, POS, |i| {
        format!("Mass of floor {i} (floor 1 is the isolation layer); must be > 0")
    });
    let k = t.parameter_array("k", Some("N/m"), &structure.k, POS, |i| {
        format!(
            "Stiffness of story {i} (between floor {} and floor {i}); must be > 0",
            i - 1
        )
    });
    let c = t.parameter_array("c", Some("N.s/m"), &structure.c, POS, |i| {
        format!(
            "Damping of story {i} (between floor {} and floor {i})",
            i - 1
        )
    });
    let isolation_locked = t.boolean_parameter(
        "isolationLocked",
        false,
        "Lock the isolation layer (x[1] = 0 at all times): the fixed-base building",
    );
    let damper_model = t.enum_parameter(
        "damperModel",
        &dm,
        1,
        "Damper model: 0 none, 1 modified LuGre, 2 Spencer Bouc-Wen",
    );
    let damper = damper_parameters::add(&mut t);

    let ag = t.input(
        "ag",
        Some("m/s2"),
        0.0,
        "Ground acceleration, held over each communication step",
    );
    let v = t.input(
        "v",
        Some("V"),
        0.0,
        "Damper voltage command; the damper sees it clipped to [0, vMax]",
    );
    let f_act = t.input("f_act", Some("N"), 0.0, "Ideal actuator force at the isolation layer, added to the damper force with the same sign convention");

    // Outputs are the values at the communication point computed with the inputs held during the
    // step that ended there (the sensor sample of SPEC section 4): no direct feedthrough.
    let x = t.output_array("x", Some("m"), n, &[], |i| {
        format!("Displacement of floor {i} relative to the ground")
    });
    let xd = t.output_array("xd", Some("m/s"), n, &[], |i| {
        format!("Velocity of floor {i} relative to the ground")
    });
    let a = t.output_array("a", Some("m/s2"), n, &[], |i| {
        format!("Absolute acceleration of floor {i} (x''[{i}] + ag)")
    });
    let drift = t.output_array("drift", Some("m"), n, &[], |i| {
        format!("Drift of story {i}: x[{i}] - x[{}]", i - 1)
    });
    let f = t.output(
        "f",
        Some("N"),
        vec![],
        "MR damper force, positive when it resists a positive xd[1] (without f_act)",
    );
    let z = t.output(
        "z",
        Some("m"),
        vec![],
        "Internal variable of the damper model (LuGre z, Bouc-Wen z; 0 without damper)",
    );
    let base_shear = t.output(
        "base_shear",
        Some("N"),
        vec![],
        "Base shear: sum of m[i] a[i]",
    );

    let layout = Layout {
        m,
        k,
        c,
        isolation_locked,
        damper_model,
        damper,
        ag,
        v,
        f_act,
        x,
        xd,
        a,
        drift,
        f,
        z,
        base_shear,
    };
    let info = ModelInfo {
        model_name: super::MODEL_IDENTIFIER.to_string(),
        model_identifier: super::MODEL_IDENTIFIER,
        description: format!(
            "{n}-story base-isolated shear building with an MR damper at the isolation layer (structure \"{}\": {})",
            structure.name, structure.description
        ),
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: concat!("mr-isolation-fmu packer ", env!("CARGO_PKG_VERSION")),
        units: units(),
        enumerations: vec![dm],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 1e-3, tolerance: None },
        table: t,
    };
    (info, layout)
}
