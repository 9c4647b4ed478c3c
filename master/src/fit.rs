//! `cosim fit`: characterize a damper from one or several measured records (tests of the same
//! damper), through `semiactive::damper::joint::characterize`: both damper models are fitted,
//! one parameter set for all the records, on the first part of each record and judged on the
//! rest; with two or more records each model is also fitted once without each record and judged
//! on all of it (leave one record out). Spencer's Bouc-Wen model is fitted in both voltage forms
//! (linear and saturating, docs/model.md section 1) and the one the held-out errors support is
//! written as `bouc_wen.ssv`. What the records span (the coverage: voltage levels, the
//! filtered voltage u, displacement, velocity and force ranges) is measured, printed and
//! written, and what they leave unseen is said in warnings ([`warnings`]). The results go into
//! one folder:
//!
//! ```text
//! bouc_wen.ssv             damperModel = 2, every bw_* parameter, vMax: the form the held-out
//!                          errors support, the set to use
//! bouc_wen_linear.ssv      the same, Spencer's linear form (bw_kappa = 0)
//! bouc_wen_saturating.ssv  the same, the saturating form (bw_kappa > 0)
//! lugre.ssv                damperModel = 1, sigma0a ... Fc, vMax          (plant / MRDamper names)
//! identifier.ssv           sigma1, sigma0a_init ... Fc_init from the LuGre fit (controller names)
//! report.json              coverage, warnings, NRMSE and peak error on each part of each record,
//!                          leave-one-record-out errors, parameters with units
//! fit.png                  measured and modelled force of the first record's test part, and the
//!                          voltage coverage
//! ```
//!
//! Each `.ssv` is what `cosim run` / `cosim study` take with `--parameter-file FILE` (see
//! [`crate::params`]).

use crate::cosim::Value;
use crate::ssv::ssv_text;
use semiactive::damper::characterize::{
    bouc_wen_named, lugre_named, FitOptions, LuGreModelFit, VoltageForm,
};
use semiactive::damper::coverage::{Coverage, LEVEL_HALF_WIDTH};
use semiactive::damper::fit::{CsvLayout, DamperRecord, ForceError};
use semiactive::damper::joint::{
    characterize, BoucWenOutcome, Characterization, ModelOutcome, TestRecord, SATURATING_MARGIN,
};
use semiactive::damper::{BoucWenParams, DamperModel};
use serde_json::{json, Map, Value as Json};
use std::fmt::Write as _;
use std::path::PathBuf;

/// One record to read: the file and its columns and units.
#[derive(Clone, Debug)]
pub struct RecordSpec {
    pub path: PathBuf,
    pub layout: CsvLayout,
}

/// What to fit and where to write it.
#[derive(Clone, Debug)]
pub struct FitRequest {
    /// One or several records of the same damper.
    pub records: Vec<RecordSpec>,
    /// `vMax` of the fitted sets \[V\]; `None`: the records' largest voltage.
    pub v_max: Option<f64>,
    pub options: FitOptions,
    /// The voltage forms of the Bouc-Wen fit (in this order; the saturating fit starts from the
    /// linear one when both are fitted).
    pub forms: Vec<VoltageForm>,
    /// The largest piston displacement \[m\] and velocity \[m/s\] the sets will be used at (a
    /// warning when the records did not reach them).
    pub use_stroke: Option<f64>,
    pub use_velocity: Option<f64>,
    pub out: PathBuf,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// What [`fit`] computed and wrote.
#[derive(Clone, Debug)]
pub struct FitSummary {
    /// The records (named by their files), the fitted and judged models, the coverage.
    pub c: Characterization,
    pub use_stroke: Option<f64>,
    pub use_velocity: Option<f64>,
    pub files: Vec<PathBuf>,
    pub elapsed_s: f64,
}

/// Read and check one record; errors name the file.
fn load(spec: &RecordSpec, fit_fraction: f64) -> Result<TestRecord, String> {
    let what = spec.path.display().to_string();
    let text =
        std::fs::read_to_string(&spec.path).map_err(|e| format!("cannot read {what}: {e}"))?;
    let rec = DamperRecord::read_csv(&text, &spec.layout).map_err(|e| format!("{what}: {e}"))?;
    rec.check(&spec.layout)
        .map_err(|e| format!("{what}: {e}"))?;
    TestRecord::new(what, rec, fit_fraction)
}

/// Read and check the records, fit both models, write the folder; see the module doc.
pub fn fit(req: &FitRequest) -> Result<FitSummary, String> {
    let t0 = std::time::Instant::now();
    if req.records.is_empty() {
        return Err("no record to fit".into());
    }
    let records = req
        .records
        .iter()
        .map(|s| load(s, req.options.fit_fraction))
        .collect::<Result<Vec<_>, _>>()?;
    let v_max = match req.v_max {
        Some(v) => v,
        None => records
            .iter()
            .flat_map(|r| r.record.v.iter())
            .fold(0.0f64, |m, &v| m.max(v)),
    };
    if !(v_max > 0.0 && v_max.is_finite()) {
        return Err(format!(
            "{}: the voltage is never above 0 V, so its effect on the damper cannot be \
             fitted (or give --v-max > 0)",
            records[0].name
        ));
    }
    let opts = FitOptions {
        v_max,
        ..req.options.clone()
    };
    let fits =
        req.forms.len() as u64 * (1 + if records.len() >= 2 { records.len() } else { 0 }) as u64;
    let per_fit = opts.starts as u64 * opts.search_iters * 13 / 10 + opts.polish_iters * 14;
    let bar = indicatif::ProgressBar::new(per_fit * fits).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/~{len} Bouc-Wen model runs ({elapsed}, {eta} left)",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if !req.progress {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let c = characterize(records, &opts, &req.forms, &|n| bar.set_position(n));
    bar.finish_and_clear();
    let c = c?;

    std::fs::create_dir_all(&req.out)
        .map_err(|e| format!("cannot create {}: {e}", req.out.display()))?;
    let mut files = vec![];
    let names: Vec<&str> = c.records.iter().map(|r| r.name.as_str()).collect();
    let source = format!("fitted by cosim fit to {}", names.join(", "));
    let mut write = |name: &str, text: String| -> Result<(), String> {
        let path = req.out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        files.push(path);
        Ok(())
    };
    let bouc_wen_ssv = |b: &BoucWenOutcome| {
        let form = match b.fit.form {
            VoltageForm::Linear => String::new(),
            f => format!("with a {} voltage dependence ", f.name()),
        };
        ssv_text(
            "bouc_wen",
            &format!("Spencer Bouc-Wen damper {form}{source}"),
            &bouc_wen_set(&b.fit.params, v_max),
        )
    };
    // bouc_wen.ssv: the set to use (the form the held-out errors support); each fitted form
    // also under its own name
    write("bouc_wen.ssv", bouc_wen_ssv(c.selected())?)?;
    for b in &c.bouc_wen {
        write(
            &format!("bouc_wen_{}.ssv", b.fit.form.name()),
            bouc_wen_ssv(b)?,
        )?;
    }
    write(
        "lugre.ssv",
        ssv_text(
            "lugre",
            &format!("modified LuGre damper {source}"),
            &lugre_set(&c.lugre, v_max),
        )?,
    )?;
    write(
        "identifier.ssv",
        ssv_text(
            "identifier",
            &format!("the controller's identifier initial values, from the LuGre damper {source}"),
            &identifier_set(&c.lugre),
        )?,
    )?;
    let mut summary = FitSummary {
        c,
        use_stroke: req.use_stroke,
        use_velocity: req.use_velocity,
        files,
        elapsed_s: 0.0,
    };
    let png = req.out.join("fit.png");
    crate::plots::write_fit_plot(&png, &summary.c)?;
    summary.files.push(png);
    summary.elapsed_s = t0.elapsed().as_secs_f64();
    let json = req.out.join("report.json");
    crate::report::write_json(&json, &report_json(req, &summary))?;
    summary.files.push(json);
    Ok(summary)
}

fn model_index(m: DamperModel) -> i32 {
    use semiactive::choice::Selector;
    DamperModel::ITEMS
        .iter()
        .find(|c| c.value == m)
        .map(|c| c.index)
        .expect("every model is in the table")
}

/// The plant / MRDamper parameters of a fitted Bouc-Wen damper.
pub fn bouc_wen_set(p: &BoucWenParams, v_max: f64) -> Vec<(String, Value)> {
    let mut s = vec![(
        "damperModel".to_string(),
        Value::Integer(model_index(DamperModel::BoucWen)),
    )];
    s.extend(
        bouc_wen_named(p)
            .iter()
            .map(|(n, _, v)| (n.to_string(), Value::Real(*v))),
    );
    s.push(("vMax".into(), Value::Real(v_max)));
    s
}

/// The plant / MRDamper parameters of the fitted LuGre damper.
pub fn lugre_set(fit: &LuGreModelFit, v_max: f64) -> Vec<(String, Value)> {
    let mut s = vec![(
        "damperModel".to_string(),
        Value::Integer(model_index(DamperModel::LuGre)),
    )];
    s.extend(
        lugre_named(&fit.params)
            .iter()
            .map(|(n, _, v)| (n.to_string(), Value::Real(*v))),
    );
    s.push(("vMax".into(), Value::Real(v_max)));
    s
}

/// The controller's identifier start: sigma1 (known, assumption i) and the initial estimates.
pub fn identifier_set(fit: &LuGreModelFit) -> Vec<(String, Value)> {
    let p = &fit.params;
    [
        ("sigma1", p.sigma1),
        ("sigma0a_init", p.sigma0a),
        ("sigma0b_init", p.sigma0b),
        ("sigma2a_init", p.sigma2a),
        ("sigma2b_init", p.sigma2b),
        ("Fc_init", p.fc),
    ]
    .iter()
    .map(|(n, v)| (n.to_string(), Value::Real(*v)))
    .collect()
}

fn error_json(e: &ForceError) -> Json {
    json!({
        "nrmse": e.nrmse, "rms_N": e.rms, "peak_error_N": e.peak, "peak_measured_N": e.peak_measured,
    })
}

fn params_json(named: &[(&str, &str, f64)]) -> Json {
    let params: Map<String, Json> = named
        .iter()
        .map(|(n, u, v)| (n.to_string(), json!({"value": v, "unit": u})))
        .collect();
    Json::Object(params)
}

/// The coverage as JSON (SI units).
pub fn coverage_json(c: &Coverage) -> Json {
    let levels: Vec<Json> = c
        .levels
        .iter()
        .map(|l| json!({"V": l.volts, "share": l.share}))
        .collect();
    let bins: Vec<Json> = c
        .bins
        .iter()
        .map(|b| {
            json!({
                "V": [b.lo, b.hi], "command": b.command, "filtered_u": b.filtered, "u_held": b.held,
            })
        })
        .collect();
    let unseen: Vec<[f64; 2]> = c
        .unseen_voltages()
        .into_iter()
        .map(|(a, b)| [a, b])
        .collect();
    json!({
        "samples": c.samples,
        "duration_s": c.duration_s,
        "vMax_V": c.v_max,
        "eta_per_s": c.eta,
        "voltage_range_V": [c.v_range.0, c.v_range.1],
        "largest_held_u_V": c.held_max,
        "levels": levels,
        "few_levels": c.few_levels(),
        "u_between_levels_share": c.u_between_levels,
        "u_held_between_levels_share": c.u_held_between_levels,
        "voltage_bins": bins,
        "unseen_held_voltages_V": unseen,
        "displacement_range_m": [c.x_range.0, c.x_range.1],
        "velocity_range_m_per_s": [c.xd_range.0, c.xd_range.1],
        "force_range_N": [c.f_range.0, c.f_range.1],
        "velocity_reversal_Hz": c.reversal_hz,
    })
}

/// A model's errors: over all records' fitted and test parts, and per record (entries of the
/// model's object).
fn outcome_json(m: &ModelOutcome, records: &[TestRecord]) -> Map<String, Json> {
    let per: Vec<Json> = m
        .judged
        .iter()
        .enumerate()
        .map(|(k, j)| {
            json!({
                "record": records[k].name,
                "fit": error_json(&j.fit),
                "test": error_json(&j.test),
                "left_out": m.left_out.get(k).map(|l| error_json(&l.error)),
            })
        })
        .collect();
    let mut o = Map::new();
    o.insert("fit".into(), error_json(&m.pooled(records, false)));
    o.insert("test".into(), error_json(&m.pooled(records, true)));
    o.insert("held_out_nrmse".into(), json!(m.held_out_nrmse()));
    o.insert("per_record".into(), json!(per));
    o
}

fn bouc_wen_json(b: &BoucWenOutcome, records: &[TestRecord]) -> Json {
    let f = &b.fit;
    let mut o = Map::new();
    o.insert("form".into(), json!(f.form.name()));
    o.insert("converged".into(), json!(f.converged));
    o.insert("evaluations".into(), json!(f.evaluations));
    o.insert("fit_nrmse_at_fit_tolerance".into(), json!(f.fit_nrmse));
    o.insert("start_nrmse".into(), json!(f.start_nrmse));
    o.insert("at_bounds".into(), json!(f.at_bounds));
    o.insert("force_scale_of_start".into(), json!(f.force_scale));
    o.insert("offset_N".into(), json!(-f.params.k1 * f.params.x0));
    o.extend(outcome_json(&b.model, records));
    o.insert("parameters".into(), params_json(&bouc_wen_named(&f.params)));
    Json::Object(o)
}

/// `report.json`, SI units.
fn report_json(req: &FitRequest, s: &FitSummary) -> Json {
    let o = &req.options;
    let records: Vec<Json> =
        s.c.records
            .iter()
            .map(|r| {
                let rec = &r.record;
                let c = Coverage::of(&[rec], s.c.v_max, s.c.coverage.eta);
                json!({
                    "file": r.name,
                    "samples": rec.len(),
                    "fit_samples": r.split,
                    "test_samples": rec.len() - r.split,
                    "fit_part_s": [rec.t[0], rec.t[r.split - 1]],
                    "test_part_s": [rec.t[r.split], rec.t[rec.len() - 1]],
                    "coverage": coverage_json(&c),
                })
            })
            .collect();
    let forms: Vec<&str> = req.forms.iter().map(|f| f.name()).collect();
    let mut j = Map::new();
    j.insert("records".into(), json!(records));
    j.insert("vMax_V".into(), json!(s.c.v_max));
    j.insert(
        "options".into(),
        json!({
            "fit_fraction": o.fit_fraction,
            "starts": o.starts,
            "seed": o.seed,
            "search_iters": o.search_iters,
            "polish_iters": o.polish_iters,
            "search_decimation": o.search_decimation,
            "fit_n": o.fit_n,
            "relTol": o.rel_tol,
            "absTol": o.abs_tol,
            "voltage_forms": forms,
            "use_stroke_m": s.use_stroke,
            "use_velocity_m_per_s": s.use_velocity,
        }),
    );
    j.insert("coverage".into(), coverage_json(&s.c.coverage));
    j.insert("warnings".into(), json!(warnings(s)));
    j.insert(
        "selected_form".into(),
        json!(s.c.selected().fit.form.name()),
    );
    j.insert("selected_by".into(), json!(s.c.held_out_basis()));
    j.insert("saturating_margin".into(), json!(SATURATING_MARGIN));
    j.insert(
        "bouc_wen".into(),
        bouc_wen_json(s.c.primary(), &s.c.records),
    );
    let primary = s.c.primary().fit.form;
    for b in s.c.bouc_wen.iter().filter(|b| b.fit.form != primary) {
        j.insert(
            format!("bouc_wen_{}", b.fit.form.name()),
            bouc_wen_json(b, &s.c.records),
        );
    }
    let lg = &s.c.lugre;
    let mut lugre = Map::new();
    lugre.insert("valid".into(), json!(lg.valid));
    lugre.insert("fit_rms_residual_N".into(), json!(lg.rms_residual));
    lugre.extend(outcome_json(&s.c.lugre_model, &s.c.records));
    lugre.insert("parameters".into(), params_json(&lugre_named(&lg.params)));
    j.insert("lugre".into(), Json::Object(lugre));
    j.insert(
        "published_bouc_wen".into(),
        Json::Object(outcome_json(&s.c.published, &s.c.records)),
    );
    let ident: Map<String, Json> = identifier_set(lg)
        .into_iter()
        .map(|(n, v)| match v {
            Value::Real(x) => (n, json!(x)),
            _ => unreachable!("identifier values are Real"),
        })
        .collect();
    j.insert("identifier_init".into(), Json::Object(ident));
    j.insert("elapsed_s".into(), json!(s.elapsed_s));
    Json::Object(j)
}

/// "1.23 cm" for a length in m (the unit engineers read a damper stroke in).
fn cm(x: f64) -> String {
    format!("{:.2} cm", 100.0 * x)
}

/// The coverage in words: what the records span.
pub fn coverage_text(c: &Coverage) -> String {
    let mut t = String::new();
    let levels: Vec<String> = c
        .levels
        .iter()
        .map(|l| format!("{:.2} V ({:.1} %)", l.volts, 100.0 * l.share))
        .collect();
    let _ = writeln!(
        t,
        "coverage: {} samples, {:.2} s; voltage {:.2} to {:.2} V as recorded, levels (within \
         {LEVEL_HALF_WIDTH} V): {}; the filtered voltage u (eta {:.0} 1/s) lies between the \
         levels {:.1} % of the time and is held there {:.1} %",
        c.samples,
        c.duration_s,
        c.v_range.0,
        c.v_range.1,
        if levels.is_empty() {
            "none".to_string()
        } else {
            levels.join(", ")
        },
        c.eta,
        100.0 * c.u_between_levels,
        100.0 * c.u_held_between_levels
    );
    let bins: Vec<String> = c
        .bins
        .iter()
        .map(|b| format!("{:.2}-{:.2} V {:.1}", b.lo, b.hi, 100.0 * b.held))
        .collect();
    let _ = writeln!(t, "  u held, % of the samples per bin: {}", bins.join(", "));
    let _ = writeln!(
        t,
        "  piston displacement {} to {}, velocity {:.3} to {:.3} m/s (reversing at about {:.1} Hz), \
         force {:.0} to {:.0} N",
        cm(c.x_range.0),
        cm(c.x_range.1),
        c.xd_range.0,
        c.xd_range.1,
        c.reversal_hz,
        c.f_range.0,
        c.f_range.1
    );
    t
}

/// The table `cosim fit` prints.
pub fn summary_text(s: &FitSummary) -> String {
    let mut t = String::new();
    for (k, r) in s.c.records.iter().enumerate() {
        let rec = &r.record;
        let _ = writeln!(
            t,
            "record {}: {}: {} samples, {:.2} s; fitted on t < {:.3} s ({} samples), tested on the \
             remaining {} samples",
            k + 1,
            r.name,
            rec.len(),
            rec.t[rec.len() - 1] - rec.t[0],
            rec.t[r.split],
            r.split,
            rec.len() - r.split
        );
    }
    let _ = writeln!(t, "vMax {} V", s.c.v_max);
    t.push_str(&coverage_text(&s.c.coverage));
    let several = s.c.records.len() >= 2;
    let _ = writeln!(
        t,
        "{:<42} {:>10} {:>10} {:>14} {:>16}{}",
        "model",
        "NRMSE fit",
        "NRMSE test",
        "peak err test",
        "peak |F| test",
        if several { "   NRMSE left out" } else { "" }
    );
    for m in s.c.models() {
        let (f, e) = (m.pooled(&s.c.records, false), m.pooled(&s.c.records, true));
        let left = if several && !m.left_out.is_empty() {
            format!("   {:>15.4}", m.held_out_nrmse())
        } else {
            String::new()
        };
        let _ = writeln!(
            t,
            "{:<42} {:>10.4} {:>10.4} {:>12.1} N {:>14.1} N{left}",
            m.label, f.nrmse, e.nrmse, e.peak, e.peak_measured
        );
    }
    if several {
        let _ = writeln!(
            t,
            "per record: NRMSE of its test part / of all of it with the set fitted without it"
        );
        for (k, r) in s.c.records.iter().enumerate() {
            let cells: Vec<String> =
                s.c.models()
                    .iter()
                    .map(|m| {
                        let left = m
                            .left_out
                            .get(k)
                            .map_or("-".to_string(), |l| format!("{:.4}", l.error.nrmse));
                        format!("{} {:.4} / {left}", m.label, m.judged[k].test.nrmse)
                    })
                    .collect();
            let _ = writeln!(t, "  {}: {}", r.name, cells.join("; "));
        }
    }
    let scores: Vec<String> =
        s.c.bouc_wen
            .iter()
            .map(|b| format!("{} {:.4}", b.fit.form.name(), b.model.held_out_nrmse()))
            .collect();
    let _ = writeln!(
        t,
        "voltage form: {} ({}: {}; the saturating form is taken when it is {} % lower) -> bouc_wen.ssv",
        s.c.selected().fit.form.name(),
        s.c.held_out_basis(),
        scores.join(", "),
        100.0 * SATURATING_MARGIN
    );
    for b in &s.c.bouc_wen {
        let _ = writeln!(t, "{}:", b.model.label);
        for (n, u, v) in bouc_wen_named(&b.fit.params) {
            let _ = writeln!(t, "  {n:<12} {v:>14.6e} {u}");
        }
    }
    let _ = writeln!(t, "modified LuGre, fitted:");
    for (n, u, v) in lugre_named(&s.c.lugre.params) {
        let _ = writeln!(t, "  {n:<12} {v:>14.6e} {u}");
    }
    for b in &s.c.bouc_wen {
        let _ = writeln!(
            t,
            "Bouc-Wen search, {}: {} model runs; NRMSE of each start after the search: {}",
            b.fit.form.name(),
            b.fit.evaluations,
            b.fit
                .start_nrmse
                .iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    t
}

/// Warnings to print: the coverage's, a fit that did not converge, parameters at a bound, an
/// invalid LuGre set.
pub fn warnings(s: &FitSummary) -> Vec<String> {
    let mut w = s.c.coverage.warnings(s.use_stroke, s.use_velocity);
    for b in &s.c.bouc_wen {
        let form = b.fit.form.name();
        if !b.fit.converged {
            w.push(format!(
                "the Bouc-Wen fit ({form}) did not converge: its Levenberg-Marquardt polish \
                 stopped at its iteration limit while still improving; the best set found is \
                 written (more --polish-iters may improve it)"
            ));
        }
        if !b.fit.at_bounds.is_empty() {
            w.push(format!(
                "Bouc-Wen parameters ({form}) at a bound of the search box (at the lower one, 1e-4 \
                 of the start, a parameter is effectively 0: the record shows no such term; with \
                 bw_k1 near 0, bw_x0 = -offset / bw_k1 is large and only the offset -bw_k1 bw_x0 = \
                 {:.1} N matters; at the upper one, 30 times the start, the fit wanted more): {}",
                -b.fit.params.k1 * b.fit.params.x0,
                b.fit.at_bounds.join(", ")
            ));
        }
    }
    if !s.c.lugre.valid {
        w.push(
            "the least-squares LuGre fit has a parameter <= 0 (the model does not describe \
             this record); such parameters were set to 1e-9 in lugre.ssv"
                .to_string(),
        );
    }
    w
}

/// The folder's files, for the message.
pub fn written(s: &FitSummary) -> String {
    s.files
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
