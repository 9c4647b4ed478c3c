//! Co-simulation of FMI 2.0 Co-Simulation FMUs loaded through the `fmi` crate, in the order of
//! SPEC section 4, with a fixed communication step.
//!
//! [`Fmu`] is one loaded instance (archive checked, extracted once per file, FMU messages kept
//! for the errors). [`ClosedLoop`] is the one stepping loop of every closed-loop run: at each
//! communication point t_k it sets ag(t_k) on the plant, reads the plant's outputs, sets the
//! controller's inputs from them (through an optional [`Measurement`] hook), reads the
//! controller's outputs (which depend on those inputs), sets the plant's inputs, records, then
//! doSteps the plant and the controller from t_k to t_(k+1), the points of its [`TimeGrid`]
//! (t_k = k h, or OSP libcosim's integer nanoseconds: [`Steps`]).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::schema::fmi2::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A value to set on a parameter or input, converted to the variable's FMI type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl std::fmt::Display for Value {
    /// The value as written on the command line: `0.1`, `-1`, `true`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
        }
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Integer(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Boolean(v)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum VarKind {
    Real,
    Integer,
    Boolean,
    Other,
}

#[derive(Clone, Debug)]
struct VarInfo {
    vr: u32,
    causality: Causality,
    kind: VarKind,
}

/// An extracted FMU archive, shared by every instance of the same file while it is unchanged
/// since it was extracted (same length and modification time), so a study of ten cases unzips
/// each FMU once.
struct CachedImport {
    path: PathBuf,
    len: u64,
    modified: std::time::SystemTime,
    import: std::sync::Arc<Fmi2Import>,
    /// The FMU's library, loaded once and held while the import is cached: every instance's own
    /// load then finds it loaded, and the library is not unloaded between the runs of a long
    /// evaluation (so what it keeps for the process, such as the controller's description with
    /// its derived defaults, is computed once, not at every fmi2Instantiate).
    _library: Option<fmi::fmi2::binding::Fmi2Binding>,
}

static IMPORTS: std::sync::Mutex<Vec<CachedImport>> = std::sync::Mutex::new(Vec::new());

/// Unload the cached FMU libraries and delete their extracted folders (the `fmi` crate's
/// temporary directories, removed when the last import is dropped). A static is never dropped, so
/// without this every process would leave its extracted FMUs in the temporary folder. Call it when
/// no [`Fmu`] is alive any more; `cosim` does before it exits.
pub fn release_imports() {
    let cached = std::mem::take(&mut *IMPORTS.lock().unwrap_or_else(|p| p.into_inner()));
    for c in cached {
        // The library first: Windows cannot delete a DLL that is still loaded.
        drop(c._library);
        drop(c.import);
    }
}

fn shared_import(name: &str, path: &Path) -> Result<std::sync::Arc<Fmi2Import>, String> {
    if !path.exists() {
        return Err(format!(
            "{name}: FMU file {} does not exist",
            path.display()
        ));
    }
    let meta = std::fs::metadata(path)
        .map_err(|e| format!("{name}: cannot read {}: {e}", path.display()))?;
    let path = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let (len, modified) = (meta.len(), meta.modified().unwrap_or(std::time::UNIX_EPOCH));
    let mut cache = IMPORTS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(hit) = cache
        .iter()
        .find(|c| c.path == path && c.len == len && c.modified == modified)
    {
        return Ok(hit.import.clone());
    }
    cache.retain(|c| c.path != path);
    crate::archive::check_archive(&path).map_err(|e| format!("{name}: {e}"))?;
    let import = import_for_this_platform(&path)
        .map_err(|e| format!("{name}: cannot load {}: {e}", path.display()))?;
    let library = import
        .model_description()
        .co_simulation
        .as_ref()
        .and_then(|cs| import.binding(&cs.model_identifier).ok());
    let import = std::sync::Arc::new(import);
    cache.push(CachedImport {
        path,
        len,
        modified,
        import: import.clone(),
        _library: library,
    });
    Ok(import)
}

/// The `binaries/` folder of this platform, as the `fmi` crate loads it.
fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("windows", _) => "win64",
        ("macos", _) => "darwin64",
        _ => "linux64",
    }
}

/// Import an FMU with only this platform's binaries unpacked: the archive's other entries are
/// copied as they are stored (no inflating) into an archive in memory without the other
/// platforms' `binaries/` folders, which the `fmi` crate then extracts. The project's FMUs carry
/// binaries for three platforms (5.5 MB compressed, 14.6 MB inflated, of which this platform's
/// library is 2 MB), and inflating all of them was 61 % of a short `cosim run`.
fn import_for_this_platform(path: &Path) -> Result<Fmi2Import, String> {
    let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut archive =
        zip::ZipArchive::new(std::io::BufReader::new(file)).map_err(|e| e.to_string())?;
    let own = format!("binaries/{}/", platform_folder());
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for i in 0..archive.len() {
        let entry = archive.by_index_raw(i).map_err(|e| e.to_string())?;
        let name = entry.name();
        if name.starts_with("binaries/") && !name.starts_with(&own) {
            continue;
        }
        out.raw_copy_file(entry).map_err(|e| e.to_string())?;
    }
    let bytes = out.finish().map_err(|e| e.to_string())?.into_inner();
    fmi::import::new(std::io::Cursor::new(bytes)).map_err(|e| e.to_string())
}

/// N of a plant or controller FMU: how many of the variables x[1], x[2], ... it has.
fn count_stories(has: impl Fn(&str) -> bool) -> usize {
    (1..).take_while(|i| has(&format!("x[{i}]"))).count()
}

/// One loaded, instantiated FMU.
pub struct Fmu {
    pub name: String,
    pub path: PathBuf,
    _import: std::sync::Arc<Fmi2Import>,
    inst: InstanceCS,
    vars: HashMap<String, VarInfo>,
    /// The Real outputs, in the order of the model description.
    real_outputs: Vec<String>,
}

/// An error of an FMI call, with what the FMU logged about it.
fn fmi_err(fmu: &str, what: &str, t: Option<f64>, e: impl std::fmt::Display) -> String {
    let said = crate::fmulog::take(fmu);
    let said = if said.is_empty() {
        String::new()
    } else {
        format!("; the FMU said: {}", said.join(" | "))
    };
    match t {
        Some(t) => format!("{fmu}: {what} failed at t = {t}: {e}{said}"),
        None => format!("{fmu}: {what} failed: {e}{said}"),
    }
}

impl Fmu {
    pub fn load(name: &str, path: &Path) -> Result<Fmu, String> {
        crate::fmulog::init();
        let import = shared_import(name, path)?;
        let md = import.model_description();
        let real_outputs = md
            .model_variables
            .variables
            .iter()
            .filter(|v| {
                v.causality == Causality::Output
                    && matches!(v.elem, ScalarVariableElement::Real { .. })
            })
            .map(|v| v.name.clone())
            .collect();
        let vars =
            md.model_variables
                .variables
                .iter()
                .map(|v| {
                    let kind = match v.elem {
                        ScalarVariableElement::Real { .. } => VarKind::Real,
                        ScalarVariableElement::Integer { .. }
                        | ScalarVariableElement::Enumeration => VarKind::Integer,
                        ScalarVariableElement::Boolean { .. } => VarKind::Boolean,
                        _ => VarKind::Other,
                    };
                    (
                        v.name.clone(),
                        VarInfo {
                            vr: v.value_reference,
                            causality: v.causality.clone(),
                            kind,
                        },
                    )
                })
                .collect();
        let inst = import
            .instantiate_cs(name, false, false)
            .map_err(|e| fmi_err(name, "fmi2Instantiate", None, e))?;
        Ok(Fmu {
            name: name.to_string(),
            path: path.to_path_buf(),
            _import: import,
            inst,
            vars,
            real_outputs,
        })
    }

    fn var(&self, name: &str) -> Result<&VarInfo, String> {
        self.vars.get(name).ok_or_else(|| {
            format!(
                "{}: no variable named \"{name}\" in {}",
                self.name,
                self.path.display()
            )
        })
    }

    /// The value reference of a Real variable with one of `causalities`.
    pub fn real_vr(&self, name: &str, causalities: &[Causality]) -> Result<u32, String> {
        let v = self.var(name)?;
        if v.kind != VarKind::Real {
            return Err(format!("{}: \"{name}\" is not a Real variable", self.name));
        }
        if !causalities.contains(&v.causality) {
            return Err(format!(
                "{}: \"{name}\" has causality {:?}, expected one of {causalities:?}",
                self.name, v.causality
            ));
        }
        Ok(v.vr)
    }

    pub fn has(&self, name: &str) -> bool {
        self.vars.contains_key(name)
    }

    /// The number of stories N: the plant's outputs and the controller's inputs are x[1..N].
    pub fn stories(&self) -> usize {
        count_stories(|n| self.has(n))
    }

    /// The names of the Real outputs, in the order of the model description.
    pub fn real_outputs(&self) -> &[String] {
        &self.real_outputs
    }

    /// Set a parameter (before initialization) by name, converted to its type.
    pub fn set_parameter(&mut self, name: &str, value: Value) -> Result<(), String> {
        let v = self.var(name)?.clone();
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(format!(
                "{}: \"{name}\" is a {:?} variable, not a parameter or input",
                self.name, v.causality
            ));
        }
        let r = match (v.kind, value) {
            (VarKind::Real, Value::Real(x)) => self.inst.set_real(&[v.vr], &[x]).map(|_| ()),
            (VarKind::Real, Value::Integer(x)) => {
                self.inst.set_real(&[v.vr], &[x as f64]).map(|_| ())
            }
            (VarKind::Integer, Value::Integer(x)) => {
                self.inst.set_integer(&[v.vr], &[x]).map(|_| ())
            }
            (VarKind::Boolean, Value::Boolean(x)) => {
                self.inst.set_boolean(&[v.vr], &[x as i32]).map(|_| ())
            }
            (k, val) => {
                return Err(format!(
                    "{}: \"{name}\" is of type {k:?}, cannot take {val}",
                    self.name
                ))
            }
        };
        r.map_err(|e| {
            fmi_err(
                &self.name,
                &format!("setting the {:?} parameter {name} = {value}", v.kind),
                None,
                e,
            )
        })
    }

    /// Set every (name, value) of `list` in order, as [`Fmu::set_parameter`] does.
    pub fn set_parameters<S: AsRef<str>>(&mut self, list: &[(S, Value)]) -> Result<(), String> {
        list.iter()
            .try_for_each(|(name, v)| self.set_parameter(name.as_ref(), *v))
    }

    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64], t: f64) -> Result<(), String> {
        self.inst
            .get_real(vrs, out)
            .map(|_| ())
            .map_err(|e| fmi_err(&self.name, "fmi2GetReal", Some(t), e))
    }

    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64], t: f64) -> Result<(), String> {
        self.inst
            .set_real(vrs, values)
            .map(|_| ())
            .map_err(|e| fmi_err(&self.name, "fmi2SetReal", Some(t), e))
    }

    pub fn initialize(&mut self, start: f64) -> Result<(), String> {
        self.initialize_with_inputs(start, &[], &[])
    }

    /// Initialize with the Real inputs `vrs` set to `values` in initialization mode (so the
    /// outputs at `start` are computed with them).
    pub fn initialize_with_inputs(
        &mut self,
        start: f64,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), String> {
        let n = self.name.clone();
        self.inst
            .setup_experiment(None, start, None)
            .map_err(|e| fmi_err(&n, "fmi2SetupExperiment", None, e))?;
        Common::enter_initialization_mode(&mut self.inst)
            .map_err(|e| fmi_err(&n, "fmi2EnterInitializationMode", None, e))?;
        if !vrs.is_empty() {
            self.inst
                .set_real(vrs, values)
                .map_err(|e| fmi_err(&n, "setting the inputs", None, e))?;
        }
        Common::exit_initialization_mode(&mut self.inst)
            .map_err(|e| fmi_err(&n, "fmi2ExitInitializationMode", None, e))?;
        Ok(())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.inst
            .do_step(t, h, true)
            .map(|_| ())
            .map_err(|e| fmi_err(&self.name, "fmi2DoStep", Some(t), e))
    }

    pub fn terminate(&mut self) {
        let _ = Common::terminate(&mut self.inst);
    }
}

/// A connection `from` (an output of the plant or the controller) -> `to` (an input of the other).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub from: String,
    pub to: String,
}

impl Connection {
    pub fn new(from: &str, to: &str) -> Self {
        Connection {
            from: from.into(),
            to: to.into(),
        }
    }
}

/// Parse `plant.NAME=ctrl.NAME` or `ctrl.NAME=plant.NAME` into a connection of the right
/// direction: `Ok((true, c))` for plant -> controller, `Ok((false, c))` for controller -> plant.
pub fn parse_connection(s: &str) -> Result<(bool, Connection), String> {
    let (from, to) = s
        .split_once('=')
        .ok_or_else(|| format!("connection \"{s}\" is not FROM=TO (e.g. plant.f=ctrl.f_meas)"))?;
    let side = |x: &str| -> Result<(bool, String), String> {
        if let Some(n) = x.strip_prefix("plant.") {
            Ok((true, n.to_string()))
        } else if let Some(n) = x.strip_prefix("ctrl.") {
            Ok((false, n.to_string()))
        } else {
            Err(format!(
                "connection \"{s}\": \"{x}\" must start with plant. or ctrl."
            ))
        }
    };
    let (fp, f) = side(from.trim())?;
    let (tp, t) = side(to.trim())?;
    if fp == tp {
        return Err(format!("connection \"{s}\" joins an FMU to itself"));
    }
    Ok((fp, Connection { from: f, to: t }))
}

/// The plant-controller connections of SPEC section 4 for an N-story structure, with the
/// controller's output `to_plant` ("v", or "f_d" / "f_sa" into `f_act` for the ideal cases).
/// The controller gets the states `x[i]`, `xd[i]` (full-state feedback), the measured force (`f`,
/// in the ideal cases `f_total`), and the absolute floor accelerations `a[i]` (what its Kalman
/// filter reads with `feedback = kalman`,
/// SPEC section 7), so either feedback runs on the same connections.
pub fn standard_connections(n: usize, ideal: Option<&str>) -> (Vec<Connection>, Vec<Connection>) {
    let mut to_ctrl: Vec<Connection> = (1..=n)
        .flat_map(|i| {
            [
                Connection::new(&format!("x[{i}]"), &format!("x[{i}]")),
                Connection::new(&format!("xd[{i}]"), &format!("xd[{i}]")),
            ]
        })
        .collect();
    // The force the controller measures is the one acting at the isolation layer: with the ideal
    // actuator the damper force f (0 there) plus f_act (the Kalman filter's known input).
    let force = if ideal.is_some() { "f_total" } else { "f" };
    to_ctrl.push(Connection::new(force, "f_meas"));
    to_ctrl.extend((1..=n).map(|i| Connection::new(&format!("a[{i}]"), &format!("a[{i}]"))));
    let to_plant = match ideal {
        None => vec![Connection::new("v", "v")],
        Some(out) => vec![Connection::new(out, "f_act")],
    };
    (to_ctrl, to_plant)
}

/// What the controller gets of the plant's outputs. At every communication point k the values
/// read from the plant for the plant -> controller connections (in the order of the connections)
/// pass through `measure` before they are set on the controller, so that a test can corrupt them
/// (sensor noise, delay) inside the one stepping loop. Without one the controller gets them as
/// they are.
pub trait Measurement: Send {
    fn measure(&mut self, k: usize, values: &mut [f64]);
}

/// Where a run's communication points lie.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum TimeGrid {
    /// t_k = k h, every doStep h (this master's own grid)
    #[default]
    Exact,
    /// OSP libcosim's clock: k h in integer nanoseconds, t_k = ns / 1e9, each doStep
    /// t_(k+1) - t_k; h must be a whole number of nanoseconds
    Nanoseconds,
}

/// The communication points t_0, t_1, ... of a run with step h on a [`TimeGrid`]: the one place
/// every runner takes t_k and the k-th doStep's step size from (the ground motion's samples stay
/// indexed by k).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steps {
    h: f64,
    /// The step in integer nanoseconds on [`TimeGrid::Nanoseconds`].
    h_ns: Option<i64>,
}

impl Steps {
    /// The grid of step `h`; on [`TimeGrid::Nanoseconds`] an error unless `h` is a whole number
    /// of nanoseconds (the count converts back to the very step given).
    pub fn new(grid: TimeGrid, h: f64) -> Result<Steps, String> {
        let h_ns = match grid {
            TimeGrid::Exact => None,
            TimeGrid::Nanoseconds => {
                let ns = (h * 1e9).round();
                if !(ns >= 1.0 && ns < 2f64.powi(53) && ns / 1e9 == h) {
                    return Err(format!(
                        "the step {h} s is not a whole number of nanoseconds, which the \
                         nanosecond time grid needs (libcosim's clock counts integer ns; \
                         the nearest: {} s)",
                        ns.max(1.0) / 1e9
                    ));
                }
                Some(ns as i64)
            }
        };
        Ok(Steps { h, h_ns })
    }

    /// t_k: k h, or on the nanosecond grid (k h) ns converted as libcosim's
    /// `to_double_time_point` does (a `duration<double>` cast: the count divided by 1e9).
    pub fn time(&self, k: usize) -> f64 {
        match self.h_ns {
            None => k as f64 * self.h,
            // i128: k h in ns cannot overflow (i64 would after 292 years of simulated time).
            Some(ns) => (k as i128 * ns as i128) as f64 / 1e9,
        }
    }

    /// The step of the doStep from t_k: h, or on the nanosecond grid t_(k+1) - t_k (libcosim's
    /// `to_double_duration`), which differs from h in the last bits at most points.
    pub fn step(&self, k: usize) -> f64 {
        match self.h_ns {
            None => self.h,
            Some(_) => self.time(k + 1) - self.time(k),
        }
    }
}

/// A closed-loop run of a plant FMU and a controller FMU.
pub struct ClosedLoop {
    pub plant: Fmu,
    pub controller: Fmu,
    to_ctrl: (Vec<u32>, Vec<u32>),
    to_plant: (Vec<u32>, Vec<u32>),
    ag_vr: u32,
    buf: Vec<f64>,
    /// Advanced by one every 1000 communication points, if set.
    pub progress: Option<indicatif::ProgressBar>,
    /// Applied to the measurements on their way to the controller, if set.
    pub measurement: Option<Box<dyn Measurement>>,
    /// Where the communication points lie ([`TimeGrid::Exact`] unless set).
    pub time_grid: TimeGrid,
}

/// Recorded trajectories: one row per communication point, columns named.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Record {
    /// An empty record with the columns `time`, `ag`, `plant.NAME` for each of `plant_rec` and
    /// `ctrl.NAME` for each of `ctrl_rec`.
    pub fn new<S: AsRef<str>>(plant_rec: &[S], ctrl_rec: &[S]) -> Record {
        Record {
            columns: ["time".to_string(), "ag".into()]
                .into_iter()
                .chain(plant_rec.iter().map(|s| format!("plant.{}", s.as_ref())))
                .chain(ctrl_rec.iter().map(|s| format!("ctrl.{}", s.as_ref())))
                .collect(),
            rows: vec![],
        }
    }

    /// Append the row of a sample.
    pub fn push(&mut self, s: &Sample) {
        let mut row = Vec::with_capacity(2 + s.plant.len() + s.controller.len());
        row.push(s.t);
        row.push(s.ag);
        row.extend_from_slice(s.plant);
        row.extend_from_slice(s.controller);
        self.rows.push(row);
    }

    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }
}

/// What a [`ClosedLoop::run`] recorded and, if it stopped early, why.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunOutcome {
    pub record: Record,
    pub failure: Option<String>,
}

impl RunOutcome {
    /// The record of a run that went to the end, the failure of one that did not.
    pub fn complete(self) -> Result<Record, String> {
        match self.failure {
            None => Ok(self.record),
            Some(e) => Err(e),
        }
    }
}

/// The recorded values at one communication point: the true plant values (whatever the
/// controller measured) and the controller's, after both FMUs' inputs are set for the step.
#[derive(Clone, Copy, Debug)]
pub struct Sample<'a> {
    pub k: usize,
    pub t: f64,
    pub ag: f64,
    pub plant: &'a [f64],
    pub controller: &'a [f64],
}

impl ClosedLoop {
    /// Check every connection (names, causalities, types) and build the loop. Parameters are
    /// set on the FMUs before [`ClosedLoop::run`] initializes them.
    pub fn new(
        plant: Fmu,
        controller: Fmu,
        to_ctrl: &[Connection],
        to_plant: &[Connection],
    ) -> Result<Self, String> {
        let out = [Causality::Output];
        let inp = [Causality::Input];
        let mut a = (vec![], vec![]);
        for c in to_ctrl {
            a.0.push(plant.real_vr(&c.from, &out)?);
            a.1.push(controller.real_vr(&c.to, &inp)?);
        }
        let mut b = (vec![], vec![]);
        for c in to_plant {
            b.0.push(controller.real_vr(&c.from, &out)?);
            b.1.push(plant.real_vr(&c.to, &inp)?);
        }
        let ag_vr = plant.real_vr("ag", &inp)?;
        let n = a.0.len().max(b.0.len());
        Ok(ClosedLoop {
            plant,
            controller,
            to_ctrl: a,
            to_plant: b,
            ag_vr,
            buf: vec![0.0; n],
            progress: None,
            measurement: None,
            time_grid: TimeGrid::Exact,
        })
    }

    /// Run from t = 0 over the samples of `ag` (step h), recording `plant_rec` and `ctrl_rec`
    /// (output names) at every `decimation`-th communication point. A failure during the run
    /// (any FMU status worse than warning) keeps the rows recorded up to it in the [`RunOutcome`]
    /// ([`RunOutcome::complete`] turns it into an error); `Err` only for a failure before the first
    /// step (a variable that does not exist, a failed initialization). The FMUs are terminated
    /// and freed however the run ends.
    pub fn run<S: AsRef<str>>(
        &mut self,
        ag: &[f64],
        h: f64,
        plant_rec: &[S],
        ctrl_rec: &[S],
        decimation: usize,
    ) -> Result<RunOutcome, String> {
        let mut rec = Record::new(plant_rec, ctrl_rec);
        let err = self.run_each(
            ag.iter().copied(),
            h,
            plant_rec,
            ctrl_rec,
            decimation,
            |s| {
                rec.push(s);
                Ok(())
            },
        )?;
        Ok(RunOutcome {
            record: rec,
            failure: err,
        })
    }

    /// The stepping loop of every run (SPEC section 4), from t = 0 with one communication point
    /// per sample of `ag` (step h, on [`ClosedLoop::time_grid`]; `Err` for a step that grid
    /// cannot take): hand each `decimation`-th point's values of `plant_rec` and
    /// `ctrl_rec` to `on_sample` instead of keeping them. Returns the failure during the run (of
    /// an FMU or of `on_sample`), `Err` only for one before the first step. The FMUs are
    /// terminated and freed however the run ends.
    pub fn run_each<S: AsRef<str>>(
        &mut self,
        ag: impl IntoIterator<Item = f64>,
        h: f64,
        plant_rec: &[S],
        ctrl_rec: &[S],
        decimation: usize,
        mut on_sample: impl FnMut(&Sample) -> Result<(), String>,
    ) -> Result<Option<String>, String> {
        let any = [
            Causality::Output,
            Causality::Input,
            Causality::Parameter,
            Causality::CalculatedParameter,
        ];
        let p_vrs: Vec<u32> = plant_rec
            .iter()
            .map(|n| self.plant.real_vr(n.as_ref(), &any))
            .collect::<Result<_, _>>()?;
        let c_vrs: Vec<u32> = ctrl_rec
            .iter()
            .map(|n| self.controller.real_vr(n.as_ref(), &any))
            .collect::<Result<_, _>>()?;
        let steps = Steps::new(self.time_grid, h)?;
        self.initialize()?;
        let mut pv = vec![0.0; p_vrs.len()];
        let mut cv = vec![0.0; c_vrs.len()];
        let decimation = decimation.max(1);
        let mut ag = ag.into_iter().peekable();
        let result = (|| -> Result<(), String> {
            let mut k = 0;
            while let Some(a) = ag.next() {
                let t = steps.time(k);
                self.exchange(k, t, a)?;
                if k % decimation == 0 {
                    self.plant.get_reals(&p_vrs, &mut pv, t)?;
                    self.controller.get_reals(&c_vrs, &mut cv, t)?;
                    on_sample(&Sample {
                        k,
                        t,
                        ag: a,
                        plant: &pv,
                        controller: &cv,
                    })?;
                }
                if ag.peek().is_none() {
                    break;
                }
                if k % 1000 == 999 {
                    if let Some(pb) = &self.progress {
                        pb.inc(1);
                    }
                }
                self.advance(t, steps.step(k))?;
                k += 1;
            }
            Ok(())
        })();
        self.terminate();
        Ok(result.err())
    }

    /// Initialize both FMUs at t = 0 with the parameters set on them; if either fails, both are
    /// terminated.
    pub fn initialize(&mut self) -> Result<(), String> {
        let r = self
            .plant
            .initialize(0.0)
            .and_then(|_| self.controller.initialize(0.0));
        if r.is_err() {
            self.terminate();
        }
        r
    }

    /// Communication point k at time t (SPEC section 4): set ag(t) on the plant, read the
    /// plant's outputs, set the controller's inputs from them (through the measurement hook),
    /// read the controller's outputs and set the plant's inputs from them.
    pub fn exchange(&mut self, k: usize, t: f64, ag: f64) -> Result<(), String> {
        self.plant.set_reals(&[self.ag_vr], &[ag], t)?;
        let n = self.to_ctrl.0.len();
        self.plant
            .get_reals(&self.to_ctrl.0, &mut self.buf[..n], t)?;
        if let Some(m) = &mut self.measurement {
            m.measure(k, &mut self.buf[..n]);
        }
        self.controller
            .set_reals(&self.to_ctrl.1, &self.buf[..n], t)?;
        let m = self.to_plant.0.len();
        self.controller
            .get_reals(&self.to_plant.0, &mut self.buf[..m], t)?;
        self.plant.set_reals(&self.to_plant.1, &self.buf[..m], t)
    }

    /// doStep the plant, then the controller, from t to t + h.
    pub fn advance(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.plant.do_step(t, h)?;
        self.controller.do_step(t, h)
    }

    /// Terminate both FMUs (they are freed when the loop is dropped).
    pub fn terminate(&mut self) {
        self.plant.terminate();
        self.controller.terminate();
    }
}
