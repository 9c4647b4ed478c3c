//! Output feedback (SPEC section 7): a steady-state Kalman filter that estimates the design
//! model's state x_p = [x; x'] from the sensors a real building has, so that every force law
//! (H-infinity, LQR -> LQG, none) and voltage law can run on the estimate.
//!
//! # The estimator model
//!
//! The controller's design model (the same m, k, c as the H-infinity and LQR designs,
//! [`crate::design_model::state_matrix`]) with the damper force f as a known input (as Dyke et
//! al. 1996 use the load cell) and the ground acceleration ag as white process noise:
//!
//! ```text
//! x_p' = A x_p + b f + e ag,     b = [0; M^-1 G],  G = [-1, 0..0]^T,  e = [0; -1..-1]
//! y    = C x_p + d f + v,        y = [a_1 .. a_N, x_1]  (SPEC 7's full sensor set)
//! a    = M^-1 (-K x - C x' + G f)   (absolute accelerations: ag cancels, eq. 1)
//! E[ag(t) ag(s)] = kfQ delta(t - s),  E[v v^T] = diag(kfRa .. kfRa, kfRx) delta(t - s)
//! ```
//!
//! The gain is L = P C^T R^-1 with P the stabilizing solution of the filter Riccati equation
//! `A P + P A^T - P C^T R^-1 C P + e kfQ e^T = 0`, solved as the dual (control) problem by
//! [`crate::linalg::solve_riccati`] with A^T, so that A - L C is Hurwitz. P is the steady-state
//! error covariance E[(x_p - x_hat)(x_p - x_hat)^T] of the model. Before the design, the
//! observability of (C, A) is checked with the orthogonal staircase reduction (a mode the
//! sensors do not see is refused, naming it); with the full sensor set and k > 0 the model is
//! always observable (an eigenvector with K + s C annihilating it needs s^2 M v = 0), so the
//! check fires for reduced sensor sets ([`Sensors`]).
//!
//! # What the controller runs: the sampled-data filter in current form
//!
//! The FMU holds its inputs over each communication step, which FMI 2.0 Co-Simulation does not
//! announce (it comes with each fmi2DoStep and may change, e.g. for the last step of a run). The
//! controller therefore runs the discrete Kalman filter of the model sampled with the step h
//! actually taken ([`SampledKalmanDesign`], designed by [`CurrentEstimator::prepare`] when h is
//! first seen or changes: the only allocation), in current form ([`CurrentEstimator`]): the
//! prediction x(k|k-1) is corrected with the measurements of t_k, x(k|k) = x(k|k-1) + M (y_k -
//! C x(k|k-1) - d f_k), then predicted over the step with the force held,
//! x(k+1|k) = Phi x(k|k) + gamma f_k. The force sample held over a step is not the force that
//! acts in it (the damper's friction sticks and slips, the voltage switches), an error on floor 1
//! alone that the ground motion (every floor) cannot explain: `kfQf` gives it as white noise on
//! the force input of the sampled model (docs/model.md section 7 has the measurements that led
//! here).
//!
//! The continuous filter `x_hat' = F x_hat + G_u u`, F = A - L C, G_u = [b - L d, L],
//! u = [f; y], advanced exactly over each step with u held ([`KalmanEstimator`]: Phi = exp(F h)
//! and Gamma from one augmented-matrix exponential, cached per step size), is the first
//! version's form and the h -> 0 limit of the sampled one (M / h -> L); it stays as a reference.

use crate::choice::selector;
use crate::design_model::{force_input, ground_input, state_matrix, DesignError};
use crate::linalg::{balance, solve_discrete_riccati, solve_riccati, RiccatiSolution};
use crate::params::{non_negative, positive, InvalidParameter};
use crate::sampling::{same_step, saved_state, zero_order_hold};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};

/// Moved to [`crate::prediction`]; re-exported here for one release so that `master` (which
/// imports `semiactive::kalman::PredictionForce`) need not change in the same step. Import it
/// from `semiactive::prediction`.
pub use crate::prediction::PredictionForce;

selector! {
    /// Where the controller's states come from (the controller FMU's `feedback`).
    #[derive(Default)]
    pub enum Feedback: "feedback" {
        /// The inputs `x[i]`, `xd[i]` are the states (a full-state sensor).
        #[default]
        FullState => 0, "fullState", "full state", "The inputs x[i], xd[i] are the states";
        /// The states are estimated by the steady-state Kalman filter from `a[i]`, `x[1]` and f_meas.
        Kalman => 1, "kalman", "Kalman estimate", "Steady-state Kalman filter from the floor accelerations a[i], x[1] and f_meas";
    }
}

/// Noise intensities of the estimator model (FMU parameters `kfQ`, `kfRa`, `kfRx`).
///
/// Defaults (and why): `kfQ` = 1e-2 (m/s2)^2 s is the two-sided intensity of white noise with
/// the variance of the built-in 0-20 Hz, 0.5 m/s2 RMS ground motion, sigma^2 / (2 * 20 Hz) = 6e-3,
/// rounded up; `kfRa` = 1e-7 (m/s2)^2 s is an accelerometer's noise of 0.01 m/s2 (1 mg) RMS
/// sampled at 1 kHz (sigma^2 dt); `kfRx` = 1e-13 m^2 s a displacement sensor's 10 um RMS at
/// 1 kHz. Only the ratios matter for the gain. With the plant of tests/kalman.rs these are within
/// a few percent of the smallest `xd[1]` error found for kfRa in 1e-9..1e-3 and kfRx in
/// 1e-15..1e-11. `kfQf` = 1e-3 N^2 s: the force sample is held over the step while the damper's
/// force moves within it (stick-slip, voltage changes); with the four-story lab model at 1 kHz
/// the force acting over a step differs from the sample by 0.16 N RMS (H-infinity + adaptive
/// inverse) to 0.75 N RMS (clipped on-off), an intensity sigma^2 h of 3e-5 to 6e-4, rounded up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KalmanNoise {
    /// `kfQ` (> 0) [(m/s2)^2 s]: intensity of the ground acceleration (process noise).
    pub q: f64,
    /// `kfRa` (> 0) [(m/s2)^2 s]: intensity of each acceleration sensor's noise.
    pub r_accel: f64,
    /// `kfRx` (> 0) [m^2 s]: intensity of the `x[1]` sensor's noise.
    pub r_disp: f64,
    /// `kfQf` (>= 0) [N^2 s]: intensity of the error of the force sample held over a step, as
    /// white process noise on the force input of the sampled filter (in continuous time the
    /// force is known at every instant, so the continuous design does not have it; 0: exact).
    pub q_force: f64,
}

impl Default for KalmanNoise {
    fn default() -> Self {
        KalmanNoise {
            q: 1e-2,
            r_accel: 1e-7,
            r_disp: 1e-13,
            q_force: 1e-3,
        }
    }
}

impl KalmanNoise {
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("kfQ", self.q)?;
        positive("kfRa", self.r_accel)?;
        positive("kfRx", self.r_disp)?;
        non_negative("kfQf", self.q_force)?;
        Ok(())
    }
}

/// Which measurements the estimator uses. The controller uses [`Sensors::full`] (SPEC 7); a
/// smaller set is for studies (and shows the observability check).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sensors {
    /// Floors (0-based) whose absolute acceleration is measured, in the order of y.
    pub accelerations: Vec<usize>,
    /// Whether `x[1]` (the damper displacement) is measured (last entry of y).
    pub displacement_x1: bool,
}

impl Sensors {
    /// Every floor's absolute acceleration and `x[1]` (SPEC 7).
    pub fn full(stories: usize) -> Self {
        Sensors {
            accelerations: (0..stories).collect(),
            displacement_x1: true,
        }
    }

    pub fn len(&self) -> usize {
        self.accelerations.len() + usize::from(self.displacement_x1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// "`a[1]`, `a[3]`, `x[1]`".
    pub fn names(&self) -> String {
        let mut names: Vec<String> = self
            .accelerations
            .iter()
            .map(|i| format!("a[{}]", i + 1))
            .collect();
        if self.displacement_x1 {
            names.push("x[1]".into());
        }
        if names.is_empty() {
            "no sensors".into()
        } else {
            names.join(", ")
        }
    }
}

/// The steady-state Kalman design of the estimator model (see the module docs for the symbols).
#[derive(Clone, Debug, PartialEq)]
pub struct KalmanDesign {
    pub sensors: Sensors,
    pub noise: KalmanNoise,
    /// A (2N x 2N), the design model's state matrix.
    pub a: DMatrix<f64>,
    /// b (2N): the known input f.
    pub b: DVector<f64>,
    /// e (2N): the process noise ag.
    pub e: DVector<f64>,
    /// Process noise intensity e kfQ e^T of the continuous model (2N x 2N).
    pub qc: DMatrix<f64>,
    /// C (p x 2N).
    pub c: DMatrix<f64>,
    /// d (p): feedthrough of f into y.
    pub d: DVector<f64>,
    /// Diagonal of the measurement noise intensity R (p).
    pub r: DVector<f64>,
    /// Error covariance P (2N x 2N), the stabilizing Riccati solution.
    pub p: DMatrix<f64>,
    /// Gain L = P C^T R^-1 (2N x p).
    pub l: DMatrix<f64>,
    /// Solver report of the dual Riccati equation (its normalized residual is the filter's).
    pub riccati: RiccatiSolution,
}

/// Relative singular-value threshold of the staircase rank decisions (on balanced A and
/// unit-norm sensor rows): far above rounding (1e-16), far below any sensor's real influence.
const RANK_TOL: f64 = 1e-10;

impl KalmanDesign {
    pub fn new(
        building: &ShearBuilding,
        sensors: &Sensors,
        noise: &KalmanNoise,
    ) -> Result<Self, DesignError> {
        noise.validate()?;
        building.validate()?;
        let n = building.stories();
        if let Some(&f) = sensors.accelerations.iter().find(|&&f| f >= n) {
            return Err(DesignError::Unobservable(format!(
                "acceleration sensor on floor {} of a {n}-story design model",
                f + 1
            )));
        }
        let a = state_matrix(building);
        let m1 = building.m[0];
        let b = force_input(building);
        let e = ground_input(building);
        let p = sensors.len();
        let mut c = DMatrix::zeros(p, 2 * n);
        let mut d = DVector::zeros(p);
        let mut r = DVector::zeros(p);
        for (row, &floor) in sensors.accelerations.iter().enumerate() {
            // a_i = row n + i of A times x_p, plus (M^-1 G f)_i.
            c.row_mut(row).copy_from(&a.row(n + floor));
            d[row] = if floor == 0 { -1.0 / m1 } else { 0.0 };
            r[row] = noise.r_accel;
        }
        if sensors.displacement_x1 {
            c[(p - 1, 0)] = 1.0;
            r[p - 1] = noise.r_disp;
        }
        let unobserved = unobservable_dimension(&a, &c);
        if unobserved > 0 {
            return Err(DesignError::Unobservable(format!(
                "{unobserved} of the design model's {} states are unobservable from the sensors \
                 ({}): a mode without motion at every sensor cannot be estimated",
                2 * n,
                sensors.names()
            )));
        }
        let r_inv = DMatrix::from_diagonal(&r.map(|x| 1.0 / x));
        let qc = &e * e.transpose() * noise.q;
        // Dual problem: X A^T + A X - X C^T R^-1 C X + Q_c = 0 in solve_riccati's form.
        let riccati = solve_riccati(&a.transpose(), &(-(c.transpose() * &r_inv * &c)), &qc)?;
        let p_cov = riccati.x.clone();
        let l = &p_cov * c.transpose() * r_inv;
        Ok(KalmanDesign {
            sensors: sensors.clone(),
            noise: *noise,
            a,
            b,
            e,
            qc,
            c,
            d,
            r,
            p: p_cov,
            l,
            riccati,
        })
    }

    /// F = A - L C, the estimator's (Hurwitz) state matrix.
    pub fn estimator_matrix(&self) -> DMatrix<f64> {
        &self.a - &self.l * &self.c
    }

    /// G_u = [b - L d, L]: the estimator's input matrix for u = [f; y].
    pub fn input_matrix(&self) -> DMatrix<f64> {
        let nx = self.a.nrows();
        let mut g = DMatrix::zeros(nx, 1 + self.sensors.len());
        g.column_mut(0).copy_from(&(&self.b - &self.l * &self.d));
        g.columns_mut(1, self.sensors.len()).copy_from(&self.l);
        g
    }

    /// The estimator, starting at x_hat = 0 (the structure at rest).
    pub fn estimator(&self) -> KalmanEstimator {
        let nx = self.a.nrows();
        let nu = 1 + self.sensors.len();
        KalmanEstimator {
            sensors: self.sensors.clone(),
            f: self.estimator_matrix(),
            g: self.input_matrix(),
            step: f64::NAN,
            phi: DMatrix::zeros(nx, nx),
            gamma: DMatrix::zeros(nx, nu),
            x_hat: DVector::zeros(nx),
            u: DVector::zeros(nu),
            next: DVector::zeros(nx),
        }
    }
}

/// The number of states of (A, C) that the outputs do not see: the dimension left over by the
/// orthogonal staircase reduction of the dual pair (A^T, C^T) (Van Dooren 1981), in balanced
/// coordinates with unit-norm output rows so that the rank decisions are scale-free. Written by
/// hand: no kept Rust crate offers controllability/observability tests (SLICOT territory).
fn unobservable_dimension(a: &DMatrix<f64>, c: &DMatrix<f64>) -> usize {
    let nx = a.nrows();
    let (a_bal, t) = balance(a);
    let mut c_bal = DMatrix::from_fn(c.nrows(), nx, |i, j| c[(i, j)] * t[j]);
    for mut row in c_bal.row_iter_mut() {
        let norm = row.norm();
        if norm > 0.0 {
            row /= norm;
        }
    }
    let tol = RANK_TOL * a_bal.norm().max(1.0);
    // Staircase on (A^T, C^T): split off the part the "input" reaches, repeat on the rest.
    let mut rest = a_bal.transpose();
    let mut input = c_bal.transpose();
    let mut left = nx;
    while left > 0 {
        if input.ncols() == 0 {
            return left;
        }
        let svd = input.clone().svd(true, false);
        let Some(u) = svd.u else { return left };
        let rank = svd.singular_values.iter().filter(|&&s| s > tol).count();
        if rank == 0 {
            return left;
        }
        if rank == left {
            return 0;
        }
        // An orthogonal basis whose first `rank` columns span the reached directions.
        let mut basis = DMatrix::zeros(left, rank + left);
        basis.columns_mut(0, rank).copy_from(&u.columns(0, rank));
        basis
            .columns_mut(rank, left)
            .copy_from(&DMatrix::identity(left, left));
        let q = basis.qr().q();
        let transformed = q.transpose() * &rest * &q;
        input = transformed
            .view((rank, 0), (left - rank, rank))
            .into_owned();
        rest = transformed
            .view((rank, rank), (left - rank, left - rank))
            .into_owned();
        left -= rank;
    }
    0
}

/// The continuous filter advanced exactly over each step with u = [f; y] held (the reference
/// form; the controller runs [`CurrentEstimator`]).
#[derive(Clone, Debug)]
pub struct KalmanEstimator {
    sensors: Sensors,
    f: DMatrix<f64>,
    g: DMatrix<f64>,
    /// The step size Phi and Gamma are for (NaN: none yet).
    step: f64,
    phi: DMatrix<f64>,
    gamma: DMatrix<f64>,
    x_hat: DVector<f64>,
    u: DVector<f64>,
    next: DVector<f64>,
}

impl KalmanEstimator {
    /// The estimate [x_hat; xd_hat] (2N).
    pub fn estimate(&self) -> &[f64] {
        self.x_hat.as_slice()
    }

    pub fn stories(&self) -> usize {
        self.x_hat.len() / 2
    }

    /// Phi = exp(F h) and Gamma for the step size `h` (allocates: called when h changes).
    fn discretize(&mut self, h: f64) {
        let (nx, nu) = (self.f.nrows(), self.g.ncols());
        let mut m = DMatrix::zeros(nx + nu, nx + nu);
        m.view_mut((0, 0), (nx, nx)).copy_from(&(&self.f * h));
        m.view_mut((0, nx), (nx, nu)).copy_from(&(&self.g * h));
        let e = m.exp();
        self.phi.copy_from(&e.view((0, 0), (nx, nx)));
        self.gamma.copy_from(&e.view((0, nx), (nx, nu)));
        self.step = h;
    }

    /// Advance x_hat over `h` with the measurements held: the damper force `f`, the absolute
    /// accelerations `a` (one per floor) and the displacements `x` (`x[1]` is used).
    pub fn advance(&mut self, f: f64, a: &[f64], x: &[f64], h: f64) {
        if h.to_bits() != self.step.to_bits() {
            self.discretize(h);
        }
        self.u[0] = f;
        for (k, &floor) in self.sensors.accelerations.iter().enumerate() {
            self.u[1 + k] = a[floor];
        }
        if self.sensors.displacement_x1 {
            let last = self.u.len() - 1;
            self.u[last] = x[0];
        }
        self.next.gemv(1.0, &self.phi, &self.x_hat, 0.0);
        self.next.gemv(1.0, &self.gamma, &self.u, 1.0);
        std::mem::swap(&mut self.x_hat, &mut self.next);
    }

    /// Back to x_hat = 0.
    pub fn reset(&mut self) {
        self.x_hat.fill(0.0);
    }

    /// Set x_hat (2N finite values).
    pub fn set_estimate(&mut self, x_hat: &[f64]) -> Result<(), String> {
        if x_hat.len() != self.x_hat.len() {
            return Err(format!(
                "Kalman estimate has {} values, this estimator needs {}",
                x_hat.len(),
                self.x_hat.len()
            ));
        }
        if x_hat.iter().any(|v| !v.is_finite()) {
            return Err("Kalman estimate holds a NaN or infinite value".into());
        }
        self.x_hat.copy_from_slice(x_hat);
        Ok(())
    }
}

/// Largest normalized residual accepted from the discrete Riccati equation of a sampled design.
const SAMPLED_MAX_RESIDUAL: f64 = 1e-8;

/// The sampled-data Kalman filter of the estimator model for one communication step h (what the
/// controller runs): the model sampled with its inputs held over the step,
///
/// ```text
/// x_(k+1) = Phi x_k + gamma f_k + w_k,   Phi = exp(A h),  gamma = int_0^h exp(A s) ds b
/// y_k     = C x_k + d f_k + v_k,        E[w w^T] = Q_d = int_0^h exp(A s) Q_c exp(A^T s) ds,
///                                       E[v v^T] = R_d = R / h
/// ```
///
/// with P the prior error covariance E[(x_k - x(k|k-1))(..)^T] (the stabilizing solution of the
/// discrete Riccati equation) and the measurement-update gain M = P C^T (C P C^T + R_d)^-1 of the
/// current estimator x(k|k) = x(k|k-1) + M (y_k - C x(k|k-1) - d f_k).
#[derive(Clone, Debug, PartialEq)]
pub struct SampledKalmanDesign {
    /// The step size h \[s\].
    pub h: f64,
    pub phi: DMatrix<f64>,
    pub gamma: DVector<f64>,
    pub qd: DMatrix<f64>,
    /// Diagonal of R_d = R / h.
    pub rd: DVector<f64>,
    /// Prior error covariance P (2N x 2N).
    pub p: DMatrix<f64>,
    /// Measurement-update gain M (2N x p).
    pub m: DMatrix<f64>,
    /// ||P - (Phi P Phi^T - Phi P C^T (C P C^T + R_d)^-1 C P Phi^T + Q_d)|| / ||P||.
    pub residual_normalized: f64,
    /// Doubling steps the Riccati solver took.
    pub doubling_steps: usize,
}

impl KalmanDesign {
    /// The sampled-data filter for the step `h` (allocates; one matrix exponential each for Phi
    /// and Q_d (Van Loan 1978) and one discrete Riccati solution).
    pub fn sampled(&self, h: f64) -> Result<SampledKalmanDesign, DesignError> {
        positive("communication step", h)?;
        let (nx, p) = (self.a.nrows(), self.sensors.len());
        let (phi, gamma) = zero_order_hold(&self.a, &self.b, h);
        // Van Loan: exp([[-A, Q_c], [0, A^T]] h) = [[., F12], [0, F22]], Q_d = F22^T F12.
        let mut vl = DMatrix::zeros(2 * nx, 2 * nx);
        vl.view_mut((0, 0), (nx, nx)).copy_from(&(-&self.a * h));
        // The sampled model's process noise adds the error of the force held over the step.
        let qc = &self.qc + &self.b * self.b.transpose() * self.noise.q_force;
        vl.view_mut((0, nx), (nx, nx)).copy_from(&(qc * h));
        vl.view_mut((nx, nx), (nx, nx))
            .copy_from(&(self.a.transpose() * h));
        let vl = vl.exp();
        let qd = vl.view((nx, nx), (nx, nx)).transpose() * vl.view((0, nx), (nx, nx));
        let qd = (&qd + qd.transpose()) * 0.5;
        let rd = &self.r / h;
        // Whitened outputs (R_d = I): the sensors' intensities span 1e6, the gain does not care.
        let scale = rd.map(|v| 1.0 / v.sqrt());
        let cw = DMatrix::from_fn(p, nx, |i, j| self.c[(i, j)] * scale[i]);
        let (p_cov, doubling_steps) = solve_discrete_riccati(&phi, &cw, &qd)?;
        let s = &cw * &p_cov * cw.transpose() + DMatrix::identity(p, p);
        let Some(chol) = s.clone().cholesky() else {
            return Err(DesignError::NoConvergence {
                what: "sampled Kalman filter: C P C^T + R_d is not positive definite",
                iterations: doubling_steps,
                residual: f64::NAN,
            });
        };
        // M_w = P C_w^T S^-1 (S symmetric), M = M_w R_d^-1/2.
        let mw = chol.solve(&(&cw * &p_cov)).transpose();
        let m = DMatrix::from_fn(nx, p, |i, j| mw[(i, j)] * scale[j]);
        let pc = &p_cov * cw.transpose();
        let next = &phi * (&p_cov - &mw * pc.transpose()) * phi.transpose() + &qd;
        let residual_normalized = (&next - &p_cov).norm() / p_cov.norm().max(f64::MIN_POSITIVE);
        if residual_normalized.is_nan()
            || residual_normalized > SAMPLED_MAX_RESIDUAL
            || m.iter().any(|v| !v.is_finite())
        {
            return Err(DesignError::NoConvergence {
                what: "sampled Kalman filter: discrete Riccati residual too large",
                iterations: doubling_steps,
                residual: residual_normalized,
            });
        }
        Ok(SampledKalmanDesign {
            h,
            phi,
            gamma,
            qd,
            rd,
            p: p_cov,
            m,
            residual_normalized,
            doubling_steps,
        })
    }

    /// The current estimator of the sampled filter, starting at x(0|-1) = 0 (at rest).
    pub fn current_estimator(&self) -> CurrentEstimator {
        let (nx, p) = (self.a.nrows(), self.sensors.len());
        CurrentEstimator {
            design: self.clone(),
            sampled: None,
            prior: DVector::zeros(nx),
            posterior: DVector::zeros(nx),
            y: DVector::zeros(p),
            f_measured: 0.0,
            measured: false,
            innovation: DVector::zeros(p),
        }
    }
}

/// The controller's estimator (SPEC 7): the sampled-data Kalman filter in its current form. At a
/// sample, [`CurrentEstimator::measure`] corrects the prediction x(k|k-1) with that sample's
/// measurements into x(k|k), which the laws use; [`CurrentEstimator::advance`] predicts
/// x(k+1|k) over the step h with the force held. The gain is for the step size last taken: it is
/// designed at the first step of each new size (allocates once), every other step is
/// allocation-free matrix-vector products. Before the first step no step size is known, so the
/// estimate at t_0 is the prediction x(0|-1) = 0 (the structure at rest).
#[derive(Clone, Debug)]
pub struct CurrentEstimator {
    design: KalmanDesign,
    sampled: Option<SampledKalmanDesign>,
    prior: DVector<f64>,
    posterior: DVector<f64>,
    /// The measurements `posterior` was corrected with (valid while `measured`).
    y: DVector<f64>,
    f_measured: f64,
    /// Whether `posterior` is x(k|k) of `y`, `f_measured` (the FMU reads its outputs before each
    /// doStep, which corrects again: the repeat is skipped).
    measured: bool,
    innovation: DVector<f64>,
}

impl CurrentEstimator {
    /// The estimate x(k|k) = [x_hat; xd_hat] (2N) after the last [`CurrentEstimator::measure`].
    pub fn estimate(&self) -> &[f64] {
        self.posterior.as_slice()
    }

    pub fn stories(&self) -> usize {
        self.prior.len() / 2
    }

    /// The sampled design of the step size last taken (None before the first step).
    pub fn sampled(&self) -> Option<&SampledKalmanDesign> {
        self.sampled.as_ref()
    }

    /// x(k|k) from x(k|k-1) and this sample's damper force `f`, absolute accelerations `a` (one
    /// per floor) and displacements `x` (`x[1]` is used). Idempotent for the same sample.
    pub fn measure(&mut self, f: f64, a: &[f64], x: &[f64]) {
        let sensors = &self.design.sensors;
        let mut same = self.measured && f.to_bits() == self.f_measured.to_bits();
        let mut set = |k: usize, v: f64| {
            same &= v.to_bits() == self.y[k].to_bits();
            self.y[k] = v;
        };
        for (k, &floor) in sensors.accelerations.iter().enumerate() {
            set(k, a[floor]);
        }
        if sensors.displacement_x1 {
            set(sensors.accelerations.len(), x[0]);
        }
        if same {
            return;
        }
        self.f_measured = f;
        self.measured = true;
        self.posterior.copy_from(&self.prior);
        let Some(s) = &self.sampled else { return };
        self.innovation.copy_from(&self.y);
        self.innovation.gemv(-1.0, &self.design.c, &self.prior, 1.0);
        self.innovation.axpy(-f, &self.design.d, 1.0);
        self.posterior.gemv(1.0, &s.m, &self.innovation, 1.0);
    }

    /// Correct with this sample's measurements, then predict x(k+1|k) over `h` with `f` held.
    pub fn advance(&mut self, f: f64, a: &[f64], x: &[f64], h: f64) -> Result<(), String> {
        self.measure(f, a, x);
        self.prepare(h)?;
        self.predict(f);
        Ok(())
    }

    /// Design the sampled filter for the step `h` unless the current one serves it ([`same_step`])
    /// (allocates). The only failure, a step the discrete Riccati equation cannot be solved for,
    /// names the step and changes nothing.
    pub fn prepare(&mut self, h: f64) -> Result<(), String> {
        if !self.sampled.as_ref().is_some_and(|s| same_step(s.h, h)) {
            let s = self
                .design
                .sampled(h)
                .map_err(|e| format!("Kalman filter for the step h = {h} s: {e}"))?;
            self.sampled = Some(s);
        }
        Ok(())
    }

    /// x(k+1|k) = Phi x(k|k) + gamma f over the step [`CurrentEstimator::prepare`] designed for
    /// (before any: the estimate stays).
    pub fn predict(&mut self, f: f64) {
        if let Some(s) = &self.sampled {
            self.prior.gemv(1.0, &s.phi, &self.posterior, 0.0);
            self.prior.axpy(f, &s.gamma, 1.0);
        }
        self.posterior.copy_from(&self.prior);
        self.measured = false;
    }

    /// Back to x(0|-1) = 0 (the gain of the last step size is kept).
    pub fn reset(&mut self) {
        self.prior.fill(0.0);
        self.posterior.fill(0.0);
        self.measured = false;
    }

    /// Length of [`CurrentEstimator::state`]: the prediction (2N) and the step size of the gain.
    pub fn state_len(&self) -> usize {
        self.prior.len() + 1
    }

    /// [x(k|k-1) (2N), h of the gain (0: none yet)].
    pub fn state(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.prior.as_slice());
        out.push(self.sampled.as_ref().map_or(0.0, |s| s.h));
    }

    /// Set the state [`CurrentEstimator::state`] wrote (redesigns if the step size differs).
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        let (x, h) = saved_state("Kalman state", "estimator", s, self.prior.len())?;
        let same = self.sampled.as_ref().map_or(0.0, |d| d.h).to_bits() == h.to_bits();
        if !same {
            self.sampled = if h == 0.0 {
                None
            } else {
                Some(self.design.sampled(h).map_err(|e| e.to_string())?)
            };
        }
        self.prior.copy_from_slice(x);
        self.posterior.copy_from(&self.prior);
        self.measured = false;
        Ok(())
    }
}
