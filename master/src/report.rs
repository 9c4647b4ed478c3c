//! Tables and files of the study: the terminal table, CSV and JSON of the metrics, and one CSV of
//! trajectories per case (header row, one row per communication point: readable by pandas and
//! fmpy's plotting as they are).

use crate::cosim::Record;
use crate::study::{Case, Metrics};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// Rows of the table: the case, then its figures; `ratio` divides by case (b)'s.
pub fn table(results: &[(Case, Metrics)], ratio: bool) -> String {
    let base = results.iter().find(|(c, _)| *c == Case::B).map(|(_, m)| m.figures());
    let Some((_, first)) = results.first() else { return String::new() };
    let names: Vec<String> = first.figures().into_iter().map(|(n, _)| n).collect();
    let mut s = String::new();
    let _ = write!(s, "{:<4}{:<44}", "case", "");
    for n in &names {
        let _ = write!(s, "{:>16}", n);
    }
    s.push('\n');
    for (case, m) in results {
        let _ = write!(s, "({}) {:<44}", case.letter(), case.label());
        for (j, (_, v)) in m.figures().into_iter().enumerate() {
            let shown = match (&base, ratio) {
                (Some(b), true) if b[j].1 != 0.0 => v / b[j].1,
                (_, true) => f64::NAN,
                _ => v,
            };
            if shown.is_nan() {
                let _ = write!(s, "{:>16}", "-");
            } else {
                let _ = write!(s, "{:>16.4e}", shown);
            }
        }
        s.push('\n');
    }
    s
}

pub fn write_metrics_csv(path: &Path, results: &[(Case, Metrics)]) -> Result<(), String> {
    let base = results.iter().find(|(c, _)| *c == Case::B).map(|(_, m)| m.figures());
    let mut s = String::from("case,label,metric,value,ratio_to_b\n");
    for (case, m) in results {
        for (j, (name, v)) in m.figures().into_iter().enumerate() {
            let r = base.as_ref().map(|b| b[j].1).filter(|b| *b != 0.0).map(|b| format!("{}", v / b)).unwrap_or_default();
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
pub fn write_summary_json(path: &Path, motion: &str, extra: &[(String, String)], results: &[(Case, Metrics)]) -> Result<(), String> {
    let base = results.iter().find(|(c, _)| *c == Case::B).map(|(_, m)| m.figures());
    let mut s = String::from("{\n");
    let _ = writeln!(s, "  \"ground_motion\": \"{}\",", motion.replace('"', "'"));
    for (k, v) in extra {
        let _ = writeln!(s, "  \"{k}\": {v},");
    }
    s.push_str("  \"cases\": [\n");
    for (i, (case, m)) in results.iter().enumerate() {
        let _ = writeln!(s, "    {{\"case\": \"{}\", \"label\": \"{}\",", case.letter(), case.label());
        let figs = m.figures();
        let body: Vec<String> = figs.iter().map(|(n, v)| format!("\"{n}\": {}", json_num(*v))).collect();
        let _ = writeln!(s, "     \"metrics\": {{{}}},", body.join(", "));
        let ratios: Vec<String> = figs
            .iter()
            .enumerate()
            .map(|(j, (n, v))| format!("\"{n}\": {}", base.as_ref().map(|b| b[j].1).filter(|b| *b != 0.0).map_or("null".into(), |b| json_num(v / b))))
            .collect();
        let _ = write!(s, "     \"ratio_to_b\": {{{}}}}}", ratios.join(", "));
        s.push_str(if i + 1 < results.len() { ",\n" } else { "\n" });
    }
    s.push_str("  ]\n}\n");
    std::fs::write(path, s).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

pub fn write_record_csv(path: &Path, rec: &Record, decimation: usize) -> Result<(), String> {
    let f = std::fs::File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let io = |e: std::io::Error| format!("writing {}: {e}", path.display());
    writeln!(w, "{}", rec.columns.join(",")).map_err(io)?;
    for row in rec.rows.iter().step_by(decimation.max(1)) {
        let line: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        writeln!(w, "{}", line.join(",")).map_err(io)?;
    }
    w.flush().map_err(io)
}
