//! The LQR force law the paper argues against (SPEC 2, "linear control"), designed on the same
//! design model as the H-infinity law ([`crate::design_model`]).
//!
//! For the plant with force input `x_p' = A_p x_p + b_f f`, b_f = -(1/m1) e_{N+1} (G = -e_1 of
//! eq. 1), [`LqrDesign`] minimizes
//!
//! ```text
//! J = integral( sum_{i=1..N} ( qAccel[i] a_i^2 + qDrift[i] (x_i - x_{i-1})^2 + qVel[i] x_i'^2 )
//!               + rForce f^2 ) dt
//! ```
//!
//! with a = C_a x_p + d_a f the absolute accelerations of all floors (C_a = [-M^-1 K, -M^-1 C],
//! d_a = -e_1/m1: floor 1's acceleration includes the damper force, giving a cross term). In
//! standard form, with W_a = diag(qAccel), W_d = diag(qDrift), W_v = diag(qVel):
//!
//! ```text
//! Q = C_a^T W_a C_a + diag(D^T W_d D, W_v),  S = C_a^T W_a d_a,  R = rForce + qAccel[1]/m1^2,
//! K = R^-1 (b_f^T X + S^T),  f_d = -K x_p,
//! ```
//!
//! with X the stabilizing solution of A^T X + X A - (X b_f + S) R^-1 (b_f^T X + S^T) + Q = 0.
//!
//! The weights are per floor (per story for the drifts), so the regulated output can be any
//! floors' responses: Dyke et al. (1996) regulate the top floor's absolute acceleration alone
//! (`qAccel = [0, .., 0, 1]`, a very small rForce: cheap control), which the benchmark of SPEC 8
//! uses.
//!
//! # Defaults (and why)
//!
//! The controller FMU's defaults are derived from its structure and damper by Bryson's rule
//! ([`crate::derived::DesignLevel::lqr_weights`], SPEC 2.4). The library's
//! [`LqrWeights::for_stories`] keeps the former constants:
//! [`LqrWeights::uniform`] with `qAccel[i]` = 1, `qDrift[i]` = 0, `qVel[i]` = 0, `rForce` = 0.1
//! (from the tuning study: the lowest mean floor acceleration of cases (f) and (g) among 1e-3,
//! 1e-2, 0.1): weight the absolute accelerations of all floors equally; no state regularization
//! is needed because A_p is Hurwitz (so the CARE has a stabilizing solution for any Q >= 0).
//! With rForce = 1e-3 the LQR force along the same uncontrolled response is about 4 N RMS / 14 N
//! peak (4-story), within the damper's range.

use crate::design_model::{force_input, state_matrix, DesignError};
use crate::linalg::{self, solve_riccati, RiccatiSolution};
use crate::params::{non_negative, positive, InvalidParameter};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};

/// LQR cost weights (FMU parameter names `qAccel[i]`, `qDrift[i]`, `qVel[i]`, `rForce`; see the
/// module docs for the cost). Each array has one entry per floor (story).
#[derive(Clone, Debug, PartialEq)]
pub struct LqrWeights {
    /// `qAccel[i]` (>= 0) [1/(m/s^2)^2]: weight on floor i's squared absolute acceleration.
    pub q_accel: Vec<f64>,
    /// `qDrift[i]` (>= 0) [1/m^2]: weight on story i's squared interstory drift (drift 1 = x_1).
    pub q_drift: Vec<f64>,
    /// `qVel[i]` (>= 0) [1/(m/s)^2]: weight on floor i's squared velocity.
    pub q_vel: Vec<f64>,
    /// `rForce` (> 0) [1/N^2]: weight on the squared force.
    pub r_force: f64,
}

/// The default weights of every floor ([`LqrWeights::uniform`]).
pub const DEFAULT_Q_ACCEL: f64 = 1.0;
pub const DEFAULT_Q_DRIFT: f64 = 0.0;
pub const DEFAULT_Q_VEL: f64 = 0.0;
pub const DEFAULT_R_FORCE: f64 = 0.1;

impl LqrWeights {
    /// The same weight on every floor: `q_accel`, `q_drift`, `q_vel` for each of `n` floors.
    pub fn uniform(n: usize, q_accel: f64, q_drift: f64, q_vel: f64, r_force: f64) -> Self {
        LqrWeights {
            q_accel: vec![q_accel; n],
            q_drift: vec![q_drift; n],
            q_vel: vec![q_vel; n],
            r_force,
        }
    }

    /// The defaults (module docs) for `n` floors.
    pub fn for_stories(n: usize) -> Self {
        Self::uniform(
            n,
            DEFAULT_Q_ACCEL,
            DEFAULT_Q_DRIFT,
            DEFAULT_Q_VEL,
            DEFAULT_R_FORCE,
        )
    }

    /// Number of floors the weights are for (that of `q_accel`).
    pub fn stories(&self) -> usize {
        self.q_accel.len()
    }

    /// Every weight finite and >= 0, rForce > 0 (checked whatever the force law).
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (name, q) in [
            ("qAccel", &self.q_accel),
            ("qDrift", &self.q_drift),
            ("qVel", &self.q_vel),
        ] {
            for (i, &w) in q.iter().enumerate() {
                non_negative(&format!("{name}[{}]", i + 1), w)?;
            }
        }
        positive("rForce", self.r_force)
    }

    /// One weight per floor of an `n`-story design model in each array, and some state weighted
    /// (with Q = 0 the stabilizing LQR gain of the stable design model is K = 0: the law would ask
    /// for no force).
    pub fn check_design(&self, n: usize) -> Result<(), DesignError> {
        for (name, w) in [
            ("qAccel", &self.q_accel),
            ("qDrift", &self.q_drift),
            ("qVel", &self.q_vel),
        ] {
            if w.len() != n {
                return Err(DesignError::Weights(format!(
                    "{} LQR weights {name}[i] for a {n}-story design model: give one per floor",
                    w.len()
                )));
            }
        }
        if self
            .q_accel
            .iter()
            .chain(&self.q_drift)
            .chain(&self.q_vel)
            .all(|&w| w == 0.0)
        {
            return Err(DesignError::Weights(
                "every LQR state weight qAccel[i], qDrift[i], qVel[i] is 0: the cost weights \
                 no response, so the LQR law would ask for no force; give at least one of them \
                 a value > 0"
                    .into(),
            ));
        }
        Ok(())
    }
}

/// LQR design for the force input: matrices of the standard problem and the gain.
#[derive(Clone, Debug, PartialEq)]
pub struct LqrDesign {
    pub weights: LqrWeights,
    /// A_p (2N x 2N).
    pub a: DMatrix<f64>,
    /// b_f = -(1/m1) e_{N+1} (2N).
    pub b: DVector<f64>,
    /// State weight Q (2N x 2N).
    pub q: DMatrix<f64>,
    /// Cross weight S (2N): cost term 2 x^T S f.
    pub s: DVector<f64>,
    /// Force weight R (scalar, > 0).
    pub r: f64,
    /// Stabilizing CARE solution X.
    pub x: DMatrix<f64>,
    /// Gain K (2N): f_d = -K x_p.
    pub k: DVector<f64>,
    /// ||A^T X + X A - (X b + S) R^-1 (b^T X + S^T) + Q||_F / ||Q||_F.
    pub residual: f64,
    /// Solver report (in the transformed form without cross term).
    pub riccati: RiccatiSolution,
}

impl LqrDesign {
    pub fn new(building: &ShearBuilding, weights: &LqrWeights) -> Result<Self, DesignError> {
        weights.validate()?;
        building.validate()?;
        let n = building.stories();
        let a = state_matrix(building);
        linalg::require_hurwitz(&a, "A_p of the design model")?;
        let m1 = building.m[0];
        let b = force_input(building);
        // absolute accelerations a = C_a x_p + d_a f
        let c_a = a.rows(n, n).into_owned();
        let mut d_a = DVector::zeros(n);
        d_a[0] = -1.0 / m1;
        // drifts D x: d_i = x_i - x_{i-1}
        let dd = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                1.0
            } else if j + 1 == i {
                -1.0
            } else {
                0.0
            }
        });
        weights.check_design(n)?;
        // W_a C_a: row i of C_a times qAccel[i]
        let wa_ca = DMatrix::from_fn(n, 2 * n, |i, j| c_a[(i, j)] * weights.q_accel[i]);
        let mut q = c_a.transpose() * &wa_ca;
        {
            let wd_dd = DMatrix::from_fn(n, n, |i, j| dd[(i, j)] * weights.q_drift[i]);
            let dtd = dd.transpose() * &wd_dd;
            let mut top = q.view_mut((0, 0), (n, n));
            top += dtd;
        }
        for i in 0..n {
            q[(n + i, n + i)] += weights.q_vel[i];
        }
        let q = (&q + q.transpose()) * 0.5;
        let s = c_a.transpose() * (&d_a * weights.q_accel[0]);
        let r = weights.r_force + weights.q_accel[0] * d_a.norm_squared();
        // transformed: A~ = A - b R^-1 S^T, Q~ = Q - S R^-1 S^T, R_ric = -b R^-1 b^T
        let at = &a - &b * s.transpose() / r;
        let qt = &q - &s * s.transpose() / r;
        let qt = (&qt + qt.transpose()) * 0.5;
        let rr = -(&b * b.transpose()) / r;
        let riccati = solve_riccati(&at, &rr, &qt)?;
        let x = riccati.x.clone();
        let k = (x.transpose() * &b + &s) / r; // K^T = R^-1 (X b + S)
        let xb_s = &x * &b + &s;
        let lhs = a.transpose() * &x + &x * &a - &xb_s * xb_s.transpose() / r + &q;
        let residual = lhs.norm() / q.norm().max(f64::MIN_POSITIVE);
        Ok(LqrDesign {
            weights: weights.clone(),
            a,
            b,
            q,
            s,
            r,
            x,
            k,
            residual,
            riccati,
        })
    }

    /// Closed loop A_p - b_f K.
    pub fn closed_loop(&self) -> DMatrix<f64> {
        &self.a - &self.b * self.k.transpose()
    }

    pub fn law(&self) -> LqrLaw {
        LqrLaw {
            k: self.k.iter().copied().collect(),
        }
    }
}

/// f_d = -K x_p without allocation.
#[derive(Clone, Debug, PartialEq)]
pub struct LqrLaw {
    /// K (2N): gains on x then x'.
    pub k: Vec<f64>,
}

impl LqrLaw {
    #[inline]
    pub fn desired_force(&self, x_p: &[f64]) -> f64 {
        assert_eq!(x_p.len(), self.k.len(), "x_p has the wrong length");
        -self.k.iter().zip(x_p).map(|(k, x)| k * x).sum::<f64>()
    }

    #[inline]
    pub fn desired_force_parts(&self, x: &[f64], xd: &[f64]) -> f64 {
        let n = self.k.len() / 2;
        assert!(x.len() == n && xd.len() == n, "wrong lengths");
        let mut f = 0.0;
        for j in 0..n {
            f -= self.k[j] * x[j] + self.k[n + j] * xd[j];
        }
        f
    }
}
