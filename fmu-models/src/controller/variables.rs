//! The variable table of `MRDamperController` (SPEC section 3): names, units, ranges,
//! descriptions and value references, in one place.

use fmi2_export::{DefaultExperiment, EnumerationType, ModelInfo, Unit, VariableTable, VrRange};
use semiactive::damper::LuGreParams;
use semiactive::hinf::{HinfWeights, LqrWeights};
use semiactive::identification::{IdentifierConfig, DEFAULT_GAMMA, DEFAULT_RHO_N};
use semiactive::inverse::DEFAULT_DELTA;
use semiactive::structure::{StructureFile, MAX_STORIES};

#[derive(Clone, Debug)]
pub struct Layout {
    pub m: VrRange,
    pub k: VrRange,
    pub c: VrRange,
    pub force_law: u32,
    pub voltage_law: u32,
    pub v_const: u32,
    pub v_max: u32,
    pub gamma: u32,
    pub gamma_factor: u32,
    pub m0: u32,
    pub rho: u32,
    pub wc: u32,
    pub eps_rel: u32,
    pub q_accel: u32,
    pub q_drift: u32,
    pub q_vel: u32,
    pub r_force: u32,
    pub sigma1: u32,
    pub sigma0a_init: u32,
    pub sigma0b_init: u32,
    pub sigma2a_init: u32,
    pub sigma2b_init: u32,
    pub fc_init: u32,
    pub bound_factor: u32,
    pub l: u32,
    pub gamma_gain: VrRange,
    pub rho_n: u32,
    pub delta: u32,
    pub use_measured_voltage: u32,
    pub gamma_min: u32,
    pub gamma_used: u32,
    pub riccati_residual: u32,
    pub x: VrRange,
    pub xd: VrRange,
    pub f_meas: u32,
    pub v_meas: u32,
    pub v: u32,
    pub f_d: u32,
    pub c_d: u32,
    pub f_sa: u32,
    pub f_hat: u32,
    pub z_hat: u32,
    pub eps: u32,
    pub theta: VrRange,
    pub sigma0a_hat: u32,
    pub sigma0b_hat: u32,
    pub sigma2a_hat: u32,
    pub sigma2b_hat: u32,
    pub fc_hat: u32,
}

pub fn units() -> Vec<Unit> {
    crate::units(&[
        "m",
        "m/s",
        "kg",
        "N",
        "N/m",
        "N.s/m",
        "N.s/m2",
        "V",
        "N/V",
        "N/(m.V)",
        "N.s/(m.V)",
        "Hz",
        "s4/m2",
    ])
}

pub fn force_law_type() -> EnumerationType {
    EnumerationType {
        name: "ForceLaw",
        description: "Law giving the desired damper force f_d",
        items: vec![
            ("none", 0, "f_d = 0"),
            (
                "bilinearHinf",
                1,
                "Bilinear H-infinity law, paper eq. (27) with weights (29)-(30)",
            ),
            ("lqr", 2, "LQR state feedback f_d = -K x (the linear law)"),
        ],
    }
}

pub fn voltage_law_type() -> EnumerationType {
    EnumerationType {
        name: "VoltageLaw",
        description: "Law turning f_d into the damper voltage v",
        items: vec![
            (
                "constant",
                0,
                "v = vConst (passive-off with 0, passive-on with vMax)",
            ),
            (
                "adaptiveInverse",
                1,
                "Adaptive inverse, paper eq. (31) with on-line identified LuGre parameters",
            ),
            (
                "fixedInverse",
                2,
                "Eq. (31) with the initial parameters, no adaptation",
            ),
            (
                "clippedOnOff",
                3,
                "Clipped on-off (Dyke et al. 1996): vMax if (f_d - f_meas) f_meas > 0, else 0",
            ),
        ],
    }
}

const POS: (Option<f64>, Option<f64>) = (Some(0.0), None);

pub fn describe(structure: &StructureFile) -> (ModelInfo, Layout) {
    let n = structure.m.len();
    assert!((1..=MAX_STORIES).contains(&n));
    let mut t = VariableTable::new();
    let (fl, vl) = (force_law_type(), voltage_law_type());
    let hw = HinfWeights::default();
    let lw = LqrWeights::default();
    let init = LuGreParams::TABLE_I_INITIAL;
    let idc = IdentifierConfig::default();

    let m = t.parameter_array("m", Some("kg"), &structure.m, POS, |i| {
        format!("Design model: mass of floor {i} (floor 1 is the isolation layer); must be > 0")
    });
    let k = t.parameter_array("k", Some("N/m"), &structure.k, POS, |i| {
        format!("Design model: stiffness of story {i}; must be > 0")
    });
    let c = t.parameter_array("c", Some("N.s/m"), &structure.c, POS, |i| {
        format!("Design model: damping of story {i}")
    });
    let force_law = t.enum_parameter(
        "forceLaw",
        &fl,
        1,
        "Force law: 0 none, 1 bilinear H-infinity, 2 LQR",
    );
    let voltage_law = t.enum_parameter(
        "voltageLaw",
        &vl,
        1,
        "Voltage law: 0 constant, 1 adaptive inverse, 2 fixed inverse, 3 clipped on-off",
    );
    let v_const = t.parameter(
        "vConst",
        Some("V"),
        0.0,
        POS,
        "Voltage of the constant law; must be <= vMax",
    );
    let v_max = t.parameter(
        "vMax",
        Some("V"),
        LuGreParams::V_MAX,
        POS,
        "Largest command voltage; must be > 0",
    );
    let gamma = t.parameter("gamma", None, hw.gamma, POS, "H-infinity attenuation level; 0 = automatic (gammaFactor * gamma_min); else must exceed gamma_min");
    let gamma_factor = t.parameter(
        "gammaFactor",
        None,
        hw.gamma_factor,
        (Some(1.0), None),
        "gamma = gammaFactor * gamma_min when gamma = 0; must be > 1",
    );
    let m0 = t.parameter(
        "m0",
        Some("s4/m2"),
        hw.m0,
        POS,
        "Constant m0 of the nonlinear weights (29)-(30): c_d grows by (1 + m0 |C11 x_s|^2)",
    );
    let rho = t.parameter(
        "rho",
        None,
        hw.rho,
        POS,
        "Constant input weight W2 = rho of the H-infinity design; must be > 0",
    );
    let wc = t.parameter(
        "wc",
        Some("Hz"),
        hw.wc_hz,
        POS,
        "Cutoff of the low-pass weight W1(s) = wc/(s + wc) on the floor accelerations; must be > 0",
    );
    let eps_rel = t.parameter("epsRel", None, hw.eps_rel, POS, "eps of the Riccati equation relative to ||C11^T C11|| (makes inequality 25 strict); must be > 0");
    let q_accel = t.parameter(
        "qAccel",
        None,
        lw.q_accel,
        POS,
        "LQR cost: weight [s4/m2] on the sum of squared absolute floor accelerations",
    );
    let q_drift = t.parameter(
        "qDrift",
        None,
        lw.q_drift,
        POS,
        "LQR cost: weight [1/m2] on the sum of squared interstory drifts",
    );
    let q_vel = t.parameter(
        "qVel",
        None,
        lw.q_vel,
        POS,
        "LQR cost: weight [s2/m2] on the sum of squared floor velocities",
    );
    let r_force = t.parameter(
        "rForce",
        None,
        lw.r_force,
        POS,
        "LQR cost: weight [1/N2] on the squared force; must be > 0",
    );
    let sigma1 = t.parameter(
        "sigma1",
        Some("N.s/m"),
        init.sigma1,
        POS,
        "Known LuGre sigma1 of the damper (assumption i); must be > 0",
    );
    let sigma0a_init = t.parameter(
        "sigma0a_init",
        Some("N/m"),
        init.sigma0a,
        POS,
        "Initial estimate of sigma0a (Table I initial value)",
    );
    let sigma0b_init = t.parameter(
        "sigma0b_init",
        Some("N/(m.V)"),
        init.sigma0b,
        POS,
        "Initial estimate of sigma0b (Table I initial value)",
    );
    let sigma2a_init = t.parameter(
        "sigma2a_init",
        Some("N.s/m"),
        init.sigma2a,
        POS,
        "Initial estimate of sigma2a (Table I initial value)",
    );
    let sigma2b_init = t.parameter(
        "sigma2b_init",
        Some("N.s/(m.V)"),
        init.sigma2b,
        POS,
        "Initial estimate of sigma2b (Table I initial value)",
    );
    let fc_init = t.parameter(
        "Fc_init",
        Some("N"),
        init.fc,
        POS,
        "Initial estimate of Fc (Table I initial value)",
    );
    let bound_factor = t.parameter("boundFactor", None, 10.0, (Some(1.0), None), "Projection bounds of the estimates of [sigma0a, sigma0b, a0, sigma2a, sigma2b]: [initial/boundFactor, initial*boundFactor]; must be > 1");
    let l = t.parameter(
        "L",
        None,
        idc.l,
        POS,
        "Observer gain L [m/(N.s)] of eq. (17) (the paper used 0.05)",
    );
    let gamma_gain = t.parameter_array("Gamma", None, &DEFAULT_GAMMA, POS, |i| {
        format!("Adaptation gain of theta[{i}] (constant diagonal Gamma, eq. 18); 0 freezes it")
    });
    let rho_n = t.parameter(
        "rhoN",
        None,
        DEFAULT_RHO_N,
        POS,
        "Normalization N^2 = rhoN + phi^T phi of the adaptive law; must be > 0",
    );
    let delta = t.parameter(
        "delta",
        Some("N/V"),
        DEFAULT_DELTA,
        POS,
        "delta of eq. (31): smallest |rho1| the inverse divides by; must be > 0",
    );
    let use_measured_voltage = t.boolean_parameter("useMeasuredVoltage", false, "Identify with the measured voltage v_meas instead of the controller's own previous command");
    let gamma_min = t.calculated_parameter("gamma_min", None, "H-infinity norm of the weighted plant (smallest feasible gamma); 0 unless forceLaw = bilinearHinf");
    let gamma_used = t.calculated_parameter(
        "gamma_used",
        None,
        "The gamma of the H-infinity design; 0 unless forceLaw = bilinearHinf",
    );
    let riccati_residual = t.calculated_parameter(
        "riccati_residual",
        None,
        "Normalized residual of the design's Riccati equation (H-infinity or LQR): ||F(P)|| / (||Q|| + 2 ||A|| ||P|| + ||R|| ||P||^2); 0 for forceLaw = none",
    );

    let x = t.input_array("x", Some("m"), n, |i| {
        format!("Measured displacement of floor {i} relative to the ground")
    });
    let xd = t.input_array("xd", Some("m/s"), n, |i| {
        format!("Measured velocity of floor {i} relative to the ground")
    });
    let f_meas = t.input(
        "f_meas",
        Some("N"),
        0.0,
        "Measured damper force (sampled with the previous voltage)",
    );
    let v_meas = t.input(
        "v_meas",
        Some("V"),
        0.0,
        "Measured damper voltage (used by the identifier only when useMeasuredVoltage)",
    );
    // Physical ranges of the measurements (far beyond any building, within f64 arithmetic): a
    // value outside is refused when set, so the identifier's regressor cannot overflow.
    for (range, lim) in [(x.indices(), 100.0), (xd.indices(), 100.0)] {
        for vr in range {
            t.vars[vr].min = Some(-lim);
            t.vars[vr].max = Some(lim);
        }
    }
    for (vr, lim) in [(f_meas, 1e9), (v_meas, 1e3)] {
        t.vars[vr as usize].min = Some(-lim);
        t.vars[vr as usize].max = Some(lim);
    }
    // Every output is computed at the sample from that sample's inputs: direct feedthrough.
    let all_inputs: Vec<u32> = x
        .indices()
        .chain(xd.indices())
        .map(|i| i as u32)
        .chain([f_meas, v_meas])
        .collect();
    let out = |t: &mut VariableTable, name: &str, unit, d: &str| {
        t.output(name, unit, all_inputs.clone(), d)
    };
    let v = out(
        &mut t,
        "v",
        Some("V"),
        "Command voltage for the damper, in [0, vMax]",
    );
    let f_d = out(
        &mut t,
        "f_d",
        Some("N"),
        "Desired damper force from the force law",
    );
    let c_d = out(
        &mut t,
        "c_d",
        Some("N.s/m"),
        "Desired damping f_d / xd[1] (eq. 2)",
    );
    let f_sa = out(
        &mut t,
        "f_sa",
        Some("N"),
        "Dissipative part of f_d: f_d where f_d xd[1] >= 0, else 0",
    );
    let f_hat = out(
        &mut t,
        "f_hat",
        Some("N"),
        "Damper force estimated by the identified LuGre model (eq. 15)",
    );
    let z_hat = out(
        &mut t,
        "z_hat",
        Some("m"),
        "Observer estimate of the LuGre internal state (eq. 17)",
    );
    let eps = out(
        &mut t,
        "eps",
        Some("N"),
        "Identification error f_hat - f_meas (eq. 16)",
    );
    let theta_units = [
        Some("N/m"),
        Some("N/(m.V)"),
        Some("N.s/m2"),
        Some("N.s/m"),
        Some("N.s/(m.V)"),
    ];
    let theta_desc = [
        "sigma0a",
        "sigma0b",
        "sigma1 a0",
        "sigma1 + sigma2a",
        "sigma2b",
    ];
    let theta_first = t.len() as u32;
    for i in 0..5 {
        out(
            &mut t,
            &format!("theta[{}]", i + 1),
            theta_units[i],
            &format!(
                "Adapted parameter theta[{}] = {} (eq. 13)",
                i + 1,
                theta_desc[i]
            ),
        );
    }
    let theta = VrRange {
        first: theta_first,
        len: 5,
    };
    let sigma0a_hat = out(
        &mut t,
        "sigma0a_hat",
        Some("N/m"),
        "Estimated sigma0a (eq. 13)",
    );
    let sigma0b_hat = out(
        &mut t,
        "sigma0b_hat",
        Some("N/(m.V)"),
        "Estimated sigma0b (eq. 13)",
    );
    let sigma2a_hat = out(
        &mut t,
        "sigma2a_hat",
        Some("N.s/m"),
        "Estimated sigma2a = theta[4] - sigma1 (eq. 13)",
    );
    let sigma2b_hat = out(
        &mut t,
        "sigma2b_hat",
        Some("N.s/(m.V)"),
        "Estimated sigma2b (eq. 13)",
    );
    let fc_hat = out(
        &mut t,
        "Fc_hat",
        Some("N"),
        "Estimated Fc = sigma1 theta[1] / theta[3] (eq. 13)",
    );

    let layout = Layout {
        m,
        k,
        c,
        force_law,
        voltage_law,
        v_const,
        v_max,
        gamma,
        gamma_factor,
        m0,
        rho,
        wc,
        eps_rel,
        q_accel,
        q_drift,
        q_vel,
        r_force,
        sigma1,
        sigma0a_init,
        sigma0b_init,
        sigma2a_init,
        sigma2b_init,
        fc_init,
        bound_factor,
        l,
        gamma_gain,
        rho_n,
        delta,
        use_measured_voltage,
        gamma_min,
        gamma_used,
        riccati_residual,
        x,
        xd,
        f_meas,
        v_meas,
        v,
        f_d,
        c_d,
        f_sa,
        f_hat,
        z_hat,
        eps,
        theta,
        sigma0a_hat,
        sigma0b_hat,
        sigma2a_hat,
        sigma2b_hat,
        fc_hat,
    };
    let info = ModelInfo {
        model_name: super::MODEL_IDENTIFIER.to_string(),
        model_identifier: super::MODEL_IDENTIFIER,
        description: format!(
            "Semi-active MR damper controller for the {n}-story structure \"{}\": force law (bilinear H-infinity / LQR) and voltage law (adaptive inverse / fixed inverse / clipped on-off / constant)",
            structure.name
        ),
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: concat!("mr-isolation-fmu packer ", env!("CARGO_PKG_VERSION")),
        units: units(),
        enumerations: vec![fl, vl],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 1e-3, tolerance: None },
        table: t,
    };
    (info, layout)
}
