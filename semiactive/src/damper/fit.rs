//! Driving a damper model with a measured record, and fitting the modified LuGre model to one.
//!
//! - [`DamperRecord`]: piston displacement, velocity, voltage and force samples in SI units
//!   ([`DamperRecord::parse_nees_csv`] reads the NEES prototype-damper record of
//!   `data/nees-mr-damper/`).
//! - [`simulate`]: the force of any [`Damper`] driven by a record through [`DrivenDamper`],
//!   with the timing of the `MRDamper` FMU.
//! - [`fit_lugre`]: least-squares LuGre parameters for a record. The model is linear in
//!   (s0a, s0b, s1, s2a, s2b) once z(t) is known, and z(t) depends on a0 = s0a/Fc alone
//!   (eq. 6), so the fit is separable: an outer one-dimensional search over ln a0 (a log-spaced
//!   grid, then golden-section refinement) with the linear parameters, and optionally a constant
//!   force offset, solved exactly by linear least squares for each a0. Fc = s0a / a0.

use super::{Damper, DrivenConfig, DrivenDamper, LuGreParams};
use nalgebra::{DMatrix, DVector};

/// A measured (or generated) damper record, SI units, uniformly or non-uniformly sampled.
#[derive(Clone, Debug, Default)]
pub struct DamperRecord {
    /// Time [s].
    pub t: Vec<f64>,
    /// Piston displacement [m].
    pub x: Vec<f64>,
    /// Piston velocity [m/s].
    pub xd: Vec<f64>,
    /// Voltage command [V].
    pub v: Vec<f64>,
    /// Measured force [N].
    pub f: Vec<f64>,
}

impl DamperRecord {
    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The NEES record `ranran_50_converted.csv`: a header row, then columns t [s], A, D [cm],
    /// Y [V], fs, V [cm/s], F [N] with a trailing comma. Converted to SI (cm -> m).
    pub fn parse_nees_csv(text: &str) -> Result<DamperRecord, String> {
        let mut r = DamperRecord::default();
        for (i, line) in text.lines().enumerate().skip(1) {
            let c: Vec<&str> = line.split(',').map(str::trim).collect();
            if c.iter().all(|s| s.is_empty()) {
                continue;
            }
            let num = |j: usize| -> Result<f64, String> {
                let s = c
                    .get(j)
                    .ok_or_else(|| format!("line {}: no column {j}", i + 1))?;
                s.parse()
                    .map_err(|e| format!("line {}: column {j} {s:?}: {e}", i + 1))
            };
            r.t.push(num(0)?);
            r.x.push(num(2)? / 100.0);
            r.v.push(num(3)?);
            r.xd.push(num(5)? / 100.0);
            r.f.push(num(6)?);
        }
        if r.len() < 2 {
            return Err("the record has fewer than two samples".into());
        }
        Ok(r)
    }

    /// Samples [a, b) as a new record.
    pub fn slice(&self, a: usize, b: usize) -> DamperRecord {
        DamperRecord {
            t: self.t[a..b].to_vec(),
            x: self.x[a..b].to_vec(),
            xd: self.xd[a..b].to_vec(),
            v: self.v[a..b].to_vec(),
            f: self.f[a..b].to_vec(),
        }
    }

    /// The voltage passed through the first-order lag u' = eta (v - u), u(t_0) = v(t_0), with v
    /// held between samples (exact for the held input).
    pub fn lagged_voltage(&self, eta: f64) -> Vec<f64> {
        let mut u = self.v[0];
        let mut out = Vec::with_capacity(self.len());
        for i in 0..self.len() {
            if i > 0 {
                let h = self.t[i] - self.t[i - 1];
                u += (self.v[i - 1] - u) * -(-eta * h).exp_m1();
            }
            out.push(u);
        }
        out
    }

    fn dt(&self, i: usize) -> f64 {
        let n = self.len();
        if i + 1 < n {
            self.t[i + 1] - self.t[i]
        } else {
            self.t[n - 1] - self.t[n - 2]
        }
    }
}

/// The force of `damper` driven by `rec` (voltage clipped to [0, v_max]), with the FMU's timing
/// (see the module doc and [`DrivenDamper`]). Returns one force per sample, or the integrator's
/// error.
pub fn simulate(
    damper: &Damper,
    rec: &DamperRecord,
    v_max: f64,
    rel_tol: f64,
    abs_tol: f64,
) -> Result<Vec<f64>, String> {
    let config = DrivenConfig {
        damper: *damper,
        v_max,
        rel_tol,
        abs_tol,
    };
    let mut driven = DrivenDamper::new(config, rec.x[0], rec.v[0]);
    let mut out = Vec::with_capacity(rec.len());
    for i in 0..rec.len() {
        let (x, xd, v) = (rec.x[i], rec.xd[i], rec.v[i]);
        out.push(driven.force(x, xd, v));
        driven
            .step(x, xd, v, rec.dt(i))
            .map_err(|e| format!("at t = {}: {e}", rec.t[i]))?;
    }
    Ok(out)
}

/// Result of [`fit_lugre`].
#[derive(Clone, Copy, Debug)]
pub struct LuGreFit {
    pub params: LuGreParams,
    /// Constant force offset added to the model force [N] (0 when not fitted).
    pub offset: f64,
    /// RMS of the residual F - f_model over the fitted record [N].
    pub rms_residual: f64,
}

/// Search range of a0 = s0a / Fc [1/m] (pre-sliding displacements Fc/s0a of 10 um to 10 cm).
pub const A0_RANGE: (f64, f64) = (10.0, 1e5);

/// Least-squares LuGre parameters (and, with `with_offset`, a constant force offset) for the
/// voltage `v` (one per sample; e.g. `rec.v` or [`DamperRecord::lagged_voltage`]). z(t_0) = 0,
/// x' held between samples (z is integrated exactly for the held velocity). `Err` when the best
/// fit has a parameter <= 0 (the model then does not describe the record).
pub fn fit_lugre(rec: &DamperRecord, v: &[f64], with_offset: bool) -> Result<LuGreFit, String> {
    assert_eq!(v.len(), rec.len());
    let eval = |ln_a0: f64| linear_part(rec, v, ln_a0.exp(), with_offset);
    // Coarse grid in ln a0, then golden-section search around the best grid point.
    let (lo, hi) = (A0_RANGE.0.ln(), A0_RANGE.1.ln());
    let n_grid = 41;
    let grid: Vec<(f64, f64)> = (0..n_grid)
        .map(|i| {
            let la = lo + (hi - lo) * i as f64 / (n_grid - 1) as f64;
            (la, eval(la).1)
        })
        .collect();
    let best = (0..n_grid)
        .min_by(|&a, &b| grid[a].1.total_cmp(&grid[b].1))
        .expect("non-empty grid");
    let (mut a, mut b) = (
        grid[best.saturating_sub(1)].0,
        grid[(best + 1).min(n_grid - 1)].0,
    );
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (eval(c).1, eval(d).1);
    while b - a > 1e-6 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = eval(c).1;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = eval(d).1;
        }
    }
    let a0 = (0.5 * (a + b)).exp();
    let (theta, rms) = eval(a0.ln());
    let params = LuGreParams {
        sigma0a: theta[0],
        sigma0b: theta[1],
        sigma1: theta[2],
        sigma2a: theta[3],
        sigma2b: theta[4],
        fc: theta[0] / a0,
    };
    params
        .validate()
        .map_err(|e| format!("the least-squares LuGre fit is not a valid model: {e}"))?;
    Ok(LuGreFit {
        params,
        offset: if with_offset { theta[5] } else { 0.0 },
        rms_residual: rms,
    })
}

/// For a fixed a0: the least-squares [s0a, s0b, s1, s2a, s2b, (offset)] and the residual RMS.
fn linear_part(rec: &DamperRecord, v: &[f64], a0: f64, with_offset: bool) -> (Vec<f64>, f64) {
    let p = if with_offset { 6 } else { 5 };
    // Normal equations, accumulated in plain arrays (fast in debug builds too).
    let mut m = [[0.0; 6]; 6];
    let mut mb = [0.0; 6];
    let mut btb = 0.0;
    let mut z = 0.0;
    for (i, ((&xd, &vi), &f)) in rec.xd.iter().zip(v).zip(&rec.f).enumerate() {
        let zd = xd - a0 * xd.abs() * z;
        let row = [z, z * vi, zd, xd, xd * vi, 1.0];
        for r in 0..p {
            mb[r] += row[r] * f;
            for c in r..p {
                m[r][c] += row[r] * row[c];
            }
        }
        btb += f * f;
        // Exact z over the step with x' held: z -> sgn(x')/a0 at rate a0 |x'|.
        let rate = a0 * xd.abs();
        if rate > 0.0 {
            let z_eq = xd.signum() / a0;
            z = z_eq + (z - z_eq) * (-rate * rec.dt(i)).exp();
        }
    }
    let ata = DMatrix::from_fn(p, p, |r, c| if r <= c { m[r][c] } else { m[c][r] });
    let atb = DVector::from_fn(p, |r, _| mb[r]);
    // Column scaling for conditioning.
    let d: Vec<f64> = (0..p)
        .map(|i| ata[(i, i)].sqrt().max(1e-300).recip())
        .collect();
    let scaled = DMatrix::from_fn(p, p, |r, c| ata[(r, c)] * d[r] * d[c]);
    let rhs = DVector::from_fn(p, |r, _| atb[r] * d[r]);
    let y = scaled
        .clone()
        .cholesky()
        .map(|ch| ch.solve(&rhs))
        .unwrap_or_else(|| scaled.lu().solve(&rhs).unwrap_or_else(|| DVector::zeros(p)));
    let theta: Vec<f64> = (0..p).map(|i| y[i] * d[i]).collect();
    // ||b - A th||^2 = b.b - 2 th.A^T b + th.A^T A th
    let th = DVector::from_column_slice(&theta);
    let sse = btb - 2.0 * th.dot(&atb) + (th.transpose() * &ata * &th)[(0, 0)];
    (theta, (sse.max(0.0) / rec.len() as f64).sqrt())
}

/// Error measures of a modelled force against a measured one over samples [a, b).
#[derive(Clone, Copy, Debug)]
pub struct ForceError {
    /// RMS(f_model - F) / RMS(F).
    pub nrmse: f64,
    /// RMS(f_model - F) [N].
    pub rms: f64,
    /// max |f_model - F| [N].
    pub peak: f64,
    /// max |F| [N].
    pub peak_measured: f64,
}

pub fn force_error(model: &[f64], measured: &[f64], a: usize, b: usize) -> ForceError {
    let (mut se, mut sf, mut peak, mut pm) = (0.0, 0.0, 0.0f64, 0.0f64);
    for i in a..b {
        let e = model[i] - measured[i];
        se += e * e;
        sf += measured[i] * measured[i];
        peak = peak.max(e.abs());
        pm = pm.max(measured[i].abs());
    }
    let n = (b - a).max(1) as f64;
    ForceError {
        nrmse: (se / sf).sqrt(),
        rms: (se / n).sqrt(),
        peak,
        peak_measured: pm,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic record from known LuGre parameters is fitted back to them.
    #[test]
    fn fit_recovers_known_lugre_parameters() {
        let truth = LuGreParams {
            sigma0a: 1.2e6,
            sigma0b: 2.0e6,
            sigma1: 900.0,
            sigma2a: 2500.0,
            sigma2b: 1500.0,
            fc: 300.0,
        };
        let n = 6000;
        let dt = 1.0 / 3000.0;
        let mut rec = DamperRecord::default();
        for i in 0..n {
            let t = i as f64 * dt;
            rec.t.push(t);
            let w = 2.0 * std::f64::consts::PI;
            rec.x
                .push(0.01 * (3.0 * w * t).sin() + 0.004 * (7.7 * w * t).sin());
            rec.xd
                .push(0.03 * w * (3.0 * w * t).cos() + 0.004 * 7.7 * w * (7.7 * w * t).cos());
            rec.v.push(1.0 + 0.9 * (0.7 * w * t).sin());
        }
        // Forces with the same exact-z discretization as the fit, plus an offset.
        let mut z = 0.0;
        let a0 = truth.a0();
        for i in 0..n {
            rec.f.push(truth.force(z, rec.xd[i], rec.v[i]) - 50.0);
            let rate = a0 * rec.xd[i].abs();
            if rate > 0.0 {
                let ze = rec.xd[i].signum() / a0;
                z = ze + (z - ze) * (-rate * dt).exp();
            }
        }
        let v = rec.v.clone();
        let fit = fit_lugre(&rec, &v, true).unwrap();
        let p = fit.params;
        for (got, want) in [
            (p.sigma0a, truth.sigma0a),
            (p.sigma0b, truth.sigma0b),
            (p.sigma1, truth.sigma1),
            (p.sigma2a, truth.sigma2a),
            (p.sigma2b, truth.sigma2b),
            (p.fc, truth.fc),
        ] {
            assert!((got / want - 1.0).abs() < 1e-4, "{got} vs {want}");
        }
        assert!((fit.offset + 50.0).abs() < 1e-3, "{}", fit.offset);
        // The residual comes from the normal equations (b.b - 2 th.A^T b + th.A^T A th), so it is
        // only accurate to about sqrt(eps) RMS(F).
        assert!(fit.rms_residual < 1e-2, "{}", fit.rms_residual);
    }
}
