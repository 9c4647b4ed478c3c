//! Drive the in-process IsolatedStructure through its C entry points, as an importer would.
#![allow(dead_code)]

use fmi2_export::testing::{callbacks, last_error};
use fmi2_export::types::*;
use isolated_structure::*;
use semiactive::structure::StructureFile;
use std::ffi::CString;
use std::path::Path;
use std::ptr::null;

pub struct Plant {
    pub c: fmi2Component,
    pub name: String,
    pub info: fmi2_export::ModelInfo,
}

impl Drop for Plant {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

pub fn guid_for(structure: &StructureFile) -> String {
    fmi2_export::content_guid(&IsolatedStructureFmu::new(structure).0)
}

/// Instantiate with `resources` (a folder holding structure.toml) or the built-in default.
pub fn try_instantiate(name: &str, resources: Option<&Path>, guid: &str) -> Option<Plant> {
    let cb = callbacks();
    let n = CString::new(name).unwrap();
    let g = CString::new(guid).unwrap();
    let uri = resources.map(|p| CString::new(format!("file://{}", p.display())).unwrap());
    let c = unsafe {
        fmi2Instantiate(
            n.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            uri.as_ref().map_or(null(), |u| u.as_ptr()),
            &cb,
            0,
            0,
        )
    };
    let structure = match resources {
        Some(r) => {
            StructureFile::parse(&std::fs::read_to_string(r.join(STRUCTURE_RESOURCE)).ok()?).ok()?
        }
        None => StructureFile::four_story_lab(),
    };
    (!c.is_null()).then(|| Plant {
        c,
        name: name.into(),
        info: IsolatedStructureFmu::new(&structure).0,
    })
}

pub fn instantiate(name: &str) -> Plant {
    try_instantiate(name, None, &guid_for(&StructureFile::four_story_lab())).expect("instantiate")
}

impl Plant {
    pub fn vr(&self, name: &str) -> u32 {
        self.info
            .table
            .find(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    pub fn set_int(&self, name: &str, v: i32) -> fmi2Status {
        let vr = self.vr(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }
    pub fn set_bool(&self, name: &str, v: bool) -> fmi2Status {
        let vr = self.vr(name);
        let b = v as fmi2Boolean;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }
    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) },
            fmi2OK,
            "{:?}",
            last_error(&self.name)
        );
        v
    }
    /// Every Real output, in value-reference order.
    pub fn outputs(&self) -> Vec<f64> {
        let vrs: Vec<u32> = self
            .info
            .table
            .vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == fmi2_export::Causality::Output)
            .map(|(i, _)| i as u32)
            .collect();
        let mut out = vec![f64::NAN; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            fmi2OK
        );
        out
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            fmi2EnterInitializationMode(self.c)
        }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }
    pub fn init(&self) {
        assert_eq!(self.enter_init(), fmi2OK);
        assert_eq!(self.exit_init(), fmi2OK, "{:?}", last_error(&self.name));
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn last_error(&self) -> String {
        last_error(&self.name).unwrap_or_default()
    }
}

/// A deterministic excitation for step k: a few incommensurate sines (no randomness needed to
/// compare two runs of the same FMU).
pub fn ag(k: usize) -> f64 {
    let t = k as f64 * 1e-3;
    0.8 * (2.0 * std::f64::consts::PI * 1.6 * t).sin()
        + 0.4 * (2.0 * std::f64::consts::PI * 7.3 * t).sin()
}

pub fn v(k: usize) -> f64 {
    [0.0, 0.4, 1.25, 0.8, 0.1][(k / 150) % 5]
}

/// Run `steps` steps of 1 ms from time t0 = k0 ms; return every output after every step.
pub fn run(p: &Plant, k0: usize, steps: usize) -> Vec<Vec<f64>> {
    (k0..k0 + steps)
        .map(|k| {
            assert_eq!(p.set("ag", ag(k)), fmi2OK);
            assert_eq!(p.set("v", v(k)), fmi2OK);
            assert_eq!(p.step(k as f64 * 1e-3, 1e-3), fmi2OK, "{}", p.last_error());
            p.outputs()
        })
        .collect()
}
