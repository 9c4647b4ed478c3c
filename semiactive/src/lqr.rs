//! The LQR force law the paper argues against (SPEC 2, "linear control"), designed on the same
//! design model as the H-infinity law ([`crate::design_model`]).
//!
//! For the plant with force input `x_p' = A_p x_p + b_f f`, b_f = -(1/m1) e_{N+1} (G = -e_1 of
//! eq. 1), [`LqrDesign`] minimizes
//!
//! ```text
//! J = integral( qAccel sum_{i=1..N} a_i^2 + qDrift sum_{i=1..N} (x_i - x_{i-1})^2
//!               + qVel sum_{i=1..N} x_i'^2 + rForce f^2 ) dt
//! ```
//!
//! with a = C_a x_p + d_a f the absolute accelerations of all floors (C_a = [-M^-1 K, -M^-1 C],
//! d_a = -e_1/m1: floor 1's acceleration includes the damper force, giving a cross term). In
//! standard form: Q = qAccel C_a^T C_a + qDrift diag(D^T D, 0) + qVel diag(0, I), S = qAccel C_a^T
//! d_a, R = rForce + qAccel/m1^2, and K = R^-1 (b_f^T X + S^T), f_d = -K x_p with X the
//! stabilizing solution of A^T X + X A - (X b_f + S) R^-1 (b_f^T X + S^T) + Q = 0.
//!
//! # Defaults (and why)
//!
//! `qAccel` = 1, `qDrift` = 0, `qVel` = 0, `rForce` = 0.1 (from the tuning study: the lowest
//! mean floor acceleration of cases (f) and (g) among 1e-3, 1e-2, 0.1): weight the absolute
//! accelerations of all floors (the clipped-optimal design of Dyke et al. 1996 weights
//! accelerations too); no state regularization is needed because A_p is Hurwitz (so the CARE has
//! a stabilizing solution for any Q >= 0). With rForce = 1e-3 the LQR force along the same
//! uncontrolled response is about 4 N RMS / 14 N peak (4-story), within the damper's range.

use crate::design_model::{state_matrix, DesignError};
use crate::linalg::{self, solve_riccati, RiccatiSolution};
use crate::params::{non_negative, positive, InvalidParameter};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};

/// LQR cost weights (FMU parameter names `qAccel`, `qDrift`, `qVel`, `rForce`; see the module
/// docs for the cost).
#[derive(Clone, Debug, PartialEq)]
pub struct LqrWeights {
    /// `qAccel` (>= 0) [1/(m/s^2)^2]: weight on the sum of squared absolute floor accelerations.
    pub q_accel: f64,
    /// `qDrift` (>= 0) [1/m^2]: weight on the sum of squared interstory drifts (drift 1 = x_1).
    pub q_drift: f64,
    /// `qVel` (>= 0) [1/(m/s)^2]: weight on the sum of squared floor velocities.
    pub q_vel: f64,
    /// `rForce` (> 0) [1/N^2]: weight on the squared force.
    pub r_force: f64,
}

impl Default for LqrWeights {
    fn default() -> Self {
        LqrWeights {
            q_accel: 1.0,
            q_drift: 0.0,
            q_vel: 0.0,
            r_force: 0.1,
        }
    }
}

impl LqrWeights {
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        non_negative("qAccel", self.q_accel)?;
        non_negative("qDrift", self.q_drift)?;
        non_negative("qVel", self.q_vel)?;
        positive("rForce", self.r_force)?;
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
        let mut b = DVector::zeros(2 * n);
        b[n] = -1.0 / m1;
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
        let mut q = c_a.transpose() * &c_a * weights.q_accel;
        {
            let dtd = dd.transpose() * &dd * weights.q_drift;
            let mut top = q.view_mut((0, 0), (n, n));
            top += dtd;
        }
        for i in 0..n {
            q[(n + i, n + i)] += weights.q_vel;
        }
        let q = (&q + q.transpose()) * 0.5;
        let s = c_a.transpose() * &d_a * weights.q_accel;
        let r = weights.r_force + weights.q_accel * d_a.norm_squared();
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
