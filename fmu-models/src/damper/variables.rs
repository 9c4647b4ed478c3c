//! The variable table of `MRDamper`: the one place that names, describes, ranges and orders the
//! FMU's variables. [`describe`] builds the table and returns the value references the model
//! uses, so the XML and the dispatch cannot disagree. Names, units and ranges of the damper
//! parameters are those of the plant `IsolatedStructure` (see [`crate::plant::variables`]).

use crate::plant::variables::BoucWenVrs;
use fmi2_export::{DefaultExperiment, EnumerationType, ModelInfo, Unit, VariableTable};
use semiactive::damper::{BoucWenParams, LuGreParams};
use semiactive::plant::{DEFAULT_ABS_TOL, DEFAULT_REL_TOL};

/// Value references of every variable the model reads or writes.
#[derive(Clone, Debug)]
pub struct Layout {
    pub damper_model: u32,
    pub sigma0a: u32,
    pub sigma0b: u32,
    pub sigma1: u32,
    pub sigma2a: u32,
    pub sigma2b: u32,
    pub fc: u32,
    pub bw: BoucWenVrs,
    pub v_max: u32,
    pub rel_tol: u32,
    pub abs_tol: u32,
    pub x: u32,
    pub xd: u32,
    pub v: u32,
    pub f: u32,
    pub z: u32,
    pub y: u32,
    pub u: u32,
}

/// SI units used by this FMU (exponents of kg, m, s, A).
pub fn units() -> Vec<Unit> {
    let u = |name, kg, m, s, a| Unit { name, kg, m, s, a };
    vec![
        u("m", 0, 1, 0, 0),
        u("m/s", 0, 1, -1, 0),
        u("N", 1, 1, -2, 0),
        u("N/m", 1, 0, -2, 0),
        u("N.s/m", 1, 0, -1, 0),
        u("V", 1, 2, -3, -1),
        u("N/(m.V)", 0, -2, 1, 1),
        u("N.s/(m.V)", 0, -2, 2, 1),
        u("1/m2", 0, -2, 0, 0),
        u("1/s", 0, 0, -1, 0),
    ]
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

const POS: (Option<f64>, Option<f64>) = (Some(0.0), None);

/// The description of `MRDamper` and its value references.
pub fn describe() -> (ModelInfo, Layout) {
    let mut t = VariableTable::new();
    let dm = damper_model_type();
    let lg = LuGreParams::TABLE_I_CONVERGED;
    let bwp = BoucWenParams::SPENCER_1997;

    let damper_model = t.enum_parameter(
        "damperModel",
        &dm,
        1,
        "Damper model: 1 modified LuGre, 2 Spencer Bouc-Wen",
    );
    let mut p = |name: &str, unit: Option<&'static str>, start: f64, range, desc: &str| {
        t.parameter(name, unit, start, range, desc)
    };
    let sigma0a = p(
        "sigma0a",
        Some("N/m"),
        lg.sigma0a,
        POS,
        "LuGre: stiffness of the internal state z at 0 V (eq. 5); must be > 0",
    );
    let sigma0b = p(
        "sigma0b",
        Some("N/(m.V)"),
        lg.sigma0b,
        POS,
        "LuGre: voltage-dependent stiffness of z (eq. 5); must be > 0",
    );
    let sigma1 = p(
        "sigma1",
        Some("N.s/m"),
        lg.sigma1,
        POS,
        "LuGre: damping of z' (eq. 5); must be > 0",
    );
    let sigma2a = p(
        "sigma2a",
        Some("N.s/m"),
        lg.sigma2a,
        POS,
        "LuGre: viscous damping at 0 V (eq. 5); must be > 0",
    );
    let sigma2b = p(
        "sigma2b",
        Some("N.s/(m.V)"),
        lg.sigma2b,
        POS,
        "LuGre: voltage-dependent viscous damping (eq. 5); must be > 0",
    );
    let fc = p(
        "Fc",
        Some("N"),
        lg.fc,
        POS,
        "LuGre: Coulomb friction force at 0 V (eq. 6); must be > 0",
    );
    let bw = BoucWenVrs {
        c0a: p(
            "bw_c0a",
            Some("N.s/m"),
            bwp.c0a,
            POS,
            "Bouc-Wen: viscous damping c0 at 0 V; must be > 0",
        ),
        c0b: p(
            "bw_c0b",
            Some("N.s/(m.V)"),
            bwp.c0b,
            POS,
            "Bouc-Wen: voltage-dependent part of c0",
        ),
        k0: p(
            "bw_k0",
            Some("N/m"),
            bwp.k0,
            POS,
            "Bouc-Wen: stiffness k0 at large velocity",
        ),
        c1a: p(
            "bw_c1a",
            Some("N.s/m"),
            bwp.c1a,
            POS,
            "Bouc-Wen: viscous damping c1 at 0 V (roll-off at low velocity); must be > 0",
        ),
        c1b: p(
            "bw_c1b",
            Some("N.s/(m.V)"),
            bwp.c1b,
            POS,
            "Bouc-Wen: voltage-dependent part of c1",
        ),
        k1: p(
            "bw_k1",
            Some("N/m"),
            bwp.k1,
            POS,
            "Bouc-Wen: accumulator stiffness k1",
        ),
        x0: p(
            "bw_x0",
            Some("m"),
            bwp.x0,
            (None, None),
            "Bouc-Wen: initial displacement x0 of the accumulator spring k1",
        ),
        alpha_a: p(
            "bw_alpha_a",
            Some("N/m"),
            bwp.alpha_a,
            POS,
            "Bouc-Wen: evolutionary stiffness alpha at 0 V",
        ),
        alpha_b: p(
            "bw_alpha_b",
            Some("N/(m.V)"),
            bwp.alpha_b,
            POS,
            "Bouc-Wen: voltage-dependent part of alpha",
        ),
        gamma: p(
            "bw_gamma",
            Some("1/m2"),
            bwp.gamma,
            POS,
            "Bouc-Wen: hysteresis shape parameter gamma",
        ),
        beta: p(
            "bw_beta",
            Some("1/m2"),
            bwp.beta,
            POS,
            "Bouc-Wen: hysteresis shape parameter beta",
        ),
        a: p(
            "bw_A",
            None,
            bwp.a,
            POS,
            "Bouc-Wen: hysteresis parameter A (dimensionless); must be > 0",
        ),
        n: p(
            "bw_n",
            None,
            bwp.n,
            (Some(1.0), Some(10.0)),
            "Bouc-Wen: hysteresis exponent n (dimensionless)",
        ),
        eta: p(
            "bw_eta",
            Some("1/s"),
            bwp.eta,
            POS,
            "Bouc-Wen: rate of the first-order lag u' = -eta (u - v); must be > 0",
        ),
    };
    let v_max = p(
        "vMax",
        Some("V"),
        LuGreParams::V_MAX,
        POS,
        "Voltage saturation: the damper sees v clipped to [0, vMax] (1.25 V for the paper's LuGre damper; use 2.25 V for Spencer's damper)",
    );
    let rel_tol = p(
        "relTol",
        None,
        DEFAULT_REL_TOL,
        (Some(1e-14), Some(0.1)),
        "Integrator: relative tolerance of the adaptive Dormand-Prince 5(4) solver inside doStep",
    );
    let abs_tol = p(
        "absTol",
        None,
        DEFAULT_ABS_TOL,
        (Some(1e-16), Some(1.0)),
        "Integrator: absolute tolerance, relative to each state's typical magnitude (10 mm for the piston, the damper model's own for its states)",
    );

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
        sigma0a,
        sigma0b,
        sigma1,
        sigma2a,
        sigma2b,
        fc,
        bw,
        v_max,
        rel_tol,
        abs_tol,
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
