//! `cosim fit`: characterize a damper from a measured record. Both damper models are fitted on
//! the first part of the record and judged on the rest (`semiactive::damper::characterize`);
//! the results go into one folder:
//!
//! ```text
//! bouc_wen.ssv     damperModel = 2, the 14 bw_* parameters, vMax  (plant / MRDamper names)
//! lugre.ssv        damperModel = 1, sigma0a ... Fc, vMax          (plant / MRDamper names)
//! identifier.ssv   sigma1, sigma0a_init ... Fc_init from the LuGre fit (controller names)
//! report.json      the figures: NRMSE and peak error on each part, parameters with units
//! fit.png          measured and modelled force of the test part against time and velocity
//! ```
//!
//! Each `.ssv` is what `cosim run` / `cosim study` take with `--params FILE` (see
//! [`crate::params`]).

use crate::cosim::Value;
use crate::ssp::ssv_text;
use semiactive::damper::characterize::{
    bouc_wen_named, fit_bouc_wen, fit_lugre_model, judge, lugre_named, split_index, BoucWenFit,
    FitOptions, Judged, LuGreModelFit,
};
use semiactive::damper::fit::{CsvLayout, DamperRecord, ForceError};
use semiactive::damper::{BoucWenParams, Damper, DamperModel};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Integrator tolerances of the judged runs (the record's own noise is far above them).
const JUDGE_TOL: f64 = 1e-7;

/// What to fit and where to write it.
#[derive(Clone, Debug)]
pub struct FitRequest {
    pub record: PathBuf,
    pub layout: CsvLayout,
    /// `vMax` of the fitted sets \[V\]; `None`: the record's largest voltage.
    pub v_max: Option<f64>,
    pub options: FitOptions,
    pub out: PathBuf,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

/// One model's outcome.
#[derive(Clone, Debug)]
pub struct ModelOutcome {
    pub label: &'static str,
    pub damper: Damper,
    pub judged: Judged,
}

/// What [`fit`] computed and wrote.
#[derive(Clone, Debug)]
pub struct FitSummary {
    pub record: DamperRecord,
    pub split: usize,
    pub v_max: f64,
    pub bouc_wen: BoucWenFit,
    pub lugre: LuGreModelFit,
    /// Fitted Bouc-Wen, fitted LuGre, and Spencer's published set (for comparison).
    pub models: [ModelOutcome; 3],
    pub files: Vec<PathBuf>,
    pub elapsed_s: f64,
}

/// Read and check the record, fit both models, write the folder; see the module doc.
pub fn fit(req: &FitRequest) -> Result<FitSummary, String> {
    let t0 = std::time::Instant::now();
    let text = std::fs::read_to_string(&req.record)
        .map_err(|e| format!("cannot read {}: {e}", req.record.display()))?;
    let what = req.record.display();
    let rec = DamperRecord::read_csv(&text, &req.layout).map_err(|e| format!("{what}: {e}"))?;
    rec.check(&req.layout).map_err(|e| format!("{what}: {e}"))?;
    let v_max = match req.v_max {
        Some(v) => v,
        None => rec.v.iter().fold(0.0f64, |m, &v| m.max(v)),
    };
    if !(v_max > 0.0 && v_max.is_finite()) {
        return Err(format!(
            "{what}: the voltage is never above 0 V, so its effect on the damper cannot be \
             fitted (or give --v-max > 0)"
        ));
    }
    let split = split_index(rec.len(), req.options.fit_fraction)?;
    let fit_part = rec.slice(0, split);
    let opts = FitOptions {
        v_max,
        ..req.options.clone()
    };

    let bar = indicatif::ProgressBar::new(
        opts.starts as u64 * opts.search_iters * 13 / 10 + opts.polish_iters * 14,
    )
    .with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/~{len} Bouc-Wen model runs ({elapsed}, {eta} left)",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    if !req.progress {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let bw = fit_bouc_wen(&fit_part, &opts, &|n| bar.set_position(n));
    bar.finish_and_clear();
    let bw = bw.map_err(|e| format!("{what}: {e}"))?;
    let lg = fit_lugre_model(&fit_part, v_max);

    let judge_model = |label: &'static str, damper: Damper, v_max: f64| {
        judge(&damper, &rec, split, v_max, JUDGE_TOL, JUDGE_TOL)
            .map(|judged| ModelOutcome {
                label,
                damper,
                judged,
            })
            .map_err(|e| format!("{label}: {e}"))
    };
    let models = [
        judge_model(
            "Spencer Bouc-Wen, fitted",
            Damper::BoucWen(bw.params),
            v_max,
        )?,
        judge_model("modified LuGre, fitted", Damper::LuGre(lg.params), v_max)?,
        judge_model(
            "Spencer Bouc-Wen, published parameters",
            Damper::BoucWen(BoucWenParams::SPENCER_1997),
            v_max,
        )?,
    ];

    std::fs::create_dir_all(&req.out)
        .map_err(|e| format!("cannot create {}: {e}", req.out.display()))?;
    let mut files = vec![];
    let source = format!("fitted by cosim fit to {}", req.record.display());
    let mut write = |name: &str, text: String| -> Result<(), String> {
        let path = req.out.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        files.push(path);
        Ok(())
    };
    write(
        "bouc_wen.ssv",
        ssv_text(
            "bouc_wen",
            &format!("Spencer Bouc-Wen damper {source}"),
            &bouc_wen_set(&bw.params, v_max),
        )?,
    )?;
    write(
        "lugre.ssv",
        ssv_text(
            "lugre",
            &format!("modified LuGre damper {source}"),
            &lugre_set(&lg, v_max),
        )?,
    )?;
    write(
        "identifier.ssv",
        ssv_text(
            "identifier",
            &format!("the controller's identifier initial values, from the LuGre damper {source}"),
            &identifier_set(&lg),
        )?,
    )?;
    let elapsed_s = t0.elapsed().as_secs_f64();
    let mut summary = FitSummary {
        record: rec,
        split,
        v_max,
        bouc_wen: bw,
        lugre: lg,
        models,
        files,
        elapsed_s,
    };
    let png = req.out.join("fit.png");
    crate::plots::write_fit_plot(&png, &req.record.display().to_string(), &summary)?;
    summary.files.push(png);
    let json = req.out.join("report.json");
    std::fs::write(&json, report_json(req, &summary))
        .map_err(|e| format!("cannot write {}: {e}", json.display()))?;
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

/// The plant / MRDamper parameters of the fitted Bouc-Wen damper.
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

fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        "null".into()
    }
}

fn json_str(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

fn error_json(e: &ForceError) -> String {
    format!(
        "{{\"nrmse\": {}, \"rms_N\": {}, \"peak_error_N\": {}, \"peak_measured_N\": {}}}",
        json_num(e.nrmse),
        json_num(e.rms),
        json_num(e.peak),
        json_num(e.peak_measured)
    )
}

fn params_json(named: &[(&str, &str, f64)]) -> String {
    let body: Vec<String> = named
        .iter()
        .map(|(n, u, v)| {
            format!(
                "{}: {{\"value\": {}, \"unit\": {}}}",
                json_str(n),
                json_num(*v),
                json_str(u)
            )
        })
        .collect();
    format!("{{{}}}", body.join(", "))
}

/// `report.json`: a fixed shape written by hand, like `report::write_summary_json`.
fn report_json(req: &FitRequest, s: &FitSummary) -> String {
    let r = &s.record;
    let o = &req.options;
    let mut j = String::from("{\n");
    let _ = writeln!(
        j,
        "  \"record\": {},",
        json_str(&req.record.display().to_string())
    );
    let _ = writeln!(
        j,
        "  \"samples\": {}, \"fit_samples\": {}, \"test_samples\": {},",
        r.len(),
        s.split,
        r.len() - s.split
    );
    let _ = writeln!(
        j,
        "  \"fit_part_s\": [{}, {}], \"test_part_s\": [{}, {}],",
        json_num(r.t[0]),
        json_num(r.t[s.split - 1]),
        json_num(r.t[s.split]),
        json_num(r.t[r.len() - 1])
    );
    let _ = writeln!(j, "  \"vMax_V\": {},", json_num(s.v_max));
    let _ = writeln!(
        j,
        "  \"options\": {{\"fit_fraction\": {}, \"starts\": {}, \"seed\": {}, \"search_iters\": {}, \
         \"polish_iters\": {}, \"search_decimation\": {}, \"fit_n\": {}, \"relTol\": {}, \"absTol\": {}}},",
        json_num(o.fit_fraction),
        o.starts,
        o.seed,
        o.search_iters,
        o.polish_iters,
        o.search_decimation,
        o.fit_n,
        json_num(o.rel_tol),
        json_num(o.abs_tol)
    );
    let bw = &s.bouc_wen;
    let starts: Vec<String> = bw.start_nrmse.iter().map(|x| json_num(*x)).collect();
    let at_bounds: Vec<String> = bw.at_bounds.iter().map(|n| json_str(n)).collect();
    let _ = writeln!(
        j,
        "  \"bouc_wen\": {{\"converged\": {}, \"evaluations\": {}, \"fit_nrmse_at_fit_tolerance\": {}, \
         \"start_nrmse\": [{}], \"at_bounds\": [{}], \"force_scale_of_start\": {}, \"offset_N\": {},\n    \"fit\": {}, \"test\": {},\n    \"parameters\": {}}},",
        bw.converged,
        bw.evaluations,
        json_num(bw.fit_nrmse),
        starts.join(", "),
        at_bounds.join(", "),
        json_num(bw.force_scale),
        json_num(-bw.params.k1 * bw.params.x0),
        error_json(&s.models[0].judged.fit),
        error_json(&s.models[0].judged.test),
        params_json(&bouc_wen_named(&bw.params))
    );
    let lg = &s.lugre;
    let _ = writeln!(
        j,
        "  \"lugre\": {{\"valid\": {}, \"fit_rms_residual_N\": {},\n    \"fit\": {}, \"test\": {},\n    \"parameters\": {}}},",
        lg.valid,
        json_num(lg.rms_residual),
        error_json(&s.models[1].judged.fit),
        error_json(&s.models[1].judged.test),
        params_json(&lugre_named(&lg.params))
    );
    let _ = writeln!(
        j,
        "  \"published_bouc_wen\": {{\"fit\": {}, \"test\": {}}},",
        error_json(&s.models[2].judged.fit),
        error_json(&s.models[2].judged.test)
    );
    let ident: Vec<String> = identifier_set(lg)
        .iter()
        .map(|(n, v)| match v {
            Value::Real(x) => format!("{}: {}", json_str(n), json_num(*x)),
            _ => unreachable!("identifier values are Real"),
        })
        .collect();
    let _ = writeln!(j, "  \"identifier_init\": {{{}}},", ident.join(", "));
    let _ = writeln!(j, "  \"elapsed_s\": {}", json_num(s.elapsed_s));
    j.push_str("}\n");
    j
}

/// The table `cosim fit` prints.
pub fn summary_text(s: &FitSummary) -> String {
    let r = &s.record;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "record: {} samples, {:.2} s; fitted on t < {:.3} s ({} samples), tested on the remaining {} \
         samples; vMax {} V",
        r.len(),
        r.t[r.len() - 1] - r.t[0],
        r.t[s.split],
        s.split,
        r.len() - s.split,
        s.v_max
    );
    let _ = writeln!(
        t,
        "{:<42} {:>10} {:>10} {:>14} {:>16}",
        "model", "NRMSE fit", "NRMSE test", "peak err test", "peak |F| test"
    );
    for m in &s.models {
        let (f, e) = (&m.judged.fit, &m.judged.test);
        let _ = writeln!(
            t,
            "{:<42} {:>10.4} {:>10.4} {:>12.1} N {:>14.1} N",
            m.label, f.nrmse, e.nrmse, e.peak, e.peak_measured
        );
    }
    let _ = writeln!(t, "Spencer Bouc-Wen, fitted:");
    for (n, u, v) in bouc_wen_named(&s.bouc_wen.params) {
        let _ = writeln!(t, "  {n:<12} {v:>14.6e} {u}");
    }
    let _ = writeln!(t, "modified LuGre, fitted:");
    for (n, u, v) in lugre_named(&s.lugre.params) {
        let _ = writeln!(t, "  {n:<12} {v:>14.6e} {u}");
    }
    let bw = &s.bouc_wen;
    let _ = writeln!(
        t,
        "Bouc-Wen search: {} model runs; NRMSE of each start after the search: {}",
        bw.evaluations,
        bw.start_nrmse
            .iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    t
}

/// Warnings to print: a fit that did not converge, parameters at a bound, an invalid LuGre set.
pub fn warnings(s: &FitSummary) -> Vec<String> {
    let mut w = vec![];
    if !s.bouc_wen.converged {
        w.push(
            "the Bouc-Wen fit did not converge: its Levenberg-Marquardt polish stopped at its \
             iteration limit while still improving; the best set found is written (more \
             --polish-iters may improve it)"
                .to_string(),
        );
    }
    if !s.bouc_wen.at_bounds.is_empty() {
        w.push(format!(
            "Bouc-Wen parameters at a bound of the search box (at the lower one, 1e-4 of the \
             start, a parameter is effectively 0: the record shows no such term; with bw_k1 \
             near 0, bw_x0 = -offset / bw_k1 is large and only the offset -bw_k1 bw_x0 = {:.1} N \
             matters): {}",
            -s.bouc_wen.params.k1 * s.bouc_wen.params.x0,
            s.bouc_wen.at_bounds.join(", ")
        ));
    }
    if !s.lugre.valid {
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
