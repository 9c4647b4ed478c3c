//! The export layer through its C entry points, with a tiny model that knows nothing of
//! buildings (`examples/gain_integrator.rs`): y = gain u + acc (feedthrough), acc' = u (state). Every refused call must return
//! fmi2Error and log a message that says why; nothing may crash.

use fmi2_export::testing::{callbacks, last_error, messages, take_messages};
use fmi2_export::types::*;
use fmi2_export::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};

// The model of the crate's example, with its C entry points (`export_fmi2_cs!` in the example).
#[path = "../examples/gain_integrator.rs"]
#[allow(dead_code)]
mod gain_integrator;
use gain_integrator::*;

// The value references an importer reads from the XML.
const GAIN: u32 = 0;
const COUNT: u32 = 1;
const FLAG: u32 = 2;
const U: u32 = 3;
const Y: u32 = 4;
const ACC: u32 = 5;

fn info() -> ModelInfo {
    let (info, model) = GainIntegrator::new();
    let vr = &model.vr;
    assert_eq!(
        [vr.gain, vr.count, vr.flag, vr.u, vr.y, vr.acc],
        [GAIN, COUNT, FLAG, U, Y, ACC].map(Vr)
    );
    info
}

/// Compile-time check: every entry point has the type of the official FMI 2.0 headers.
#[test]
fn entry_points_have_the_official_signatures() {
    fmi2_export::check_official_signatures!();
}

struct Inst {
    c: fmi2Component,
    name: String,
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

fn instantiate(name: &str) -> Inst {
    let cb = callbacks();
    let n = CString::new(name).unwrap();
    let g = CString::new(content_guid(&info())).unwrap();
    let c = unsafe { fmi2Instantiate(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0) };
    assert!(!c.is_null(), "{:?}", messages(name));
    Inst {
        c,
        name: name.into(),
    }
}

fn initialized(name: &str) -> Inst {
    let i = instantiate(name);
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2OK);
    }
    i
}

fn get(i: &Inst, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetReal(i.c, &vr, 1, &mut v) },
        fmi2OK,
        "{:?}",
        last_error(&i.name)
    );
    v
}

fn set(i: &Inst, vr: u32, v: f64) -> fmi2Status {
    unsafe { fmi2SetReal(i.c, &vr, 1, &v) }
}

/// The call returned fmi2Error and the instance logged an error containing `needle`.
fn assert_refused(i: &Inst, status: fmi2Status, needle: &str) {
    assert_eq!(status, fmi2Error, "expected fmi2Error");
    let e = last_error(&i.name).unwrap_or_default();
    assert!(
        e.contains(needle),
        "logged error {e:?} does not mention {needle:?}"
    );
    take_messages(&i.name);
}

#[test]
fn calls_in_the_wrong_state_are_refused_with_a_reason() {
    let i = instantiate("wrong-state");
    unsafe {
        assert_refused(
            &i,
            fmi2DoStep(i.c, 0.0, 0.1, 1),
            "fmi2DoStep may not be called in state \"instantiated\"",
        );
        assert_refused(&i, fmi2ExitInitializationMode(i.c), "may not be called");
        assert_refused(&i, fmi2Terminate(i.c), "may not be called");
        let mut v = 0.0;
        assert_refused(
            &i,
            fmi2GetReal(i.c, &Y, 1, &mut v),
            "fmi2GetReal may not be called",
        );
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_refused(
            &i,
            fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0),
            "may not be called",
        );
        assert_refused(&i, fmi2EnterInitializationMode(i.c), "may not be called");
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2Terminate(i.c), fmi2OK);
        assert_refused(&i, fmi2DoStep(i.c, 0.0, 0.1, 1), "terminated");
        // Reset brings it back to the instantiated state with start values.
        assert_eq!(fmi2Reset(i.c), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2OK);
        assert_eq!(get(&i, ACC), 0.0);
    }
}

#[test]
fn bad_arguments_are_refused_and_change_nothing() {
    let i = initialized("bad-args");
    unsafe {
        let mut v = 0.0;
        assert_refused(
            &i,
            fmi2GetReal(i.c, null(), 1, &mut v),
            "vr is a null pointer",
        );
        assert_refused(
            &i,
            fmi2GetReal(i.c, &Y, 1, null_mut()),
            "value is a null pointer",
        );
        assert_refused(
            &i,
            fmi2GetReal(i.c, &99, 1, &mut v),
            "unknown value reference 99",
        );
        assert_eq!(
            fmi2GetReal(i.c, null(), 0, null_mut()),
            fmi2OK,
            "an empty request is fine"
        );
        assert_refused(
            &i,
            fmi2GetReal(i.c, &COUNT, 1, &mut v),
            "is of type Integer, use fmi2GetInteger",
        );
        assert_refused(&i, set(&i, Y, 1.0), "it is an output");
        assert_refused(&i, set(&i, GAIN, 5.0), "fixed parameter");
        assert_eq!(set(&i, U, 1.5), fmi2OK);
        assert_refused(&i, set(&i, U, f64::NAN), "not a finite number");
        assert_refused(&i, set(&i, U, f64::INFINITY), "not a finite number");
        assert_eq!(
            get(&i, Y),
            2.0 * 1.5,
            "the refused NaN did not overwrite u, and y feeds through"
        );
        // A refused multi-value call stores none of its values.
        let vrs = [U, Y];
        let vals = [7.0, 1.0];
        assert_refused(
            &i,
            fmi2SetReal(i.c, vrs.as_ptr(), 2, vals.as_ptr()),
            "output",
        );
        assert_eq!(get(&i, Y), 3.0);
        // Integer range and tunable parameter in step mode.
        let bad = 11;
        assert_refused(
            &i,
            fmi2SetInteger(i.c, &COUNT, 1, &bad),
            "outside its allowed range [0, 10]",
        );
        let ok = 4;
        assert_eq!(fmi2SetInteger(i.c, &COUNT, 1, &ok), fmi2OK);
        let mut b = 0;
        assert_eq!(fmi2GetBoolean(i.c, &FLAG, 1, &mut b), fmi2OK);
        assert_eq!(b, fmi2True);
        let mut s: fmi2String = null();
        assert_refused(&i, fmi2GetString(i.c, &U, 1, &mut s), "is of type Real");
        // Steps: size, time, NaN.
        assert_refused(
            &i,
            fmi2DoStep(i.c, 0.0, 0.0, 1),
            "communicationStepSize 0 must be",
        );
        assert_refused(
            &i,
            fmi2DoStep(i.c, 0.0, -0.1, 1),
            "must be a finite number > 0",
        );
        assert_refused(
            &i,
            fmi2DoStep(i.c, 0.0, f64::NAN, 1),
            "must be a finite number > 0",
        );
        assert_refused(
            &i,
            fmi2DoStep(i.c, 0.5, 0.1, 1),
            "does not match the FMU's time 0",
        );
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2OK);
        assert!((get(&i, ACC) - 0.15).abs() < 1e-15);
        // Unsupported functions.
        assert_refused(
            &i,
            fmi2GetDirectionalDerivative(i.c, null(), 0, null(), 0, null(), null_mut()),
            "not supported",
        );
        assert_refused(
            &i,
            fmi2SetRealInputDerivatives(i.c, null(), 0, null(), null()),
            "not supported",
        );
        assert_refused(
            &i,
            fmi2GetRealOutputDerivatives(i.c, null(), 0, null(), null_mut()),
            "not supported",
        );
        assert_refused(&i, fmi2CancelStep(i.c), "no step to cancel");
        let mut t = 0.0;
        assert_eq!(
            fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert!((t - 0.1).abs() < 1e-15);
        // A null instance is refused (there is nobody to log to).
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 0.1, 1), fmi2Error);
    }
}

#[test]
fn instantiate_refuses_bad_requests_with_a_reason() {
    let cb = callbacks();
    let guid = CString::new(content_guid(&info())).unwrap();
    let name = CString::new("inst-refuse").unwrap();
    unsafe {
        let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            wrong.as_ptr(),
            null(),
            &cb,
            0,
            0
        )
        .is_null());
        assert!(last_error("inst-refuse")
            .unwrap()
            .contains("does not match this FMU's GUID"));
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2ModelExchange,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0
        )
        .is_null());
        assert!(last_error("inst-refuse")
            .unwrap()
            .contains("Co-Simulation only, but Model Exchange was requested"));
        assert!(
            fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, null(), null(), &cb, 0, 0).is_null()
        );
        assert!(last_error("inst-refuse")
            .unwrap()
            .contains("fmuGUID is a null pointer"));
        let no_logger = fmi2CallbackFunctions { logger: None, ..cb };
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &no_logger,
            0,
            0
        )
        .is_null());
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0
        )
        .is_null());
        let empty = CString::new("").unwrap();
        assert!(fmi2Instantiate(
            empty.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0
        )
        .is_null());
        assert!(last_error("(unnamed)")
            .unwrap()
            .contains("instanceName must be a non-empty string"));
    }
}

#[test]
fn failed_initialization_names_the_parameter_and_can_be_corrected() {
    let i = instantiate("init-fail");
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(i.c), fmi2OK);
        assert_refused(
            &i,
            set(&i, GAIN, -1.0),
            "\"gain\" = -1 is outside its allowed range [0, 100]",
        );
        assert_eq!(set(&i, GAIN, 0.0), fmi2OK);
        assert_refused(
            &i,
            fmi2ExitInitializationMode(i.c),
            "parameter \"gain\" = 0 is outside its allowed range (0, 100]",
        );
        assert_eq!(set(&i, GAIN, 3.0), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), fmi2OK);
    }
}

#[test]
fn a_panic_becomes_an_error_not_a_crash() {
    let i = initialized("panic");
    unsafe {
        assert_eq!(set(&i, U, 13.0), fmi2OK);
        assert_refused(&i, fmi2DoStep(i.c, 0.0, 0.1, 1), "panic: unlucky input");
        // The instance is in the error state: stepping is refused, values can still be read,
        // and reset recovers it.
        assert_refused(&i, fmi2DoStep(i.c, 0.0, 0.1, 1), "state \"error\"");
        let _ = get(&i, ACC);
        assert_eq!(fmi2Reset(i.c), fmi2OK);
    }
}

#[test]
fn a_discarded_step_leaves_the_state_and_can_be_recovered_by_a_saved_state() {
    let i = initialized("discard");
    unsafe {
        assert_eq!(set(&i, U, 1.0), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2OK);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK);
        assert_eq!(set(&i, U, 666.0), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.1, 0.1, 1), fmi2Discard);
        assert!(messages("discard")
            .iter()
            .any(|m| m.text.contains("the input is evil")));
        assert_refused(&i, fmi2DoStep(i.c, 0.1, 0.1, 1), "step failed");
        assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.1, 0.1, 1), fmi2OK);
        assert!((get(&i, ACC) - 0.2).abs() < 1e-15);
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK);
        assert!(s.is_null());
    }
}

/// The export layer keeps the model's running state; a (well-formed) FMU state that claims step
/// mode but holds no running model makes doStep discard, not crash.
#[test]
fn a_state_without_a_running_model_discards_the_step_and_a_bad_model_part_is_refused() {
    let i = initialized("not-running");
    let info = info();
    let guid = content_guid(&info);
    let serialized = |model: Vec<f64>| -> Vec<fmi2Byte> {
        fmi2_export::state::Snapshot {
            tag: fmi2_export::state::SNAPSHOT_TAG,
            machine: 2, // step complete
            outputs_stale: false,
            time: 0.0,
            values: info.table.start_values().into_vec(),
            model,
        }
        .serialize(info.model_identifier, &guid)
        .into_iter()
        .map(|b| b as fmi2Byte)
        .collect()
    };
    unsafe {
        let mut s: fmi2FMUstate = null_mut();
        // The model part is a flag (0 not initialized, 1 initialized) and the model's own state.
        for bad in [
            vec![],
            vec![0.0, 1.0],
            vec![2.0],
            vec![1.0],
            vec![1.0, 0.5, 0.5],
        ] {
            let bytes = serialized(bad.clone());
            assert_refused(
                &i,
                fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), bytes.len(), &mut s),
                "",
            );
            assert!(s.is_null(), "model part {bad:?} accepted");
        }
        let bytes = serialized(vec![0.0]);
        assert_eq!(
            fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), bytes.len(), &mut s),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2Discard);
        assert!(messages("not-running")
            .iter()
            .any(|m| m.text.contains("GainIntegrator is not initialized")));
        fmi2FreeFMUstate(i.c, &mut s);
        // A state with a running model brings stepping back.
        let bytes = serialized(vec![1.0, 0.5]);
        assert_eq!(
            fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), bytes.len(), &mut s),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2OK);
        assert_eq!(get(&i, ACC), 0.5);
        fmi2FreeFMUstate(i.c, &mut s);
    }
}

#[test]
fn fmu_state_round_trips_through_serialization_and_refuses_bad_bytes() {
    let i = initialized("serialize");
    unsafe {
        assert_eq!(set(&i, U, 0.7), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2OK);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut size), fmi2OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_refused(
            &i,
            fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr(), size - 1),
            "the buffer holds",
        );
        assert_eq!(
            fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        let before = get(&i, ACC);
        for _ in 0..3 {
            assert_eq!(fmi2DoStep(i.c, get_time(&i), 0.1, 1), fmi2OK);
        }
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(i.c, s2), fmi2OK);
        assert_eq!(get(&i, ACC).to_bits(), before.to_bits());
        let mut s3: fmi2FMUstate = null_mut();
        assert_refused(
            &i,
            fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), size - 3, &mut s3),
            "serialized state",
        );
        let mut bad = bytes.clone();
        bad[size / 2] ^= 1;
        assert_refused(
            &i,
            fmi2DeSerializeFMUstate(i.c, bad.as_ptr(), size, &mut s3),
            "checksum",
        );
        assert!(s3.is_null());
        assert_refused(
            &i,
            fmi2SetFMUstate(i.c, null_mut()),
            "not a state made by this FMU",
        );
        fmi2FreeFMUstate(i.c, &mut s);
        fmi2FreeFMUstate(i.c, &mut s2);
    }
}

fn get_time(i: &Inst) -> f64 {
    let mut t = 0.0;
    assert_eq!(
        unsafe { fmi2GetRealStatus(i.c, fmi2LastSuccessfulTime, &mut t) },
        fmi2OK
    );
    t
}

#[test]
fn debug_logging_follows_set_debug_logging() {
    let i = initialized("logging");
    unsafe {
        take_messages("logging");
        assert_eq!(fmi2DoStep(i.c, 0.0, 0.1, 1), fmi2OK);
        assert!(
            messages("logging").is_empty(),
            "debug logging is off by default"
        );
        let cat = CString::new("logCalls").unwrap();
        let cats = [cat.as_ptr()];
        assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), fmi2OK);
        assert_eq!(fmi2DoStep(i.c, 0.1, 0.1, 1), fmi2OK);
        assert!(messages("logging")
            .iter()
            .any(|m| m.text.contains("fmi2DoStep(currentCommunicationPoint=0.1")));
        assert_eq!(fmi2SetDebugLogging(i.c, 0, 0, null()), fmi2OK);
        take_messages("logging");
        assert_eq!(fmi2DoStep(i.c, 0.2, 0.1, 1), fmi2OK);
        assert!(messages("logging").is_empty());
        let bogus = CString::new("logEverything").unwrap();
        let cats = [bogus.as_ptr()];
        assert_refused(
            &i,
            fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()),
            "unknown log category \"logEverything\"",
        );
    }
}

#[test]
fn instances_are_independent_across_threads() {
    let run = |name: String, u: f64| {
        let i = initialized(&name);
        let mut t = 0.0;
        for k in 0..100 {
            assert_eq!(set(&i, U, 0.1 * u + 0.01 * k as f64), fmi2OK); // stays below 13 (the panic input)
            assert_eq!(unsafe { fmi2DoStep(i.c, t, 0.01, 1) }, fmi2OK);
            t += 0.01;
        }
        get(&i, ACC)
    };
    let alone: Vec<f64> = (0..8).map(|k| run(format!("seq{k}"), k as f64)).collect();
    let threads: Vec<_> = (0..8)
        .map(|k| std::thread::spawn(move || run(format!("par{k}"), k as f64)))
        .collect();
    let together: Vec<f64> = threads.into_iter().map(|h| h.join().unwrap()).collect();
    assert_eq!(alone, together);
}

/// The FMU writes nothing to stdout or stderr, not even for a panic: run the panic test above in
/// a child process and look at what it printed.
#[test]
fn a_panic_prints_nothing_to_stdout_or_stderr() {
    if std::env::var_os("FMI2_EXPORT_CHILD").is_some() {
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "a_panic_becomes_an_error_not_a_crash",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("FMI2_EXPORT_CHILD", "1")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "child test failed: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stdout.contains("1 passed"),
        "the child did not run the panic test: {stdout}"
    );
    assert!(
        !stderr.contains("unlucky") && !stdout.contains("unlucky"),
        "the panic leaked: {stderr}{stdout}"
    );
    assert!(stderr.trim().is_empty(), "stderr: {stderr}");
}

/// A pointer this FMU did not hand out as an FMU state is refused before it is followed, not
/// dereferenced: fmusim 0.0.39 (Reference-FMUs) passes the state itself to fmi2FreeFMUstate where
/// the standard asks for its address (fmi2FMUstate*), which crashed the FMU.
#[test]
fn fmu_state_functions_refuse_pointers_this_fmu_did_not_hand_out() {
    let i = initialized("foreign-state");
    unsafe {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(i.c, &mut s), fmi2OK);
        // The state where its address belongs (fmusim's call), in both functions taking one.
        let state_as_address = s as *mut fmi2FMUstate;
        assert_refused(&i, fmi2FreeFMUstate(i.c, state_as_address), "its address");
        assert_refused(&i, fmi2GetFMUstate(i.c, state_as_address), "its address");
        let bytes = [0 as fmi2Byte; 4];
        assert_refused(
            &i,
            fmi2DeSerializeFMUstate(i.c, bytes.as_ptr(), 0, state_as_address),
            "its address",
        );
        // Addresses this FMU never handed out, which would crash if followed.
        let mut bogus = 0x10 as fmi2FMUstate;
        let foreign = "a state made by this FMU";
        assert_refused(&i, fmi2FreeFMUstate(i.c, &mut bogus), foreign);
        assert_refused(&i, fmi2GetFMUstate(i.c, &mut bogus), foreign);
        assert_refused(&i, fmi2SetFMUstate(i.c, bogus), foreign);
        let mut size = 0;
        assert_refused(
            &i,
            fmi2SerializedFMUstateSize(i.c, bogus, &mut size),
            foreign,
        );
        let mut out = [0 as fmi2Byte; 8];
        assert_refused(
            &i,
            fmi2SerializeFMUstate(i.c, bogus, out.as_mut_ptr(), out.len()),
            foreign,
        );
        // The refused calls left the state as it was: it still sets and frees.
        assert_eq!(fmi2SetFMUstate(i.c, s), fmi2OK);
        let kept = s;
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), fmi2OK);
        assert!(s.is_null());
        // A copy of a freed state's pointer is no longer a state.
        assert_refused(&i, fmi2SetFMUstate(i.c, kept), foreign);
    }
}
