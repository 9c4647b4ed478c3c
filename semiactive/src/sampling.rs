//! The design model sampled with its inputs held over a communication step (zero-order hold):
//! what the controller's sampled-data Kalman filter ([`crate::kalman`]) and the delay
//! compensation's state prediction ([`crate::prediction`]) both run on, so that the two share
//! Phi and gamma bit for bit.
//!
//! ```text
//! x_p' = A x_p + b f + e ag       (crate::design_model: state_matrix, force_input, ground_input)
//! x_(k+1) = Phi x_k + gamma f_k,  Phi = exp(A h),  gamma = int_0^h exp(A s) ds b
//! ```

use nalgebra::{DMatrix, DVector};

/// The model x' = A x + b f sampled over `h` with f held (zero-order hold): Phi = exp(A h),
/// gamma = int_0^h exp(A s) ds b, from one exponential of [[A, b], [0, 0]] h (allocates).
pub fn zero_order_hold(a: &DMatrix<f64>, b: &DVector<f64>, h: f64) -> (DMatrix<f64>, DVector<f64>) {
    let nx = a.nrows();
    let mut zoh = DMatrix::zeros(nx + 1, nx + 1);
    zoh.view_mut((0, 0), (nx, nx)).copy_from(&(a * h));
    zoh.view_mut((0, nx), (nx, 1)).copy_from(&(b * h));
    let zoh = zoh.exp();
    let phi = zoh.view((0, 0), (nx, nx)).into_owned();
    let gamma = zoh.view((0, nx), (nx, 1)).column(0).into_owned();
    (phi, gamma)
}

/// Relative difference below which two step sizes share one sampled design: masters that count
/// time in integer nanoseconds (OSP libcosim) hand over steps of 1 ms that differ from each other
/// in the last bits; redesigning for each would allocate in every doStep, while the gain for a
/// step 1e-9 away differs from the exact one by about 1e-9 of itself.
pub const SAME_STEP: f64 = 1e-9;

/// Whether a design sampled with the step `sampled` serves the step `h` ([`SAME_STEP`]; false
/// for a NaN `sampled`, none yet).
pub fn same_step(sampled: f64, h: f64) -> bool {
    (sampled - h).abs() <= SAME_STEP * sampled
}

/// A saved state `[x (nx values), h]` of a block run at the step size h (a restored FMU state):
/// `nx + 1` values, all finite, h >= 0. `what` and `owner` name them in the message ("Kalman
/// state", "estimator"). Returns x and h.
pub fn saved_state<'a>(
    what: &str,
    owner: &str,
    s: &'a [f64],
    nx: usize,
) -> Result<(&'a [f64], f64), String> {
    if s.len() != nx + 1 {
        return Err(format!(
            "{what} has {} values, this {owner} needs {}",
            s.len(),
            nx + 1
        ));
    }
    if s.iter().any(|v| !v.is_finite()) {
        return Err(format!("{what} holds a NaN or infinite value"));
    }
    let h = s[nx];
    if h < 0.0 {
        return Err(format!("{what}: step size {h} < 0"));
    }
    Ok((&s[..nx], h))
}
