//! Adaptive identification of the modified LuGre damper with a nonlinear observer (paper III.B,
//! SPEC 2.2).
//!
//! # The paper's algorithm
//!
//! With `a0 = s0a / Fc`, eq. (9) writes the model linearly in the parameters:
//!
//! ```text
//! theta = [s0a, s0b, s1 a0, s1 + s2a, s2b]                      (10)
//! phi   = [z, z v, -|x'| z, x', x' v]                           (11)
//! f     = theta^T phi                                           (12)
//! ```
//!
//! z is not measured, so `phi_hat` uses the observer's `z_hat` (14); `f_hat = theta_hat^T phi_hat`
//! (15), `eps = f_hat - f_meas` (16), `N^2 = rhoN + phi_hat^T phi_hat`, and
//!
//! ```text
//! theta_hat' = -Gamma phi_hat eps / N^2                         (18), Gamma constant diagonal
//! z_hat'     = x' - (theta_hat_3 / s1) |x'| z_hat - L eps       (17), L >= 0
//! ```
//!
//! s1 is known (assumption i); it is the `sigma1` field of [`IdentifierConfig::initial`]. The
//! physical estimates follow from eq. (13): `s0a = th1, s0b = th2, a0 = th3/s1, Fc = s1 th1/th3,
//! s2a = th4 - s1, s2b = th5` ([`Identifier::estimates`]). A zero entry of Gamma freezes that
//! parameter; all zeros give the fixed-parameter observer used by the fixed inverse.
//!
//! # Beyond the paper (SPEC 2.2)
//!
//! 1. **Projection** (property (a): all parameters positive). Every parameter of
//!    `p = [s0a, s0b, a0, s2a, s2b]` is kept in `[lo_i, hi_i]`, `0 < lo_i < hi_i`
//!    ([`IdentifierConfig::lower`], [`IdentifierConfig::upper`]; default: the initial value
//!    divided and multiplied by 10). Each `theta_i` is an increasing affine function of `p_i`
//!    alone, so this is a box in theta, and because Gamma is diagonal, clamping each component
//!    is the orthogonal projection in the `Gamma^-1` metric: it never increases the Lyapunov
//!    function `V = theta_tilde^T Gamma^-1 theta_tilde` when the true parameters are in the box.
//!    The bounds imply `Fc = s0a/a0` in `[s0a_lo/a0_hi, s0a_hi/a0_lo]`.
//! 2. **Observer bound** (assumption ii): `|z_hat| <= 1/a0_hat = s1/th3` after every sample, the
//!    invariant set of the true z (eq. 7) with the current estimate.
//! 3. **Discretization that stays stable at 1 kHz with the paper's gains.** An explicit Euler step
//!    of (18) multiplies the output error by `1 - x`, `x = dt phi^T Gamma phi / N^2`; with the
//!    paper's gains and a small rhoN, x reaches 10-1000 at 1 kHz, so Euler diverges within a few
//!    samples (`tests/identification.rs` shows it, and that the same Euler code is fine for
//!    x << 2). Here each piece is integrated **exactly** over a sample with the other held:
//!    - theta: along a held regressor phi, (18) is linear and `eps(t) = eps_0 exp(-q t / N^2)`
//!      with `q = phi^T Gamma phi`, so `theta+ = theta - Gamma phi eps_0 (1 - exp(-x)) / q`. The
//!      a posteriori error is `eps_0 exp(-x)`: it decays monotonically for **every** dt and
//!      Gamma (no overshoot). Written as the normalized projection algorithm
//!      `theta+ = theta - a P phi eps / (N^2 + phi^T P phi)`, `P = Gamma dt`, the gain is
//!      `a = (1 - e^-x)(1 + x)/x` in `(0, 1.30]`, inside the classical stability range `(0, 2)`:
//!      for `f_meas = theta*^T phi` (noise-free, exact regressor), `theta_tilde = theta - theta*`
//!      and `V = theta_tilde^T P^-1 theta_tilde`,
//!      `V+ - V = -a eps^2 (2 N^2 + (2 - a) q dt) / (N^2 + q dt)^2 <= 0` for every dt and Gamma.
//!      For small x the update equals Euler's, so the paper's continuous-time law is recovered
//!      as `dt -> 0`.
//!    - z_hat: with theta and the inputs held, (17) is linear in z_hat,
//!      `z' = (x' - L c) - (th3/s1 |x'| + L b) z` with `b = th1 + th2 v - th3 |x'|` (the
//!      sensitivity of f_hat to z_hat) and `c = th4 x' + th5 x' v - f_meas`, and is solved in
//!      closed form. With L > 0 the observer's time constant `1/(L b)` is 0.2-0.7 ms for
//!      Table I, shorter than the 1 ms sample: an explicit step would oscillate or diverge.
//!    - Between samples the observer sees the midpoint velocity and force of the interval by
//!      default ([`Intersample::Midpoint`]); holding the sample's inputs instead
//!      ([`Intersample::Held`]) lags z by dt/2, and on the Fig. 3 excitation that small error
//!      leaves s2b 50 % off after 30 s where the midpoint rule gives 2 %.
//!
//! # Gains: the paper's 4 entries for 5 parameters (SPEC erratum 3)
//!
//! The paper prints `Gamma(0) = diag[1e9, 1e9, 1e4, 1e4]`. The entries follow `Gamma_i ~ th_i^2`
//! (equal relative rates): th1^2 = 1e9, th2^2 = 2.7e9, th4^2 = (s1 + s2a)^2 = 1.1e4. We read the
//! list as `[th1, th2, -, th4, th5]` with the entry of th3 (= s1 a0 = 1.6e5, regressor
//! `-|x'| z`) lost, and fill it by the same rule: [`DEFAULT_ADAPTATION_GAIN`] =
//! `[1e9, 1e9, 1e10, 1e4, 1e4]`. Measured (Fig. 3 excitation, 60 s): with 1e9 for th3, a0 is
//! still 2.6 % off and drags the others (s2b 38 % off); with 1e10 every parameter converges;
//! 1e11 converges too but is noisier at small rhoN. The lab experiment of section IV.D adapted
//! only Fc, s0a and s2a: `Gamma = [g1, 0, g3, g4, 0]`.
//!
//! # Observer gain L: 0 by default, not the paper's 0.05
//!
//! With L = 0.05 the observer pulls z_hat within a fraction of a sample to the value that makes
//! f_hat = f_meas. That absorbs the output error that should drive the adaptation: on simulated
//! data (the model is exact) the force is still tracked (RMS ratio 0.8 %) but the parameters
//! wander towards their projection bounds (s2b +100 % after 60 s; with 1 % sensor noise s0a and
//! a0 four times too large after 10 minutes, at their bounds after an hour), whereas with L = 0 they converge (RMS ratio 0.1 %). On measured
//! data, where the LuGre model is only approximate, L > 0 does help the force estimate (NEES
//! damper: NRMSE 0.21 with L = 0, 0.08 with the paper's L scaled to that damper). L stays a
//! parameter; [`PAPER_L`] is the paper's value.
//!
//! # Identifiability (what converges; measured in `tests/identification.rs`)
//!
//! In steady sliding z_hat saturates at `sgn(x')/a0_hat`, where `-|x'| z_hat = -x'/a0_hat` is
//! collinear with `x'`, and `z_hat`, `z_hat v` with `sgn(x')`, `sgn(x') v`. The sliding force
//! `sgn(x') Fc (1 + s0b/s0a v) + (s2a + s2b v) x'` (eq. 8) then identifies Fc, `Fc s0b/s0a`, s2a
//! and s2b; s0a and a0 separately (the pre-sliding stiffness) only from the transients of z after
//! velocity reversals, which are a few ms long at 0.05 m/s. From Table I initial values, with the
//! default configuration at 1 kHz and random stepwise velocity (0.1-0.5 s, +-0.05 m/s, 10 ms lag)
//! and voltage: s0b is within 5 % after 3 s, Fc after 6 s, s0a after 15 s, s2a after 21 s, s2b
//! after 27 s; at 60 s all are within 1 % (s2b 1 %). The initial a0 is 3.6 % off and reaches
//! 0.1 % at 60 s. A smooth (two-sine) velocity excites less: s2a within 5 % after 47 s, s2b still
//! 10 % off at 60 s. Over one hour with 1 % noise on f_meas and x' the estimates stay within a
//! few % of the truth (s2b within 15 %).

// Index loops over the parameter arrays read like the equations; negated comparisons are
// deliberate so that NaN fails every range check.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

use crate::damper::LuGreParams;
use crate::math;
use crate::params::{non_negative, positive, state_length, InvalidParameter};

/// Number of adapted parameters.
pub const NUM_PARAMS: usize = 5;
/// Length of the flat state of [`Identifier::state`]:
/// theta (5), z_hat, xd_prev, f_prev, dt_prev, f_hat, eps.
pub const STATE_LEN: usize = 11;

/// How the observer treats the velocity (and force) between two samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Intersample {
    /// Inputs held over `[t_k, t_k + dt]` (zero-order hold): `update` at t_k advances z_hat to
    /// t_k + dt with x'_k. Simple, but it lags the true z by about dt/2 when the velocity varies:
    /// with Table I, 1 kHz and a velocity changing over ~10 ms, the force error of the exact
    /// model with this observer is about 0.6 % RMS, and that error biases the adaptation.
    Held,
    /// The interval `[t_{k-1}, t_k]` is completed when sample k arrives, with the midpoint
    /// velocity `(x'_{k-1} + x'_k)/2` and force `(f_{k-1} + f_k)/2` (exponential midpoint rule,
    /// second order): the same case gives about 0.02 %. The state then refers to the last sample;
    /// the controller's output at a sample is still a function of the state and that sample's
    /// inputs ([`Identifier::z_hat_at`], [`Identifier::predict`]). Default.
    #[default]
    Midpoint,
}

/// Names of the bounded physical parameters `p = [s0a, s0b, a0, s2a, s2b]`, in order.
pub const PARAM_NAMES: [&str; NUM_PARAMS] = ["sigma0a", "sigma0b", "a0", "sigma2a", "sigma2b"];

/// Default adaptation gains: the paper's printed entries with the missing th3 entry filled in
/// (see the module docs).
pub const DEFAULT_ADAPTATION_GAIN: [f64; NUM_PARAMS] = [1e9, 1e9, 1e10, 1e4, 1e4];
/// The paper's observer gain L [m/(N s)]. Not the default (see the module docs).
pub const PAPER_L: f64 = 0.05;
/// Default factor of the projection bounds `[p / factor, p * factor]` around the initial
/// estimates (the FMU parameter `boundFactor`).
pub const DEFAULT_BOUND_FACTOR: f64 = 10.0;
/// Default rhoN (units of phi^T phi, a mix of m^2 and (m/s)^2).
///
/// The paper gives none. With the small damper's signals (|x'| up to 0.05 m/s) `phi^T phi` is
/// 1e-3 to 1e-2, so rhoN = 0.1 dominates N^2 there and the adaptation rates
/// `Gamma_i phi_i^2 / N^2` are up to a few hundred per second, while larger excursions are
/// still normalized. On the Fig. 3 excitation 0.01 and 0.1 converge alike within 60 s, 1 is
/// slower (s2b 20 % off at 60 s) and 10 too slow. Any rhoN > 0 is stable with the exact
/// discretization.
pub const DEFAULT_RHO_N: f64 = 0.1;

/// theta of eq. (10) for a parameter set (its sigma1 is the known s1).
pub fn theta_from_params(p: &LuGreParams) -> [f64; NUM_PARAMS] {
    [
        p.sigma0a,
        p.sigma0b,
        p.sigma1 * p.a0(),
        p.sigma1 + p.sigma2a,
        p.sigma2b,
    ]
}

/// Physical parameters from theta, eq. (13), with the known s1.
pub fn params_from_theta(theta: &[f64; NUM_PARAMS], sigma1: f64) -> LuGreParams {
    LuGreParams {
        sigma0a: theta[0],
        sigma0b: theta[1],
        sigma1,
        sigma2a: theta[3] - sigma1,
        sigma2b: theta[4],
        fc: sigma1 * theta[0] / theta[2],
    }
}

/// `p = [s0a, s0b, a0, s2a, s2b]` of a parameter set, the quantities the bounds apply to.
pub fn bounded_params(p: &LuGreParams) -> [f64; NUM_PARAMS] {
    [p.sigma0a, p.sigma0b, p.a0(), p.sigma2a, p.sigma2b]
}

/// Configuration of the identifier.
#[derive(Clone, Debug, PartialEq)]
pub struct IdentifierConfig {
    /// Initial estimates (Table I "initial values" by default). Its `sigma1` is the known s1 of
    /// assumption (i), used throughout.
    pub initial: LuGreParams,
    /// Constant diagonal adaptation gain, one entry per theta_i; 0 freezes that parameter.
    pub adaptation_gain: [f64; NUM_PARAMS],
    /// Normalization constant rhoN > 0 of `N^2 = rhoN + phi^T phi`.
    pub rho_n: f64,
    /// Observer gain L >= 0 [m/(N s)].
    pub l: f64,
    /// Lower bounds of `p = [s0a, s0b, a0, s2a, s2b]` (all > 0).
    pub lower: [f64; NUM_PARAMS],
    /// Upper bounds of `p` (each > the lower bound).
    pub upper: [f64; NUM_PARAMS],
    /// Initial observer state z_hat(0) \[m\]; must satisfy |z0| <= 1/a0 of `initial`.
    pub z0: f64,
    /// Intersample treatment of the observer's inputs (default [`Intersample::Midpoint`]).
    pub intersample: Intersample,
}

impl Default for IdentifierConfig {
    /// Table I initial values (s1 = 36.2), [`DEFAULT_ADAPTATION_GAIN`], [`DEFAULT_RHO_N`], L = 0 (not the
    /// paper's [`PAPER_L`], see the module docs), bounds initial/10 .. initial*10, z_hat(0) = 0,
    /// [`Intersample::Midpoint`].
    fn default() -> Self {
        Self::with_initial(LuGreParams::TABLE_I_INITIAL)
    }
}

impl IdentifierConfig {
    /// The default gains with the given initial estimates and bounds
    /// [p / [`DEFAULT_BOUND_FACTOR`], p * [`DEFAULT_BOUND_FACTOR`]] around them.
    pub fn with_initial(initial: LuGreParams) -> Self {
        let p = bounded_params(&initial);
        IdentifierConfig {
            initial,
            adaptation_gain: DEFAULT_ADAPTATION_GAIN,
            rho_n: DEFAULT_RHO_N,
            l: 0.0,
            lower: p.map(|x| x / DEFAULT_BOUND_FACTOR),
            upper: p.map(|x| x * DEFAULT_BOUND_FACTOR),
            z0: 0.0,
            intersample: Intersample::Midpoint,
        }
    }

    /// Replace the bounds by `[p / factor, p * factor]` around the initial values (factor > 1).
    pub fn with_bound_factor(mut self, factor: f64) -> Self {
        let p = bounded_params(&self.initial);
        self.lower = p.map(|x| x / factor);
        self.upper = p.map(|x| x * factor);
        self
    }

    /// Every check of the module docs; the error names the parameter, its value and its range.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("sigma1", self.initial.sigma1)?;
        for (i, g) in self.adaptation_gain.iter().enumerate() {
            non_negative(&format!("Gamma[{}]", i + 1), *g)?;
        }
        positive("rhoN", self.rho_n)?;
        non_negative("L", self.l)?;
        for i in 0..NUM_PARAMS {
            positive(&format!("{}_min", PARAM_NAMES[i]), self.lower[i])?;
            let hi = self.upper[i];
            if !(hi.is_finite() && hi > self.lower[i]) {
                return Err(InvalidParameter {
                    name: format!("{}_max", PARAM_NAMES[i]),
                    value: hi,
                    allowed: format!("({}, inf) (above {}_min)", self.lower[i], PARAM_NAMES[i]),
                });
            }
        }
        let init = &self.initial;
        let p = bounded_params(init);
        for i in [0, 1, 3, 4] {
            if !(p[i] >= self.lower[i] && p[i] <= self.upper[i]) {
                return Err(InvalidParameter {
                    name: PARAM_NAMES[i].into(),
                    value: p[i],
                    allowed: format!(
                        "[{}, {}] (initial estimate within its projection bounds)",
                        self.lower[i], self.upper[i]
                    ),
                });
            }
        }
        positive("Fc", init.fc)?;
        if !(p[2] >= self.lower[2] && p[2] <= self.upper[2]) {
            return Err(InvalidParameter {
                name: "Fc".into(),
                value: init.fc,
                allowed: format!(
                    "[{}, {}] (initial a0 = sigma0a/Fc within [a0_min, a0_max] = [{}, {}])",
                    init.sigma0a / self.upper[2],
                    init.sigma0a / self.lower[2],
                    self.lower[2],
                    self.upper[2]
                ),
            });
        }
        let zmax = 1.0 / p[2];
        if !(self.z0.is_finite() && self.z0.abs() <= zmax) {
            return Err(InvalidParameter {
                name: "z0".into(),
                value: self.z0,
                allowed: format!("[{}, {}] (|z0| <= Fc/sigma0a)", -zmax, zmax),
            });
        }
        Ok(())
    }

    /// The frozen-parameter version of this configuration (all gains 0): the observer of the
    /// fixed inverse.
    pub fn frozen(&self) -> Self {
        IdentifierConfig {
            adaptation_gain: [0.0; NUM_PARAMS],
            ..self.clone()
        }
    }
}

/// The adaptive identifier with observer. Allocation-free after construction.
#[derive(Clone, Debug, PartialEq)]
pub struct Identifier {
    cfg: IdentifierConfig,
    s1: f64,
    /// Bounds in theta coordinates.
    th_lo: [f64; NUM_PARAMS],
    th_hi: [f64; NUM_PARAMS],
    theta: [f64; NUM_PARAMS],
    /// Held: z_hat predicted for the next sample. Midpoint: z_hat at the last sample.
    z_hat: f64,
    /// Midpoint: velocity, force and step length of the last sample (dt_prev = 0: none yet).
    xd_prev: f64,
    f_prev: f64,
    dt_prev: f64,
    f_hat: f64,
    eps: f64,
}

impl Identifier {
    pub fn new(cfg: IdentifierConfig) -> Result<Self, InvalidParameter> {
        cfg.validate()?;
        let s1 = cfg.initial.sigma1;
        let to_theta = |p: &[f64; NUM_PARAMS]| [p[0], p[1], s1 * p[2], s1 + p[3], p[4]];
        let th_lo = to_theta(&cfg.lower);
        let th_hi = to_theta(&cfg.upper);
        let mut id = Identifier {
            s1,
            th_lo,
            th_hi,
            theta: [0.0; NUM_PARAMS],
            z_hat: 0.0,
            xd_prev: 0.0,
            f_prev: 0.0,
            dt_prev: 0.0,
            f_hat: 0.0,
            eps: 0.0,
            cfg,
        };
        id.reset();
        Ok(id)
    }

    /// Back to the initial estimates and z_hat(0), with no previous sample; f_hat, eps = 0.
    pub fn reset(&mut self) {
        self.theta = theta_from_params(&self.cfg.initial);
        for i in 0..NUM_PARAMS {
            // Guard against rounding of s1 * a0 at a bound.
            self.theta[i] = self.theta[i].clamp(self.th_lo[i], self.th_hi[i]);
        }
        self.z_hat = self.cfg.z0;
        self.xd_prev = 0.0;
        self.f_prev = 0.0;
        self.dt_prev = 0.0;
        self.f_hat = 0.0;
        self.eps = 0.0;
    }

    pub fn config(&self) -> &IdentifierConfig {
        &self.cfg
    }

    /// The known s1.
    pub fn sigma1(&self) -> f64 {
        self.s1
    }

    /// Current theta_hat, eq. (13).
    pub fn theta(&self) -> [f64; NUM_PARAMS] {
        self.theta
    }

    /// The stored observer state \[m\]: with [`Intersample::Midpoint`] z_hat at the last sample
    /// given to [`update`](Self::update) (the one f_hat and eps refer to); with
    /// [`Intersample::Held`] z_hat already advanced to the next sample. For the value at a new
    /// sample use [`z_hat_at`](Self::z_hat_at).
    pub fn z_hat(&self) -> f64 {
        self.z_hat
    }

    /// f_hat at the last sample given to [`update`](Self::update), from the estimates before
    /// that sample's adaptation (a priori) \[N\].
    pub fn f_hat(&self) -> f64 {
        self.f_hat
    }

    /// eps = f_hat - f_meas at the last sample \[N\].
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The physical estimates of eq. (13) (sigma1 = the known s1).
    pub fn estimates(&self) -> LuGreParams {
        params_from_theta(&self.theta, self.s1)
    }

    /// Bounds of theta implied by the configured bounds of `[s0a, s0b, a0, s2a, s2b]`.
    pub fn theta_bounds(&self) -> ([f64; NUM_PARAMS], [f64; NUM_PARAMS]) {
        (self.th_lo, self.th_hi)
    }

    /// Observer (17) over `h` with theta and the inputs held at the given values, solved exactly:
    /// it is linear in z, `z' = alpha - beta z`.
    #[inline]
    fn observer_step(&self, z: f64, xd: f64, v: f64, f: f64, h: f64) -> f64 {
        let th = &self.theta;
        let ax = xd.abs();
        let l = self.cfg.l;
        let b = th[0] + th[1] * v - th[2] * ax;
        let c = th[3] * xd + th[4] * xd * v - f;
        let alpha = xd - l * c;
        let beta = th[2] / self.s1 * ax + l * b;
        // z(h) = z + (alpha - beta z) h phi1(-beta h), phi1(s) = (e^s - 1)/s. The exponent is
        // capped: a growing solution (beta < 0, possible when L b < 0 at high speed) is clamped
        // to the invariant set anyway.
        let s = (-beta * h).min(50.0);
        let phi1 = if s.abs() < 1e-12 {
            1.0
        } else {
            math::exp_m1(s) / s
        };
        let z_new = z + (alpha - beta * z) * h * phi1;
        let zmax = self.s1 / th[2];
        if z_new.is_nan() {
            0.0
        } else {
            z_new.clamp(-zmax, zmax)
        }
    }

    /// z_hat at a new sample with velocity `xd`, voltage `v` and force `f_meas`, without changing
    /// anything: the value [`update`](Self::update) will use for this sample. With
    /// [`Intersample::Midpoint`] it completes the observer over the interval since the last
    /// sample; with [`Intersample::Held`] it is [`z_hat`](Self::z_hat).
    #[inline]
    pub fn z_hat_at(&self, xd: f64, v: f64, f_meas: f64) -> f64 {
        match self.cfg.intersample {
            Intersample::Held => self.z_hat,
            Intersample::Midpoint => {
                if self.dt_prev > 0.0 && xd.is_finite() && v.is_finite() && f_meas.is_finite() {
                    self.observer_step(
                        self.z_hat,
                        0.5 * (self.xd_prev + xd),
                        v,
                        0.5 * (self.f_prev + f_meas),
                        self.dt_prev,
                    )
                } else {
                    self.z_hat
                }
            }
        }
    }

    /// The estimated force `theta_hat^T phi_hat` at a new sample, without changing anything (a
    /// sampled-data controller's output at the sample). Equals the [`f_hat`](Self::f_hat) that
    /// [`update`](Self::update) with the same inputs will record.
    #[inline]
    pub fn predict(&self, xd: f64, v: f64, f_meas: f64) -> f64 {
        let z = self.z_hat_at(xd, v, f_meas);
        self.force_at(z, xd, v)
    }

    #[inline]
    fn force_at(&self, z: f64, xd: f64, v: f64) -> f64 {
        let th = &self.theta;
        th[0] * z + th[1] * z * v - th[2] * xd.abs() * z + th[3] * xd + th[4] * xd * v
    }

    /// Take one sample: velocity `xd` [m/s], the voltage `v` \[V\] that acted on the damper while
    /// `f_meas` \[N\] built up (the command of the previous sample in a sampled-data loop, or the
    /// measured voltage), and the time `dt` \[s\] to the next sample. Sets
    /// [`f_hat`](Self::f_hat), [`eps`](Self::eps) at this sample, adapts theta_hat over `dt`
    /// with the regressor held, and advances the observer (see [`Intersample`]). Non-finite
    /// inputs or dt <= 0 leave the estimates unchanged. Allocation-free.
    pub fn update(&mut self, xd: f64, v: f64, f_meas: f64, dt: f64) {
        if !(xd.is_finite() && v.is_finite() && f_meas.is_finite() && dt.is_finite() && dt > 0.0) {
            return;
        }
        let z = self.z_hat_at(xd, v, f_meas);
        let th = self.theta;
        let phi = [z, z * v, -xd.abs() * z, xd, xd * v];
        let f_hat = self.force_at(z, xd, v);
        let eps = f_hat - f_meas;

        // Held: observer over [t, t + dt] with the sample-start theta.
        let z_next = match self.cfg.intersample {
            Intersample::Held => self.observer_step(z, xd, v, f_meas, dt),
            Intersample::Midpoint => z,
        };

        // Adaptive law (18), exact along the held regressor.
        let n2 = self.cfg.rho_n + phi.iter().map(|p| p * p).sum::<f64>();
        let g = &self.cfg.adaptation_gain;
        let q: f64 = (0..NUM_PARAMS).map(|i| g[i] * phi[i] * phi[i]).sum();
        let x = q * dt / n2;
        // (1 - e^-x)/q, -> dt/N^2 as x -> 0.
        let k = if x > 1e-12 {
            -math::exp_m1(-x) / q
        } else {
            dt / n2
        };
        let mut theta = th;
        for i in 0..NUM_PARAMS {
            theta[i] = (th[i] - k * g[i] * phi[i] * eps).clamp(self.th_lo[i], self.th_hi[i]);
        }
        // Inputs far outside the physical range (|x'| near f64::MAX, dt = 1e300) can overflow the
        // regressor; then the sample is dropped and the estimates stay as they were.
        if !(theta.iter().all(|t| t.is_finite()) && z_next.is_finite() && f_hat.is_finite()) {
            return;
        }
        self.f_hat = f_hat;
        self.eps = eps;
        self.theta = theta;

        // Invariant set of z with the new estimate (assumption ii).
        let zmax = self.s1 / self.theta[2];
        self.z_hat = z_next.clamp(-zmax, zmax);
        self.xd_prev = xd;
        self.f_prev = f_meas;
        self.dt_prev = dt;
    }

    /// The full internal state as
    /// `[theta_1..5, z_hat, xd_prev, f_prev, dt_prev, f_hat, eps]` (for FMU state save/restore).
    pub fn state(&self) -> [f64; STATE_LEN] {
        let t = &self.theta;
        [
            t[0],
            t[1],
            t[2],
            t[3],
            t[4],
            self.z_hat,
            self.xd_prev,
            self.f_prev,
            self.dt_prev,
            self.f_hat,
            self.eps,
        ]
    }

    /// Restore a state written by [`state`](Self::state). Rejects a wrong length, non-finite
    /// values, theta outside its bounds, |z_hat| > s1/theta_3 and dt_prev < 0, leaving `self`
    /// unchanged.
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), InvalidParameter> {
        state_length("identifier state length", s.len(), STATE_LEN)?;
        for i in 0..NUM_PARAMS {
            if !(s[i] >= self.th_lo[i] && s[i] <= self.th_hi[i]) {
                return Err(InvalidParameter {
                    name: format!("theta[{}]", i + 1),
                    value: s[i],
                    allowed: format!("[{}, {}]", self.th_lo[i], self.th_hi[i]),
                });
            }
        }
        let zmax = self.s1 / s[2];
        if !(s[5].abs() <= zmax) {
            return Err(InvalidParameter {
                name: "z_hat".into(),
                value: s[5],
                allowed: format!("[{}, {}]", -zmax, zmax),
            });
        }
        for (i, name) in [(6, "xd_prev"), (7, "f_prev"), (9, "f_hat"), (10, "eps")] {
            if !s[i].is_finite() {
                return Err(InvalidParameter {
                    name: name.into(),
                    value: s[i],
                    allowed: "(-inf, inf)".into(),
                });
            }
        }
        non_negative("dt_prev", s[8])?;
        self.theta.copy_from_slice(&s[..NUM_PARAMS]);
        self.z_hat = s[5];
        self.xd_prev = s[6];
        self.f_prev = s[7];
        self.dt_prev = s[8];
        self.f_hat = s[9];
        self.eps = s[10];
        Ok(())
    }

    /// Set theta_hat and the stored z_hat directly (e.g. to the true values in a test), clamped
    /// to the bounds and the invariant set, and forget the previous sample (so that
    /// [`z_hat_at`](Self::z_hat_at) returns this z_hat).
    pub fn set_estimates(&mut self, theta: [f64; NUM_PARAMS], z_hat: f64) {
        for i in 0..NUM_PARAMS {
            self.theta[i] = theta[i].clamp(self.th_lo[i], self.th_hi[i]);
        }
        let zmax = self.s1 / self.theta[2];
        self.z_hat = z_hat.clamp(-zmax, zmax);
        self.dt_prev = 0.0;
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;

    #[test]
    fn theta_round_trip() {
        let p = LuGreParams::TABLE_I_CONVERGED;
        let q = params_from_theta(&theta_from_params(&p), p.sigma1);
        for field in &LuGreParams::FIELDS {
            let (a, b) = ((field.get)(&p), (field.get)(&q));
            assert!(
                (a - b).abs() <= 1e-12 * a.abs(),
                "{}: {a} vs {b}",
                field.name
            );
        }
    }

    #[test]
    fn validation_names_the_parameter() {
        let mut c = IdentifierConfig::default();
        c.adaptation_gain[2] = -1.0;
        assert_eq!(c.validate().unwrap_err().name, "Gamma[3]");
        let mut c = IdentifierConfig::default();
        c.rho_n = 0.0;
        assert_eq!(c.validate().unwrap_err().name, "rhoN");
        let mut c = IdentifierConfig::default();
        c.l = -0.1;
        assert_eq!(c.validate().unwrap_err().name, "L");
        let mut c = IdentifierConfig::default();
        c.initial.sigma1 = 0.0;
        assert_eq!(c.validate().unwrap_err().name, "sigma1");
        let mut c = IdentifierConfig::default();
        c.lower[3] = 0.0;
        assert_eq!(c.validate().unwrap_err().name, "sigma2a_min");
        let mut c = IdentifierConfig::default();
        c.upper[1] = c.lower[1];
        assert_eq!(c.validate().unwrap_err().name, "sigma0b_max");
        let mut c = IdentifierConfig::default();
        c.initial.sigma2b = 100.0;
        let e = c.validate().unwrap_err();
        assert_eq!(e.name, "sigma2b");
        assert!(e.allowed.contains("59.5"), "{e}");
        let mut c = IdentifierConfig::default();
        c.initial.fc = 1000.0;
        assert_eq!(c.validate().unwrap_err().name, "Fc");
        let mut c = IdentifierConfig::default();
        c.z0 = 1.0;
        assert_eq!(c.validate().unwrap_err().name, "z0");
        assert!(IdentifierConfig::default().validate().is_ok());
    }

    #[test]
    fn state_round_trip_and_rejection() {
        let mut a = Identifier::new(IdentifierConfig::default()).unwrap();
        for k in 0..500 {
            let t = k as f64 * 1e-3;
            a.update(0.05 * (7.0 * t).sin(), 0.5, 10.0 * (7.0 * t).sin(), 1e-3);
        }
        let s = a.state();
        let mut b = Identifier::new(IdentifierConfig::default()).unwrap();
        b.set_state(&s).unwrap();
        assert_eq!(a, b);
        let mut bad = s;
        bad[0] = -1.0;
        assert_eq!(b.set_state(&bad).unwrap_err().name, "theta[1]");
        assert!(b.set_state(&s[..7]).is_err());
        assert_eq!(a, b);
    }

    #[test]
    fn zero_gain_freezes_and_nonfinite_input_is_ignored() {
        let mut c = IdentifierConfig::default();
        c.adaptation_gain = [1e9, 0.0, 1e9, 0.0, 1e4];
        let mut id = Identifier::new(c).unwrap();
        let th0 = id.theta();
        for k in 0..1000 {
            let t = k as f64 * 1e-3;
            id.update(0.04 * (9.0 * t).sin(), 1.0, 20.0 * (9.0 * t).cos(), 1e-3);
        }
        let th = id.theta();
        assert_eq!(th[1], th0[1]);
        assert_eq!(th[3], th0[3]);
        assert_ne!(th[0], th0[0]);
        let s = id.state();
        id.update(f64::NAN, 1.0, 1.0, 1e-3);
        id.update(0.01, 1.0, f64::INFINITY, 1e-3);
        assert_eq!(id.state(), s);
    }
}
