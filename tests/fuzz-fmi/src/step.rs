//! fmi2DoStep, and the Co-Simulation functions this FMU does not support (derivatives, fmi2CancelStep).

use super::*;

impl Seq<'_> {
    pub(crate) fn do_step(&mut self, i: usize) {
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
        // A step that starts or ends beyond f64's range (after an earlier huge step): the FMUs
        // refuse it with fmi2Error and a message ("overflows the time"), as for any argument they
        // cannot handle; it is not a legal step that may be discarded.
        if matches!(why.class(), "legal" | "huge_step") && !(t.is_finite() && (t + h).is_finite()) {
            why = Why(Some("time_overflow"));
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

    pub(crate) fn unsupported(&mut self, i: usize) {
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
}
