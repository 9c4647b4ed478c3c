//! The design model both force-law designs start from ([`crate::hinf`], [`crate::lqr`]): the
//! building of eq. (1) in first-order form, and the errors the designs report.
//!
//! ```text
//! x_p = [x; x']   (2N),   A_p = [[0, I], [-M^-1 K, -M^-1 C]]
//! ```

use crate::params::InvalidParameter;
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};
use std::fmt;

/// A_p of a (validated) design model (2N x 2N).
pub fn state_matrix(building: &ShearBuilding) -> DMatrix<f64> {
    let n = building.stories();
    let minv: Vec<f64> = building.m.iter().map(|m| 1.0 / m).collect();
    let k = building.stiffness_matrix();
    let c = building.damping_matrix();
    let mut a_p = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a_p[(i, n + i)] = 1.0;
        for j in 0..n {
            a_p[(n + i, j)] = -minv[i] * k[(i, j)];
            a_p[(n + i, n + j)] = -minv[i] * c[(i, j)];
        }
    }
    a_p
}

/// b (2N) of the design model's damper force input: the force acts on floor 1 with G = -1
/// (x_p' = A x_p + b f).
pub fn force_input(building: &ShearBuilding) -> DVector<f64> {
    let n = building.stories();
    let mut b = DVector::zeros(2 * n);
    b[n] = -1.0 / building.m[0];
    b
}

/// e (2N) of the design model's ground acceleration input: every floor's -m_i ag, so -1 in each
/// velocity row (x_p' = A x_p + b f + e ag; the influence vector).
pub fn ground_input(building: &ShearBuilding) -> DVector<f64> {
    let n = building.stories();
    DVector::from_fn(2 * n, |i, _| if i < n { 0.0 } else { -1.0 })
}

/// Errors of the designs: invalid parameters, unstable design model, gamma too small, an
/// unobservable estimator model, numerics.
#[derive(Clone, Debug, PartialEq)]
pub enum DesignError {
    /// A weight or parameter outside its range (names the parameter, value and range).
    Parameter(InvalidParameter),
    /// A matrix that must be Hurwitz is not (e.g. the design model has an undamped mode).
    NotHurwitz {
        what: &'static str,
        max_real_part: f64,
        spectral_radius: f64,
    },
    /// The requested gamma does not exceed gamma_min: no stabilizing P exists.
    GammaTooSmall { gamma: f64, gamma_min: f64 },
    /// The estimator's sensors do not see every state of the design model (names the reason).
    Unobservable(String),
    /// Weights that cannot define the design (the wrong number of them, or none weighting
    /// anything); says which and why.
    Weights(String),
    /// An iterative solver failed.
    NoConvergence {
        what: &'static str,
        iterations: usize,
        residual: f64,
    },
}

impl fmt::Display for DesignError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DesignError::Parameter(p) => write!(f, "{p}"),
            DesignError::NotHurwitz {
                what,
                max_real_part,
                spectral_radius,
            } => write!(
                f,
                "{what} is not Hurwitz: its largest eigenvalue real part is {max_real_part:e} \
                 (spectral radius {spectral_radius:e}); the design model must be asymptotically \
                 stable (m > 0, k > 0 and enough damping c > 0 that no mode is undamped)"
            ),
            DesignError::GammaTooSmall { gamma, gamma_min } => write!(
                f,
                "gamma = {gamma} must exceed gamma_min = {gamma_min} (the H-infinity norm of \
                 C_eps (sI - A)^-1 b1): no stabilizing Riccati solution exists; use gamma = 0 \
                 (automatic: gammaFactor * gamma_min) or a larger gamma"
            ),
            DesignError::Unobservable(why) => {
                write!(
                    f,
                    "the Kalman estimator cannot observe the design model: {why}"
                )
            }
            DesignError::Weights(why) => write!(f, "{why}"),
            DesignError::NoConvergence {
                what,
                iterations,
                residual,
            } => write!(
                f,
                "{what}: failed after {iterations} iterations (relative residual {residual:e})"
            ),
        }
    }
}

impl std::error::Error for DesignError {}

impl From<InvalidParameter> for DesignError {
    fn from(p: InvalidParameter) -> Self {
        DesignError::Parameter(p)
    }
}
