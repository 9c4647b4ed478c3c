//! `cosim run`: one closed-loop run of a plant and a controller FMU with chosen connections and
//! recorded variables, written as CSV (header row) and a JSON summary next to it.

use crate::cosim::{
    parse_connection, standard_connections, ClosedLoop, Connection, Fmu, RunOutcome, TimeGrid,
    Value,
};
use crate::metrics::rms;
use crate::motion::Motion;
use crate::report;
use semiactive::excitation::peak_abs;
use std::path::PathBuf;

/// What to run and where to write it.
#[derive(Clone, Debug)]
pub struct RunOptions {
    pub plant_fmu: PathBuf,
    pub controller_fmu: PathBuf,
    /// N of both FMUs (for the default connections and recorded variables).
    pub stories: usize,
    pub plant_parameters: Vec<(String, Value)>,
    pub controller_parameters: Vec<(String, Value)>,
    /// `FROM=TO` connections (see [`parse_connection`]); empty: the SPEC section 4 ones.
    pub connections: Vec<String>,
    /// `plant.NAME` / `ctrl.NAME`; empty: `x[i]`, `a[i]`, `f` of the plant, `v`, `f_d` of the controller.
    pub record: Vec<String>,
    /// Keep every n-th communication point.
    pub decimation: usize,
    /// The CSV; the JSON summary goes next to it.
    pub out: PathBuf,
    /// Where the communication points lie.
    pub time_grid: TimeGrid,
}

impl RunOptions {
    /// (plant -> controller, controller -> plant) connections.
    fn connections(&self) -> Result<(Vec<Connection>, Vec<Connection>), String> {
        if self.connections.is_empty() {
            return Ok(standard_connections(self.stories, None));
        }
        let mut to_ctrl = vec![];
        let mut to_plant = vec![];
        for c in &self.connections {
            let (plant_to_ctrl, conn) = parse_connection(c)?;
            if plant_to_ctrl {
                to_ctrl.push(conn)
            } else {
                to_plant.push(conn)
            }
        }
        Ok((to_ctrl, to_plant))
    }

    /// The recorded (plant names, controller names).
    fn recorded(&self) -> Result<(Vec<String>, Vec<String>), String> {
        let default: Vec<String>;
        let record = if self.record.is_empty() {
            let n = self.stories;
            default = (1..=n)
                .map(|i| format!("plant.x[{i}]"))
                .chain((1..=n).map(|i| format!("plant.a[{i}]")))
                .chain(["plant.f", "ctrl.v", "ctrl.f_d"].map(String::from))
                .collect();
            &default
        } else {
            &self.record
        };
        let mut plant = vec![];
        let mut ctrl = vec![];
        for r in record {
            if let Some(n) = r.strip_prefix("plant.") {
                plant.push(n.to_string());
            } else if let Some(n) = r.strip_prefix("ctrl.") {
                ctrl.push(n.to_string());
            } else {
                return Err(format!(
                    "recorded variable \"{r}\" must start with plant. or ctrl."
                ));
            }
        }
        Ok((plant, ctrl))
    }
}

/// Run `opts` on the ground motion `m` at the communication step `h`, write the CSV and the JSON
/// summary, and print where they are. A failure during the run keeps the rows before it.
pub fn run(opts: &RunOptions, m: &Motion, h: f64) -> Result<(), String> {
    let (to_ctrl, to_plant) = opts.connections()?;
    let mut plant = Fmu::load("plant", &opts.plant_fmu)?;
    let mut ctrl = Fmu::load("controller", &opts.controller_fmu)?;
    plant.set_parameters(&opts.plant_parameters)?;
    ctrl.set_parameters(&opts.controller_parameters)?;
    let (pr, cr) = opts.recorded()?;
    let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant)?;
    let steps = m.ag.len() as u64 / 1000;
    let pb = indicatif::ProgressBar::new(steps).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} s of simulated time ({eta} left)",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    lp.progress = Some(pb.clone());
    lp.time_grid = opts.time_grid;
    let t0 = std::time::Instant::now();
    let RunOutcome {
        record: rec,
        failure: err,
    } = lp.run(&m.ag, h, &pr, &cr, opts.decimation)?;
    pb.finish_and_clear();
    let elapsed = t0.elapsed().as_secs_f64();
    let out = &opts.out;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    report::write_record_csv(out, &rec, 1)?;
    let json = out.with_extension("json");
    let columns: serde_json::Map<String, serde_json::Value> = rec
        .columns
        .iter()
        .skip(1)
        .map(|c| {
            let v = rec.column(c).unwrap_or_default();
            let figures = serde_json::json!({"peak": peak_abs(&v), "rms": rms(&v)});
            (c.clone(), figures)
        })
        .collect();
    let mut summary = serde_json::json!({
        "ground_motion": m.name,
        "rows": rec.rows.len(),
        "elapsed_s": elapsed,
        "completed": err.is_none(),
    });
    if let Some(e) = &err {
        summary["error"] = serde_json::json!(e);
    }
    summary["columns"] = serde_json::Value::Object(columns);
    report::write_json(&json, &summary)?;
    println!(
        "{} rows in {elapsed:.2} s ({}) written to {} and {}",
        rec.rows.len(),
        m.name,
        out.display(),
        json.display()
    );
    match err {
        None => Ok(()),
        Some(e) => Err(format!(
            "{e}\n  (the rows recorded before the failure are in {})",
            out.display()
        )),
    }
}
