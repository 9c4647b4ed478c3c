//! Tables and files of the studies (the lab-model study and the benchmark): the terminal table
//! (engineer's units, fixed decimals), CSV and JSON of the metrics (SI), and one CSV of
//! trajectories per case (header row, one row per communication point: readable by pandas and
//! fmpy's plotting as they are).

use crate::cases::Case;
use crate::cosim::Record;
use crate::metrics::Metrics;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// One row of a study's tables and files: a case's key (its letter, or a benchmark case's name),
/// label and figures (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub key: String,
    pub label: String,
    /// What the terminal table shows ("(b) isolation, no damper").
    pub title: String,
    pub figures: Vec<(String, f64)>,
}

impl Row {
    fn value(&self, name: &str) -> Option<f64> {
        self.figures
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }

    /// `value / base's value`, None where the base has no such figure or it is 0.
    fn ratio(&self, base: Option<&Row>, name: &str, value: f64) -> Option<f64> {
        base.and_then(|b| b.value(name))
            .filter(|b| *b != 0.0)
            .map(|b| value / b)
    }
}

/// The rows of the lab-model study, and case (b)'s index, the base of its ratios.
fn study_rows(results: &[(Case, Metrics)]) -> (Vec<Row>, Option<usize>) {
    let rows = results
        .iter()
        .map(|(c, m)| Row {
            key: c.letter().to_string(),
            label: c.label().to_string(),
            title: format!("({}) {}", c.letter(), c.label()),
            figures: m.study_figures(),
        })
        .collect();
    (rows, results.iter().position(|(c, _)| *c == Case::B))
}

/// How the terminal shows a figure: its unit and the factor from SI (the files stay in SI).
/// Floor displacements and drifts in cm, accelerations in m/s2, forces in N.
fn display_unit(name: &str) -> (&'static str, f64) {
    if name.starts_with("peak_x") || name.starts_with("rms_x") || name.starts_with("peak_drift") {
        ("cm", 100.0)
    } else if name.starts_with("rms_a") || name.starts_with("peak_a") {
        ("m/s2", 1.0)
    } else if name.contains("force") || name.contains("shear") {
        ("N", 1.0)
    } else {
        ("", 1.0)
    }
}

/// A column header short enough for the table.
fn short_name(name: &str) -> String {
    name.replace("tracking_error", "track_err")
        .replace("dissipative_share", "dissip")
        .replace("peak_base_shear", "peak_shear")
        .replace("peak_x1", "iso_drift")
        .replace("peak_drift_super", "super_drift")
}

/// A table of `rows` with the figures `columns` (in that order), in the units of
/// `display_unit` with fixed decimals per column (3; forces 0-2 by their size), or with
/// `ratio` each divided by `base`'s figure (3 decimals, "-" where the base's is 0).
pub fn format_table(rows: &[Row], columns: &[String], base: Option<&Row>, ratio: bool) -> String {
    let cell = |r: &Row, name: &str| -> Option<f64> {
        let v = r.value(name)?;
        if ratio {
            r.ratio(base, name, v)
        } else {
            Some(v * display_unit(name).1)
        }
    };
    let decimals = |name: &str| -> usize {
        let (unit, _) = display_unit(name);
        if ratio || unit != "N" {
            return 3;
        }
        let max = rows
            .iter()
            .filter_map(|r| cell(r, name))
            .fold(0.0f64, |m, v| m.max(v.abs()));
        match max {
            m if m >= 1000.0 => 0,
            m if m >= 100.0 => 1,
            _ => 2,
        }
    };
    let texts: Vec<Vec<String>> = columns
        .iter()
        .map(|name| {
            let d = decimals(name);
            rows.iter()
                .map(|r| match cell(r, name) {
                    Some(v) if v.is_finite() => format!("{v:.d$}"),
                    _ => "-".into(),
                })
                .collect()
        })
        .collect();
    let heads: Vec<(String, String)> = columns
        .iter()
        .map(|n| {
            let unit = match display_unit(n).0 {
                _ if ratio => String::new(),
                "" => String::new(),
                u => format!("[{u}]"),
            };
            (short_name(n), unit)
        })
        .collect();
    let widths: Vec<usize> = heads
        .iter()
        .zip(&texts)
        .map(|((h, u), col)| {
            col.iter()
                .map(String::len)
                .chain([h.len(), u.len()])
                .max()
                .unwrap_or(0)
                + 2
        })
        .collect();
    let label_w = rows
        .iter()
        .map(|r| r.title.len() + 2)
        .max()
        .unwrap_or(4)
        .max(4);
    let mut s = String::new();
    let _ = write!(s, "{:<label_w$}", "case");
    for ((h, _), w) in heads.iter().zip(&widths) {
        let _ = write!(s, "{h:>w$}");
    }
    s.push('\n');
    if heads.iter().any(|(_, u)| !u.is_empty()) {
        let _ = write!(s, "{:<label_w$}", "");
        for ((_, u), w) in heads.iter().zip(&widths) {
            let _ = write!(s, "{u:>w$}");
        }
        s.push('\n');
    }
    for (i, r) in rows.iter().enumerate() {
        let _ = write!(s, "{:<label_w$}", r.title);
        for (col, w) in texts.iter().zip(&widths) {
            let _ = write!(s, "{:>w$}", col[i]);
        }
        s.push('\n');
    }
    s
}

/// The terminal table: one row per case, the RMS and the peak absolute acceleration of every
/// floor, the isolation drift (`iso_drift`, peak x_1 = drift 1), the largest drift of the stories
/// above it (`super_drift`) and the other scalar figures (each story's peak drift is in the CSV
/// and JSON files); `ratio` divides by case (b)'s.
pub fn table(results: &[(Case, Metrics)], ratio: bool) -> String {
    let (rows, base) = study_rows(results);
    let Some(first) = rows.first() else {
        return String::new();
    };
    let names: Vec<&String> = first.figures.iter().map(|(n, _)| n).collect();
    let accel = |prefix: &str| -> Vec<String> {
        names
            .iter()
            .filter(|n| n.starts_with(prefix))
            .map(|n| n.to_string())
            .collect()
    };
    let mut columns = accel("rms_a");
    columns.extend(accel("peak_a"));
    columns.extend(
        ["peak_x1", "rms_x1", "peak_drift_super"]
            .iter()
            .map(|n| n.to_string()),
    );
    columns.extend(
        names
            .iter()
            .filter(|n| {
                !(n.starts_with("rms_a")
                    || n.starts_with("peak_a")
                    || n.starts_with("peak_drift")
                    || ["peak_x1", "rms_x1"].contains(&n.as_str()))
            })
            .map(|n| n.to_string()),
    );
    format_table(&rows, &columns, base.map(|b| &rows[b]), ratio)
}

pub fn write_metrics_csv(path: &Path, results: &[(Case, Metrics)]) -> Result<(), String> {
    let (rows, base) = study_rows(results);
    write_rows_csv(path, &rows, base.map(|b| &rows[b]), "ratio_to_b")
}

/// `case,label,metric,value,<ratio_name>`: every figure of every row, SI units, the ratio to
/// `base`'s figure (empty where that is 0 or there is no base).
pub fn write_rows_csv(
    path: &Path,
    rows: &[Row],
    base: Option<&Row>,
    ratio_name: &str,
) -> Result<(), String> {
    let mut s = format!("case,label,metric,value,{ratio_name}\n");
    for r in rows {
        for (name, v) in &r.figures {
            let ratio = r
                .ratio(base, name, *v)
                .map(|x| format!("{x}"))
                .unwrap_or_default();
            let _ = writeln!(s, "{},\"{}\",{name},{v},{ratio}", r.key, r.label);
        }
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// `value` as pretty-printed JSON, ending in a newline. serde_json escapes every string (a record
/// path may hold quotes or backslashes) and writes a non-finite number as null, as JSON has none.
pub fn write_json(path: &Path, value: &Value) -> Result<(), String> {
    let mut text = serde_json::to_string_pretty(value).map_err(|e| e.to_string())?;
    text.push('\n');
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The lab-model study's summary.json: [`write_rows_json`] with case (b) as the base.
pub fn write_summary_json(
    path: &Path,
    motion: &str,
    extra: Map<String, Value>,
    results: &[(Case, Metrics)],
) -> Result<(), String> {
    let (rows, base) = study_rows(results);
    write_rows_json(
        path,
        motion,
        extra,
        &rows,
        base.map(|b| &rows[b]),
        "ratio_to_b",
    )
}

/// The summary of `rows`: `ground_motion`, the `extra` entries, then `cases`: per row its key,
/// label, `metrics` (SI) and `<ratio_name>` (to `base`, null where undefined).
pub fn write_rows_json(
    path: &Path,
    motion: &str,
    extra: Map<String, Value>,
    rows: &[Row],
    base: Option<&Row>,
    ratio_name: &str,
) -> Result<(), String> {
    let cases: Vec<Value> = rows
        .iter()
        .map(|r| {
            let metrics: Map<String, Value> = r
                .figures
                .iter()
                .map(|(n, v)| (n.clone(), json!(v)))
                .collect();
            let ratios: Map<String, Value> = r
                .figures
                .iter()
                .map(|(n, v)| (n.clone(), json!(r.ratio(base, n, *v))))
                .collect();
            let mut case = Map::new();
            case.insert("case".into(), json!(r.key));
            case.insert("label".into(), json!(r.label));
            case.insert("metrics".into(), Value::Object(metrics));
            case.insert(ratio_name.into(), Value::Object(ratios));
            Value::Object(case)
        })
        .collect();
    let mut summary = Map::new();
    summary.insert("ground_motion".into(), json!(motion));
    summary.extend(extra);
    summary.insert("cases".into(), Value::Array(cases));
    write_json(path, &Value::Object(summary))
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
    comparison_table(full, kalman, "K/full")
}

/// Two runs of the study side by side, case by case: each figure of `full` (the reference run)
/// and its ratio `kalman` / `full` under the heading `ratio_head` ("-" where the reference is 0).
pub fn comparison_table(
    full: &[(Case, Metrics)],
    kalman: &[(Case, Metrics)],
    ratio_head: &str,
) -> String {
    let mut s = String::new();
    let Some((_, first)) = full.first() else {
        return s;
    };
    let _ = write!(s, "{:<47}", "case");
    for (n, _) in feedback_figures(first) {
        let head = match display_unit(&n).0 {
            "" => short_name(&n),
            unit => format!("{} [{unit}]", short_name(&n)),
        };
        let _ = write!(s, "{head:>17}{ratio_head:>8}");
    }
    s.push('\n');
    for (case, f, k) in paired(full, kalman) {
        let _ = write!(s, "({}) {:<43}", case.letter(), case.label());
        for ((name, a), (_, b)) in feedback_figures(f).into_iter().zip(feedback_figures(k)) {
            let _ = write!(s, "{:>17.4}", a * display_unit(&name).1);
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

/// The three runs of `cosim study --controller-delay`, every figure of every case:
/// `case,label,metric,feedthrough,delayed,compensated,delayed_ratio,compensated_ratio,recovered`
/// (ratios to feedthrough, empty where it is 0; recovered = (delayed - compensated) / (delayed -
/// feedthrough), the share of the delay's change the compensation takes back: 1 all of it, 0
/// none, < 0 further off; empty where the delay changes nothing). A case whose delayed or
/// compensated run failed keeps its rows, with that run's columns (and what needs them) empty;
/// a case whose feedthrough run failed has none.
pub fn write_compensation_csv(
    path: &Path,
    feedthrough: &[(Case, Metrics)],
    delayed: &[(Case, Metrics)],
    compensated: &[(Case, Metrics)],
) -> Result<(), String> {
    let ratio = |x: Option<f64>, of: Option<f64>| match (x, of) {
        (Some(x), Some(of)) if of != 0.0 => format!("{}", x / of),
        _ => String::new(),
    };
    let value = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x}"));
    let figures_of = |run: &[(Case, Metrics)], case: Case| {
        run.iter().find(|(k, _)| *k == case).map(|(_, m)| {
            m.figures()
                .into_iter()
                .map(|(_, x)| x)
                .collect::<Vec<f64>>()
        })
    };
    let mut s = String::from(
        "case,label,metric,feedthrough,delayed,compensated,delayed_ratio,compensated_ratio,recovered\n",
    );
    for (case, f) in feedthrough {
        let (d, c) = (figures_of(delayed, *case), figures_of(compensated, *case));
        for (i, (name, a)) in f.figures().into_iter().enumerate() {
            let b = d.as_ref().map(|d| d[i]);
            let p = c.as_ref().map(|c| c[i]);
            let _ = writeln!(
                s,
                "{},\"{}\",{name},{a},{},{},{},{},{}",
                case.letter(),
                case.label(),
                value(b),
                value(p),
                ratio(b, Some(a)),
                ratio(p, Some(a)),
                ratio(b.zip(p).map(|(b, p)| b - p), b.map(|b| b - a))
            );
        }
    }
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Every figure of every case with both feedbacks: `case,label,metric,full_state,kalman,ratio`
/// (ratio kalman / full_state, empty where full_state is 0).
pub fn write_feedback_csv(
    path: &Path,
    full: &[(Case, Metrics)],
    kalman: &[(Case, Metrics)],
) -> Result<(), String> {
    write_comparison_csv(path, full, kalman, ("full_state", "kalman"))
}

/// Every figure of every case of two runs: `case,label,metric,A,B,ratio` with the column names
/// `names` = (A, B) (ratio B / A, empty where A is 0).
pub fn write_comparison_csv(
    path: &Path,
    full: &[(Case, Metrics)],
    kalman: &[(Case, Metrics)],
    names: (&str, &str),
) -> Result<(), String> {
    let mut s = format!("case,label,metric,{},{},ratio\n", names.0, names.1);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A record's path goes into summary.json as it is (it may hold quotes and backslashes, as a
    /// Windows path does), a figure without a value is null, and the keys stay in their order.
    #[test]
    fn a_summary_keeps_every_name_and_writes_no_nan() {
        let dir = std::env::temp_dir().join(format!("cosim-report-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("summary.json");
        let motion = r#"C:\records\"El Centro"\tab.csv"#;
        let row = |key: &str, x: f64| Row {
            key: key.into(),
            label: format!("case \"{key}\""),
            title: key.into(),
            figures: vec![("peak_x1".into(), x), ("rms_a3".into(), f64::NAN)],
        };
        let rows = [row("b", 0.02), row("d", 0.01)];
        let extra = Map::from_iter([("elapsed_s".to_string(), json!(1.5))]);
        write_rows_json(&path, motion, extra, &rows, Some(&rows[0]), "ratio_to_b").unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let doc: Value = serde_json::from_str(&text).unwrap();
        let keys: Vec<&String> = doc.as_object().unwrap().keys().collect();
        assert_eq!(keys, ["ground_motion", "elapsed_s", "cases"], "{text}");
        assert_eq!(doc["ground_motion"], motion, "{text}");
        let d = &doc["cases"][1];
        assert_eq!(d["label"], "case \"d\"", "{text}");
        assert_eq!(d["metrics"]["peak_x1"], 0.01, "{text}");
        assert!(d["metrics"]["rms_a3"].is_null(), "{text}");
        assert_eq!(d["ratio_to_b"]["peak_x1"], 0.5, "{text}");
        assert!(d["ratio_to_b"]["rms_a3"].is_null(), "{text}");
    }
}
