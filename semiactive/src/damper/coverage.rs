//! What damper records span, and so what a model fitted to them has seen (`cosim fit`'s
//! coverage): the command voltage and the filtered voltage u the Bouc-Wen model sees, the
//! piston displacement, velocity and force.
//!
//! A static model fitted to a record interpolates, or extrapolates, wherever the record did not
//! go. Two measures say where that is for the voltage:
//! - the **levels**: the few voltages the command dwells at (found greedily: the 0.2 V wide window
//!   holding the most samples, then the next among the rest, [`MAX_LEVELS`] at most). A record
//!   whose voltage is within [`LEVEL_HALF_WIDTH`] of at most [`FEW_LEVELS`] levels for
//!   [`LEVELS_SHARE`] of its samples shows the model only those voltages held;
//! - the **held voltage per bin**: [`VOLTAGE_BINS`] equal bins over [0, vMax]; a sample counts as
//!   held in the bin of u when u is within [`LEVEL_HALF_WIDTH`] of the command (the filter has
//!   settled: u is not merely passing through while the voltage switches). A bin with less than
//!   [`SEEN_SHARE`] of the samples held in it is a voltage the record has not shown held.

use super::fit::DamperRecord;

/// Half-width of a voltage level, and the lag |v - u| below which u counts as held \[V\].
pub const LEVEL_HALF_WIDTH: f64 = 0.1;
/// At most this many levels are looked for.
pub const MAX_LEVELS: usize = 4;
/// A voltage with at most this many levels "takes only a few levels".
pub const FEW_LEVELS: usize = 3;
/// ... when they hold at least this share of the samples.
pub const LEVELS_SHARE: f64 = 0.98;
/// A level holds at least this share of the samples.
pub const MIN_LEVEL_SHARE: f64 = 0.01;
/// Bins of the voltage histogram over [0, vMax].
pub const VOLTAGE_BINS: usize = 10;
/// A voltage bin has been seen held when at least this share of the samples is held in it.
pub const SEEN_SHARE: f64 = 0.01;

/// A voltage the command dwells at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VoltageLevel {
    /// The median of the samples within [`LEVEL_HALF_WIDTH`] of it \[V\].
    pub volts: f64,
    /// Their share of all samples.
    pub share: f64,
}

/// One bin of the voltage histogram.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VoltageBin {
    /// [lo, hi) \[V\] (the last bin includes vMax).
    pub lo: f64,
    pub hi: f64,
    /// Share of the samples whose command (clipped to [0, vMax]) is in the bin.
    pub command: f64,
    /// Share of the samples whose filtered voltage u is in the bin.
    pub filtered: f64,
    /// Share of the samples whose u is in the bin and held (|v - u| <= [`LEVEL_HALF_WIDTH`]).
    pub held: f64,
}

impl VoltageBin {
    pub fn seen(&self) -> bool {
        self.held >= SEEN_SHARE
    }
}

/// What one or several records span.
#[derive(Clone, Debug, PartialEq)]
pub struct Coverage {
    pub samples: usize,
    pub duration_s: f64,
    /// The voltage limit the histogram spans, and the rate eta of the filter u' = eta (v - u).
    pub v_max: f64,
    pub eta: f64,
    /// Smallest and largest command voltage as recorded (not clipped) \[V\].
    pub v_range: (f64, f64),
    /// The largest u held (|v - u| <= [`LEVEL_HALF_WIDTH`]) \[V\].
    pub held_max: f64,
    /// The levels, largest share first.
    pub levels: Vec<VoltageLevel>,
    /// Share of the samples whose u is farther than [`LEVEL_HALF_WIDTH`] from every level.
    pub u_between_levels: f64,
    /// ... and held there.
    pub u_held_between_levels: f64,
    pub bins: Vec<VoltageBin>,
    /// Smallest and largest piston displacement \[m\], velocity \[m/s\] and force \[N\].
    pub x_range: (f64, f64),
    pub xd_range: (f64, f64),
    pub f_range: (f64, f64),
    /// Half the rate of the velocity's sign changes (a sign change counted when it crosses from
    /// below -1 % to above +1 % of its peak or back) \[Hz\]: the frequency of a sine of that
    /// many reversals.
    pub reversal_hz: f64,
}

fn range(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    })
}

/// The levels of `v` (clipped), largest share first; see the module doc.
fn levels(v: &[f64]) -> Vec<VoltageLevel> {
    let n = v.len();
    let mut rest: Vec<f64> = v.to_vec();
    rest.sort_by(f64::total_cmp);
    let mut out = vec![];
    while out.len() < MAX_LEVELS && !rest.is_empty() {
        // The window [rest[i], rest[i] + 2 w] with the most samples.
        let (mut best, mut best_i, mut j) = (0usize, 0usize, 0usize);
        for i in 0..rest.len() {
            j = j.max(i);
            while j < rest.len() && rest[j] <= rest[i] + 2.0 * LEVEL_HALF_WIDTH {
                j += 1;
            }
            if j - i > best {
                (best, best_i) = (j - i, i);
            }
        }
        let share = best as f64 / n as f64;
        if share < MIN_LEVEL_SHARE {
            break;
        }
        let volts = rest[best_i + best / 2];
        out.push(VoltageLevel { volts, share });
        rest.retain(|&x| (x - volts).abs() > LEVEL_HALF_WIDTH);
    }
    out
}

impl Coverage {
    /// The coverage of `records` together, with the voltage clipped to [0, `v_max`] and filtered
    /// at `eta` \[1/s\] as the Bouc-Wen model does ([`DamperRecord::lagged_voltage`]).
    pub fn of(records: &[&DamperRecord], v_max: f64, eta: f64) -> Coverage {
        let samples: usize = records.iter().map(|r| r.len()).sum();
        let n = samples.max(1) as f64;
        let mut v = Vec::with_capacity(samples);
        let mut u = Vec::with_capacity(samples);
        for r in records {
            let clipped = DamperRecord {
                v: r.clipped_voltage(v_max),
                ..(*r).clone()
            };
            v.extend_from_slice(&clipped.v);
            u.extend(clipped.lagged_voltage(eta));
        }
        let held = |k: usize| (v[k] - u[k]).abs() <= LEVEL_HALF_WIDTH;
        let levels = levels(&v);
        let far = |x: f64| {
            levels
                .iter()
                .all(|l| (x - l.volts).abs() > LEVEL_HALF_WIDTH)
        };
        let between: Vec<bool> = u.iter().map(|&x| far(x)).collect();
        let u_between_levels = between.iter().filter(|&&b| b).count() as f64 / n;
        let u_held_between_levels =
            (0..samples).filter(|&k| between[k] && held(k)).count() as f64 / n;
        let width = v_max / VOLTAGE_BINS as f64;
        let bin = |x: f64| ((x / width).floor().max(0.0) as usize).min(VOLTAGE_BINS - 1);
        let mut bins: Vec<VoltageBin> = (0..VOLTAGE_BINS)
            .map(|b| VoltageBin {
                lo: b as f64 * width,
                hi: (b + 1) as f64 * width,
                command: 0.0,
                filtered: 0.0,
                held: 0.0,
            })
            .collect();
        let mut held_max = f64::NEG_INFINITY;
        for k in 0..samples {
            bins[bin(v[k])].command += 1.0 / n;
            bins[bin(u[k])].filtered += 1.0 / n;
            if held(k) {
                bins[bin(u[k])].held += 1.0 / n;
                held_max = held_max.max(u[k]);
            }
        }
        let all = |f: fn(&DamperRecord) -> &Vec<f64>| {
            range(records.iter().flat_map(|r| f(r).iter().copied()))
        };
        let duration_s: f64 = records.iter().map(|r| r.t[r.len() - 1] - r.t[0]).sum();
        let reversals: usize = records
            .iter()
            .map(|r| {
                let peak = r.xd.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let level = 0.01 * peak;
                let (mut side, mut count) = (0i8, 0usize);
                for &x in &r.xd {
                    let s = if x > level {
                        1
                    } else if x < -level {
                        -1
                    } else {
                        0
                    };
                    if s != 0 && s != side {
                        if side != 0 {
                            count += 1;
                        }
                        side = s;
                    }
                }
                count
            })
            .sum();
        Coverage {
            samples,
            duration_s,
            v_max,
            eta,
            v_range: all(|r| &r.v),
            held_max,
            levels,
            u_between_levels,
            u_held_between_levels,
            bins,
            x_range: all(|r| &r.x),
            xd_range: all(|r| &r.xd),
            f_range: all(|r| &r.f),
            reversal_hz: reversals as f64 / (2.0 * duration_s.max(f64::MIN_POSITIVE)),
        }
    }

    /// How many of the levels (largest share first) hold [`LEVELS_SHARE`] of the samples, if
    /// they do.
    pub fn level_count(&self) -> Option<usize> {
        let mut sum = 0.0;
        for (k, l) in self.levels.iter().enumerate() {
            sum += l.share;
            if sum >= LEVELS_SHARE {
                return Some(k + 1);
            }
        }
        None
    }

    /// The voltage takes at most [`FEW_LEVELS`] levels for [`LEVELS_SHARE`] of the samples.
    pub fn few_levels(&self) -> bool {
        self.level_count().is_some_and(|k| k <= FEW_LEVELS)
    }

    /// The voltage ranges [lo, hi) within [0, vMax] not seen held (runs of unseen bins).
    pub fn unseen_voltages(&self) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = vec![];
        for b in self.bins.iter().filter(|b| !b.seen()) {
            match out.last_mut() {
                Some(last) if (last.1 - b.lo).abs() < 1e-12 => last.1 = b.hi,
                _ => out.push((b.lo, b.hi)),
            }
        }
        out
    }
}

/// "0.27-2.15 V" for the ranges `r`.
fn volt_ranges(r: &[(f64, f64)]) -> String {
    r.iter()
        .map(|(a, b)| format!("{a:.2}-{b:.2} V"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// "1.23 cm" for a length in m (the unit engineers read a damper stroke in).
fn cm(x: f64) -> String {
    format!("{:.2} cm", 100.0 * x)
}

impl Coverage {
    /// What the records have not shown, in words (empty when they span [0, vMax] held): the
    /// voltages not seen held, vMax beyond the largest held voltage, and a use beyond the records'
    /// strokes and velocities.
    pub fn warnings(&self, use_stroke: Option<f64>, use_velocity: Option<f64>) -> Vec<String> {
        let c = self;
        let mut w = vec![];
        let strokes = format!(
            "they have seen piston displacements only from {} to {} and velocities from {:.2} to \
             {:.2} m/s",
            cm(c.x_range.0),
            cm(c.x_range.1),
            c.xd_range.0,
            c.xd_range.1
        );
        // Voltages not seen held, below the largest held one (above it: the vMax warning).
        let top = c.held_max + LEVEL_HALF_WIDTH;
        let unseen: Vec<(f64, f64)> = c
            .unseen_voltages()
            .into_iter()
            .filter(|&(lo, _)| lo < c.held_max)
            .map(|(lo, hi)| (lo, hi.min(top)))
            .collect();
        if c.few_levels() || !unseen.is_empty() {
            let levels: Vec<String> = c
                .levels
                .iter()
                .map(|l| format!("{:.2} V ({:.1} % of the samples)", l.volts, 100.0 * l.share))
                .collect();
            let what = if c.few_levels() {
                format!(
                    "the voltage of the record(s) takes only {} level(s), {}; the filtered voltage u the \
                     model sees lies between them {:.0} % of the time but is held there {:.1} % of it \
                     (it passes through while the voltage switches)",
                    c.level_count().unwrap_or(c.levels.len()),
                    levels.join(", "),
                    100.0 * c.u_between_levels,
                    100.0 * c.u_held_between_levels
                )
            } else {
                "the voltage of the record(s) is not held everywhere in [0, vMax]".to_string()
            };
            w.push(format!(
                "{what}. The fitted sets have not seen the voltage held {}: u only passes through \
                 there while the voltage switches, so their force at such a voltage held rests \
                 on the model's voltage lag (u' = eta (v - u)) and on the voltage form assumed \
                 (linear or saturating), not on a measurement; and {strokes}. Test the damper \
                 at constant intermediate voltages, or with a voltage that varies continuously \
                 and slowly (docs/fit.md), and fit those records together (--measured, repeated)",
                if unseen.is_empty() {
                    "between the levels".to_string()
                } else {
                    format!("within {}", volt_ranges(&unseen))
                }
            ));
        }
        if c.v_max > top {
            w.push(format!(
                "vMax = {:.2} V is above the largest voltage the record(s) hold ({:.2} V): between \
                 them the fitted sets extrapolate",
                c.v_max, c.held_max
            ));
        }
        let peak = |r: (f64, f64)| r.0.abs().max(r.1.abs());
        if let Some(x) = use_stroke {
            if x > peak(c.x_range) {
                w.push(format!(
                    "--use-stroke {} is beyond the record(s)' largest piston displacement ({}): the \
                     fitted sets extrapolate to it",
                    cm(x),
                    cm(peak(c.x_range))
                ));
            }
        }
        if let Some(v) = use_velocity {
            if v > peak(c.xd_range) {
                w.push(format!(
                    "--use-velocity {v} m/s is beyond the record(s)' largest piston velocity ({:.3} \
                     m/s): the fitted sets extrapolate to it",
                    peak(c.xd_range)
                ));
            }
        }
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(v: impl Fn(f64) -> f64, seconds: f64) -> DamperRecord {
        let fs = 1000.0;
        let mut r = DamperRecord::default();
        for i in 0..(seconds * fs) as usize {
            let t = i as f64 / fs;
            let w = 2.0 * std::f64::consts::PI * 2.0;
            r.t.push(t);
            r.x.push(0.01 * (w * t).sin());
            r.xd.push(0.01 * w * (w * t).cos());
            r.v.push(v(t));
            r.f.push(100.0 * (w * t).cos());
        }
        r
    }

    /// 10 s of 0 or 2 V, switching every 0.5 s: u settles within 0.1 V in ln(20)/eta = 16 ms.
    fn on_off() -> DamperRecord {
        let v = |t: f64| {
            if ((t / 0.5) as usize).is_multiple_of(2) {
                0.0
            } else {
                2.0
            }
        };
        record(v, 10.0)
    }

    #[test]
    fn an_on_off_voltage_has_two_levels_and_leaves_the_middle_unseen() {
        let r = on_off();
        let c = Coverage::of(&[&r], 2.0, 190.0);
        assert_eq!(c.levels.len(), 2, "{:?}", c.levels);
        assert!((c.levels[0].share - 0.5).abs() < 0.01);
        assert!(c.few_levels());
        assert_eq!(c.level_count(), Some(2));
        // Bins 0 and 9 hold the levels; 1-8 (0.2-1.8 V) are only passed through.
        assert_eq!(c.unseen_voltages().len(), 1);
        let (lo, hi) = c.unseen_voltages()[0];
        assert!(
            (lo - 0.2).abs() < 1e-9 && (hi - 1.8).abs() < 1e-9,
            "{lo} {hi}"
        );
        assert!(c.u_between_levels > 0.0 && c.u_held_between_levels == 0.0);
        // Ranges and the 2 Hz motion's reversals (4 a second: 2 Hz).
        assert!((c.x_range.1 - 0.01).abs() < 1e-6);
        assert!((c.reversal_hz - 2.0).abs() < 0.1, "{}", c.reversal_hz);
    }

    #[test]
    fn a_slowly_varying_voltage_is_seen_everywhere() {
        let r = record(|t| 1.0 - (2.0 * std::f64::consts::PI * 0.2 * t).cos(), 10.0);
        let c = Coverage::of(&[&r], 2.0, 190.0);
        assert!(!c.few_levels(), "{:?}", c.levels);
        assert!(c.unseen_voltages().is_empty(), "{:?}", c.bins);
        assert!(c.held_max > 1.99);
        assert!(c.warnings(Some(0.01), Some(0.1)).is_empty());
        // A use beyond the record's 1 cm and 0.126 m/s is named.
        let w = c.warnings(Some(0.05), Some(0.5));
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(
            w[0].contains("--use-stroke 5.00 cm") && w[0].contains("(1.00 cm)"),
            "{w:?}"
        );
        assert!(w[1].contains("--use-velocity 0.5 m/s"), "{w:?}");
    }

    #[test]
    fn the_warning_names_the_voltages_and_strokes_not_seen() {
        let r = on_off();
        let w = Coverage::of(&[&r], 2.5, 190.0).warnings(None, None);
        assert_eq!(w.len(), 2, "{w:?}");
        for part in [
            "takes only 2 level(s)",
            "have not seen the voltage held within 0.25-1.75 V",
            "displacements only from -1.00 cm to 1.00 cm",
        ] {
            assert!(w[0].contains(part), "{part}: {w:?}");
        }
        // vMax 2.5 V above the 2 V held.
        assert!(w[1].contains("vMax = 2.50 V is above"), "{w:?}");
    }
}
