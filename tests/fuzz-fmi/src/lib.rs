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

#![allow(non_upper_case_globals)] // the FMI C constants (fmi2OK, ...) in patterns

pub mod fmu;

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

    // ---- argument generators ----

    /// A value reference: mostly one of a variable of type family `ty`, sometimes of another
    /// type or unknown. Returns the vr and the fault it carries.
    fn pick_vr(&mut self, ty: Ty, why: &mut Why) -> u32 {
        let r: f64 = self.rng.gen();
        let vars = &self.fmus[self.f].vars;
        let max_vr = vars.iter().map(|v| v.vr).max().unwrap_or(0);
        if r < 0.06 {
            why.add("unknown_vr");
            *[max_vr + 1, max_vr + 1000, u32::MAX, u32::MAX - 1]
                .choose(&mut self.rng)
                .unwrap()
        } else if r < 0.12 {
            let other: Vec<u32> = vars
                .iter()
                .filter(|v| v.ty.family() != ty)
                .map(|v| v.vr)
                .collect();
            if other.is_empty() {
                why.add("unknown_vr");
                max_vr + 1
            } else {
                why.add("wrong_type_vr");
                *other.choose(&mut self.rng).unwrap()
            }
        } else {
            let same: Vec<u32> = vars
                .iter()
                .filter(|v| v.ty.family() == ty)
                .map(|v| v.vr)
                .collect();
            match same.choose(&mut self.rng) {
                Some(vr) => *vr,
                None => {
                    why.add("unknown_vr"); // no variable of this type (String)
                    max_vr + 1
                }
            }
        }
    }

    /// A value reference of a variable that is likely settable now.
    fn pick_settable_vr(&mut self, ty: Ty, st: St, why: &mut Why) -> u32 {
        if self.rng.gen_bool(0.25) {
            return self.pick_vr(ty, why);
        }
        let vars = &self.fmus[self.f].vars;
        let ok: Vec<u32> = vars
            .iter()
            .filter(|v| v.ty.family() == ty && settable(v, st))
            .map(|v| v.vr)
            .collect();
        match ok.choose(&mut self.rng) {
            Some(vr) => *vr,
            None => self.pick_vr(ty, why),
        }
    }

    /// A value for `var` (or for an unknown vr), with the fault it carries and whether it
    /// perturbs the model (a parameter off its start value, an extreme input).
    fn pick_value(&mut self, var: Option<&Var>, why: &mut Why) -> (f64, bool) {
        let r: f64 = self.rng.gen();
        let Some(var) = var else {
            return (self.rng.gen_range(-10.0..10.0), false);
        };
        let start = var.start.unwrap_or(0.0);
        let integral = matches!(var.ty, Ty::Integer | Ty::Enumeration | Ty::Boolean);
        if var.ty == Ty::Real && r < 0.08 {
            why.add("non_finite_value");
            return (
                *[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN]
                    .choose(&mut self.rng)
                    .unwrap(),
                false,
            );
        }
        if r < 0.16 && (var.min.is_some() || var.max.is_some()) && var.ty != Ty::Boolean {
            let v = match (var.min, var.max) {
                (Some(_), Some(hi)) if self.rng.gen_bool(0.5) => hi + (hi.abs() * 0.5).max(1.0),
                (Some(lo), _) => lo - (lo.abs() * 0.5).max(1.0),
                (None, Some(hi)) => hi + (hi.abs() * 0.5).max(1.0),
                (None, None) => unreachable!(),
            };
            let v = if integral { v.round() } else { v };
            if !var.accepts(v) {
                why.add("out_of_range_value");
                return (v, false);
            }
        }
        if var.ty == Ty::Boolean {
            let v = *[0.0, 1.0, 1.0, 7.0, -1.0].choose(&mut self.rng).unwrap();
            return (v, (v != 0.0) != (start != 0.0));
        }
        if integral {
            let lo = var.min.unwrap_or(start - 3.0);
            let hi = var.max.unwrap_or(start + 3.0).max(lo);
            let v = if self.rng.gen_bool(0.5) {
                start
            } else {
                self.rng.gen_range(lo..=hi).round()
            };
            return (v, v != start);
        }
        if var.causality == "input" {
            // Any finite value is legal for an input without a range; some are extreme.
            let r: f64 = self.rng.gen();
            let special: &[f64] = if self.extreme {
                &[1e300, -1e300, f64::MAX, f64::MIN, 1e30, -1e15, 5e-324, -0.0]
            } else {
                &[1e30, -1e15, 1e6, -1e6, 5e-324, -0.0]
            };
            let v = if r < 0.15 {
                *special.choose(&mut self.rng).unwrap()
            } else if r < 0.3 {
                start
            } else {
                self.rng.gen_range(-2.0..2.0) * [0.1, 1.0, 10.0].choose(&mut self.rng).unwrap()
            };
            let v = match (var.min, var.max) {
                (Some(lo), Some(hi)) => v.clamp(lo, hi),
                (Some(lo), None) => v.max(lo),
                (None, Some(hi)) => v.min(hi),
                _ => v,
            };
            return (v, v.abs() > 1e3);
        }
        // A parameter: its start value, or a value near it within range.
        let v = if self.rng.gen_bool(0.6) {
            start
        } else {
            let v = start * (1.0 + self.rng.gen_range(-0.05..0.05));
            let v = match var.min {
                Some(lo) if v < lo => lo,
                _ => v,
            };
            match var.max {
                Some(hi) if v > hi => hi,
                _ => v,
            }
        };
        (v, v != start)
    }

    fn pick_len(&mut self) -> usize {
        *[0, 1, 1, 1, 2, 3, 5, 8].choose(&mut self.rng).unwrap()
    }

    fn inst_index(&mut self) -> usize {
        self.rng.gen_range(0..self.insts.len())
    }

    // ---- the calls ----

    fn get(&mut self, i: usize, ty: Ty) {
        let st = self.insts[i].st;
        let c = self.insts[i].c;
        let mut why = Why::default();
        let n = self.pick_len();
        let vrs: Vec<u32> = (0..n).map(|_| self.pick_vr(ty, &mut why)).collect();
        let null_vr = n > 0 && self.rng.gen_bool(0.05);
        let null_val = n > 0 && !null_vr && self.rng.gen_bool(0.05);
        let mut stray = Why::default();
        if null_vr || null_val {
            stray.add("null_pointer");
        } else if !GET.contains(&st) {
            stray.add("wrong_state");
        }
        let why = if stray.illegal() { stray } else { why };
        let vp = if null_vr { null() } else { vrs.as_ptr() };
        let api = &self.fmus[self.f].api;
        let mut reals = vec![f64::NAN; n];
        let mut ints = vec![-7i32; n];
        let mut strs = vec![null::<c_char>(); n];
        // SAFETY: arrays of length n or null (with the null fault recorded).
        let got = unsafe {
            match ty {
                Ty::Real => (api.get_real)(
                    c,
                    vp,
                    n,
                    if null_val {
                        null_mut()
                    } else {
                        reals.as_mut_ptr()
                    },
                ),
                Ty::Integer => (api.get_integer)(
                    c,
                    vp,
                    n,
                    if null_val {
                        null_mut()
                    } else {
                        ints.as_mut_ptr()
                    },
                ),
                Ty::Boolean => (api.get_boolean)(
                    c,
                    vp,
                    n,
                    if null_val {
                        null_mut()
                    } else {
                        ints.as_mut_ptr()
                    },
                ),
                _ => (api.get_string)(
                    c,
                    vp,
                    n,
                    if null_val {
                        null_mut()
                    } else {
                        strs.as_mut_ptr()
                    },
                ),
            }
        };
        let expect = if why.illegal() {
            Expect::Error
        } else {
            Expect::Ok
        };
        self.check(
            Some(i),
            &format!("fmi2Get{ty:?}({vrs:?}, null_vr={null_vr}, null_value={null_val})"),
            why.class(),
            expect,
            got,
        );
        if got == fmi2OK && ty == Ty::Boolean && ints.iter().any(|&b| b != 0 && b != 1) {
            self.report
                .failures
                .push(format!("{} fmi2GetBoolean returned {ints:?}", self.tag));
        }
    }

    fn set(&mut self, i: usize, ty: Ty) {
        let st = self.insts[i].st;
        let c = self.insts[i].c;
        let mut why = Why::default();
        let n = self.pick_len();
        let mut vrs = Vec::with_capacity(n);
        let mut vals = Vec::with_capacity(n);
        let mut perturbed = false;
        let mut state_fault = false;
        for _ in 0..n {
            let vr = self.pick_settable_vr(ty, st, &mut why);
            let var = self.fmus[self.f].var(vr).cloned();
            let (v, p) = self.pick_value(var.as_ref(), &mut why);
            match &var {
                Some(var) if var.ty.family() == ty && ty != Ty::String => {
                    if !settable(var, st) {
                        if SET.contains(&st) {
                            why.add("not_settable");
                        } else {
                            state_fault = true;
                        }
                    }
                    // The value as the FMU receives it through the C type of the family.
                    let seen = match ty {
                        Ty::Real => v,
                        Ty::Boolean => ((v as i32) != 0) as i32 as f64,
                        _ => (v as i32) as f64,
                    };
                    if !var.accepts(seen) {
                        why.add("bad_value");
                    }
                }
                _ => why.add(if var.is_none() {
                    "unknown_vr"
                } else {
                    "wrong_type_vr"
                }),
            }
            perturbed |= p;
            vrs.push(vr);
            vals.push(v);
        }
        let null_vr = n > 0 && self.rng.gen_bool(0.05);
        let null_val = n > 0 && !null_vr && self.rng.gen_bool(0.05);
        let mut stray = Why::default();
        if null_vr || null_val {
            stray.add("null_pointer");
        } else if !SET.contains(&st) || state_fault {
            stray.add("wrong_state");
        }
        let why = if stray.illegal() { stray } else { why };
        let vp = if null_vr { null() } else { vrs.as_ptr() };
        let reals = vals.clone();
        let ints: Vec<i32> = vals.iter().map(|&v| v as i32).collect();
        let strings: Vec<CString> = (0..n)
            .map(|k| CString::new(format!("s{k}")).unwrap())
            .collect();
        let sptrs: Vec<fmi2String> = strings.iter().map(|s| s.as_ptr()).collect();
        let api = &self.fmus[self.f].api;
        // SAFETY: arrays of length n or null (with the null fault recorded).
        let got = unsafe {
            match ty {
                Ty::Real => {
                    (api.set_real)(c, vp, n, if null_val { null() } else { reals.as_ptr() })
                }
                Ty::Integer => {
                    (api.set_integer)(c, vp, n, if null_val { null() } else { ints.as_ptr() })
                }
                Ty::Boolean => {
                    (api.set_boolean)(c, vp, n, if null_val { null() } else { ints.as_ptr() })
                }
                _ => (api.set_string)(c, vp, n, if null_val { null() } else { sptrs.as_ptr() }),
            }
        };
        let expect = if why.illegal() {
            Expect::Error
        } else {
            Expect::Ok
        };
        self.check(
            Some(i),
            &format!("fmi2Set{ty:?}({vrs:?}, {vals:?}, null_vr={null_vr}, null_value={null_val})"),
            why.class(),
            expect,
            got,
        );
        if got == fmi2OK {
            self.insts[i].perturbed |= perturbed;
        }
    }

    fn setup_experiment(&mut self, i: usize) {
        let st = self.insts[i].st;
        let mut why = Why::default();
        let tol_def = self.rng.gen_bool(0.5);
        let mut tol = *[1e-6, 1e-4, 1e-3].choose(&mut self.rng).unwrap();
        if !tol_def && self.rng.gen_bool(0.3) {
            tol = f64::NAN; // ignored when not defined: legal
        } else if tol_def && self.rng.gen_bool(0.15) {
            tol = *[0.0, -1e-3, f64::NAN, f64::INFINITY]
                .choose(&mut self.rng)
                .unwrap();
            why.add("bad_setup_args");
        }
        let mut start = *[0.0, 0.0, 0.0, 1.5, -3.0, 1e3]
            .choose(&mut self.rng)
            .unwrap();
        if self.rng.gen_bool(0.1) {
            start = *[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]
                .choose(&mut self.rng)
                .unwrap();
            why.add("bad_setup_args");
        }
        let stop_def = self.rng.gen_bool(0.4);
        let mut stop = start
            + *[0.0, 0.005, 0.05, 1.0, 100.0]
                .choose(&mut self.rng)
                .unwrap();
        if !stop_def && self.rng.gen_bool(0.3) {
            stop = f64::NAN; // ignored when not defined: legal
        } else if stop_def && self.rng.gen_bool(0.15) {
            stop = *[start - 1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY]
                .choose(&mut self.rng)
                .unwrap();
            if !(start.is_finite() && stop.is_finite() && stop >= start) {
                why.add("bad_setup_args");
            }
        }
        if st != Instantiated {
            why = Why(Some("wrong_state"));
        }
        let api = &self.fmus[self.f].api;
        let c = self.insts[i].c;
        // SAFETY: plain values.
        let got =
            unsafe { (api.setup_experiment)(c, tol_def as i32, tol, start, stop_def as i32, stop) };
        let expect = if why.illegal() {
            Expect::Error
        } else {
            Expect::Ok
        };
        self.check(
            Some(i),
            &format!("fmi2SetupExperiment({tol_def}, {tol}, {start}, {stop_def}, {stop})"),
            why.class(),
            expect,
            got,
        );
        if got == fmi2OK {
            let inst = &mut self.insts[i];
            inst.start = start;
            inst.time = start;
            inst.stop = stop_def.then_some(stop);
        }
    }

    fn simple(&mut self, i: usize, which: &str) {
        let inst = &self.insts[i];
        let (st, c) = (inst.st, inst.c);
        let api = &self.fmus[self.f].api;
        let (allowed, f): (&[St], unsafe extern "C" fn(fmi2Component) -> fmi2Status) = match which {
            "enter" => (&[Instantiated], api.enter_initialization_mode),
            "exit" => (&[InitializationMode], api.exit_initialization_mode),
            "terminate" => (TERMINATE, api.terminate),
            _ => (ANY, api.reset),
        };
        // SAFETY: a live instance.
        let got = unsafe { f(c) };
        let legal = allowed.contains(&st);
        let expect = match (legal, which) {
            (false, _) => Expect::Error,
            (true, "exit") if inst.perturbed => Expect::OkOrError,
            _ => Expect::Ok,
        };
        self.check(
            Some(i),
            which,
            if legal { "legal" } else { "wrong_state" },
            expect,
            got,
        );
        if legal && which == "exit" && got == fmi2Error {
            self.model_dependent("exit_init_refused_params");
        }
        if got == fmi2OK {
            let inst = &mut self.insts[i];
            match which {
                "enter" => inst.st = InitializationMode,
                "exit" => {
                    inst.st = StepComplete;
                    inst.time = inst.start;
                }
                "terminate" => inst.st = Terminated,
                _ => {
                    inst.st = Instantiated;
                    inst.time = 0.0;
                    inst.start = 0.0;
                    inst.stop = None;
                    inst.perturbed = false;
                }
            }
        }
    }

    fn do_step(&mut self, i: usize) {
        let inst = &self.insts[i];
        let (st, c, time, stop) = (inst.st, inst.c, inst.time, inst.stop);
        let mut why = Why::default();
        let mut t = time;
        let mut h = *[1e-3, 1e-3, 1e-4, 5e-3, 0.02]
            .choose(&mut self.rng)
            .unwrap();
        if let Some(stop) = stop {
            if t + h > stop {
                h = stop - t;
            }
        }
        let r: f64 = self.rng.gen();
        if r < 0.08 {
            h = *[
                0.0,
                -0.0,
                -1e-3,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::MIN,
                -f64::MIN_POSITIVE,
            ]
            .choose(&mut self.rng)
            .unwrap();
            why.add("bad_step_size");
        } else if r < 0.14 {
            // Off by more than the FMU's tolerance (1e-9 relative to max(|time|, 1)).
            let scale = time.abs().max(1.0);
            t = *[
                time + 0.5 * scale,
                time - 1e-3 * scale,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                time + 1e-6 * scale,
            ]
            .choose(&mut self.rng)
            .unwrap();
            why.add("bad_communication_point");
        } else if r < 0.17 {
            // Within the FMU's documented tolerance (1e-9 relative): legal.
            t = time + 1e-12 * time.abs().max(1.0);
        } else if r < 0.2 {
            let huge: &[f64] = if self.extreme {
                &[10.0, 1e3, 1e7, 1e15, 1e50, 1e100, 1e200, 1e300, f64::MAX]
            } else {
                &[10.0, 1e3, 1e7]
            };
            h = *huge.choose(&mut self.rng).unwrap();
            why.add("huge_step");
        } else if r < 0.23 {
            if let Some(stop) = stop {
                h = stop - t + 1.0;
                why.add("past_stop_time");
            }
        }
        if h <= 0.0 && !why.illegal() {
            why.add("past_stop_time"); // at the stop time already: no step left
        }
        if st != StepComplete {
            why = Why(Some("wrong_state"));
        }
        let past_stop = stop.is_some_and(|s| t + h > s + 1e-9 * s.abs().max(1.0));
        let expect = match why.class() {
            "legal" => Expect::OkOrDiscard,
            "huge_step" if !past_stop => Expect::OkOrDiscard,
            _ => Expect::Error,
        };
        let api = &self.fmus[self.f].api;
        let no_prior = self.rng.gen_bool(0.5) as i32;
        // SAFETY: plain values.
        let got = unsafe { (api.do_step)(c, t, h, no_prior) };
        self.check(
            Some(i),
            &format!("fmi2DoStep({t}, {h})"),
            why.class(),
            expect,
            got,
        );
        match got {
            fmi2OK if expect != Expect::Error => self.insts[i].time = t + h,
            fmi2Discard => {
                self.model_dependent(&format!("do_step_discard[{}]", why.class()));
                self.insts[i].st = StepFailed;
                // Discards are rare: keep the step-failed state so fmi2SetFMUstate can return there.
                if self.rng.gen_bool(0.7) {
                    self.get_state(i);
                }
            }
            _ => {}
        }
    }

    fn status(&mut self, i: usize) {
        let inst = &self.insts[i];
        let (st, c, time) = (inst.st, inst.c, inst.time);
        let kind: fmi2StatusKind = *[0, 1, 2, 2, 3, 3, 4, 99, u32::MAX]
            .choose(&mut self.rng)
            .unwrap();
        let which = self.rng.gen_range(0..5);
        let null_val = self.rng.gen_bool(0.1);
        let api = &self.fmus[self.f].api;
        let mut s: fmi2Status = 77;
        let mut r = f64::NAN;
        let mut n: i32 = -5;
        let mut p: fmi2String = null();
        // SAFETY: value points to a local of the right type, or is null.
        let (got, available) = unsafe {
            match which {
                0 => (
                    (api.get_status)(c, kind, if null_val { null_mut() } else { &mut s }),
                    false,
                ),
                1 => (
                    (api.get_real_status)(c, kind, if null_val { null_mut() } else { &mut r }),
                    kind == fmi2LastSuccessfulTime,
                ),
                2 => (
                    (api.get_integer_status)(c, kind, if null_val { null_mut() } else { &mut n }),
                    false,
                ),
                3 => (
                    (api.get_boolean_status)(c, kind, if null_val { null_mut() } else { &mut n }),
                    kind == fmi2Terminated,
                ),
                _ => (
                    (api.get_string_status)(c, kind, if null_val { null_mut() } else { &mut p }),
                    false,
                ),
            }
        };
        let (class, expect) = if !STATUS.contains(&st) {
            ("wrong_state", Expect::Error)
        } else if null_val {
            ("null_pointer", Expect::Error)
        } else if available {
            ("legal", Expect::Ok)
        } else {
            ("unavailable_status_kind", Expect::Discard)
        };
        self.check(
            Some(i),
            &format!("fmi2Get*Status#{which}(kind={kind}, null={null_val})"),
            class,
            expect,
            got,
        );
        if got == fmi2OK && which == 1 && r != time {
            self.report.failures.push(format!(
                "{} fmi2LastSuccessfulTime = {r}, expected {time}",
                self.tag
            ));
        }
        if got == fmi2OK && which == 3 && n != fmi2False {
            self.report.failures.push(format!(
                "{} fmi2Terminated = {n}, expected fmi2False",
                self.tag
            ));
        }
    }

    fn unsupported(&mut self, i: usize) {
        let c = self.insts[i].c;
        let which = self.rng.gen_range(0..4);
        let vr = [0u32, 1];
        let order = [1i32, 1];
        let dv = [1.0f64, 2.0];
        let mut out = [0.0f64; 2];
        let n = self.rng.gen_range(0..3usize).min(2);
        let nulls = self.rng.gen_bool(0.5);
        let api = &self.fmus[self.f].api;
        // SAFETY: arrays of length >= n, or null (the FMU must not read them).
        let got = unsafe {
            match which {
                0 => (api.get_directional_derivative)(
                    c,
                    if nulls { null() } else { vr.as_ptr() },
                    n,
                    vr.as_ptr(),
                    n,
                    dv.as_ptr(),
                    if nulls { null_mut() } else { out.as_mut_ptr() },
                ),
                1 => (api.set_real_input_derivatives)(
                    c,
                    vr.as_ptr(),
                    n,
                    if nulls { null() } else { order.as_ptr() },
                    dv.as_ptr(),
                ),
                2 => (api.get_real_output_derivatives)(
                    c,
                    vr.as_ptr(),
                    n,
                    order.as_ptr(),
                    if nulls { null_mut() } else { out.as_mut_ptr() },
                ),
                _ => (api.cancel_step)(c),
            }
        };
        self.check(
            Some(i),
            &format!("unsupported function #{which}"),
            "unsupported_function",
            Expect::Error,
            got,
        );
    }

    fn debug_logging(&mut self, i: usize) {
        let c = self.insts[i].c;
        let on = self.rng.gen_bool(0.5);
        let cats = self.fmus[self.f].categories.clone();
        let mut names: Vec<CString> = Vec::new();
        let mut why = Why::default();
        let n = *[0usize, 0, 1, 2, 3].choose(&mut self.rng).unwrap();
        for _ in 0..n {
            if self.rng.gen_bool(0.15) {
                names.push(CString::new("logNoSuchCategory").unwrap());
                why.add("bad_log_category");
            } else {
                names.push(CString::new(cats.choose(&mut self.rng).unwrap().as_str()).unwrap());
            }
        }
        let mut ptrs: Vec<fmi2String> = names.iter().map(|s| s.as_ptr()).collect();
        if n > 0 && self.rng.gen_bool(0.08) {
            ptrs[0] = null();
            why = Why(Some("null_pointer"));
        }
        let null_array = n > 0 && self.rng.gen_bool(0.05);
        if null_array {
            why = Why(Some("null_pointer"));
        }
        let api = &self.fmus[self.f].api;
        // SAFETY: an array of n strings, or null.
        let got = unsafe {
            (api.set_debug_logging)(
                c,
                on as i32,
                n,
                if null_array { null() } else { ptrs.as_ptr() },
            )
        };
        let expect = if why.illegal() {
            Expect::Error
        } else {
            Expect::Ok
        };
        self.check(
            Some(i),
            &format!("fmi2SetDebugLogging({on}, {names:?})"),
            why.class(),
            expect,
            got,
        );
        if got == fmi2OK {
            if n == 0 {
                self.insts[i].discard_logged = true; // errors, warnings and discards stay on
            } else if names.iter().any(|s| s.to_bytes() == b"logStatusDiscard") {
                self.insts[i].discard_logged = on;
            }
        }
    }

    fn get_state(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        let r: f64 = self.rng.gen();
        let saved = self.insts[i].saved();
        if r < 0.1 {
            // SAFETY: null FMUstate* (refused).
            let got = unsafe { (api.get_fmu_state)(c, null_mut()) };
            self.check(
                Some(i),
                "fmi2GetFMUstate(NULL)",
                "null_pointer",
                Expect::Error,
                got,
            );
        } else if r < 0.35 && !self.states.is_empty() {
            let k = self.rng.gen_range(0..self.states.len());
            let mut s = self.states[k].0;
            // SAFETY: a live state of this FMU, overwritten in place.
            let got = unsafe { (api.get_fmu_state)(c, &mut s) };
            self.check(
                Some(i),
                "fmi2GetFMUstate(existing)",
                "legal",
                Expect::Ok,
                got,
            );
            if got == fmi2OK {
                self.states[k] = (s, saved);
            }
        } else {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: a fresh state.
            let got = unsafe { (api.get_fmu_state)(c, &mut s) };
            self.check(Some(i), "fmi2GetFMUstate(new)", "legal", Expect::Ok, got);
            if got == fmi2OK && !s.is_null() {
                self.states.push((s, saved));
            }
        }
    }

    fn set_state(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        if self.states.is_empty() || self.rng.gen_bool(0.1) {
            // SAFETY: null state (refused).
            let got = unsafe { (api.set_fmu_state)(c, null_mut()) };
            self.check(
                Some(i),
                "fmi2SetFMUstate(NULL)",
                "null_pointer",
                Expect::Error,
                got,
            );
            return;
        }
        let (s, saved) = *self.states.choose(&mut self.rng).unwrap();
        // SAFETY: a live state of this FMU (possibly made by the other instance).
        let got = unsafe { (api.set_fmu_state)(c, s) };
        // A state taken in the error state (after a contained panic) may be refused.
        let expect = if saved.st == Error {
            Expect::OkOrError
        } else {
            Expect::Ok
        };
        self.check(Some(i), "fmi2SetFMUstate", "legal", expect, got);
        if got == fmi2OK {
            let inst = &mut self.insts[i];
            inst.st = saved.st;
            inst.time = saved.time;
            inst.perturbed = saved.perturbed;
        }
    }

    fn free_state(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        let r: f64 = self.rng.gen();
        if r < 0.15 || self.states.is_empty() {
            let mut s: fmi2FMUstate = null_mut();
            let p = if r < 0.07 {
                null_mut()
            } else {
                &mut s as *mut _
            };
            // SAFETY: null FMUstate* or *FMUstate == NULL: nothing to free.
            let got = unsafe { (api.free_fmu_state)(c, p) };
            self.check(Some(i), "fmi2FreeFMUstate(NULL)", "legal", Expect::Ok, got);
            return;
        }
        let k = self.rng.gen_range(0..self.states.len());
        let mut s = self.states.swap_remove(k).0;
        // SAFETY: a live state, freed once.
        let got = unsafe { (api.free_fmu_state)(c, &mut s) };
        self.check(Some(i), "fmi2FreeFMUstate", "legal", Expect::Ok, got);
        if !s.is_null() {
            self.report.failures.push(format!(
                "{} fmi2FreeFMUstate did not set *FMUstate to NULL",
                self.tag
            ));
        }
    }

    fn serialize(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        if self.states.is_empty() || self.rng.gen_bool(0.1) {
            let mut size = 0usize;
            // SAFETY: null state (refused).
            let got = unsafe { (api.serialized_fmu_state_size)(c, null_mut(), &mut size) };
            self.check(
                Some(i),
                "fmi2SerializedFMUstateSize(NULL)",
                "null_pointer",
                Expect::Error,
                got,
            );
            return;
        }
        let (s, saved) = *self.states.choose(&mut self.rng).unwrap();
        if self.rng.gen_bool(0.1) {
            // SAFETY: null size pointer (refused).
            let got = unsafe { (api.serialized_fmu_state_size)(c, s, null_mut()) };
            self.check(
                Some(i),
                "fmi2SerializedFMUstateSize(size=NULL)",
                "null_pointer",
                Expect::Error,
                got,
            );
            return;
        }
        let mut size = 0usize;
        // SAFETY: a live state and a size.
        let got = unsafe { (api.serialized_fmu_state_size)(c, s, &mut size) };
        self.check(
            Some(i),
            "fmi2SerializedFMUstateSize",
            "legal",
            Expect::Ok,
            got,
        );
        if got != fmi2OK {
            return;
        }
        let r: f64 = self.rng.gen();
        let mut buf = vec![0u8; size + 16];
        let (len, ptr, class, expect) = if r < 0.1 && size > 0 {
            (
                size - self.rng.gen_range(1..=size),
                buf.as_mut_ptr(),
                "short_buffer",
                Expect::Error,
            )
        } else if r < 0.18 {
            (size, null_mut(), "null_pointer", Expect::Error)
        } else {
            (
                size + if self.rng.gen_bool(0.2) { 16 } else { 0 },
                buf.as_mut_ptr(),
                "legal",
                Expect::Ok,
            )
        };
        // SAFETY: buf holds size + 16 bytes >= len, or the pointer is null.
        let got = unsafe { (api.serialize_fmu_state)(c, s, ptr as *mut fmi2Byte, len) };
        self.check(
            Some(i),
            &format!("fmi2SerializeFMUstate(len={len} of {size})"),
            class,
            expect,
            got,
        );
        if got == fmi2OK && class == "legal" {
            buf.truncate(size);
            let pool = &mut self.pools[self.f];
            if pool.len() >= 8 {
                pool.remove(0);
            }
            pool.push((buf, saved));
        }
    }

    fn deserialize(&mut self, i: usize) {
        let c = self.insts[i].c;
        let f = self.f;
        let r: f64 = self.rng.gen();
        let other: Vec<usize> = (0..self.fmus.len())
            .filter(|&g| g != f && !self.pools[g].is_empty())
            .collect();
        let (bytes, saved, class): (Vec<u8>, Option<Saved>, &str) = if r < 0.1 && !other.is_empty()
        {
            let g = *other.choose(&mut self.rng).unwrap();
            let (b, _) = self.pools[g].choose(&mut self.rng).unwrap().clone();
            (b, None, "foreign_serialized_state")
        } else if let Some((b, s)) = self.pools[f].choose(&mut self.rng).cloned() {
            let mut b = b;
            let r: f64 = self.rng.gen();
            if r < 0.2 {
                let cut = self.rng.gen_range(0..b.len());
                b.truncate(cut);
                (b, None, "corrupt_serialized_state")
            } else if r < 0.4 {
                let k = self.rng.gen_range(0..b.len());
                b[k] ^= 1 << self.rng.gen_range(0..8);
                (b, None, "corrupt_serialized_state")
            } else if r < 0.45 {
                b.extend_from_slice(&[0, 1, 2]);
                (b, None, "corrupt_serialized_state")
            } else {
                (b, Some(s), "legal")
            }
        } else {
            let n = self.rng.gen_range(0..64);
            (
                (0..n).map(|_| self.rng.gen()).collect(),
                None,
                "corrupt_serialized_state",
            )
        };
        let api = &self.fmus[f].api;
        let r: f64 = self.rng.gen();
        let mut s: fmi2FMUstate = null_mut();
        let existing = r < 0.3 && !self.states.is_empty();
        let k = if existing {
            self.rng.gen_range(0..self.states.len())
        } else {
            0
        };
        if existing {
            s = self.states[k].0;
        }
        let (class, expect, data, state_ptr) = if r > 0.93 {
            ("null_pointer", Expect::Error, bytes.as_ptr(), null_mut())
        } else if r > 0.88 && !bytes.is_empty() {
            (
                "null_pointer",
                Expect::Error,
                null(),
                &mut s as *mut fmi2FMUstate,
            )
        } else {
            let expect = match saved {
                Some(Saved { st: Error, .. }) => Expect::OkOrError,
                Some(_) => Expect::Ok,
                None => Expect::Error,
            };
            (class, expect, bytes.as_ptr(), &mut s as *mut fmi2FMUstate)
        };
        // SAFETY: `bytes.len()` bytes or null; FMUstate* to a null or live state, or null.
        let got = unsafe {
            (api.deserialize_fmu_state)(c, data as *const fmi2Byte, bytes.len(), state_ptr)
        };
        self.check(
            Some(i),
            &format!(
                "fmi2DeSerializeFMUstate({} bytes, existing={existing})",
                bytes.len()
            ),
            class,
            expect,
            got,
        );
        if got == fmi2OK {
            let saved = saved.unwrap_or(Saved {
                st: Instantiated,
                time: 0.0,
                perturbed: true,
            });
            if existing {
                self.states[k] = (s, saved);
            } else if !s.is_null() {
                self.states.push((s, saved));
            }
        }
    }

    /// A call with a null fmi2Component: refused, with no instance to log through.
    fn null_component(&mut self) {
        let api = &self.fmus[self.f].api;
        let which = self.rng.gen_range(0..8);
        let vr = [0u32];
        let mut x = [0.0f64];
        let mut st: fmi2FMUstate = null_mut();
        // SAFETY: null component; other pointers valid.
        let got = unsafe {
            match which {
                0 => (api.get_real)(null_mut(), vr.as_ptr(), 1, x.as_mut_ptr()),
                1 => (api.set_real)(null_mut(), vr.as_ptr(), 1, x.as_ptr()),
                2 => (api.do_step)(null_mut(), 0.0, 1e-3, 0),
                3 => (api.enter_initialization_mode)(null_mut()),
                4 => (api.get_fmu_state)(null_mut(), &mut st),
                5 => (api.reset)(null_mut()),
                6 => (api.set_debug_logging)(null_mut(), 1, 0, null()),
                _ => {
                    (api.free_instance)(null_mut());
                    fmi2Error
                }
            }
        };
        self.check(
            None,
            &format!("null component #{which}"),
            "null_component",
            Expect::Error,
            got,
        );
    }

    /// fmi2Instantiate with one bad argument: refused (NULL), with an error logged when there is
    /// a logger.
    fn bad_instantiate(&mut self) {
        let fmu = &self.fmus[self.f];
        let cb = testing::callbacks();
        let mut no_logger = cb;
        no_logger.logger = None;
        let name = CString::new(format!("{}bad", self.tag)).unwrap();
        let empty = CString::new("").unwrap();
        let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let which = self.rng.gen_range(0..8);
        let (n, ty, g, f, logged_as) = match which {
            0 => (
                null(),
                fmi2CoSimulation,
                fmu.guid.as_ptr(),
                &cb as *const _,
                Some("(unnamed)"),
            ),
            1 => (
                empty.as_ptr(),
                fmi2CoSimulation,
                fmu.guid.as_ptr(),
                &cb as *const _,
                Some("(unnamed)"),
            ),
            2 => (
                name.as_ptr(),
                fmi2ModelExchange,
                fmu.guid.as_ptr(),
                &cb as *const _,
                Some(name.to_str().unwrap()),
            ),
            3 => (
                name.as_ptr(),
                7,
                fmu.guid.as_ptr(),
                &cb as *const _,
                Some(name.to_str().unwrap()),
            ),
            4 => (
                name.as_ptr(),
                fmi2CoSimulation,
                wrong_guid.as_ptr(),
                &cb as *const _,
                Some(name.to_str().unwrap()),
            ),
            5 => (
                name.as_ptr(),
                fmi2CoSimulation,
                null(),
                &cb as *const _,
                Some(name.to_str().unwrap()),
            ),
            6 => (
                name.as_ptr(),
                fmi2CoSimulation,
                fmu.guid.as_ptr(),
                null(),
                None,
            ),
            _ => (
                name.as_ptr(),
                fmi2CoSimulation,
                fmu.guid.as_ptr(),
                &no_logger as *const _,
                None,
            ),
        };
        let _ = testing::take_messages("(unnamed)");
        // SAFETY: valid strings or null, callbacks valid or null.
        let c = unsafe {
            (fmu.api.instantiate)(
                n,
                ty,
                g,
                fmu.resource_uri.as_ptr(),
                f,
                0,
                self.rng.gen_bool(0.5) as i32,
            )
        };
        self.k += 1;
        self.report.calls += 1;
        *self
            .report
            .classes
            .entry("bad_instantiate".into())
            .or_default() += 1;
        let mut problems = Vec::new();
        if !c.is_null() {
            problems.push("instance created".to_string());
            // SAFETY: the instance it just made.
            unsafe { (fmu.api.free_instance)(c) };
        }
        if let Some(who) = logged_as {
            if !testing::take_messages(who)
                .iter()
                .any(|m| m.level == log::Level::Error)
            {
                problems.push(format!("no error logged for {who}"));
            }
        }
        *self
            .report
            .statuses
            .entry(
                if c.is_null() {
                    "NULL instance"
                } else {
                    "instance"
                }
                .into(),
            )
            .or_default() += 1;
        if !problems.is_empty() {
            self.report.failures.push(format!(
                "{} bad fmi2Instantiate #{which}: {}",
                self.tag,
                problems.join("; ")
            ));
        }
    }

    fn instantiate(&mut self, k: usize) -> bool {
        let fmu = &self.fmus[self.f];
        let cb = testing::callbacks();
        let name = CString::new(format!("{}i{k}", self.tag)).unwrap();
        let plain = CString::new(fmu.resource_dir.to_str().unwrap()).unwrap();
        let loc = if self.rng.gen_bool(0.8) {
            fmu.resource_uri.as_ptr()
        } else {
            plain.as_ptr()
        };
        let logging_on = self.rng.gen_bool(0.5) as i32;
        // SAFETY: valid arguments.
        let c = unsafe {
            (fmu.api.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                fmu.guid.as_ptr(),
                loc,
                &cb,
                self.rng.gen_bool(0.5) as i32,
                logging_on,
            )
        };
        self.k += 1;
        self.report.calls += 1;
        *self.report.classes.entry("legal".into()).or_default() += 1;
        let msgs = testing::take_messages(name.to_str().unwrap());
        if c.is_null() {
            self.report
                .failures
                .push(format!("{} fmi2Instantiate failed: {msgs:?}", self.tag));
            return false;
        }
        *self.report.statuses.entry("instance".into()).or_default() += 1;
        self.insts.push(Inst {
            c,
            name,
            st: Instantiated,
            time: 0.0,
            start: 0.0,
            stop: None,
            perturbed: false,
            discard_logged: true,
        });
        true
    }

    fn free_instance(&mut self, i: usize) {
        let inst = self.insts.remove(i);
        // SAFETY: a live instance, freed once.
        unsafe { (self.fmus[self.f].api.free_instance)(inst.c) };
        self.k += 1;
        self.report.calls += 1;
        *self.report.classes.entry("legal".into()).or_default() += 1;
        *self
            .report
            .states
            .entry(format!("{:?}", inst.st))
            .or_default() += 1;
        let _ = testing::take_messages(inst.name.to_str().unwrap());
    }

    fn platform(&mut self) {
        let api = &self.fmus[self.f].api;
        // SAFETY: static strings.
        let (p, v) = unsafe {
            (
                CStr::from_ptr((api.get_types_platform)()),
                CStr::from_ptr((api.get_version)()),
            )
        };
        self.k += 2;
        self.report.calls += 2;
        *self.report.classes.entry("legal".into()).or_default() += 2;
        if p.to_bytes() != b"default" || v.to_bytes() != b"2.0" {
            self.report.failures.push(format!(
                "{} fmi2GetTypesPlatform/fmi2GetVersion = {p:?}/{v:?}",
                self.tag
            ));
        }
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

    /// Free every FMU state of the sequence through instance `i` (before an instance is freed,
    /// so that no state outlives the last instance).
    fn free_state_all(&mut self, i: usize, force: bool) {
        if self.insts.len() > 1 && !force {
            return; // another instance can still free them later
        }
        while !self.states.is_empty() {
            let mut s = self.states.pop().unwrap().0;
            // SAFETY: a live state, freed once.
            let got = unsafe { (self.fmus[self.f].api.free_fmu_state)(self.insts[i].c, &mut s) };
            self.check(
                Some(i),
                "fmi2FreeFMUstate (cleanup)",
                "legal",
                Expect::Ok,
                got,
            );
        }
    }
}

/// Open the FMUs `names` (file stems) in `dir`.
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
            Fmu::open(&p)
        })
        .collect()
}

/// Run a campaign over `fmus` (sequence k uses FMU k mod len).
pub fn campaign(fmus: &[Fmu], cfg: &Config) -> Report {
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
pub const DEFAULT_FMUS: &[&str] = &["IsolatedStructure", "MRDamperController", "MRDamper"];
