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

use super::lugre::z_after_held_step;
use super::{Damper, DrivenConfig, DrivenDamper, LuGreParams};
use crate::math;
use nalgebra::{DMatrix, DVector};

/// A measured (or generated) damper record, SI units, uniformly or non-uniformly sampled.
#[derive(Clone, Debug, Default)]
pub struct DamperRecord {
    /// Time \[s\].
    pub t: Vec<f64>,
    /// Piston displacement \[m\].
    pub x: Vec<f64>,
    /// Piston velocity [m/s].
    pub xd: Vec<f64>,
    /// Voltage command \[V\].
    pub v: Vec<f64>,
    /// Measured force \[N\].
    pub f: Vec<f64>,
}

/// Fewest samples [`DamperRecord::check`] accepts.
pub const MIN_SAMPLES: usize = 100;
/// Upper end of the voltage range of an MR damper driver \[V\].
pub const V_RANGE_MAX: f64 = 10.0;
/// How far outside [0, V_RANGE_MAX] a voltage sample may lie \[V\] (the NEES record's driver
/// overshoots to -0.43 V and 2.69 V when it switches between 0 and 2.25 V).
pub const V_TOLERANCE: f64 = 0.5;

/// Unit of a length (displacement) or of a velocity column: metres or centimetres (per second).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LengthUnit {
    M,
    Cm,
}

impl LengthUnit {
    pub fn to_si(self) -> f64 {
        match self {
            LengthUnit::M => 1.0,
            LengthUnit::Cm => 0.01,
        }
    }

    /// `m` or `cm` (`per_second`: `m/s` or `cm/s`).
    pub fn parse(s: &str, per_second: bool) -> Result<LengthUnit, String> {
        let (m, cm) = if per_second {
            ("m/s", "cm/s")
        } else {
            ("m", "cm")
        };
        match s {
            _ if s == m => Ok(LengthUnit::M),
            _ if s == cm => Ok(LengthUnit::Cm),
            _ => Err(format!("unit \"{s}\": use {m} or {cm}")),
        }
    }
}

/// Which CSV columns hold time \[s\], displacement, velocity, voltage \[V\] and force \[N\], and the
/// units of displacement and velocity.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvLayout {
    pub t: String,
    pub x: String,
    pub xd: String,
    pub v: String,
    pub f: String,
    pub x_unit: LengthUnit,
    pub xd_unit: LengthUnit,
}

impl CsvLayout {
    /// The NEES record's columns: t, D \[cm\], V [cm/s], Y \[V\], F \[N\].
    pub fn nees() -> CsvLayout {
        CsvLayout {
            t: "t".into(),
            x: "D".into(),
            xd: "V".into(),
            v: "Y".into(),
            f: "F".into(),
            x_unit: LengthUnit::Cm,
            xd_unit: LengthUnit::Cm,
        }
    }

    /// (column name, what it holds) in the order t, x, xd, v, f.
    fn columns(&self) -> [(&str, &str); 5] {
        [
            (self.t.as_str(), "time [s]"),
            (self.x.as_str(), "piston displacement"),
            (self.xd.as_str(), "piston velocity"),
            (self.v.as_str(), "voltage [V]"),
            (self.f.as_str(), "force [N]"),
        ]
    }
}

impl DamperRecord {
    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The NEES record `ranran_50_converted.csv`: a header row, then columns t \[s\], A, D \[cm\],
    /// Y \[V\], fs, V [cm/s], F \[N\] with a trailing comma. Converted to SI (cm -> m).
    pub fn parse_nees_csv(text: &str) -> Result<DamperRecord, String> {
        DamperRecord::read_csv(text, &CsvLayout::nees())
    }

    /// A CSV record with a header row naming the columns (quotes around names are dropped,
    /// empty lines skipped), the columns of `layout` read and converted to SI. Every cell read
    /// must be a finite number (an error names its line and column), time must increase, and
    /// the record must pass [`DamperRecord::check`].
    pub fn read_csv(text: &str, layout: &CsvLayout) -> Result<DamperRecord, String> {
        let mut lines = text.lines().enumerate();
        let header: Vec<String> = loop {
            match lines.next() {
                None => return Err("the record is empty (no header row)".into()),
                Some((_, l)) if l.trim().is_empty() => continue,
                Some((_, l)) => {
                    break l
                        .split(',')
                        .map(|c| c.trim().trim_matches('"').trim().to_string())
                        .collect()
                }
            }
        };
        let wanted = layout.columns();
        let mut index = [0usize; 5];
        for (k, (name, what)) in wanted.iter().enumerate() {
            index[k] = header.iter().position(|h| h == name).ok_or_else(|| {
                let have: Vec<&str> = header
                    .iter()
                    .filter(|h| !h.is_empty())
                    .map(String::as_str)
                    .collect();
                format!(
                    "the record has no column \"{name}\" (the {what}); its header names {}",
                    have.join(", ")
                )
            })?;
        }
        let mut r = DamperRecord::default();
        let mut line_of = Vec::new();
        for (i, line) in lines {
            if line.trim().is_empty() {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let mut row = [0.0; 5];
            for (k, (name, _)) in wanted.iter().enumerate() {
                let cell = cells.get(index[k]).copied().unwrap_or("");
                row[k] = cell
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        format!(
                            "line {}, column \"{name}\": {cell:?} is not a finite number",
                            i + 1
                        )
                    })?;
            }
            r.t.push(row[0]);
            r.x.push(row[1] * layout.x_unit.to_si());
            r.xd.push(row[2] * layout.xd_unit.to_si());
            r.v.push(row[3]);
            r.f.push(row[4]);
            line_of.push(i + 1);
        }
        if r.len() < 2 {
            return Err("the record has fewer than two samples".into());
        }
        if let Some(k) = (1..r.len()).find(|&k| r.t[k] <= r.t[k - 1]) {
            return Err(format!(
                "time column \"{}\" does not increase at line {} (t = {} after {} at line {})",
                layout.t,
                line_of[k],
                r.t[k],
                r.t[k - 1],
                line_of[k - 1]
            ));
        }
        Ok(r)
    }

    /// Whether the record can characterize a damper: at least [`MIN_SAMPLES`] samples, time
    /// increasing, the voltage within [0, [`V_RANGE_MAX`]] V (up to [`V_TOLERANCE`] outside it is
    /// accepted: a driver's switching transients, clipped by the model as by the FMU), and the
    /// force and the velocity not constant. `names` are the columns, for the messages.
    pub fn check(&self, names: &CsvLayout) -> Result<(), String> {
        let n = self.len();
        if n < MIN_SAMPLES {
            return Err(format!(
                "the record has {n} samples; at least {MIN_SAMPLES} are needed"
            ));
        }
        if let Some(k) = (1..n).find(|&k| self.t[k] <= self.t[k - 1] || !self.t[k].is_finite()) {
            return Err(format!(
                "time column \"{}\" does not increase at sample {k} (t = {} after {})",
                names.t,
                self.t[k],
                self.t[k - 1]
            ));
        }
        let (lo, hi) = (-V_TOLERANCE, V_RANGE_MAX + V_TOLERANCE);
        if let Some(k) = (0..n).find(|&k| !(lo..=hi).contains(&self.v[k])) {
            return Err(format!(
                "voltage column \"{}\": {} V at t = {} s is outside [0, {V_RANGE_MAX}] V (by more \
                 than the {V_TOLERANCE} V accepted for switching transients); is it the right column, \
                 in volts?",
                names.v, self.v[k], self.t[k]
            ));
        }
        let constant = |v: &[f64]| {
            let (mn, mx) = v
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            mx - mn <= 1e-9 * mx.abs().max(mn.abs()).max(f64::MIN_POSITIVE)
        };
        if constant(&self.f) {
            return Err(format!(
                "force column \"{}\" is constant ({} N): there is no damper force to fit",
                names.f, self.f[0]
            ));
        }
        if constant(&self.xd) {
            return Err(format!(
                "velocity column \"{}\" is constant ({} m/s): the piston does not move",
                names.xd, self.xd[0]
            ));
        }
        Ok(())
    }

    /// Every `k`-th sample from the first, for a quicker first search.
    pub fn every(&self, k: usize) -> DamperRecord {
        let keep = |v: &[f64]| v.iter().step_by(k.max(1)).copied().collect::<Vec<f64>>();
        DamperRecord {
            t: keep(&self.t),
            x: keep(&self.x),
            xd: keep(&self.xd),
            v: keep(&self.v),
            f: keep(&self.f),
        }
    }

    /// The voltage clipped to [0, `v_max`], as the damper models see it.
    pub fn clipped_voltage(&self, v_max: f64) -> Vec<f64> {
        self.v.iter().map(|v| v.clamp(0.0, v_max)).collect()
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
                u += (self.v[i - 1] - u) * -math::exp_m1(-eta * h);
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
    /// Constant force offset added to the model force \[N\] (0 when not fitted).
    pub offset: f64,
    /// RMS of the residual F - f_model over the fitted record \[N\].
    pub rms_residual: f64,
}

/// Search range of a0 = s0a / Fc [1/m] (pre-sliding displacements Fc/s0a of 10 um to 10 cm).
pub const A0_RANGE: (f64, f64) = (10.0, 1e5);

/// Least-squares LuGre parameters (and, with `with_offset`, a constant force offset) for the
/// voltage `v` (one per sample; e.g. `rec.v` or [`DamperRecord::lagged_voltage`]). z(t_0) = 0,
/// x' held between samples (z is integrated exactly for the held velocity). `Err` when the best
/// fit has a parameter <= 0 (the model then does not describe the record).
pub fn fit_lugre(rec: &DamperRecord, v: &[f64], with_offset: bool) -> Result<LuGreFit, String> {
    let fit = fit_lugre_unchecked(rec, v, with_offset);
    fit.params
        .validate()
        .map_err(|e| format!("the least-squares LuGre fit is not a valid model: {e}"))?;
    Ok(fit)
}

/// [`fit_lugre`] without the check that every parameter is > 0 (the caller says what it does
/// with an invalid set).
pub fn fit_lugre_unchecked(rec: &DamperRecord, v: &[f64], with_offset: bool) -> LuGreFit {
    fit_lugre_parts_unchecked(&[(rec, v)], with_offset)
}

/// [`fit_lugre_unchecked`] over several records at once, each with its voltage: one parameter
/// set, least squares over all their samples (z starts from 0 in each record).
pub fn fit_lugre_parts_unchecked(parts: &[(&DamperRecord, &[f64])], with_offset: bool) -> LuGreFit {
    for (rec, v) in parts {
        assert_eq!(v.len(), rec.len());
    }
    let eval = |ln_a0: f64| linear_part(parts, math::exp(ln_a0), with_offset);
    let a0 = best_a0(|ln_a0| eval(ln_a0).1);
    let (theta, rms) = eval(math::ln(a0));
    let params = lugre_params(&theta, a0);
    LuGreFit {
        params,
        offset: if with_offset { theta[5] } else { 0.0 },
        rms_residual: rms,
    }
}

/// The LuGre parameters of a fit's linear part theta = [s0a, s0b, s1, s2a, s2b, ..] at a0 =
/// s0a / Fc (what [`best_a0`] searches).
pub fn lugre_params(theta: &[f64], a0: f64) -> LuGreParams {
    LuGreParams {
        sigma0a: theta[0],
        sigma0b: theta[1],
        sigma1: theta[2],
        sigma2a: theta[3],
        sigma2b: theta[4],
        fc: theta[0] / a0,
    }
}

/// The a0 = s0a / Fc in [`A0_RANGE`] that minimizes `cost(ln a0)` (the residual of the LuGre fit
/// that is linear in the other parameters for a fixed a0): a 41-point grid in ln a0, then a
/// golden-section search between the best grid point's neighbours, to 1e-6 in ln a0. What
/// [`fit_lugre`] and the LuGre equivalent of a Bouc-Wen damper ([`crate::derived`]) both search.
pub fn best_a0(cost: impl Fn(f64) -> f64) -> f64 {
    let (lo, hi) = (math::ln(A0_RANGE.0), math::ln(A0_RANGE.1));
    let n_grid = 41;
    let grid: Vec<(f64, f64)> = (0..n_grid)
        .map(|i| {
            let la = lo + (hi - lo) * i as f64 / (n_grid - 1) as f64;
            (la, cost(la))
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
    let (mut fc, mut fd) = (cost(c), cost(d));
    while b - a > 1e-6 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = cost(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = cost(d);
        }
    }
    math::exp(0.5 * (a + b))
}

/// For a fixed a0: the least-squares [s0a, s0b, s1, s2a, s2b, (offset)] over the records of
/// `parts` and the residual RMS.
fn linear_part(parts: &[(&DamperRecord, &[f64])], a0: f64, with_offset: bool) -> (Vec<f64>, f64) {
    let p = if with_offset { 6 } else { 5 };
    // Normal equations, accumulated in plain arrays (fast in debug builds too).
    let mut m = [[0.0; 6]; 6];
    let mut mb = [0.0; 6];
    let mut btb = 0.0;
    let mut samples = 0;
    for (rec, v) in parts {
        accumulate(rec, v, a0, p, (&mut m, &mut mb, &mut btb));
        samples += rec.len();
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
    (theta, (sse.max(0.0) / samples as f64).sqrt())
}

/// Add one record's rows [z, z v, z', x', x' v, (1)] and forces to the normal equations
/// (`m` upper triangle, `mb` = A^T b, `btb` = b.b); z from 0, exact for the held velocity.
fn accumulate(
    rec: &DamperRecord,
    v: &[f64],
    a0: f64,
    p: usize,
    (m, mb, btb): (&mut [[f64; 6]; 6], &mut [f64; 6], &mut f64),
) {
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
        *btb += f * f;
        z = z_after_held_step(z, xd, a0, rec.dt(i));
    }
}

/// Error measures of a modelled force against a measured one over samples [a, b).
#[derive(Clone, Copy, Debug)]
pub struct ForceError {
    /// RMS(f_model - F) / RMS(F).
    pub nrmse: f64,
    /// RMS(f_model - F) \[N\].
    pub rms: f64,
    /// max |f_model - F| \[N\].
    pub peak: f64,
    /// max |F| \[N\].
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
        for field in &LuGreParams::FIELDS {
            let (got, want) = ((field.get)(&p), (field.get)(&truth));
            assert!(
                (got / want - 1.0).abs() < 1e-4,
                "{}: {got} vs {want}",
                field.name
            );
        }
        assert!((fit.offset + 50.0).abs() < 1e-3, "{}", fit.offset);
        // The residual comes from the normal equations (b.b - 2 th.A^T b + th.A^T A th), so it is
        // only accurate to about sqrt(eps) RMS(F).
        assert!(fit.rms_residual < 1e-2, "{}", fit.rms_residual);
    }
}
