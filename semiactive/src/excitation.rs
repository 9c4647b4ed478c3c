//! Ground motions built into the project.

use crate::math;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Parameters of the built-in band-limited random excitation (the paper's shaker test: random
/// acceleration with frequency range 0-20 Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandLimitedRandom {
    pub seed: u64,
    /// Highest frequency \[Hz\]; components are spread evenly over (0, f_max].
    pub f_max: f64,
    /// RMS of the acceleration over the record [m/s2].
    pub rms: f64,
    pub duration: f64,
    pub dt: f64,
}

impl Default for BandLimitedRandom {
    /// 60 s at 1 kHz, 0-20 Hz, 0.5 m/s2 RMS (peak about 1.8 m/s2), seed 1.
    fn default() -> Self {
        BandLimitedRandom {
            seed: 1,
            f_max: 20.0,
            rms: 0.5,
            duration: 60.0,
            dt: 1e-3,
        }
    }
}

impl BandLimitedRandom {
    /// The default excitation (seed 1, 0-20 Hz, 0.5 m/s2 RMS, 1 kHz) over `duration` seconds.
    pub fn lasting(duration: f64) -> Self {
        BandLimitedRandom {
            duration,
            ..BandLimitedRandom::default()
        }
    }

    /// Samples at t = 0, dt, ..., duration: a sum of equal-amplitude cosines at frequencies
    /// k / duration up to f_max with phases uniform in [0, 2 pi) drawn from ChaCha8 with the
    /// seed (so the same seed gives the same record on every platform), scaled to the RMS.
    pub fn samples(&self) -> Vec<f64> {
        self.samples_with(sum_and_rotate)
    }

    /// [`samples`](Self::samples) as it was computed before [`sum_and_rotate`]: each sample's
    /// sum first, then every phasor rotated. The reference its test and its benchmark compare
    /// with.
    #[doc(hidden)]
    pub fn samples_summed_then_rotated(&self) -> Vec<f64> {
        self.samples_with(|z, rot| {
            let sum = z.iter().map(|c| c.0).sum::<f64>();
            for (zj, r) in z.iter_mut().zip(rot) {
                *zj = rotate(*zj, *r);
            }
            sum
        })
    }

    /// [`samples`](Self::samples) with `next(z, rot)` giving each sample's sum of the phasors'
    /// real parts (before the amplitude) and rotating each phasor `z[j]` by `rot[j]`.
    fn samples_with(
        &self,
        mut next: impl FnMut(&mut [(f64, f64)], &[(f64, f64)]) -> f64,
    ) -> Vec<f64> {
        let n = (self.duration / self.dt).round() as usize + 1;
        let df = 1.0 / self.duration;
        let count = (self.f_max / df).floor().max(1.0) as usize;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let comps: Vec<(f64, f64)> = (1..=count)
            .map(|k| {
                (
                    2.0 * std::f64::consts::PI * k as f64 * df,
                    rng.gen_range(0.0..2.0 * std::f64::consts::PI),
                )
            })
            .collect();
        // Each unit-amplitude cosine has mean square 1/2 over whole periods.
        let amp = self.rms * (2.0 / count as f64).sqrt();
        // Rotate each component's phasor by w dt per sample (one complex multiply instead of a
        // cosine), re-seeding the phasors exactly every 1000 samples so rounding cannot drift.
        let rot: Vec<(f64, f64)> = comps
            .iter()
            .map(|(w, _)| (math::cos(w * self.dt), math::sin(w * self.dt)))
            .collect();
        let mut z: Vec<(f64, f64)> = vec![(0.0, 0.0); count];
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            if i % 1000 == 0 {
                let t = i as f64 * self.dt;
                for (zj, (w, p)) in z.iter_mut().zip(&comps) {
                    *zj = (math::cos(w * t + p), math::sin(w * t + p));
                }
            }
            out.push(amp * next(&mut z, &rot));
        }
        out
    }
}

/// `c` rotated by the unit phasor `r` (a complex multiply).
fn rotate(c: (f64, f64), r: (f64, f64)) -> (f64, f64) {
    (c.0 * r.0 - c.1 * r.1, c.0 * r.1 + c.1 * r.0)
}

/// The sum of the phasors' real parts, added in component order from -0.0 as `Iterator::sum`
/// adds them, each phasor rotated as it is added. One pass over the phasors instead of a sum and
/// then a rotation: 1.6x faster (63 ms against 103 ms for the default 60 s at 1 ms,
/// benches/benches/excitation.rs), the same samples to the bit.
fn sum_and_rotate(z: &mut [(f64, f64)], rot: &[(f64, f64)]) -> f64 {
    let mut sum = -0.0;
    for (zj, r) in z.iter_mut().zip(rot) {
        sum += zj.0;
        *zj = rotate(*zj, *r);
    }
    sum
}

/// Standard gravity [m/s2], for records given in g.
pub const G: f64 = 9.80665;

/// A ground acceleration record sampled at a fixed step.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundMotion {
    pub name: String,
    /// Sample step \[s\].
    pub dt: f64,
    /// Acceleration [m/s2] at t = 0, dt, 2 dt, ...
    pub samples: Vec<f64>,
}

/// Unit of the acceleration column of a CSV record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AccelUnit {
    MetersPerSecond2,
    G,
    CentimetersPerSecond2,
}

impl AccelUnit {
    pub fn factor(self) -> f64 {
        match self {
            AccelUnit::MetersPerSecond2 => 1.0,
            AccelUnit::G => G,
            AccelUnit::CentimetersPerSecond2 => 0.01,
        }
    }
}

fn parse_number(token: &str, line: usize, what: &str) -> Result<f64, String> {
    let v: f64 = token.trim().parse().map_err(|_| {
        format!(
            "line {line}: cannot read {what} \"{}\" as a number",
            token.trim()
        )
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!(
            "line {line}: {what} \"{}\" is not finite",
            token.trim()
        ))
    }
}

impl GroundMotion {
    /// A PEER NGA `.AT2` file: three header lines, a line with `NPTS=..., DT=... SEC`, then the
    /// accelerations in g, several per line. Errors name the line.
    pub fn from_at2(name: &str, text: &str) -> Result<GroundMotion, String> {
        let lines: Vec<&str> = text.lines().collect();
        if lines.len() < 5 {
            return Err(format!(
                "{name}: an AT2 file has 4 header lines and data; this one has {} lines",
                lines.len()
            ));
        }
        if !lines[2].to_ascii_uppercase().contains("UNITS OF G") {
            return Err(format!(
                "{name}: line 3: expected \"ACCELERATION TIME SERIES IN UNITS OF G\", found \"{}\"",
                lines[2].trim()
            ));
        }
        let header = lines[3].to_ascii_uppercase();
        let field = |key: &str| -> Result<f64, String> {
            let at = header
                .find(key)
                .ok_or_else(|| format!("{name}: line 4: no {key} in \"{}\"", lines[3].trim()))?;
            let rest = header[at + key.len()..].trim_start_matches(['=', ' ']);
            let tok: String = rest
                .chars()
                .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | 'E' | '-' | '+'))
                .collect();
            parse_number(&tok, 4, key).map_err(|e| format!("{name}: {e}"))
        };
        let npts = field("NPTS")?;
        let dt = field("DT")?;
        if dt.is_nan() || dt <= 0.0 || npts < 1.0 || npts.fract() != 0.0 {
            return Err(format!(
                "{name}: line 4: NPTS = {npts} and DT = {dt} must be a positive count and step"
            ));
        }
        let mut samples = Vec::with_capacity(npts as usize);
        for (i, line) in lines.iter().enumerate().skip(4) {
            for tok in line.split_whitespace() {
                samples.push(
                    parse_number(tok, i + 1, "acceleration").map_err(|e| format!("{name}: {e}"))?
                        * G,
                );
            }
        }
        if samples.len() != npts as usize {
            return Err(format!(
                "{name}: the header announces NPTS = {npts} samples, the file holds {}",
                samples.len()
            ));
        }
        Ok(GroundMotion {
            name: name.to_string(),
            dt,
            samples,
        })
    }

    /// A two-column CSV (time \[s\], acceleration in `unit`), comma or whitespace separated, an
    /// optional header line, uniformly sampled from t = 0. Errors name the line.
    pub fn from_csv(name: &str, text: &str, unit: AccelUnit) -> Result<GroundMotion, String> {
        let mut t = Vec::new();
        let mut a = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let cols: Vec<&str> = line
                .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
                .filter(|s| !s.is_empty())
                .collect();
            if t.is_empty()
                && a.is_empty()
                && cols.first().is_some_and(|c| c.parse::<f64>().is_err())
            {
                continue; // header
            }
            if cols.len() != 2 {
                return Err(format!(
                    "{name}: line {}: expected 2 columns (time, acceleration), found {}",
                    i + 1,
                    cols.len()
                ));
            }
            t.push(parse_number(cols[0], i + 1, "time").map_err(|e| format!("{name}: {e}"))?);
            a.push(
                parse_number(cols[1], i + 1, "acceleration").map_err(|e| format!("{name}: {e}"))?
                    * unit.factor(),
            );
        }
        if t.len() < 2 {
            return Err(format!(
                "{name}: a record needs at least 2 samples, found {}",
                t.len()
            ));
        }
        let dt = t[1] - t[0];
        if dt.is_nan() || dt <= 0.0 {
            return Err(format!(
                "{name}: time must increase (t = {} then {})",
                t[0], t[1]
            ));
        }
        for k in 1..t.len() {
            let want = t[0] + k as f64 * dt;
            if (t[k] - want).abs() > 1e-6 * dt.max(want.abs() * 1e-3) {
                return Err(format!(
                    "{name}: sample {} at t = {} breaks the uniform step {dt} s",
                    k + 1,
                    t[k]
                ));
            }
        }
        if t[0].abs() > 1e-9 {
            return Err(format!(
                "{name}: the record must start at t = 0, it starts at {}",
                t[0]
            ));
        }
        Ok(GroundMotion {
            name: name.to_string(),
            dt,
            samples: a,
        })
    }

    pub fn duration(&self) -> f64 {
        self.dt * (self.samples.len() - 1) as f64
    }

    pub fn pga(&self) -> f64 {
        peak_abs(&self.samples)
    }

    /// The same record scaled so that its peak absolute acceleration is `pga` [m/s2].
    pub fn scaled_to_pga(mut self, pga: f64) -> GroundMotion {
        let s = pga / self.pga();
        self.samples.iter_mut().for_each(|a| *a *= s);
        self
    }

    /// The same record with its time axis multiplied by `s` (0.2: five times faster; the
    /// accelerations are unchanged): the samples stay, their step becomes s dt.
    pub fn time_scaled(mut self, s: f64) -> GroundMotion {
        self.dt *= s;
        self
    }

    /// Linear interpolation at time t (0 after the end).
    pub fn at(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return self.samples[0];
        }
        let x = t / self.dt;
        let i = x.floor() as usize;
        if i + 1 >= self.samples.len() {
            return if i + 1 == self.samples.len() {
                self.samples[i]
            } else {
                0.0
            };
        }
        let w = x - i as f64;
        self.samples[i] * (1.0 - w) + self.samples[i + 1] * w
    }

    /// Samples at t = 0, h, ..., duration (linear interpolation, SPEC section 4).
    pub fn resampled(&self, h: f64) -> Vec<f64> {
        let n = (self.duration() / h + 1e-9).floor() as usize + 1;
        (0..n).map(|k| self.at(k as f64 * h)).collect()
    }
}

/// A Kanai-Tajimi excitation: seeded Gaussian white noise through the Kanai-Tajimi soil filter
/// (natural frequency wg, damping zeta_g), ag = -(2 zeta_g wg xf' + wg^2 xf) with
/// xf'' + 2 zeta_g wg xf' + wg^2 xf = -w(t), under a trapezoidal envelope (2 s rise, 2 s decay),
/// scaled to the requested RMS over the strong part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KanaiTajimi {
    pub seed: u64,
    /// Ground natural frequency [rad/s] (15.6 rad/s: firm soil, Kanai and Tajimi).
    pub wg: f64,
    /// Ground damping ratio.
    pub zeta_g: f64,
    pub rms: f64,
    pub duration: f64,
    pub dt: f64,
}

impl Default for KanaiTajimi {
    fn default() -> Self {
        KanaiTajimi {
            seed: 1,
            wg: 15.6,
            zeta_g: 0.6,
            rms: 0.5,
            duration: 30.0,
            dt: 1e-3,
        }
    }
}

impl KanaiTajimi {
    /// Its RMS is set over the strong part between the 2 s ramps, so a duration of 4 s or less
    /// has none and would give no motion at all: refused (the GroundMotion FMU and the master's
    /// `--motion kanai-tajimi` both ask here).
    pub fn check_duration(duration: f64) -> Result<(), String> {
        if duration > 4.0 {
            Ok(())
        } else {
            Err(format!(
                "the Kanai-Tajimi excitation needs duration > 4 s (2 s ramps in and out), got {duration} s"
            ))
        }
    }

    pub fn samples(&self) -> Vec<f64> {
        let n = (self.duration / self.dt).round() as usize + 1;
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        // Box-Muller: two uniforms to one standard normal (rand_distr would add a crate for this line).
        let mut normal = || {
            let u1: f64 = rng.gen_range(f64::MIN_POSITIVE..1.0);
            let u2: f64 = rng.gen_range(0.0..1.0);
            (-2.0 * math::ln(u1)).sqrt() * math::cos(2.0 * std::f64::consts::PI * u2)
        };
        let (w2, c) = (self.wg * self.wg, 2.0 * self.zeta_g * self.wg);
        // The filter driven by a zero-order-held noise sample, integrated with 4 RK4 substeps.
        let (mut x, mut v) = (0.0, 0.0);
        let sub = 4;
        let h = self.dt / sub as f64;
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let t = k as f64 * self.dt;
            let env = (t / 2.0).min(1.0).min(((self.duration - t) / 2.0).max(0.0));
            out.push(env * -(c * v + w2 * x));
            let w = normal() / self.dt.sqrt();
            for _ in 0..sub {
                let f = |x: f64, v: f64| (v, -w - c * v - w2 * x);
                let (k1x, k1v) = f(x, v);
                let (k2x, k2v) = f(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
                let (k3x, k3v) = f(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
                let (k4x, k4v) = f(x + h * k3x, v + h * k3v);
                x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
                v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
        }
        let strong: Vec<f64> = out
            .iter()
            .enumerate()
            .filter(|(k, _)| {
                let t = *k as f64 * self.dt;
                t >= 2.0 && t <= self.duration - 2.0
            })
            .map(|(_, a)| *a)
            .collect();
        let rms = (strong.iter().map(|a| a * a).sum::<f64>() / strong.len().max(1) as f64).sqrt();
        let s = if rms > 0.0 { self.rms / rms } else { 0.0 };
        out.iter_mut().for_each(|a| *a *= s);
        out
    }
}

/// The largest magnitude of `x` (0 for none): a record's PGA, a response's peak.
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}
