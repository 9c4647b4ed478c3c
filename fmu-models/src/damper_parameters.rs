//! The damper parameters shared by `IsolatedStructure` and `MRDamper`: one definition of their
//! names, units, ranges, defaults and descriptions (SPEC section 3), and of how their values
//! become a [`Damper`].

use fmi2_export::VariableTable;
use semiactive::damper::{BoucWenParams, Damper, LuGreParams};
use semiactive::plant::{DEFAULT_ABS_TOL, DEFAULT_REL_TOL};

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

/// Value references of the damper, voltage-saturation and integrator parameters.
#[derive(Clone, Debug)]
pub struct DamperVrs {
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
}

const POS: (Option<f64>, Option<f64>) = (Some(0.0), None);

/// Add the LuGre parameters (Table I converged values), the Bouc-Wen parameters (Spencer 1997,
/// SI), `vMax`, `relTol` and `absTol` to `t`, in that order.
pub fn add(t: &mut VariableTable) -> DamperVrs {
    let lg = LuGreParams::TABLE_I_CONVERGED;
    let b = BoucWenParams::SPENCER_1997;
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
            b.c0a,
            POS,
            "Bouc-Wen: viscous damping c0 at 0 V; must be > 0",
        ),
        c0b: p(
            "bw_c0b",
            Some("N.s/(m.V)"),
            b.c0b,
            POS,
            "Bouc-Wen: voltage-dependent part of c0",
        ),
        k0: p(
            "bw_k0",
            Some("N/m"),
            b.k0,
            POS,
            "Bouc-Wen: stiffness k0 at large velocity",
        ),
        c1a: p(
            "bw_c1a",
            Some("N.s/m"),
            b.c1a,
            POS,
            "Bouc-Wen: viscous damping c1 at 0 V (roll-off at low velocity); must be > 0",
        ),
        c1b: p(
            "bw_c1b",
            Some("N.s/(m.V)"),
            b.c1b,
            POS,
            "Bouc-Wen: voltage-dependent part of c1",
        ),
        k1: p(
            "bw_k1",
            Some("N/m"),
            b.k1,
            POS,
            "Bouc-Wen: accumulator stiffness k1",
        ),
        x0: p(
            "bw_x0",
            Some("m"),
            b.x0,
            (None, None),
            "Bouc-Wen: initial displacement x0 of the accumulator spring k1",
        ),
        alpha_a: p(
            "bw_alpha_a",
            Some("N/m"),
            b.alpha_a,
            POS,
            "Bouc-Wen: evolutionary stiffness alpha at 0 V",
        ),
        alpha_b: p(
            "bw_alpha_b",
            Some("N/(m.V)"),
            b.alpha_b,
            POS,
            "Bouc-Wen: voltage-dependent part of alpha",
        ),
        gamma: p(
            "bw_gamma",
            Some("1/m2"),
            b.gamma,
            POS,
            "Bouc-Wen: hysteresis shape parameter gamma",
        ),
        beta: p(
            "bw_beta",
            Some("1/m2"),
            b.beta,
            POS,
            "Bouc-Wen: hysteresis shape parameter beta",
        ),
        a: p(
            "bw_A",
            None,
            b.a,
            POS,
            "Bouc-Wen: hysteresis parameter A (dimensionless); must be > 0",
        ),
        n: p(
            "bw_n",
            None,
            b.n,
            (Some(1.0), Some(10.0)),
            "Bouc-Wen: hysteresis exponent n (dimensionless)",
        ),
        eta: p(
            "bw_eta",
            Some("1/s"),
            b.eta,
            POS,
            "Bouc-Wen: rate of the first-order lag u' = -eta (u - v); must be > 0",
        ),
    };
    let v_max = p("vMax", Some("V"), LuGreParams::V_MAX, POS, "Voltage saturation: the damper sees v clipped to [0, vMax] (1.25 V for the paper's LuGre damper; use 2.25 V for Spencer's damper)");
    let rel_tol = p(
        "relTol",
        None,
        DEFAULT_REL_TOL,
        (Some(1e-14), Some(0.1)),
        "Integrator: relative tolerance of the adaptive Dormand-Prince 5(4) solver inside doStep",
    );
    let abs_tol = p("absTol", None, DEFAULT_ABS_TOL, (Some(1e-16), Some(1.0)), "Integrator: absolute tolerance, relative to each state's typical magnitude (displacements 1 mm, velocities 10 mm/s, the damper model's own for its states)");
    DamperVrs {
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
    }
}

impl DamperVrs {
    pub fn lugre(&self, v: &[f64]) -> LuGreParams {
        let g = |vr: u32| v[vr as usize];
        LuGreParams {
            sigma0a: g(self.sigma0a),
            sigma0b: g(self.sigma0b),
            sigma1: g(self.sigma1),
            sigma2a: g(self.sigma2a),
            sigma2b: g(self.sigma2b),
            fc: g(self.fc),
        }
    }

    pub fn bouc_wen(&self, v: &[f64]) -> BoucWenParams {
        let g = |vr: u32| v[vr as usize];
        let b = &self.bw;
        BoucWenParams {
            c0a: g(b.c0a),
            c0b: g(b.c0b),
            k0: g(b.k0),
            c1a: g(b.c1a),
            c1b: g(b.c1b),
            k1: g(b.k1),
            x0: g(b.x0),
            alpha_a: g(b.alpha_a),
            alpha_b: g(b.alpha_b),
            gamma: g(b.gamma),
            beta: g(b.beta),
            a: g(b.a),
            n: g(b.n),
            eta: g(b.eta),
        }
    }

    /// The damper selected by a `damperModel` value (0 none, 1 LuGre, 2 Bouc-Wen), or an error
    /// naming the allowed values (`allowed`, e.g. "[0, 2] (0 none, 1 LuGre, 2 Bouc-Wen)").
    pub fn damper(&self, v: &[f64], model: i64, allowed: &str) -> Result<Damper, String> {
        match model {
            0 if allowed.contains("0 none") => Ok(Damper::None),
            1 => Ok(Damper::LuGre(self.lugre(v))),
            2 => Ok(Damper::BoucWen(self.bouc_wen(v))),
            other => Err(format!(
                "parameter \"damperModel\" = {other} is outside its allowed range {allowed}"
            )),
        }
    }
}
