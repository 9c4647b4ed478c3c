//! FMU states: fmi2Get/Set/FreeFMUstate and their serialization, checked against what the oracle
//! saved with them.

use super::*;

impl Seq<'_> {
    /// Check call `what` on instance `i`, given a null pointer: refused with fmi2Error.
    fn check_null_refused(&mut self, i: usize, what: &str, got: fmi2Status) {
        self.check(Some(i), what, "null_pointer", Expect::Error, got);
    }

    pub(crate) fn get_state(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        let r: f64 = self.rng.gen();
        let saved = self.insts[i].saved();
        if r < 0.1 {
            // SAFETY: null FMUstate* (refused).
            let got = unsafe { (api.get_fmu_state)(c, null_mut()) };
            self.check_null_refused(i, "fmi2GetFMUstate(NULL)", got);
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

    pub(crate) fn set_state(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        if self.states.is_empty() || self.rng.gen_bool(0.1) {
            // SAFETY: null state (refused).
            let got = unsafe { (api.set_fmu_state)(c, null_mut()) };
            self.check_null_refused(i, "fmi2SetFMUstate(NULL)", got);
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

    pub(crate) fn free_state(&mut self, i: usize) {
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

    pub(crate) fn serialize(&mut self, i: usize) {
        let c = self.insts[i].c;
        let api = &self.fmus[self.f].api;
        if self.states.is_empty() || self.rng.gen_bool(0.1) {
            let mut size = 0usize;
            // SAFETY: null state (refused).
            let got = unsafe { (api.serialized_fmu_state_size)(c, null_mut(), &mut size) };
            self.check_null_refused(i, "fmi2SerializedFMUstateSize(NULL)", got);
            return;
        }
        let (s, saved) = *self.states.choose(&mut self.rng).unwrap();
        if self.rng.gen_bool(0.1) {
            // SAFETY: null size pointer (refused).
            let got = unsafe { (api.serialized_fmu_state_size)(c, s, null_mut()) };
            self.check_null_refused(i, "fmi2SerializedFMUstateSize(size=NULL)", got);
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

    pub(crate) fn deserialize(&mut self, i: usize) {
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

    /// Free every FMU state of the sequence through instance `i` (before an instance is freed,
    /// so that no state outlives the last instance).
    pub(crate) fn free_state_all(&mut self, i: usize, force: bool) {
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
