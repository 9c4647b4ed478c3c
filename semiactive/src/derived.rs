//! The controller defaults derived from the structure file (SPEC 2.4): what the controller FMU
//! starts from when nothing but its `resources/structure.toml` (design model and `[damper]`
//! table) is known.
//!
//! - [`DerivedIdentifier`]: the identifier's initial estimates (the damper's LuGre model, for
//!   Spencer's Bouc-Wen damper its LuGre equivalent, [`equivalent_lugre`]), gains and the voltage
//!   law's delta, scaled to the damper;
//! - [`DesignLevel`]: the design-level response and the rho of the bilinear law;
//! - [`Derived::for_structure`]: all of them for a structure file, as the FMU's start values
//!   (rounded to 3 digits, [`round3`]).
//!
//! The derivations live here, over the modules whose defaults they set (identification, voltage,
//! hinf), so that none of those needs another one's constants.

use crate::damper::lugre::z_after_held_step;
use crate::damper::{BoucWenParams, Damper, DamperModel, LuGreParams};
use crate::design_model::DesignError;
use crate::hinf::{HinfDesign, HinfWeights};
use crate::identification::{
    theta_from_params, DEFAULT_ADAPTATION_GAIN, DEFAULT_RHO_N, NUM_PARAMS,
};
use crate::kalman::KalmanNoise;
use crate::linalg;
use crate::lqr::LqrWeights;
use crate::math;
use crate::params::{positive, InvalidParameter};
use crate::structure::{DamperSpec, ShearBuilding, StructureFile, DEFAULT_GROUND_RMS, MAX_STORIES};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Integrator tolerance of the Bouc-Wen force record [`equivalent_lugre`] fits.
const FIT_TOL: f64 = 1e-7;

/// The identifier's defaults (and the voltage law's delta) for the damper the controller is told
/// about, the structure file's `[damper]` (SPEC 2.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DerivedIdentifier {
    /// Initial estimates; their `sigma1` is the known s1.
    pub initial: LuGreParams,
    pub adaptation_gain: [f64; NUM_PARAMS],
    pub rho_n: f64,
    /// delta of eq. (31) [N/V].
    pub delta: f64,
    /// RMS(fit - damper) / RMS(damper force) of the LuGre equivalent of a Bouc-Wen damper over
    /// its fitting record (0 for a LuGre damper).
    pub fit_residual: f64,
}

/// Sliding force at vMax, Fc (1 + s0b/s0a vMax) (eq. 8 without the viscous part) [N]: the force
/// scale of the gains.
fn sliding_force(p: &LuGreParams, v_max: f64) -> f64 {
    p.fc * (1.0 + p.sigma0b / p.sigma0a * v_max)
}

/// `x` rounded to 3 significant digits (as Table I prints its values): readable defaults, and
/// the same modelDescription.xml (GUID) whatever the last bits of a fit or design.
pub fn round3(x: f64) -> f64 {
    format!("{x:.2e}").parse().unwrap_or(x)
}

impl DerivedIdentifier {
    /// The rule of SPEC 2.4:
    /// - initial estimates: the paper's Table I initial values for the paper's damper (Table I
    ///   converged values, the project's default); a LuGre damper's own parameters otherwise;
    ///   for Spencer's Bouc-Wen damper its LuGre equivalent ([`equivalent_lugre`]);
    /// - gains that keep the paper's rule Gamma_i ~ theta_i^2 (module docs) and the adaptation
    ///   rates of the defaults: Gamma_i = default_i (theta_i / theta_i,ref)^2 and
    ///   rhoN = default (F / F_ref)^2, with F the sliding force at vMax and ref the Table I
    ///   initial values at 1.25 V. The rate of theta_i is Gamma_i phi_i^2 / N^2, about
    ///   Gamma_i phi_i^2 / rhoN, and Gamma_i phi_i^2 scales as (theta_i phi_i)^2, the square of
    ///   a force: both scale as F^2, so the rates carry over to a damper of another size;
    /// - delta = default (F_v / F_v,ref), F_v = Fc s0b / s0a the voltage sensitivity of the
    ///   sliding force [N/V] (delta stays about 1 % of rho1 in sliding).
    ///
    /// The `[damper]` table's `*_init` entries replace the estimates they name; the gains then
    /// follow from the estimates used. With a Bouc-Wen damper and all five given, the fit is
    /// skipped and the known s1 is the table's `sigma1`, which must then be given too.
    ///
    /// For the paper's damper every value equals the constant default. `f1_hz` is the
    /// structure's first modal frequency (the frequency of the fitting record).
    pub fn for_damper(spec: &DamperSpec, f1_hz: f64) -> Result<DerivedIdentifier, String> {
        let reference = LuGreParams::TABLE_I_INITIAL;
        let given = &spec.identifier_init;
        let (initial, fit_residual) = match spec.model {
            DamperModel::BoucWen if given.is_complete() => {
                if spec.lugre.sigma1 == LuGreParams::TABLE_I_CONVERGED.sigma1 {
                    return Err(
                        "[damper] model = \"boucWen\" with all five *_init estimates: \
                                give the identifier's known sigma1 too (the fit that would give \
                                it is skipped)"
                            .into(),
                    );
                }
                (given.applied_to(spec.lugre), 0.0)
            }
            DamperModel::BoucWen => {
                let (p, r) = equivalent_lugre(&spec.bouc_wen, spec.v_max, f1_hz).map_err(|e| {
                    format!(
                        "{e}; the [damper] table may give the identifier's estimates instead \
                         ({} and sigma1)",
                        crate::structure::IdentifierInit::NAMES.join(", ")
                    )
                })?;
                (given.applied_to(p.map_round()), r)
            }
            DamperModel::LuGre if spec.lugre != LuGreParams::TABLE_I_CONVERGED => {
                (given.applied_to(spec.lugre), 0.0)
            }
            _ => (given.applied_to(reference), 0.0),
        };
        initial
            .validate()
            .map_err(|e| format!("the identifier's initial estimates: {e}"))?;
        let (th, th_ref) = (theta_from_params(&initial), theta_from_params(&reference));
        let mut adaptation_gain = DEFAULT_ADAPTATION_GAIN;
        for i in 0..NUM_PARAMS {
            let r = th[i] / th_ref[i];
            adaptation_gain[i] = round3(adaptation_gain[i] * r * r);
        }
        let f = sliding_force(&initial, spec.v_max) / sliding_force(&reference, LuGreParams::V_MAX);
        let fv = (initial.fc * initial.sigma0b / initial.sigma0a)
            / (reference.fc * reference.sigma0b / reference.sigma0a);
        Ok(DerivedIdentifier {
            initial,
            adaptation_gain,
            rho_n: round3(DEFAULT_RHO_N * f * f),
            delta: round3(crate::voltage::DEFAULT_DELTA * fv),
            fit_residual,
        })
    }
}

trait MapRound {
    fn map_round(self) -> Self;
}

impl MapRound for LuGreParams {
    fn map_round(self) -> Self {
        LuGreParams {
            sigma0a: round3(self.sigma0a),
            sigma0b: round3(self.sigma0b),
            sigma1: round3(self.sigma1),
            sigma2a: round3(self.sigma2a),
            sigma2b: round3(self.sigma2b),
            fc: round3(self.fc),
        }
    }
}

/// Most samples per cycle of [`equivalent_lugre`]'s record: at 1 kHz down to 1 Hz, coarser below
/// (a 0.2 Hz isolation mode would need 5000 per cycle at 1 kHz for nothing).
pub const MAX_SAMPLES_PER_CYCLE: usize = 1000;

/// Every term of the LuGre equivalent must carry at least this share of the record's RMS force
/// (its parameter's lower bound in [`equivalent_lugre`]'s constrained fit).
pub const MIN_TERM_SHARE: f64 = 1e-3;

/// The LuGre parameters that best reproduce a Bouc-Wen damper over a record at the structure's
/// first modal frequency `f1_hz`: sine displacements of amplitude 1/4, 1/2 and 1 times the
/// damper's hysteresis scale (A / (gamma + beta))^(1/n) (its pre-yield to fully yielded range),
/// each at 0, vMax/2 and vMax, three cycles each, sampled at 1 kHz (at [`MAX_SAMPLES_PER_CYCLE`]
/// per cycle below 1 Hz). Returns the parameters and the relative RMS residual.
///
/// The fit is the separable least squares of [`fit_lugre`] (a search over a0 = s0a/Fc, the
/// linear parameters solved for each a0) with every linear parameter bounded below by
/// [`MIN_TERM_SHARE`] of the record's RMS force over the RMS of its regressor, so that the result
/// is always a valid LuGre model (every parameter > 0). Where the unconstrained optimum is valid
/// the two agree; where it is not (an isolation mode below about 1.7 Hz with Spencer's damper:
/// sigma0b < 0) the constrained optimum is the best valid model (each bounded linear problem is
/// solved exactly, over the 2^5 sets of parameters at their bound).
///
/// [`fit_lugre`]: crate::damper::fit::fit_lugre
pub fn equivalent_lugre(
    bw: &BoucWenParams,
    v_max: f64,
    f1_hz: f64,
) -> Result<(LuGreParams, f64), String> {
    use crate::damper::fit::{best_a0, lugre_params, simulate, DamperRecord};
    positive("f1 (first modal frequency)", f1_hz).map_err(|e| e.to_string())?;
    bw.validate().map_err(|e| e.to_string())?;
    positive("vMax", v_max).map_err(|e| e.to_string())?;
    let scale = math::powf(bw.a / (bw.gamma + bw.beta), 1.0 / bw.n);
    let w = 2.0 * PI * f1_hz;
    let dt = if 1e3 / f1_hz <= MAX_SAMPLES_PER_CYCLE as f64 {
        1e-3
    } else {
        1.0 / (f1_hz * MAX_SAMPLES_PER_CYCLE as f64)
    };
    let cycle = (1.0 / (f1_hz * dt)).round().max(8.0) as usize;
    let mut rec = DamperRecord::default();
    for amplitude in [0.25, 0.5, 1.0].map(|a| a * scale) {
        for v in [0.0, 0.5 * v_max, v_max] {
            for i in 0..3 * cycle {
                let phase = w * i as f64 * dt;
                rec.t.push(rec.t.len() as f64 * dt);
                rec.x.push(amplitude * math::sin(phase));
                rec.xd.push(amplitude * w * math::cos(phase));
                rec.v.push(v);
            }
        }
    }
    let damper = Damper::BoucWen(*bw);
    // 1e-7: far below the fit residual, and 5 times faster than the plant's 1e-10 in debug builds.
    rec.f = simulate(&damper, &rec, v_max, FIT_TOL, FIT_TOL)
        .map_err(|e| format!("the Bouc-Wen damper's fitting record: {e}"))?;
    let btb: f64 = rec.f.iter().map(|f| f * f).sum();
    if !(btb.is_finite() && btb > 0.0) {
        return Err(format!(
            "the Bouc-Wen damper's fitting record has no force (sum of squares {btb}): no LuGre \
             equivalent; give the identifier's sigma0a_init, sigma0b_init, sigma2a_init, \
             sigma2b_init and Fc_init in the [damper] table"
        ));
    }
    let eval = |ln_a0: f64| bounded_fit(&rec, dt, math::exp(ln_a0), btb);
    let a0 = best_a0(|ln_a0| eval(ln_a0).1);
    let (theta, sse) = eval(math::ln(a0));
    let params = lugre_params(&theta, a0);
    params.validate().map_err(|e| {
        format!("the LuGre equivalent of the Bouc-Wen damper is not a valid model: {e}")
    })?;
    Ok((params, (sse / btb).sqrt()))
}

/// For a fixed a0: the LuGre [s0a, s0b, s1, s2a, s2b] that minimize the squared force error over
/// `rec` with each bounded below ([`MIN_TERM_SHARE`]), and that squared error (`btb` = sum f^2).
/// z follows eq. (6) exactly over each sample step `dt` with x' held ([`z_after_held_step`], as
/// `fit_lugre`).
fn bounded_fit(
    rec: &crate::damper::fit::DamperRecord,
    dt: f64,
    a0: f64,
    btb: f64,
) -> ([f64; 5], f64) {
    const P: usize = 5;
    let mut m = [[0.0; P]; P];
    let mut mb = [0.0; P];
    let mut z = 0.0;
    for ((&xd, &v), &f) in rec.xd.iter().zip(&rec.v).zip(&rec.f) {
        let zd = xd - a0 * xd.abs() * z;
        let row = [z, z * v, zd, xd, xd * v];
        for r in 0..P {
            mb[r] += row[r] * f;
            for c in 0..P {
                m[r][c] += row[r] * row[c];
            }
        }
        z = z_after_held_step(z, xd, a0, dt);
    }
    let lower: [f64; P] = std::array::from_fn(|j| {
        if m[j][j] > 0.0 {
            MIN_TERM_SHARE * (btb / m[j][j]).sqrt()
        } else {
            f64::MIN_POSITIVE
        }
    });
    let sse = |th: &[f64; P]| {
        let mut q = btb;
        for r in 0..P {
            q -= 2.0 * th[r] * mb[r];
            for c in 0..P {
                q += th[r] * m[r][c] * th[c];
            }
        }
        q.max(0.0)
    };
    // The bounded problem is convex: its solution is the unconstrained minimum over the free
    // parameters with the others at their bound, for one of the 2^5 sets; the feasible one with
    // the smallest error is it.
    let mut best: Option<([f64; P], f64)> = None;
    for fixed in 0u32..(1 << P) {
        let free: Vec<usize> = (0..P).filter(|j| fixed & (1 << j) == 0).collect();
        let mut th = lower;
        if !free.is_empty() {
            let k = free.len();
            // Scaled normal equations of the free parameters, the fixed ones moved to the right.
            let d: Vec<f64> = free
                .iter()
                .map(|&j| m[j][j].sqrt().max(1e-300).recip())
                .collect();
            let a = DMatrix::from_fn(k, k, |r, c| m[free[r]][free[c]] * d[r] * d[c]);
            let rhs = nalgebra::DVector::from_fn(k, |r, _| {
                let j = free[r];
                let fixed_part: f64 = (0..P)
                    .filter(|c| fixed & (1 << c) != 0)
                    .map(|c| m[j][c] * lower[c])
                    .sum();
                (mb[j] - fixed_part) * d[r]
            });
            let Some(y) = a
                .clone()
                .cholesky()
                .map(|ch| ch.solve(&rhs))
                .or_else(|| a.lu().solve(&rhs))
            else {
                continue;
            };
            for (r, &j) in free.iter().enumerate() {
                th[j] = y[r] * d[r];
            }
        }
        if th.iter().zip(&lower).any(|(t, l)| !t.is_finite() || t < l) {
            continue;
        }
        let e = sse(&th);
        if best.is_none_or(|(_, b)| e < b) {
            best = Some((th, e));
        }
    }
    // The all-at-bound set is always feasible.
    best.unwrap_or((lower, sse(&lower)))
}

/// What the derived rho follows from besides the design model: the damper the controller is told
/// about, as the LuGre model of its identifier, and the design excitation (SPEC 2.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceScale {
    /// The controller's model of the damper (its initial estimates).
    pub damper: LuGreParams,
    /// The largest command voltage \[V\].
    pub v_max: f64,
    /// Two-sided intensity of the ground acceleration as white noise [(m/s2)^2 s] (the Kalman
    /// design's `kfQ`: one design excitation for both).
    pub excitation: f64,
}

/// The damping ratio of the first mode that the bilinear law asks for at the design level
/// (SPEC 2.4): 10 %, a usual target of supplemental damping. It sets the law's force level in
/// units of the structure: the damping coefficient 2 zeta M omega_1.
pub const DESIGN_DAMPING_RATIO: f64 = 0.1;

/// The design-level response of SPEC 2.4 and the rho it gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignLevel {
    /// RMS floor-1 velocity of the design model with the damper at 0 V, statistically
    /// linearized, under the design excitation [m/s].
    pub rms_xd1: f64,
    /// The damper's equivalent viscous coefficient there, s2a + sqrt(2/pi) Fc / rms_xd1 [N s/m].
    pub c_equivalent: f64,
    /// RMS of the law's c_d along that response with rho = 1 [N s/m] (it scales with 1/rho^2).
    pub rms_cd_unit_rho: f64,
    /// The damping coefficient asked for: 2 [`DESIGN_DAMPING_RATIO`] (sum of m) omega_1 [N s/m].
    pub c_target: f64,
    /// The rho of the damping ratio, sqrt(rms_cd_unit_rho / c_target) [m/(kg s)].
    pub rho_damping: f64,
    /// The smallest rho whose RMS f_d along that response is within the damper's capacity,
    /// RMS f_d(rho) = rms_force_at_v_max [m/(kg s)].
    pub rho_capacity: f64,
    /// The derived rho: max(rho_damping, rho_capacity) [m/(kg s)].
    pub rho: f64,
    /// RMS of the law's f_d along that response with that rho \[N\] (for comparison with the
    /// damper's force).
    pub rms_fd: f64,
    /// RMS of the damper's steady-sliding force at vMax along that response (eq. 8) \[N\]: the
    /// damper's capacity at the design level.
    pub rms_force_at_v_max: f64,
    /// RMS absolute acceleration of every floor along that response [m/s2] (floor 1 with the
    /// linearized damper force).
    pub rms_accel: [f64; MAX_STORIES],
}

impl DesignLevel {
    /// The design level of `design` (any rho; P does not depend on it) for `scale`.
    ///
    /// The response is the stationary covariance X of the generalized plant (design model + W1)
    /// with the damper's force replaced by c_eq x1', A X + X A^T + q b1 b1^T = 0 (Lyapunov). The
    /// 0-V LuGre force in sliding, Fc sgn(x1') + s2a x1' (eq. 8), has for a Gaussian x1' of RMS
    /// s the equivalent coefficient c_eq = s2a + sqrt(2/pi) Fc / s (statistical linearization);
    /// s = RMS x1' of that X is one equation in s, solved by regula falsi (its two sides move
    /// in opposite directions, so the root is unique). Along x_s Gaussian, with u = x1' and
    /// w = (P x_s)_(N+1), f_d = u^2 w / (rho^2 m1) and E[u^4 w^2] = 3 s_u^4 s_w^2 + 12 s_u^2 s_uw^2
    /// (Isserlis), and c_d = u w / (rho^2 m1) with E[u^2 w^2] = s_u^2 s_w^2 + 2 s_uw^2. rho makes
    /// RMS c_d equal to [`DesignLevel::c_target`].
    pub fn of(
        design: &HinfDesign,
        building: &ShearBuilding,
        scale: &ForceScale,
    ) -> Result<DesignLevel, DesignError> {
        let plant = &design.plant;
        let n = plant.states();
        let xd1 = plant.xd1_index();
        let d = &scale.damper;
        positive("kfQ", scale.excitation)?;
        positive("vMax", scale.v_max)?;
        d.validate()?;
        let b1 = DMatrix::from_column_slice(n, 1, plant.b1.as_slice());
        let q = &b1 * b1.transpose() * scale.excitation;
        let covariance = |c_eq: f64| -> Result<DMatrix<f64>, DesignError> {
            let mut a = plant.a.clone();
            a[(xd1, xd1)] -= c_eq / plant.m1;
            // solve_lyapunov solves A^T X + X A + Q = 0: pass A^T for A X + X A^T + Q = 0.
            Ok(linalg::solve_lyapunov(&a.transpose(), &q)?.0)
        };
        let c_eq = |s: f64| d.sigma2a + (2.0 / PI).sqrt() * d.fc / s;
        let rms_xd1 = |s: f64| covariance(c_eq(s)).map(|x| x[(xd1, xd1)].max(0.0).sqrt());
        // Root of g(l) = l - ln rms_xd1(e^l), which rises with l (rms_xd1 falls as c_eq grows),
        // by regula falsi with the Illinois modification (about 10 Lyapunov solutions where
        // bisection needs 40; this runs at every instantiation).
        let g = |l: f64| -> Result<f64, DesignError> { Ok(l - math::ln(rms_xd1(math::exp(l))?)) };
        let (mut a, mut b) = (math::ln(1e-9), math::ln(1e3));
        let (mut ga, mut gb) = (g(a)?, g(b)?);
        for _ in 0..100 {
            if !(ga < 0.0 && gb > 0.0 || ga > 0.0 && gb < 0.0) || (b - a).abs() < 1e-12 {
                break;
            }
            let c = b - gb * (b - a) / (gb - ga);
            let gc = g(c)?;
            if gc.abs() < 1e-12 {
                (b, gb) = (c, gc);
                break;
            }
            if (gc > 0.0) == (gb > 0.0) {
                ga *= 0.5;
            } else {
                (a, ga) = (b, gb);
            }
            (b, gb) = (c, gc);
        }
        let s = math::exp(if ga.abs() < gb.abs() { a } else { b });
        let x = covariance(c_eq(s))?;
        let p = design.p.column(xd1);
        let su2 = x[(xd1, xd1)];
        let xp = &x * p;
        let (sw2, suw) = (p.dot(&xp), xp[xd1]);
        let rms_fd_unit_rho = (3.0 * su2 * su2 * sw2 + 12.0 * su2 * suw * suw).sqrt() / plant.m1;
        let rms_cd_unit_rho = (su2 * sw2 + 2.0 * suw * suw).sqrt() / plant.m1;
        let omega_1 = 2.0 * PI * building.modal_frequencies_hz()[0];
        let c_target = 2.0 * DESIGN_DAMPING_RATIO * building.m.iter().sum::<f64>() * omega_1;
        let (fv, cv) = (
            d.fc * (1.0 + d.sigma0b / d.sigma0a * scale.v_max),
            d.sigma2a + d.sigma2b * scale.v_max,
        );
        let su = su2.sqrt();
        let rms_force_at_v_max =
            (fv * fv + 2.0 * fv * cv * su * (2.0 / PI).sqrt() + cv * cv * su2).sqrt();
        let rho_damping = (rms_cd_unit_rho / c_target).sqrt();
        let rho_capacity = (rms_fd_unit_rho / rms_force_at_v_max).sqrt();
        let rho = rho_damping.max(rho_capacity);
        if !(rho.is_finite() && rho > 0.0) {
            return Err(DesignError::Parameter(InvalidParameter {
                name: "rho (derived)".into(),
                value: rho,
                allowed: format!(
                    "(0, inf): the design response (RMS xd[1] = {su} m/s) gives no desired force"
                ),
            }));
        }
        // The absolute accelerations are rows N..2N of the linearized A (the ground
        // acceleration cancels: x'' = A x + b1 ag with b1 = -1 there, a = x'' + ag).
        let c_eq_s = c_eq(s);
        let mut a_lin = plant.a.clone();
        a_lin[(xd1, xd1)] -= c_eq_s / plant.m1;
        let floors = building.stories();
        let mut rms_accel = [0.0; MAX_STORIES];
        for (i, r) in rms_accel.iter_mut().enumerate().take(floors) {
            let row = a_lin.row(floors + i);
            *r = (row * &x * row.transpose())[(0, 0)].max(0.0).sqrt();
        }
        Ok(DesignLevel {
            rms_xd1: su,
            c_equivalent: c_eq_s,
            rms_cd_unit_rho,
            c_target,
            rho_damping,
            rho_capacity,
            rho,
            rms_fd: rms_fd_unit_rho / (rho * rho),
            rms_force_at_v_max,
            rms_accel,
        })
    }

    /// The LQR weights of SPEC 2.4 (Bryson's rule: each regulated quantity over its size at the
    /// design level): `qAccel[i] = 1 / (N RMS a_i^2)`, each floor's absolute acceleration over its
    /// RMS along the design response (so that the N terms sum to 1 there); qDrift = qVel = 0;
    /// rForce = 1 / F^2 with F the damper's RMS force at vMax there (its capacity). Rounded to 3
    /// digits; `n` floors.
    /// `Err` names a floor whose design response has no (resolvable) acceleration.
    pub fn lqr_weights(&self, n: usize) -> Result<LqrWeights, InvalidParameter> {
        let mut w = LqrWeights::uniform(n, 0.0, 0.0, 0.0, round3(self.rms_force_at_v_max.powi(-2)));
        positive("rForce (1 / RMS damper force at vMax^2)", w.r_force)?;
        for (i, (q, a)) in w.q_accel.iter_mut().zip(&self.rms_accel).enumerate() {
            *q = round3(1.0 / (n as f64 * a * a));
            positive(
                &format!(
                    "qAccel[{}] (1 / (N RMS a_{}^2) of the design response)",
                    i + 1,
                    i + 1
                ),
                *q,
            )?;
        }
        Ok(w)
    }
}

/// [`HinfDesign::new`], with `rho` = 0 replaced by the derived rho of [`DesignLevel`].
pub fn design_with_derived_rho(
    building: &ShearBuilding,
    weights: &HinfWeights,
    scale: &ForceScale,
) -> Result<(HinfDesign, Option<DesignLevel>), DesignError> {
    if weights.rho != 0.0 {
        return Ok((HinfDesign::new(building, weights)?, None));
    }
    let mut design = HinfDesign::new(
        building,
        &HinfWeights {
            rho: 1.0,
            ..weights.clone()
        },
    )?;
    let level = DesignLevel::of(&design, building, scale)?;
    design.weights.rho = level.rho;
    Ok((design, Some(level)))
}

/// Every default the controller derives from a structure file (SPEC 2.4).
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    /// The damper the structure file describes.
    pub damper: DamperSpec,
    pub identifier: DerivedIdentifier,
    /// The design level's RMS ground acceleration, the structure file's `[design] groundRms`
    /// [m/s2].
    pub ground_rms: f64,
    /// The design excitation: white-noise ground acceleration of this intensity
    /// [(m/s2)^2 s] ([`design_excitation`]); also the Kalman design's default kfQ.
    pub excitation: f64,
    /// The design level, with rho rounded to 3 digits.
    pub level: DesignLevel,
    /// The LQR weights of the design level ([`DesignLevel::lqr_weights`]).
    pub lqr: LqrWeights,
}

/// The intensity of the white-noise design excitation for a design level of `ground_rms`
/// [m/s2] RMS: the default kfQ (1e-2 (m/s2)^2 s, the 0-20 Hz, 0.5 m/s2 RMS random motion's
/// sigma^2 / (2 * 20 Hz) = 6.25e-3 rounded up, SPEC 7) times (ground_rms / 0.5 m/s2)^2.
pub fn design_excitation(ground_rms: f64) -> f64 {
    let r = ground_rms / DEFAULT_GROUND_RMS;
    KalmanNoise::default().q * r * r
}

impl Derived {
    /// The defaults for `structure` (design model, `[damper]` and `[design]` tables), with the
    /// default wc, gammaFactor and epsRel. Errors name the structure file.
    pub fn for_structure(structure: &StructureFile) -> Result<Derived, String> {
        let named = |e: String| format!("structure file \"{}\": {e}", structure.name);
        let building = structure.building().map_err(|e| named(e.to_string()))?;
        let damper = structure.damper().map_err(named)?;
        let ground_rms = structure.design_level().map_err(named)?;
        let excitation = round3(design_excitation(ground_rms));
        let identifier = DerivedIdentifier::for_damper(&damper, building.modal_frequencies_hz()[0])
            .map_err(named)?;
        let level = derived_level(&building, &damper, &identifier, excitation)
            .map_err(|e| named(format!("deriving rho and the LQR weights: {e}")))?;
        Ok(Derived {
            damper,
            identifier,
            ground_rms,
            excitation,
            lqr: level
                .lqr_weights(building.stories())
                .map_err(|e| named(format!("deriving the LQR weights: {e}")))?,
            level,
        })
    }
}

/// The design level and rho of SPEC 2.4 for `building` with the derived initial estimates,
/// vMax, the default weights and the design excitation `excitation`, rho rounded to 3 digits.
fn derived_level(
    building: &ShearBuilding,
    damper: &DamperSpec,
    identifier: &DerivedIdentifier,
    excitation: f64,
) -> Result<DesignLevel, DesignError> {
    let scale = ForceScale {
        damper: identifier.initial,
        v_max: damper.v_max,
        excitation,
    };
    let weights = HinfWeights {
        rho: 0.0,
        ..HinfWeights::default()
    };
    let (_, level) = design_with_derived_rho(building, &weights, &scale)?;
    let level = level.expect("rho = 0 is derived");
    Ok(DesignLevel {
        rho: round3(level.rho),
        ..level
    })
}
