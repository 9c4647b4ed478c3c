//! Tables and files of the study: the terminal table, CSV and JSON of the metrics, and one CSV of
//! trajectories per case (header row, one row per communication point: readable by pandas and
//! fmpy's plotting as they are).

use crate::cosim::Record;
use crate::study::{Case, Metrics};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// The terminal table: one row per case, the RMS acceleration of every floor and the scalar
/// figures (peak accelerations are in the CSV and JSON files); `ratio` divides by case (b)'s.
pub fn table(results: &[(Case, Metrics)], ratio: bool) -> String {
    let shown = |m: &Metrics| -> Vec<(String, f64)> {
        m.figures()
            .into_iter()
            .filter(|(n, _)| !n.starts_with("peak_a"))
            .collect()
    };
    let base = results
        .iter()
        .find(|(c, _)| *c == Case::B)
        .map(|(_, m)| shown(m));
    let Some((_, first)) = results.first() else {
        return String::new();
    };
    let names: Vec<String> = shown(first).into_iter().map(|(n, _)| n).collect();
    let mut s = String::new();
    let _ = write!(s, "{:<47}", "case");
    for n in &names {
        let short = n
            .replace("tracking_error", "track_err")
            .replace("dissipative_share", "dissip")
            .replace("peak_base_shear", "peak_shear");
        let _ = write!(s, "{:>11}", short);
    }
    s.push('\n');
    for (case, m) in results {
        let _ = write!(s, "({}) {:<43}", case.letter(), case.label());
        for (j, (_, v)) in shown(m).into_iter().enumerate() {
            let x = match (&base, ratio) {
                (Some(b), true) if b[j].1 != 0.0 => v / b[j].1,
                (_, true) => f64::NAN,
                _ => v,
            };
            if x.is_nan() {
                let _ = write!(s, "{:>11}", "-");
            } else if ratio {
                let _ = write!(s, "{:>11.4}", x);
            } else {
                let _ = write!(s, "{:>11.3e}", x);
            }
        }
        s.push('\n');
    }
    s
}

pub fn write_metrics_csv(path: &Path, results: &[(Case, Metrics)]) -> Result<(), String> {
    let base = results
        .iter()
        .find(|(c, _)| *c == Case::B)
        .map(|(_, m)| m.figures());
    let mut s = String::from("case,label,metric,value,ratio_to_b\n");
    for (case, m) in results {
        for (j, (name, v)) in m.figures().into_iter().enumerate() {
            let r = base
                .as_ref()
                .map(|b| b[j].1)
                .filter(|b| *b != 0.0)
                .map(|b| format!("{}", v / b))
                .unwrap_or_default();
            let _ = writeln!(s, "{},\"{}\",{name},{v},{r}", case.letter(), case.label());
        }
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn json_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".into()
    }
}

/// JSON written by hand: a flat, fixed shape (serde_json would add a crate for 20 lines).
pub fn write_summary_json(
    path: &Path,
    motion: &str,
    extra: &[(String, String)],
    results: &[(Case, Metrics)],
) -> Result<(), String> {
    let base = results
        .iter()
        .find(|(c, _)| *c == Case::B)
        .map(|(_, m)| m.figures());
    let mut s = String::from("{\n");
    let _ = writeln!(s, "  \"ground_motion\": \"{}\",", motion.replace('"', "'"));
    for (k, v) in extra {
        let _ = writeln!(s, "  \"{k}\": {v},");
    }
    s.push_str("  \"cases\": [\n");
    for (i, (case, m)) in results.iter().enumerate() {
        let _ = writeln!(
            s,
            "    {{\"case\": \"{}\", \"label\": \"{}\",",
            case.letter(),
            case.label()
        );
        let figs = m.figures();
        let body: Vec<String> = figs
            .iter()
            .map(|(n, v)| format!("\"{n}\": {}", json_num(*v)))
            .collect();
        let _ = writeln!(s, "     \"metrics\": {{{}}},", body.join(", "));
        let ratios: Vec<String> = figs
            .iter()
            .enumerate()
            .map(|(j, (n, v))| {
                format!(
                    "\"{n}\": {}",
                    base.as_ref()
                        .map(|b| b[j].1)
                        .filter(|b| *b != 0.0)
                        .map_or("null".into(), |b| json_num(v / b))
                )
            })
            .collect();
        let _ = write!(s, "     \"ratio_to_b\": {{{}}}}}", ratios.join(", "));
        s.push_str(if i + 1 < results.len() { ",\n" } else { "\n" });
    }
    s.push_str("  ]\n}\n");
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// A trajectory CSV: header row, then one row per kept communication point. Numbers are written
/// in the shortest form that reads back to the same f64 (ryu: the std formatter is 4x slower, and
/// a 60 s study writes 30 million numbers).
pub fn write_record_csv(path: &Path, rec: &Record, decimation: usize) -> Result<(), String> {
    let f = std::fs::File::create(path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::with_capacity(1 << 20, f);
    let io = |e: std::io::Error| format!("writing {}: {e}", path.display());
    writeln!(w, "{}", rec.columns.join(",")).map_err(io)?;
    let mut buf = ryu::Buffer::new();
    for row in rec.rows.iter().step_by(decimation.max(1)) {
        for (j, v) in row.iter().enumerate() {
            if j > 0 {
                w.write_all(b",").map_err(io)?;
            }
            let text = if v.is_finite() {
                buf.format_finite(*v)
            } else if v.is_nan() {
                "nan"
            } else if *v > 0.0 {
                "inf"
            } else {
                "-inf"
            };
            w.write_all(text.as_bytes()).map_err(io)?;
        }
        w.write_all(b"\n").map_err(io)?;
    }
    w.flush().map_err(io)
}

/// The figures of the feedback comparison table: the top floor's RMS acceleration, the peak
/// isolation-layer displacement and drift, the RMS force and the tracking error.
fn feedback_figures(m: &Metrics) -> Vec<(String, f64)> {
    let top = format!("rms_a{}", m.rms_accel.len());
    m.figures()
        .into_iter()
        .filter(|(n, _)| {
            *n == top
                || ["peak_x1", "peak_drift", "rms_force", "tracking_error"].contains(&n.as_str())
        })
        .collect()
}

/// The cases run with both feedbacks, in `full`'s order, with their metrics.
fn paired<'a>(
    full: &'a [(Case, Metrics)],
    kalman: &'a [(Case, Metrics)],
) -> impl Iterator<Item = (Case, &'a Metrics, &'a Metrics)> {
    full.iter()
        .filter_map(|(c, f)| kalman.iter().find(|(k, _)| k == c).map(|(_, k)| (*c, f, k)))
}

/// Full-state against Kalman feedback, case by case: each figure with full-state feedback and
/// its ratio kalman / full ("-" where the full-state figure is 0).
pub fn feedback_table(full: &[(Case, Metrics)], kalman: &[(Case, Metrics)]) -> String {
    let mut s = String::new();
    let Some((_, first)) = full.first() else {
        return s;
    };
    let _ = write!(s, "{:<47}", "case");
    for (n, _) in feedback_figures(first) {
        let short = n.replace("tracking_error", "track_err");
        let _ = write!(s, "{:>11}{:>8}", short, "K/full");
    }
    s.push('\n');
    for (case, f, k) in paired(full, kalman) {
        let _ = write!(s, "({}) {:<43}", case.letter(), case.label());
        for ((_, a), (_, b)) in feedback_figures(f).into_iter().zip(feedback_figures(k)) {
            let _ = write!(s, "{:>11.3e}", a);
            if a != 0.0 {
                let _ = write!(s, "{:>8.3}", b / a);
            } else {
                let _ = write!(s, "{:>8}", "-");
            }
        }
        s.push('\n');
    }
    s
}

/// Every figure of every case with both feedbacks: `case,label,metric,full_state,kalman,ratio`
/// (ratio kalman / full_state, empty where full_state is 0).
pub fn write_feedback_csv(
    path: &Path,
    full: &[(Case, Metrics)],
    kalman: &[(Case, Metrics)],
) -> Result<(), String> {
    let mut s = String::from("case,label,metric,full_state,kalman,ratio\n");
    for (case, f, k) in paired(full, kalman) {
        for ((name, a), (_, b)) in f.figures().into_iter().zip(k.figures()) {
            let r = if a != 0.0 {
                format!("{}", b / a)
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "{},\"{}\",{name},{a},{b},{r}",
                case.letter(),
                case.label()
            );
        }
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
