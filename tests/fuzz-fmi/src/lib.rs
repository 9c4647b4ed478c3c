//! Call-sequence fuzzing of FMI 2.0 Co-Simulation FMUs through their C interface.
//!
//! Each sequence picks one FMU, instantiates one or two instances (after, sometimes, a refused
//! fmi2Instantiate), makes random FMI calls with random arguments on them in whatever state they
//! are, then frees every FMU state and instance. Each call's outcome is predicted by an oracle of
//! the FMI 2.0 Co-Simulation rules (state machine of section 4.2.4, value references, variable
//! causality/variability/initial, ranges, step arguments, FMU states) and checked:
//!
//! - an illegal call returns fmi2Error (fmi2Discard for an unavailable status kind) and logs an
//!   error (a discard message) for that instance through the logger callback;
//! - a legal call returns fmi2OK and logs no error (fmi2DoStep may also return fmi2Discard with a
//!   logged reason, and fmi2ExitInitializationMode after changed parameters may refuse them);
//! - no call panics inside the FMU (a contained panic is logged as "internal error") or crashes.
//!
//! Left out, as the standard leaves their outcome undefined: freeing an instance or an FMU state
//! twice, freed or garbage pointers, an FMU state of another FMU, and arrays shorter than their
//! length argument.
//!
//! Every sequence has its own ChaCha8 stream seeded from (campaign seed, sequence index), so a
//! failure is reproduced by `fuzz-fmi --seed S --first K --sequences 1`.
//!
//! Layout: this file holds the oracle's states and expectations, one sequence ([`campaign`] runs
//! them) and the check of each call; the calls, one family per module, are methods of the same
//! sequence: `arguments.rs` (random value references, values, lengths), `get_set.rs`, `state.rs`
//! (setup, initialization, terminate, reset, status), `step.rs`, `fmu_state.rs` and
//! `instance.rs` (instantiate, free, debug logging, platform).

#![allow(non_upper_case_globals)] // the FMI C constants (fmi2OK, ...) in patterns

mod arguments;
pub mod fmu;
mod fmu_state;
mod get_set;
mod instance;
mod state;
mod step;

use fmi2_export::testing;
use fmi2_export::types::*;
use fmu::{Fmu, Ty, Var};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::path::Path;
use std::ptr::{null, null_mut};

/// The FMI 2.0 Co-Simulation states the oracle tracks (no asynchronous steps).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    /// Entered only by a contained panic (a bug the campaign reports).
    Error,
}

use St::*;

// FMI 2.0 section 4.2.4: where each function may be called.
const ANY: &[St] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const GET: &[St] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const SET: &[St] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[St] = &[StepComplete, StepFailed, Terminated];
const TERMINATE: &[St] = &[StepComplete, StepFailed];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Expect {
    Ok,
    Error,
    Discard,
    OkOrDiscard,
    /// Model-dependent: fmi2ExitInitializationMode after parameters were changed.
    OkOrError,
}

impl Expect {
    fn allows(self, s: fmi2Status) -> bool {
        match self {
            Expect::Ok => s == fmi2OK,
            Expect::Error => s == fmi2Error,
            Expect::Discard => s == fmi2Discard,
            Expect::OkOrDiscard => s == fmi2OK || s == fmi2Discard,
            Expect::OkOrError => s == fmi2OK || s == fmi2Error,
        }
    }
}

/// What the oracle keeps of an FMU state (fmi2GetFMUstate) to predict fmi2SetFMUstate.
#[derive(Clone, Copy, Debug)]
struct Saved {
    st: St,
    time: f64,
    perturbed: bool,
}

struct Inst {
    c: fmi2Component,
    name: CString,
    st: St,
    time: f64,
    start: f64,
    stop: Option<f64>,
    /// Parameters or inputs hold values other than their start values.
    perturbed: bool,
    /// Whether the logStatusDiscard category is on (discard messages are then required).
    discard_logged: bool,
}

impl Inst {
    fn saved(&self) -> Saved {
        Saved {
            st: self.st,
            time: self.time,
            perturbed: self.perturbed,
        }
    }
}

/// Campaign settings.
#[derive(Clone, Debug)]
pub struct Config {
    pub seed: u64,
    /// Index of the first sequence (to reproduce one sequence of a campaign).
    pub first: u64,
    pub sequences: u64,
    /// Calls per sequence (random up to this many).
    pub calls: usize,
    /// Also try extreme step sizes (1e15 .. f64::MAX) besides the huge ones (10 .. 1e7), and
    /// extreme input values (+-1e300, +-f64::MAX) besides the large ones (1e30, -1e15).
    pub extreme: bool,
}

/// Campaign results.
#[derive(Debug, Default)]
pub struct Report {
    pub sequences: u64,
    pub calls: u64,
    /// Calls per fault class ("legal" for calls without a fault).
    pub classes: BTreeMap<String, u64>,
    /// Calls per oracle state (calls on a live instance).
    pub states: BTreeMap<String, u64>,
    /// Results per status.
    pub statuses: BTreeMap<String, u64>,
    /// Model-dependent outcomes seen (fmi2DoStep discards, refused initializations).
    pub model_dependent: BTreeMap<String, u64>,
    pub failures: Vec<String>,
}

impl Report {
    pub fn ok(&self) -> bool {
        self.failures.is_empty()
    }

    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} sequences, {} FMI calls, {} failures\n",
            self.sequences,
            self.calls,
            self.failures.len()
        );
        s += "calls per fault class:\n";
        for (k, v) in &self.classes {
            s += &format!("  {k:<28} {v}\n");
        }
        s += "calls per state of the instance:\n";
        for (k, v) in &self.states {
            s += &format!("  {k:<28} {v}\n");
        }
        s += "results:\n";
        for (k, v) in &self.statuses {
            s += &format!("  {k:<28} {v}\n");
        }
        s += "model-dependent outcomes:\n";
        for (k, v) in &self.model_dependent {
            s += &format!("  {k:<28} {v}\n");
        }
        for f in self.failures.iter().take(30) {
            s += &format!("FAILURE: {f}\n");
        }
        s
    }
}

fn status_name(s: fmi2Status) -> String {
    match s {
        fmi2OK => "fmi2OK".into(),
        fmi2Warning => "fmi2Warning".into(),
        fmi2Discard => "fmi2Discard".into(),
        fmi2Error => "fmi2Error".into(),
        fmi2Fatal => "fmi2Fatal".into(),
        fmi2Pending => "fmi2Pending".into(),
        s => format!("status {s}"),
    }
}

/// Serialized FMU states kept between sequences, per FMU, with what the oracle knows of them.
type BytesPool = Vec<(Vec<u8>, Saved)>;

struct Seq<'a> {
    fmus: &'a [Fmu],
    f: usize,
    rng: ChaCha8Rng,
    insts: Vec<Inst>,
    /// Live FMU states of this sequence (all of FMU `f`).
    states: Vec<(fmi2FMUstate, Saved)>,
    pools: &'a mut [BytesPool],
    report: &'a mut Report,
    tag: String,
    k: usize,
    extreme: bool,
    trace: bool,
}

/// Why a call is illegal: the first fault found names the class.
#[derive(Default)]
struct Why(Option<&'static str>);

impl Why {
    fn add(&mut self, class: &'static str) {
        if self.0.is_none() {
            self.0 = Some(class);
        }
    }
    fn class(&self) -> &'static str {
        self.0.unwrap_or("legal")
    }
    fn illegal(&self) -> bool {
        self.0.is_some()
    }
    /// What the standard requires of a call with this fault, or of a legal one.
    fn expect(&self) -> Expect {
        if self.illegal() {
            Expect::Error
        } else {
            Expect::Ok
        }
    }
}

/// `p`, or a null pointer for a call that passes one on purpose (a null-pointer fault).
fn or_null<T>(null: bool, p: *mut T) -> *mut T {
    if null {
        null_mut()
    } else {
        p
    }
}

/// FMI 2.0 rules for fmi2Set* on `var` in state `st` (Table of section 2.2.7 and 4.2.4).
fn settable(var: &Var, st: St) -> bool {
    if !matches!(var.causality.as_str(), "parameter" | "input") || var.variability == "constant" {
        return false;
    }
    let input = var.causality == "input";
    match st {
        Instantiated | InitializationMode => {
            input || matches!(var.initial.as_str(), "exact" | "approx")
        }
        StepComplete => input || var.variability == "tunable",
        _ => false,
    }
}

impl Seq<'_> {
    fn fmu(&self) -> &Fmu {
        &self.fmus[self.f]
    }

    /// Check one call's outcome against the expectation and the instance's log.
    fn check(
        &mut self,
        i: Option<usize>,
        what: &str,
        class: &str,
        expect: Expect,
        got: fmi2Status,
    ) {
        self.k += 1;
        self.report.calls += 1;
        if self.trace {
            println!(
                "{} call {} {}: {what} [{class}] -> {}",
                self.tag,
                self.k,
                self.fmus[self.f].name,
                status_name(got)
            );
        }
        *self.report.classes.entry(class.to_string()).or_default() += 1;
        *self.report.statuses.entry(status_name(got)).or_default() += 1;
        let (name, discard_logged, st) = match i {
            Some(i) => {
                let inst = &self.insts[i];
                (
                    Some(inst.name.to_str().unwrap().to_string()),
                    inst.discard_logged,
                    Some(inst.st),
                )
            }
            None => (None, false, None),
        };
        if let Some(st) = st {
            *self.report.states.entry(format!("{st:?}")).or_default() += 1;
        }
        let msgs = name
            .as_deref()
            .map(testing::take_messages)
            .unwrap_or_default();
        let errors: Vec<&str> = msgs
            .iter()
            .filter(|m| m.level == log::Level::Error)
            .map(|m| m.text.as_str())
            .collect();
        let mut problems = Vec::new();
        if !expect.allows(got) {
            problems.push(format!("expected {expect:?}, got {}", status_name(got)));
        }
        if name.is_some() {
            if got == fmi2Error && errors.is_empty() {
                problems.push("fmi2Error without a logged error message".into());
            }
            if got == fmi2OK && !errors.is_empty() {
                problems.push("fmi2OK but an error was logged".into());
            }
            if got == fmi2Discard
                && discard_logged
                && !msgs.iter().any(|m| m.level == log::Level::Trace)
            {
                problems.push("fmi2Discard without a logged reason".into());
            }
        }
        if let Some(p) = msgs
            .iter()
            .find(|m| m.text.contains("internal error (panic"))
        {
            problems.push(format!("panic inside the FMU: {}", p.text));
            if let Some(i) = i {
                self.insts[i].st = Error; // where the FMU now is
            }
        }
        if !problems.is_empty() {
            self.report.failures.push(format!(
                "{} call {} {}: {what} in state {st:?} [{class}]: {}; logged: {:?}",
                self.tag,
                self.k,
                self.fmu().name,
                problems.join("; "),
                msgs.iter()
                    .map(|m| format!("{:?} {}", m.level, m.text))
                    .collect::<Vec<_>>()
            ));
        }
    }

    fn model_dependent(&mut self, what: &str) {
        *self
            .report
            .model_dependent
            .entry(what.to_string())
            .or_default() += 1;
    }

    fn run(&mut self, calls: usize) {
        self.platform();
        if self.rng.gen_bool(0.5) {
            self.bad_instantiate();
        }
        let n = if self.rng.gen_bool(0.3) { 2 } else { 1 };
        for k in 0..n {
            if !self.instantiate(k) {
                return;
            }
        }
        let calls = self.rng.gen_range(calls / 2..=calls);
        for _ in 0..calls {
            if self.insts.is_empty() {
                break;
            }
            let i = self.inst_index();
            let st = self.insts[i].st;
            // Weights favour the calls that move the state machine forward, so that every
            // state is reached often.
            let forward = match st {
                Instantiated => "setup_enter",
                InitializationMode => "exit",
                StepComplete => "step",
                StepFailed => "failed",
                _ => "",
            };
            let r = self.rng.gen_range(0..100);
            match r {
                0..=11 => match forward {
                    "setup_enter" => {
                        if self.rng.gen_bool(0.5) {
                            self.setup_experiment(i)
                        } else {
                            self.simple(i, "enter")
                        }
                    }
                    "exit" => self.simple(i, "exit"),
                    "step" => self.do_step(i),
                    "failed" => match self.rng.gen_range(0..4) {
                        0 => self.status(i),
                        1 => self.get(i, Ty::Real),
                        2 => self.simple(i, "terminate"),
                        _ => self.do_step(i),
                    },
                    _ => self.simple(i, "reset"),
                },
                12..=21 => self.do_step(i),
                22..=24 => self.setup_experiment(i),
                25..=27 => self.simple(i, "enter"),
                28..=30 => self.simple(i, "exit"),
                31..=32 => self.simple(i, "terminate"),
                33..=34 => self.simple(i, "reset"),
                35..=42 => self.set(i, Ty::Real),
                43..=45 => self.set(i, Ty::Integer),
                46..=47 => self.set(i, Ty::Boolean),
                48 => self.set(i, Ty::String),
                49..=55 => self.get(i, Ty::Real),
                56..=58 => self.get(i, Ty::Integer),
                59..=60 => self.get(i, Ty::Boolean),
                61 => self.get(i, Ty::String),
                62..=65 => self.get_state(i),
                66..=69 => self.set_state(i),
                70..=72 => self.free_state(i),
                73..=76 => self.serialize(i),
                77..=80 => self.deserialize(i),
                81..=84 => self.status(i),
                85..=87 => self.unsupported(i),
                88..=90 => self.debug_logging(i),
                91..=92 => self.null_component(),
                93 => {
                    if self.insts.len() > 1 || self.rng.gen_bool(0.3) {
                        self.free_state_all(i, false);
                        self.free_instance(i);
                    }
                }
                _ => self.get(i, Ty::Real),
            }
        }
        if let Some(i) = (!self.insts.is_empty()).then_some(0) {
            self.free_state_all(i, true);
        }
        while !self.insts.is_empty() {
            let i = self.inst_index();
            self.free_instance(i);
        }
    }
}

/// Open the FMUs `names` (file stems) in `dir`, with the [`CAMPAIGN_STARTS`] of those among them.
pub fn open_fmus(dir: &Path, names: &[&str]) -> Result<Vec<Fmu>, String> {
    names
        .iter()
        .map(|n| {
            let p = dir.join(format!("{n}.fmu"));
            if !p.exists() {
                return Err(format!(
                    "{} is missing: run `cargo run --release -p packer` first",
                    p.display()
                ));
            }
            let mut fmu = Fmu::open(&p)?;
            for (_, name, value) in CAMPAIGN_STARTS.iter().filter(|(f, _, _)| f == n) {
                fmu.set_start(name, *value)?;
            }
            Ok(fmu)
        })
        .collect()
}

/// Start values the campaigns give (FMU, Real parameter, value; [`Fmu::set_start`]): a
/// GroundMotion of 2 s instead of 60. Its samples, made at each initialization (1200 cosines at
/// 60 001 points by default), took 10.3 s of the 300-sequence campaign's 10.8 s natively and
/// most of its 12 minutes under valgrind, in arithmetic the campaign does not test; with 2 s
/// the campaign takes 0.5 s natively.
pub const CAMPAIGN_STARTS: &[(&str, &str, f64)] = &[("GroundMotion", "duration", 2.0)];

/// Run a campaign over `fmus` (sequence k uses FMU k mod len).
pub fn campaign(fmus: &[Fmu], cfg: &Config) -> Report {
    // The log collector is one per process and keyed by instance name, and two campaigns with
    // the same seed name their instances alike (and both log as "(unnamed)" for a bad
    // fmi2Instantiate): run concurrently (cargo test's threads), each would read or drain the
    // other's messages. One campaign at a time owns the collector.
    static ONE_CAMPAIGN_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _owner = ONE_CAMPAIGN_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    testing::init();
    let mut report = Report::default();
    let mut pools: Vec<BytesPool> = fmus.iter().map(|_| Vec::new()).collect();
    for s in cfg.first..cfg.first + cfg.sequences {
        let seq_seed = cfg.seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ s;
        let mut seq = Seq {
            fmus,
            f: (s % fmus.len() as u64) as usize,
            rng: ChaCha8Rng::seed_from_u64(seq_seed),
            insts: Vec::new(),
            states: Vec::new(),
            pools: &mut pools,
            report: &mut report,
            tag: format!("s{}q{s}", cfg.seed),
            k: 0,
            extreme: cfg.extreme,
            trace: std::env::var_os("FUZZ_FMI_TRACE").is_some(),
        };
        seq.run(cfg.calls);
        report.sequences += 1;
    }
    report
}

/// The default FMU folder of this workspace (where the packer writes).
pub fn default_fmu_dir() -> std::path::PathBuf {
    project_data::fmu_dir()
}

/// The FMUs fuzzed by default: the plant, the controller and the damper alone.
pub const DEFAULT_FMUS: &[&str] = &[
    "IsolatedStructure",
    "MRDamperController",
    "MRDamper",
    "GroundMotion",
];
