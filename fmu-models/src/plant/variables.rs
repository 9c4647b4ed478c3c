//! The variable table of `IsolatedStructure`: the one place that names, describes, ranges and
//! orders the FMU's variables (SPEC section 3). [`describe`] builds the table and returns the
//! value references the model uses, so the XML and the dispatch cannot disagree.

use fmi2_export::{DefaultExperiment, EnumerationType, ModelInfo, Unit, VariableTable, VrRange};
use semiactive::damper::{BoucWenParams, LuGreParams};
use semiactive::plant::{DEFAULT_ABS_TOL, DEFAULT_REL_TOL};
use semiactive::structure::{StructureFile, MAX_STORIES};

/// Value references of the Bouc-Wen parameters.
#[derive(Clone, Debug)]
pub struct BoucWenVrs {
    pub c0a: u32,
    pub c0b: u32,
    pub k0: u32,
    pub c1a: u32,
    pub c1b: u32,
    pub k1: u32,
    pub x0: u32,
    pub alpha_a: u32,
    pub alpha_b: u32,
    pub gamma: u32,
    pub beta: u32,
    pub a: u32,
    pub n: u32,
    pub eta: u32,
}

/// Value references of every variable the model reads or writes.
#[derive(Clone, Debug)]
pub struct Layout {
    pub m: VrRange,
    pub k: VrRange,
    pub c: VrRange,
    pub isolation_locked: u32,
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

/// SI units used by this FMU (exponents of kg, m, s, A).
pub fn units() -> Vec<Unit> {
    let u = |name, kg, m, s, a| Unit { name, kg, m, s, a };
    vec![
        u("m", 0, 1, 0, 0),
        u("m/s", 0, 1, -1, 0),
        u("m/s2", 0, 1, -2, 0),
        u("kg", 1, 0, 0, 0),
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
    let lg = LuGreParams::TABLE_I_CONVERGED;
    let bwp = BoucWenParams::SPENCER_1997;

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
    let sigma0a = t.parameter(
        "sigma0a",
        Some("N/m"),
        lg.sigma0a,
        POS,
        "LuGre: stiffness of the internal state z at 0 V (eq. 5); must be > 0",
    );
    let sigma0b = t.parameter(
        "sigma0b",
        Some("N/(m.V)"),
        lg.sigma0b,
        POS,
        "LuGre: voltage-dependent stiffness of z (eq. 5); must be > 0",
    );
    let sigma1 = t.parameter(
        "sigma1",
        Some("N.s/m"),
        lg.sigma1,
        POS,
        "LuGre: damping of z' (eq. 5); must be > 0",
    );
    let sigma2a = t.parameter(
        "sigma2a",
        Some("N.s/m"),
        lg.sigma2a,
        POS,
        "LuGre: viscous damping at 0 V (eq. 5); must be > 0",
    );
    let sigma2b = t.parameter(
        "sigma2b",
        Some("N.s/(m.V)"),
        lg.sigma2b,
        POS,
        "LuGre: voltage-dependent viscous damping (eq. 5); must be > 0",
    );
    let fc = t.parameter(
        "Fc",
        Some("N"),
        lg.fc,
        POS,
        "LuGre: Coulomb friction force at 0 V (eq. 6); must be > 0",
    );
    let bw = BoucWenVrs {
        c0a: t.parameter(
            "bw_c0a",
            Some("N.s/m"),
            bwp.c0a,
            POS,
            "Bouc-Wen: viscous damping c0 at 0 V; must be > 0",
        ),
        c0b: t.parameter(
            "bw_c0b",
            Some("N.s/(m.V)"),
            bwp.c0b,
            POS,
            "Bouc-Wen: voltage-dependent part of c0",
        ),
        k0: t.parameter(
            "bw_k0",
            Some("N/m"),
            bwp.k0,
            POS,
            "Bouc-Wen: stiffness k0 at large velocity",
        ),
        c1a: t.parameter(
            "bw_c1a",
            Some("N.s/m"),
            bwp.c1a,
            POS,
            "Bouc-Wen: viscous damping c1 at 0 V (roll-off at low velocity); must be > 0",
        ),
        c1b: t.parameter(
            "bw_c1b",
            Some("N.s/(m.V)"),
            bwp.c1b,
            POS,
            "Bouc-Wen: voltage-dependent part of c1",
        ),
        k1: t.parameter(
            "bw_k1",
            Some("N/m"),
            bwp.k1,
            POS,
            "Bouc-Wen: accumulator stiffness k1",
        ),
        x0: t.parameter(
            "bw_x0",
            Some("m"),
            bwp.x0,
            (None, None),
            "Bouc-Wen: initial displacement x0 of the accumulator spring k1",
        ),
        alpha_a: t.parameter(
            "bw_alpha_a",
            Some("N/m"),
            bwp.alpha_a,
            POS,
            "Bouc-Wen: evolutionary stiffness alpha at 0 V",
        ),
        alpha_b: t.parameter(
            "bw_alpha_b",
            Some("N/(m.V)"),
            bwp.alpha_b,
            POS,
            "Bouc-Wen: voltage-dependent part of alpha",
        ),
        gamma: t.parameter(
            "bw_gamma",
            Some("1/m2"),
            bwp.gamma,
            POS,
            "Bouc-Wen: hysteresis shape parameter gamma",
        ),
        beta: t.parameter(
            "bw_beta",
            Some("1/m2"),
            bwp.beta,
            POS,
            "Bouc-Wen: hysteresis shape parameter beta",
        ),
        a: t.parameter(
            "bw_A",
            None,
            bwp.a,
            POS,
            "Bouc-Wen: hysteresis parameter A (dimensionless); must be > 0",
        ),
        n: t.parameter(
            "bw_n",
            None,
            bwp.n,
            (Some(1.0), Some(10.0)),
            "Bouc-Wen: hysteresis exponent n (dimensionless)",
        ),
        eta: t.parameter(
            "bw_eta",
            Some("1/s"),
            bwp.eta,
            POS,
            "Bouc-Wen: rate of the first-order lag u' = -eta (u - v); must be > 0",
        ),
    };
    let v_max = t.parameter("vMax", Some("V"), LuGreParams::V_MAX, POS, "Voltage saturation: the applied voltage is v clipped to [0, vMax] (2.25 V for Spencer's damper)");
    let rel_tol = t.parameter(
        "relTol",
        None,
        DEFAULT_REL_TOL,
        (Some(1e-14), Some(0.1)),
        "Integrator: relative tolerance of the adaptive Dormand-Prince 5(4) solver inside doStep",
    );
    let abs_tol = t.parameter("absTol", None, DEFAULT_ABS_TOL, (Some(1e-16), Some(1.0)), "Integrator: absolute tolerance, relative to each state's typical magnitude (1 mm, 10 mm/s, damper's own)");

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
