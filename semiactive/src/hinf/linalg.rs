//! Dense linear algebra for the H-infinity and LQR designs, in pure Rust on nalgebra's `DMatrix`:
//!
//! - [`eigenvalues`]: eigenvalues of a general real matrix (diagonal balancing, Hessenberg form,
//!   Francis double-shift QR);
//! - [`hinf_norm`]: the H-infinity norm of a stable `C (sI - A)^-1 B` by the Boyd-Balakrishnan /
//!   Bruinsma-Steinbuch level-set iteration on the Hamiltonian's imaginary-axis eigenvalues;
//! - [`solve_riccati`]: the stabilizing solution of `X A + A^T X + X R X + Q = 0` (R symmetric of
//!   either sign: H-infinity and LQR alike) by the matrix sign function of the Hamiltonian with
//!   determinant scaling, followed by Newton (Kleinman-type) refinement steps;
//! - [`solve_lyapunov`]: `A^T X + X A + Q = 0` for Hurwitz A by the sign-function (Roberts)
//!   iteration, used by the Newton steps.
//!
//! All algorithms are textbook ones (Roberts 1971/1980; Kenney & Laub 1995 for the scaled sign
//! function; Boyd, Balakrishnan & Kabamba 1989 and Bruinsma & Steinbuch 1990 for the norm).

use super::HinfError;
use nalgebra::linalg::Hessenberg;
use nalgebra::{Complex, DMatrix, DVector};

/// Upper bound on matrix-sign (Newton) iterations; the scaled iteration needs 10-20 in practice.
pub const SIGN_MAX_ITERATIONS: usize = 100;
/// Upper bound on Newton refinement steps after the sign function.
pub const NEWTON_MAX_STEPS: usize = 6;
/// Upper bound on level-set iterations of the H-infinity norm (quadratic convergence: < 10).
pub const NORM_MAX_ITERATIONS: usize = 60;

/// Frobenius norm.
pub fn fro(m: &DMatrix<f64>) -> f64 {
    m.norm()
}

/// Max-column-sum (1-)norm.
fn norm1(m: &DMatrix<f64>) -> f64 {
    (0..m.ncols())
        .map(|j| m.column(j).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn symmetrize(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}

/// Diagonal balancing (Parlett-Reinsch, radix 2, no permutations): returns `D^-1 M D` and `d`.
/// A similarity, so eigenvalues are unchanged; it equalizes row and column norms so that the QR
/// algorithm sees a matrix of moderate norm.
pub fn balance(m: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = m.nrows();
    let mut b = m.clone();
    let mut d = vec![1.0; n];
    for _sweep in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let mut c = 0.0;
            let mut r = 0.0;
            for j in 0..n {
                if j != i {
                    c += b[(j, i)].abs();
                    r += b[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c >= r * 2.0 {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if c + r < 0.95 * s {
                converged = false;
                d[i] *= f;
                for j in 0..n {
                    b[(j, i)] *= f;
                    b[(i, j)] /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    (b, d)
}

/// Eigenvalues of a general real square matrix: diagonal balancing, Householder reduction to
/// upper Hessenberg form (nalgebra), then the Francis implicit double-shift QR iteration on the
/// active window with exceptional shifts after 10 and 20 stagnant iterations (Golub & Van Loan,
/// Matrix Computations, algorithm 7.5.2; eigenvalues only, no Schur vectors).
pub fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, HinfError> {
    let n = m.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    if m.iter().any(|v| !v.is_finite()) {
        return Err(HinfError::NoConvergence {
            what: "eigenvalues (matrix has non-finite entries)",
            iterations: 0,
            residual: f64::NAN,
        });
    }
    let (b, _) = balance(m);
    if n == 1 {
        return Ok(vec![Complex::new(b[(0, 0)], 0.0)]);
    }
    let mut h = Hessenberg::new(b).h();
    // exact zeros below the subdiagonal
    for j in 0..n {
        for i in (j + 2)..n {
            h[(i, j)] = 0.0;
        }
    }
    let hnorm = h.norm().max(f64::MIN_POSITIVE);
    let eps = f64::EPSILON;
    let mut out = Vec::with_capacity(n);
    let mut hi = n - 1;
    let mut its = 0usize;
    let mut total = 0usize;
    let max_total = 100 * n;
    loop {
        // look for a negligible subdiagonal entry in the active window: relative to its
        // diagonal neighbours, or -- once the window stagnates -- relative to ||H||, with a
        // factor doubling every 4 further stagnant iterations. Stagnation happens for clusters
        // of equal eigenvalues (the N-1 filter poles at -wc): the window is then lambda I plus
        // rounding noise of order u ||H||, which no shift can reduce. Deflating there perturbs
        // H by a small multiple of u ||H||, the backward error of the QR algorithm anyway.
        let mut l = hi;
        while l > 0 {
            let mut s = h[(l - 1, l - 1)].abs() + h[(l, l)].abs();
            if s == 0.0 {
                s = hnorm;
            }
            if its >= 10 {
                s = s.max(hnorm * 2f64.powi(((its - 10) / 4).min(40) as i32));
            }
            if h[(l, l - 1)].abs() <= eps * s {
                h[(l, l - 1)] = 0.0;
                break;
            }
            l -= 1;
        }
        if l == hi {
            out.push(Complex::new(h[(hi, hi)], 0.0));
            its = 0;
            if hi == 0 {
                break;
            }
            hi -= 1;
            continue;
        }
        if l + 1 == hi {
            let (z1, z2) = eig2x2(h[(l, l)], h[(l, hi)], h[(hi, l)], h[(hi, hi)]);
            out.push(z1);
            out.push(z2);
            its = 0;
            if l == 0 {
                break;
            }
            hi = l - 1;
            continue;
        }
        total += 1;
        its += 1;
        if total > max_total {
            return Err(HinfError::NoConvergence {
                what: "eigenvalues (Francis double-shift QR)",
                iterations: total,
                residual: f64::NAN,
            });
        }
        // shift polynomial p(z) = z^2 - s z + t
        let (s, t) = if its.is_multiple_of(10) {
            let sigma = h[(hi, hi - 1)].abs() + h[(hi - 1, hi - 2)].abs();
            let d = h[(hi, hi)];
            (
                2.0 * d + 1.5 * sigma,
                d * d + 1.5 * sigma * d + sigma * sigma,
            )
        } else {
            let (a, bb, c, d) = (
                h[(hi - 1, hi - 1)],
                h[(hi - 1, hi)],
                h[(hi, hi - 1)],
                h[(hi, hi)],
            );
            (a + d, a * d - bb * c)
        };
        // first column of p(H) restricted to the window
        let mut x = h[(l, l)] * h[(l, l)] + h[(l, l + 1)] * h[(l + 1, l)] - s * h[(l, l)] + t;
        let mut y = h[(l + 1, l)] * (h[(l, l)] + h[(l + 1, l + 1)] - s);
        let mut z = h[(l + 1, l)] * h[(l + 2, l + 1)];
        for k in l..=hi - 2 {
            if let Some(v) = householder3(x, y, z) {
                let q = if k > l { k - 1 } else { l };
                // left: rows k..k+2, columns q..=hi
                for j in q..=hi {
                    let dot = v[0] * h[(k, j)] + v[1] * h[(k + 1, j)] + v[2] * h[(k + 2, j)];
                    h[(k, j)] -= 2.0 * v[0] * dot;
                    h[(k + 1, j)] -= 2.0 * v[1] * dot;
                    h[(k + 2, j)] -= 2.0 * v[2] * dot;
                }
                // right: columns k..k+2, rows l..=min(k+3, hi)
                let r = (k + 3).min(hi);
                for i in l..=r {
                    let dot = v[0] * h[(i, k)] + v[1] * h[(i, k + 1)] + v[2] * h[(i, k + 2)];
                    h[(i, k)] -= 2.0 * v[0] * dot;
                    h[(i, k + 1)] -= 2.0 * v[1] * dot;
                    h[(i, k + 2)] -= 2.0 * v[2] * dot;
                }
            }
            x = h[(k + 1, k)];
            y = h[(k + 2, k)];
            if k + 3 <= hi {
                z = h[(k + 3, k)];
            }
        }
        // final 2x2 reflector on rows/columns hi-1, hi
        if let Some(v) = householder2(x, y) {
            let k = hi - 1;
            for j in (hi - 2)..=hi {
                let dot = v[0] * h[(k, j)] + v[1] * h[(k + 1, j)];
                h[(k, j)] -= 2.0 * v[0] * dot;
                h[(k + 1, j)] -= 2.0 * v[1] * dot;
            }
            for i in l..=hi {
                let dot = v[0] * h[(i, k)] + v[1] * h[(i, k + 1)];
                h[(i, k)] -= 2.0 * v[0] * dot;
                h[(i, k + 1)] -= 2.0 * v[1] * dot;
            }
        }
        // clean the bulge remnants below the subdiagonal
        for j in l..hi {
            for i in (j + 2)..=hi {
                h[(i, j)] = 0.0;
            }
        }
    }
    if out.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
        return Err(HinfError::NoConvergence {
            what: "eigenvalues (non-finite result)",
            iterations: total,
            residual: f64::NAN,
        });
    }
    Ok(out)
}

/// Unit vector v with (I - 2 v v^T) [x, y, z]^T = alpha e1; None for the zero vector.
fn householder3(x: f64, y: f64, z: f64) -> Option<[f64; 3]> {
    let norm = (x * x + y * y + z * z).sqrt();
    if norm == 0.0 {
        return None;
    }
    let alpha = if x >= 0.0 { -norm } else { norm };
    let v = [x - alpha, y, z];
    let vn = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if vn == 0.0 {
        return None;
    }
    Some([v[0] / vn, v[1] / vn, v[2] / vn])
}

fn householder2(x: f64, y: f64) -> Option<[f64; 2]> {
    let norm = (x * x + y * y).sqrt();
    if norm == 0.0 {
        return None;
    }
    let alpha = if x >= 0.0 { -norm } else { norm };
    let v = [x - alpha, y];
    let vn = (v[0] * v[0] + v[1] * v[1]).sqrt();
    if vn == 0.0 {
        return None;
    }
    Some([v[0] / vn, v[1] / vn])
}

/// Eigenvalues of [[a, b], [c, d]] (cancellation-free for real pairs).
fn eig2x2(a: f64, b: f64, c: f64, d: f64) -> (Complex<f64>, Complex<f64>) {
    let p = 0.5 * (a - d);
    let disc = p * p + b * c;
    if disc >= 0.0 {
        let sq = disc.sqrt();
        let zz = if p >= 0.0 { p + sq } else { p - sq };
        let l1 = d + zz;
        let l2 = if zz != 0.0 { d - b * c / zz } else { d };
        (Complex::new(l1, 0.0), Complex::new(l2, 0.0))
    } else {
        let re = d + p;
        let im = (-disc).sqrt();
        (Complex::new(re, im), Complex::new(re, -im))
    }
}

/// The largest real part and the spectral radius of `a`.
pub fn spectral_abscissa(a: &DMatrix<f64>) -> Result<(f64, f64), HinfError> {
    let ev = eigenvalues(a)?;
    let max_re = ev.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
    let radius = ev.iter().map(|z| z.norm()).fold(0.0, f64::max);
    Ok((max_re, radius))
}

/// True when every eigenvalue of `a` has real part < -1e-10 * max(1, spectral radius).
pub fn is_hurwitz(a: &DMatrix<f64>) -> Result<bool, HinfError> {
    let (max_re, radius) = spectral_abscissa(a)?;
    Ok(max_re < -1e-10 * radius.max(1.0))
}

/// Error unless `a` is Hurwitz; `what` names the matrix in the message.
pub fn require_hurwitz(a: &DMatrix<f64>, what: &'static str) -> Result<(), HinfError> {
    let (max_re, radius) = spectral_abscissa(a)?;
    if max_re < -1e-10 * radius.max(1.0) {
        Ok(())
    } else {
        Err(HinfError::NotHurwitz {
            what,
            max_real_part: max_re,
            spectral_radius: radius,
        })
    }
}

/// Largest singular value of `G(jw) = C (jw I - A)^-1 B`, via the real 2n x 2n system
/// `[[-A, -wI], [wI, -A]] [Vr; Vi] = [B; 0]` and the real embedding `[[Gr, -Gi], [Gi, Gr]]`
/// (whose singular values are those of G, each twice).
pub fn gain_at(a: &DMatrix<f64>, b: &DMatrix<f64>, c: &DMatrix<f64>, w: f64) -> Option<f64> {
    let n = a.nrows();
    let m = b.ncols();
    let p = c.nrows();
    let mut big = DMatrix::zeros(2 * n, 2 * n);
    big.view_mut((0, 0), (n, n)).copy_from(&(-a));
    big.view_mut((n, n), (n, n)).copy_from(&(-a));
    for i in 0..n {
        big[(i, n + i)] = -w;
        big[(n + i, i)] = w;
    }
    let mut rhs = DMatrix::zeros(2 * n, m);
    rhs.view_mut((0, 0), (n, m)).copy_from(b);
    let v = big.lu().solve(&rhs)?;
    let gr = c * v.rows(0, n);
    let gi = c * v.rows(n, n);
    if p * m == 0 {
        return Some(0.0);
    }
    if m == 1 {
        // a column: its norm is its singular value
        return Some((gr.norm_squared() + gi.norm_squared()).sqrt());
    }
    let mut emb = DMatrix::zeros(2 * p, 2 * m);
    emb.view_mut((0, 0), (p, m)).copy_from(&gr);
    emb.view_mut((p, m), (p, m)).copy_from(&gr);
    emb.view_mut((p, 0), (p, m)).copy_from(&gi);
    emb.view_mut((0, m), (p, m)).copy_from(&(-&gi));
    Some(emb.singular_values().iter().copied().fold(0.0, f64::max))
}

/// The Hamiltonian `[[A, B B^T / gamma^2], [-C^T C, -A^T]]` of `C (sI - A)^-1 B` at level gamma:
/// gamma is a singular value of G(jw) iff jw is one of its eigenvalues.
pub fn norm_hamiltonian(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    gamma: f64,
) -> DMatrix<f64> {
    let r = (b * b.transpose()) / (gamma * gamma);
    let q = c.transpose() * c;
    hamiltonian(a, &r, &q)
}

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

/// Eigenvalues `lambda` of `h` treated as lying on the imaginary axis: `|Re| <= tol * max(|lambda|, 1)`.
pub fn imaginary_axis_eigenvalues(
    h: &DMatrix<f64>,
    tol: f64,
) -> Result<Vec<Complex<f64>>, HinfError> {
    Ok(eigenvalues(h)?
        .into_iter()
        .filter(|z| z.re.abs() <= tol * z.norm().max(1.0))
        .collect())
}

/// Result of [`hinf_norm`].
#[derive(Clone, Debug, PartialEq)]
pub struct NormResult {
    /// The norm (midpoint of the final bracket).
    pub norm: f64,
    /// Certified lower bound: a value of sigma_max(G(jw)) actually attained, at `peak_frequency`.
    pub lower: f64,
    /// Upper bound: the level at which the Hamiltonian showed no imaginary-axis eigenvalue.
    pub upper: f64,
    /// Frequency of the peak [rad/s].
    pub peak_frequency: f64,
    /// Level-set iterations (one Hamiltonian eigenvalue problem each).
    pub iterations: usize,
}

/// Relative width of the level-set test: the final bracket is `[lower, (1 + 2 NORM_REL_TOL) lower]`.
pub const NORM_REL_TOL: f64 = 1e-10;
/// Relative real-part tolerance of the imaginary-axis test. Deliberately loose: a spurious
/// candidate only costs a frequency evaluation (the lower bound always comes from an evaluated
/// gain), whereas a missed crossing could end the iteration early.
pub const IMAG_AXIS_TOL: f64 = 1e-6;

/// H-infinity norm of the stable system `C (sI - A)^-1 B` (no feedthrough), by the quadratically
/// convergent level-set iteration of Boyd-Balakrishnan / Bruinsma-Steinbuch:
///
/// 1. lower bound gl = max sigma(G(jw)) over w = 0 and the pole frequencies |Im p|, |p| of A;
/// 2. at gamma = (1 + 2 tol) gl, take the imaginary-axis eigenvalues jw_k of the Hamiltonian
///    (plus w = 0); if there are none, the norm lies in [gl, gamma]: stop;
/// 3. else gl = max sigma(G(j w)) over the midpoints of consecutive w_k (and the w_k); repeat.
///
/// Errors: A not Hurwitz (the norm is infinite or undefined), non-convergence.
pub fn hinf_norm(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
) -> Result<NormResult, HinfError> {
    require_hurwitz(a, "A of the system whose H-infinity norm is computed")?;
    let gain = |w: f64| -> Result<f64, HinfError> {
        gain_at(a, b, c, w).ok_or(HinfError::NoConvergence {
            what: "frequency response (singular jwI - A)",
            iterations: 0,
            residual: f64::NAN,
        })
    };
    let mut candidates = vec![0.0];
    for p in eigenvalues(a)? {
        candidates.push(p.im.abs());
        candidates.push(p.norm());
    }
    let mut lower = 0.0;
    let mut peak = 0.0;
    for &w in &candidates {
        let g = gain(w)?;
        if g > lower {
            lower = g;
            peak = w;
        }
    }
    if lower == 0.0 {
        return Ok(NormResult {
            norm: 0.0,
            lower: 0.0,
            upper: 0.0,
            peak_frequency: 0.0,
            iterations: 0,
        });
    }
    for it in 1..=NORM_MAX_ITERATIONS {
        let level = (1.0 + 2.0 * NORM_REL_TOL) * lower;
        let h = norm_hamiltonian(a, b, c, level);
        let mut ws: Vec<f64> = imaginary_axis_eigenvalues(&h, IMAG_AXIS_TOL)?
            .iter()
            .map(|z| z.im.abs())
            .collect();
        if ws.is_empty() {
            return Ok(NormResult {
                norm: 0.5 * (lower + level),
                lower,
                upper: level,
                peak_frequency: peak,
                iterations: it,
            });
        }
        ws.push(0.0);
        ws.sort_by(f64::total_cmp);
        ws.dedup();
        let mut improved = false;
        let mut tests: Vec<f64> = ws.windows(2).map(|p| 0.5 * (p[0] + p[1])).collect();
        tests.extend_from_slice(&ws);
        for w in tests {
            let g = gain(w)?;
            if g > lower * (1.0 + NORM_REL_TOL) {
                improved = true;
            }
            if g > lower {
                lower = g;
                peak = w;
            }
        }
        if !improved {
            // Only spurious or numerically coalesced crossings remain: the peak is resolved to
            // the working accuracy (the level-set test is at (1 + 2 tol) of an attained gain).
            return Ok(NormResult {
                norm: 0.5 * (lower + level),
                lower,
                upper: level,
                peak_frequency: peak,
                iterations: it,
            });
        }
    }
    Err(HinfError::NoConvergence {
        what: "H-infinity norm level-set iteration",
        iterations: NORM_MAX_ITERATIONS,
        residual: f64::NAN,
    })
}

/// log |det| and sign from an LU factorization; None when singular.
fn lu_inverse_and_logdet(z: &DMatrix<f64>) -> Option<(DMatrix<f64>, f64)> {
    let lu = z.clone().lu();
    let u = lu.u();
    let mut logdet = 0.0;
    for i in 0..u.nrows() {
        let d = u[(i, i)].abs();
        if d == 0.0 || !d.is_finite() {
            return None;
        }
        logdet += d.ln();
    }
    let inv = lu.try_inverse()?;
    if inv.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some((inv, logdet))
}

/// Matrix sign function by the Newton iteration `Z <- (c Z + (c Z)^-1) / 2` with determinant
/// scaling `c = |det Z|^(-1/n)` (switched off once the iteration is in its quadratic phase).
/// Returns `(sign, iterations)`. Fails when Z becomes singular (an eigenvalue on the imaginary
/// axis) or the iteration does not converge.
pub fn matrix_sign(h: &DMatrix<f64>) -> Result<(DMatrix<f64>, usize), HinfError> {
    let n = h.nrows();
    let mut z = h.clone();
    let mut scaling = true;
    let mut prev_change = f64::INFINITY;
    for it in 1..=SIGN_MAX_ITERATIONS {
        let (inv, logdet) = lu_inverse_and_logdet(&z).ok_or(HinfError::NoConvergence {
            what: "matrix sign function (singular iterate: eigenvalue on the imaginary axis)",
            iterations: it,
            residual: prev_change,
        })?;
        let c = if scaling {
            (-logdet / n as f64).exp()
        } else {
            1.0
        };
        let znew = (&z * c + inv * (1.0 / c)) * 0.5;
        let change = norm1(&(&znew - &z)) / norm1(&znew);
        z = znew;
        if !change.is_finite() {
            break;
        }
        if change < 1e-2 {
            scaling = false;
        }
        if change <= 1e-14 {
            return Ok((z, it));
        }
        if change < 1e-9 {
            // quadratic phase: one more step reaches the rounding level
            let (inv, _) = lu_inverse_and_logdet(&z).ok_or(HinfError::NoConvergence {
                what: "matrix sign function (singular iterate)",
                iterations: it + 1,
                residual: change,
            })?;
            z = (&z + inv) * 0.5;
            return Ok((z, it + 1));
        }
        prev_change = change;
    }
    Err(HinfError::NoConvergence {
        what: "matrix sign function",
        iterations: SIGN_MAX_ITERATIONS,
        residual: prev_change,
    })
}

/// Solution of `A^T X + X A + Q = 0` for Hurwitz A, by the scaled sign-function iteration
/// `A_k+1 = (c A_k + (c A_k)^-1)/2`, `Q_k+1 = (c Q_k + A_k^-T Q_k A_k^-1 / c)/2`, `X = Q_inf / 2`.
pub fn solve_lyapunov(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, usize), HinfError> {
    let n = a.nrows();
    let mut ak = a.clone();
    let mut qk = q.clone();
    let mut scaling = true;
    for it in 1..=SIGN_MAX_ITERATIONS {
        let (inv, logdet) = lu_inverse_and_logdet(&ak).ok_or(HinfError::NoConvergence {
            what: "Lyapunov sign iteration (singular iterate: A not Hurwitz)",
            iterations: it,
            residual: f64::NAN,
        })?;
        let c = if scaling {
            (-logdet / n as f64).exp()
        } else {
            1.0
        };
        let anew = (&ak * c + &inv * (1.0 / c)) * 0.5;
        let qnew = (&qk * c + inv.transpose() * &qk * &inv * (1.0 / c)) * 0.5;
        let change = norm1(&(&anew - &ak)) / norm1(&anew);
        ak = anew;
        qk = symmetrize(&qnew);
        if !change.is_finite() {
            break;
        }
        if change < 1e-2 {
            scaling = false;
        }
        if change < 1e-9 {
            // quadratic phase: one more unscaled step reaches the rounding level
            if let Some((inv, _)) = lu_inverse_and_logdet(&ak) {
                qk = symmetrize(&((&qk + inv.transpose() * &qk * &inv) * 0.5));
                ak = (&ak + inv) * 0.5;
            }
            // A_k -> -I exactly when A is Hurwitz (sign(A) = -I)
            let dist = norm1(&(&ak + DMatrix::identity(n, n)));
            if dist > 1e-6 {
                return Err(HinfError::NotHurwitz {
                    what: "A of the Lyapunov equation (its sign is not -I)",
                    max_real_part: f64::NAN,
                    spectral_radius: f64::NAN,
                });
            }
            return Ok((qk * 0.5, it + 1));
        }
    }
    Err(HinfError::NoConvergence {
        what: "Lyapunov sign iteration",
        iterations: SIGN_MAX_ITERATIONS,
        residual: f64::NAN,
    })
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
    let f = fro(&riccati_lhs(a, r, q, x));
    let qn = fro(q);
    let xn = fro(x);
    let scale = qn + 2.0 * fro(a) * xn + fro(r) * xn * xn;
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
) -> Result<RiccatiSolution, HinfError> {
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
    let xt = qr.r().solve_upper_triangular(&rhs).ok_or(HinfError::NoConvergence {
        what: "Riccati: stable invariant subspace is not a graph [I; X] (no stabilizing solution)",
        iterations: sign_iterations,
        residual: f64::NAN,
    })?;
    let mut xt = symmetrize(&xt);
    if xt.iter().any(|v| !v.is_finite()) {
        return Err(HinfError::NoConvergence {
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
        return Err(HinfError::NoConvergence {
            what: "Riccati: solution is not stabilizing (A + R X not Hurwitz)",
            iterations: sign_iterations,
            residual,
        });
    }
    if residual_normalized.is_nan() || residual_normalized > RICCATI_MAX_RESIDUAL {
        return Err(HinfError::NoConvergence {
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

/// `v^T M v` helper used by tests and designs.
pub fn quad(m: &DMatrix<f64>, v: &DVector<f64>) -> f64 {
    v.dot(&(m * v))
}
