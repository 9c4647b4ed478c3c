//! Instances: fmi2Instantiate (good and bad), fmi2FreeInstance, calls on a null component,
//! fmi2SetDebugLogging and the platform/version strings.

use super::*;

impl Seq<'_> {
    /// A call with a null fmi2Component: refused, with no instance to log through.
    pub(crate) fn null_component(&mut self) {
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
    pub(crate) fn bad_instantiate(&mut self) {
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

    pub(crate) fn instantiate(&mut self, k: usize) -> bool {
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
        self.apply_setup(self.insts.len() - 1);
        true
    }

    /// Set the FMU's [`Fmu::setup`] values (legal calls, fmi2OK expected): after fmi2Instantiate
    /// and fmi2Reset, when the instance holds its start values.
    pub(crate) fn apply_setup(&mut self, i: usize) {
        for (vr, value) in self.fmus[self.f].setup.clone() {
            let c = self.insts[i].c;
            // SAFETY: a live instance, one value reference and one value.
            let got = unsafe { (self.fmus[self.f].api.set_real)(c, &vr, 1, &value) };
            self.check(
                Some(i),
                &format!("fmi2SetReal(vr {vr} = {value}) (setup)"),
                "legal",
                Expect::Ok,
                got,
            );
        }
    }

    pub(crate) fn free_instance(&mut self, i: usize) {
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

    pub(crate) fn platform(&mut self) {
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

    pub(crate) fn debug_logging(&mut self, i: usize) {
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
        let expect = why.expect();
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
}
