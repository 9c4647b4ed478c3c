//! The state machine: fmi2SetupExperiment, fmi2Enter/ExitInitializationMode, fmi2Terminate,
//! fmi2Reset, and the fmi2Get*Status family.

use super::*;

impl Seq<'_> {
    pub(crate) fn setup_experiment(&mut self, i: usize) {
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
        let expect = why.expect();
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

    pub(crate) fn simple(&mut self, i: usize, which: &str) {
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
                    self.apply_setup(i);
                }
            }
        }
    }

    pub(crate) fn status(&mut self, i: usize) {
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
                0 => ((api.get_status)(c, kind, or_null(null_val, &mut s)), false),
                1 => (
                    (api.get_real_status)(c, kind, or_null(null_val, &mut r)),
                    kind == fmi2LastSuccessfulTime,
                ),
                2 => (
                    (api.get_integer_status)(c, kind, or_null(null_val, &mut n)),
                    false,
                ),
                3 => (
                    (api.get_boolean_status)(c, kind, or_null(null_val, &mut n)),
                    kind == fmi2Terminated,
                ),
                _ => (
                    (api.get_string_status)(c, kind, or_null(null_val, &mut p)),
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
}
