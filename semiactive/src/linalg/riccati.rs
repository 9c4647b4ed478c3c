use super::{balance, is_hurwitz, matrix_sign, solve_lyapunov, symmetrize};
use crate::design_model::DesignError;
use nalgebra::DMatrix;

/// Upper bound on Newton refinement steps after the sign function.
pub const NEWTON_MAX_STEPS: usize = 6;

/// `[[A, R], [-Q, -A^T]]`: the Hamiltonian of `X A + A^T X + X R X + Q = 0`.
pub fn hamiltonian(a: &DMatrix<f64>, r: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(a);
    h.view_mut((0, n), (n, n)).copy_from(r);
    h.view_mut((n, 0), (n, n)).copy_from(&(-q));
    h.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    h
}

/// Stabilizing solution of a Riccati equation and how it was obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct RiccatiSolution {
    /// The symmetric stabilizing solution X (A + R X is Hurwitz).
    pub x: DMatrix<f64>,
    /// ||X A + A^T X + X R X + Q||_F / ||Q||_F.
    pub residual: f64,
    /// Backward-error-like residual ||lhs||_F / (||Q||_F + 2 ||A||_F ||X||_F + ||R||_F ||X||_F^2):
    /// scale-free, near the rounding unit for a solution exact to working precision (the
    /// acceptance criterion; `residual` alone is limited by cancellation in X A when ||X|| ||A||
    /// is much larger than ||Q||, as for states in m, m/s and m/s^2).
    pub residual_normalized: f64,
    /// Normalized residual right after the sign function, before Newton refinement.
    pub residual_sign: f64,
    /// Matrix-sign iterations.
    pub sign_iterations: usize,
    /// Newton refinement steps taken (each one Lyapunov solve).
    pub newton_steps: usize,
}

/// Left side `X A + A^T X + X R X + Q`.
pub fn riccati_lhs(
    a: &DMatrix<f64>,
    r: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
) -> DMatrix<f64> {
    let xa = x * a;
    &xa + xa.transpose() + x * r * x + q
}

/// Residual acceptance bound of [`solve_riccati`] on [`RiccatiSolution::residual_normalized`].
pub const RICCATI_MAX_RESIDUAL: f64 = 1e-12;

/// `(||lhs||_F / ||Q||_F, ||lhs||_F / (||Q||_F + 2 ||A||_F ||X||_F + ||R||_F ||X||_F^2))`.
pub fn riccati_residuals(
    a: &DMatrix<f64>,
    r: &DMatrix<f64>,
    q: &DMatrix<f64>,
    x: &DMatrix<f64>,
) -> (f64, f64) {
    let f = riccati_lhs(a, r, q, x).norm();
    let qn = q.norm();
    let xn = x.norm();
    let scale = qn + 2.0 * a.norm() * xn + r.norm() * xn * xn;
    (
        f / qn.max(f64::MIN_POSITIVE),
        f / scale.max(f64::MIN_POSITIVE),
    )
}

/// Stabilizing solution X of `X A + A^T X + X R X + Q = 0` (Q, R symmetric; the H-infinity case
/// has R = b1 b1^T / gamma^2 >= 0, the LQR case R = -B R_f^-1 B^T <= 0).
///
/// Method: the sign S of the Hamiltonian `H = [[A, R], [-Q, -A^T]]`; the stable invariant subspace
/// `[I; X]` satisfies `(S + I) [I; X] = 0`, an overdetermined consistent system solved by QR in
/// the least-squares sense; then Newton steps `(A + R X)^T D + D (A + R X) = -lhs(X)` while they
/// reduce the residual. The computation runs in balanced coordinates `x = T x~` (T diagonal, from
/// balancing A), which is exact (X = T^-1 X~ T^-1) and improves conditioning for models whose
/// states have very different scales (m, m/s, m/s^2).
pub fn solve_riccati(
    a: &DMatrix<f64>,
    r: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<RiccatiSolution, DesignError> {
    let n = a.nrows();
    let (_, t) = balance(a);
    // A~ = T^-1 A T, R~ = T^-1 R T^-1, Q~ = T Q T, X = T^-1 X~ T^-1
    let at = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * t[j] / t[i]);
    let rt = DMatrix::from_fn(n, n, |i, j| r[(i, j)] / (t[i] * t[j]));
    let qt = DMatrix::from_fn(n, n, |i, j| q[(i, j)] * t[i] * t[j]);
    let unscale = |xt: &DMatrix<f64>| DMatrix::from_fn(n, n, |i, j| xt[(i, j)] / (t[i] * t[j]));

    let rel_residual = |x: &DMatrix<f64>| riccati_residuals(a, r, q, x).1;

    let h = hamiltonian(&at, &rt, &qt);
    let (s, sign_iterations) = matrix_sign(&h)?;
    let w = s + DMatrix::identity(2 * n, 2 * n);
    let w1 = w.columns(0, n).into_owned();
    let w2 = w.columns(n, n).into_owned();
    let qr = w2.qr();
    let rhs = qr.q().transpose() * (-w1);
    let xt = qr.r().solve_upper_triangular(&rhs).ok_or(DesignError::NoConvergence {
        what: "Riccati: stable invariant subspace is not a graph [I; X] (no stabilizing solution)",
        iterations: sign_iterations,
        residual: f64::NAN,
    })?;
    let mut xt = symmetrize(&xt);
    if xt.iter().any(|v| !v.is_finite()) {
        return Err(DesignError::NoConvergence {
            what: "Riccati: non-finite solution from the sign function",
            iterations: sign_iterations,
            residual: f64::NAN,
        });
    }
    let residual_sign = rel_residual(&unscale(&xt));
    let mut best = (xt.clone(), residual_sign);
    let mut newton_steps = 0;
    for _ in 0..NEWTON_MAX_STEPS {
        let acl = &at + &rt * &xt;
        let lhs = riccati_lhs(&at, &rt, &qt, &xt);
        let Ok((d, _)) = solve_lyapunov(&acl, &lhs) else {
            break;
        };
        let cand = symmetrize(&(&xt + d));
        let res = rel_residual(&unscale(&cand));
        if !res.is_finite() || res >= best.1 {
            break;
        }
        newton_steps += 1;
        let gain = best.1 / res;
        xt = cand;
        best = (xt.clone(), res);
        if gain < 2.0 {
            break;
        }
    }
    let x = unscale(&best.0);
    let (residual, residual_normalized) = riccati_residuals(a, r, q, &x);
    let acl = a + r * &x;
    if !is_hurwitz(&acl)? {
        return Err(DesignError::NoConvergence {
            what: "Riccati: solution is not stabilizing (A + R X not Hurwitz)",
            iterations: sign_iterations,
            residual,
        });
    }
    if residual_normalized.is_nan() || residual_normalized > RICCATI_MAX_RESIDUAL {
        return Err(DesignError::NoConvergence {
            what:
                "Riccati: normalized residual above 1e-12 after sign function and Newton refinement",
            iterations: sign_iterations + newton_steps,
            residual: residual_normalized,
        });
    }
    Ok(RiccatiSolution {
        x,
        residual,
        residual_normalized,
        residual_sign,
        sign_iterations,
        newton_steps,
    })
}
