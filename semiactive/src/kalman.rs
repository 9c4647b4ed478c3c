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
//! # Why a continuous filter advanced exactly over each step
//!
//! FMI 2.0 Co-Simulation does not announce the communication step (it comes with each
//! fmi2DoStep and may change, e.g. for the last step of a run), so a discrete design for one
//! sampling period would be wrong or refused for any other. The continuous filter
//! `x_hat' = F x_hat + G_u u`, F = A - L C, G_u = [b - L d, L], u = [f; y], is instead advanced
//! exactly over each doStep with the inputs held (zero-order hold, as the FMU holds them):
//! `x_hat(t + h) = Phi x_hat(t) + Gamma u`, Phi = exp(F h), Gamma = int_0^h exp(F s) ds G_u,
//! both taken from one augmented-matrix exponential exp([[F, G_u], [0, 0]] h) (nalgebra's Pade
//! `exp`). They are cached for the last step size: the first step of a new size allocates once
//! (and costs one exponential), every other step is two matrix-vector products and does not
//! allocate. Because Phi is an exact exponential of a Hurwitz F, the estimator is stable for any
//! step size.

use crate::choice::{Choice, Selector};
use crate::design_model::{state_matrix, DesignError};
use crate::linalg::{balance, solve_riccati, RiccatiSolution};
use crate::params::{positive, InvalidParameter};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};

/// Where the controller's states come from (the controller FMU's `feedback`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Feedback {
    /// The inputs `x[i]`, `xd[i]` are the states (a full-state sensor).
    #[default]
    FullState,
    /// The states are estimated by the steady-state Kalman filter from `a[i]`, `x[1]` and f_meas.
    Kalman,
}

impl Selector for Feedback {
    const VARIABLE: &'static str = "feedback";
    const ITEMS: &'static [Choice<Self>] = &[
        Choice {
            value: Feedback::FullState,
            index: 0,
            name: "fullState",
            label: "full state",
            description: "The inputs x[i], xd[i] are the states",
        },
        Choice {
            value: Feedback::Kalman,
            index: 1,
            name: "kalman",
            label: "Kalman estimate",
            description:
                "Steady-state Kalman filter from the floor accelerations a[i], x[1] and f_meas",
        },
    ];
}

/// Noise intensities of the estimator model (FMU parameters `kfQ`, `kfRa`, `kfRx`).
///
/// Defaults (and why): `kfQ` = 1e-2 (m/s2)^2 s is the two-sided intensity of white noise with
/// the variance of the built-in 0-20 Hz, 0.5 m/s2 RMS ground motion, sigma^2 / (2 * 20 Hz) = 6e-3,
/// rounded up; `kfRa` = 1e-7 (m/s2)^2 s is an accelerometer's noise of 0.01 m/s2 (1 mg) RMS
/// sampled at 1 kHz (sigma^2 dt); `kfRx` = 1e-13 m^2 s a displacement sensor's 10 um RMS at
/// 1 kHz. Only the ratios matter for the gain. With the plant of tests/kalman.rs these are within
/// a few percent of the smallest `xd[1]` error found for kfRa in 1e-9..1e-3 and kfRx in
/// 1e-15..1e-11.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KalmanNoise {
    /// `kfQ` (> 0) [(m/s2)^2 s]: intensity of the ground acceleration (process noise).
    pub q: f64,
    /// `kfRa` (> 0) [(m/s2)^2 s]: intensity of each acceleration sensor's noise.
    pub r_accel: f64,
    /// `kfRx` (> 0) [m^2 s]: intensity of the `x[1]` sensor's noise.
    pub r_disp: f64,
}

impl Default for KalmanNoise {
    fn default() -> Self {
        KalmanNoise {
            q: 1e-2,
            r_accel: 1e-7,
            r_disp: 1e-13,
        }
    }
}

impl KalmanNoise {
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("kfQ", self.q)?;
        positive("kfRa", self.r_accel)?;
        positive("kfRx", self.r_disp)?;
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
        let mut b = DVector::zeros(2 * n);
        b[n] = -1.0 / m1;
        let e = DVector::from_fn(2 * n, |i, _| if i < n { 0.0 } else { -1.0 });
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
        // Dual problem: X A^T + A X - X C^T R^-1 C X + e q e^T = 0 in solve_riccati's form.
        let riccati = solve_riccati(
            &a.transpose(),
            &(-(c.transpose() * &r_inv * &c)),
            &(&e * e.transpose() * noise.q),
        )?;
        let p_cov = riccati.x.clone();
        let l = &p_cov * c.transpose() * r_inv;
        Ok(KalmanDesign {
            sensors: sensors.clone(),
            noise: *noise,
            a,
            b,
            e,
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

/// The running estimator: x_hat advanced exactly over each step with u = [f; y] held.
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
