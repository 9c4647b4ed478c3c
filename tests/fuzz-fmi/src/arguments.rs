//! Argument generators: value references, values and lengths, each with the fault it carries.

use super::*;

impl Seq<'_> {
    /// A value reference: mostly one of a variable of type family `ty`, sometimes of another
    /// type or unknown. Returns the vr and the fault it carries.
    pub(crate) fn pick_vr(&mut self, ty: Ty, why: &mut Why) -> u32 {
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
    pub(crate) fn pick_settable_vr(&mut self, ty: Ty, st: St, why: &mut Why) -> u32 {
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
    pub(crate) fn pick_value(&mut self, var: Option<&Var>, why: &mut Why) -> (f64, bool) {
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

    pub(crate) fn pick_len(&mut self) -> usize {
        *[0, 1, 1, 1, 2, 3, 5, 8].choose(&mut self.rng).unwrap()
    }

    pub(crate) fn inst_index(&mut self) -> usize {
        self.rng.gen_range(0..self.insts.len())
    }
}
