//! What the controller's test files share: the delayed variant's instance, the measurement
//! inputs' value references and setting them (not every file uses each).
#![allow(dead_code)]

use fmi2_export::testing::{resources_dir, TestInstance};
use fmi2_export::types::*;
use mr_damper_controller::*;

pub type Ctrl = TestInstance<MrDamperControllerFmu>;

/// A resources folder `name` (in the temporary directory) with the structure file
/// `structures/<file>` as the packer writes it.
pub fn structure_resources(name: &str, file: &str) -> std::path::PathBuf {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let toml = std::fs::read_to_string(root.join("structures").join(file)).unwrap();
    resources_dir(name, &[(STRUCTURE_RESOURCE, &toml)])
}

/// A resources folder of the delayed four-story controller, as the packer writes it.
pub fn delayed_resources(name: &str) -> std::path::PathBuf {
    let dir = structure_resources(&format!("delayed-ctrl-{name}"), "four_story_lab.toml");
    std::fs::write(dir.join(DELAY_RESOURCE), DELAY_RESOURCE_TEXT).unwrap();
    dir
}

/// An instance of the delayed four-story controller.
pub fn delayed(name: &str) -> Ctrl {
    let dir = delayed_resources(name);
    Ctrl::try_instantiate(name, Some(&dir), &Ctrl::guid(Some(&dir))).expect("instantiate")
}

/// Value references of x[1..4], xd[1..4], a[1..4], f_meas, in that order.
pub fn input_vrs(c: &Ctrl) -> [u32; 13] {
    let mut v = [0; 13];
    for i in 0..4 {
        v[i] = c.vr(&format!("x[{}]", i + 1));
        v[4 + i] = c.vr(&format!("xd[{}]", i + 1));
        v[8 + i] = c.vr(&format!("a[{}]", i + 1));
    }
    v[12] = c.vr("f_meas");
    v
}

/// Set the inputs of [`input_vrs`] (no allocation).
pub fn set_all(c: &Ctrl, vrs: &[u32; 13], vals: &[f64; 13]) {
    assert_eq!(
        unsafe { fmi2SetReal(c.c, vrs.as_ptr(), 13, vals.as_ptr()) },
        fmi2OK
    );
}

/// Switch the instance's warnings off (fmi2SetDebugLogging, logStatusWarning), so that an
/// allocation count measures the FMU and not the importer's logger: the test's collector
/// allocates to store a message (the capacity warning the FMU writes without allocating).
pub fn quiet_warnings(c: &Ctrl) {
    let name = std::ffi::CString::new("logStatusWarning").unwrap();
    let names = [name.as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(c.c, fmi2False, 1, names.as_ptr()) },
        fmi2OK
    );
}

/// A smooth, made-up measurement of the inputs of [`input_vrs`] for sample k (no allocation).
pub fn sample(k: usize) -> [f64; 13] {
    let t = k as f64 * 1e-3;
    let mut vals = [0.0; 13];
    for i in 0..4 {
        let ph = 2.0 * std::f64::consts::PI * 1.6 * t + i as f64;
        vals[i] = 1e-3 * (i + 1) as f64 * ph.sin();
        vals[4 + i] = 1e-2 * (i + 1) as f64 * ph.cos();
        vals[8 + i] = -0.1 * (i + 1) as f64 * ph.sin();
    }
    vals[12] = 5.0 * (2.0 * std::f64::consts::PI * 1.6 * t).cos();
    vals
}

/// Samples `from..to`: set the inputs `inputs` ([`input_vrs`]) of sample k ([`sample`]), read
/// the outputs `vrs`, take one 1 ms doStep; returns every value read, sample after sample.
pub fn run(c: &Ctrl, inputs: &[u32; 13], vrs: &[u32], from: usize, to: usize) -> Vec<f64> {
    let mut all = Vec::with_capacity((to - from) * vrs.len());
    let mut out = vec![0.0; vrs.len()];
    for k in from..to {
        set_all(c, inputs, &sample(k));
        unsafe {
            assert_eq!(
                fmi2GetReal(c.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                fmi2OK
            );
            assert_eq!(fmi2DoStep(c.c, k as f64 * 1e-3, 1e-3, 1), fmi2OK);
        }
        all.extend_from_slice(&out);
    }
    all
}

/// Run samples 0..300, save the FMU state, run 300..`to`, restore the state and run 300..`to`
/// again: asserts that both runs read the same bits, not all zero and finite, and that the
/// second allocates nothing. Returns the saved state (for fmi2FreeFMUstate) and the first run.
pub fn assert_a_restored_run_repeats(c: &Ctrl, vrs: &[u32], to: usize) -> (fmi2FMUstate, Vec<f64>) {
    let inputs = input_vrs(c);
    run(c, &inputs, vrs, 0, 300);
    let s = c.get_fmu_state();
    let first = run(c, &inputs, vrs, 300, to);
    assert_eq!(unsafe { fmi2SetFMUstate(c.c, s) }, fmi2OK);
    let before = fmi2_export::testing::allocations();
    let again = run(c, &inputs, vrs, 300, to);
    let allocs = fmi2_export::testing::allocations() - before - 2; // the two Vecs of `run` itself
    assert!(first
        .iter()
        .zip(&again)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
    assert!(first.iter().all(|v| v.is_finite()) && first.iter().any(|v| *v != 0.0));
    assert_eq!(
        allocs,
        0,
        "{}: {allocs} allocations in {} steps (fmi2SetReal, fmi2GetReal, fmi2DoStep)",
        c.name,
        to - 300
    );
    (s, first)
}
