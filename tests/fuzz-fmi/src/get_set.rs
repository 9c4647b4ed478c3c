//! fmi2Get* and fmi2Set*: value references, types, values, states and null arrays.

use super::*;

impl Seq<'_> {
    pub(crate) fn get(&mut self, i: usize, ty: Ty) {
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
                Ty::Real => (api.get_real)(c, vp, n, or_null(null_val, reals.as_mut_ptr())),
                Ty::Integer => (api.get_integer)(c, vp, n, or_null(null_val, ints.as_mut_ptr())),
                Ty::Boolean => (api.get_boolean)(c, vp, n, or_null(null_val, ints.as_mut_ptr())),
                _ => (api.get_string)(c, vp, n, or_null(null_val, strs.as_mut_ptr())),
            }
        };
        let expect = why.expect();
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

    pub(crate) fn set(&mut self, i: usize, ty: Ty) {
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
        let expect = why.expect();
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
}
