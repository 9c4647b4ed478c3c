//! Drive the in-process IsolatedStructure through its C entry points, as an importer would.
#![allow(dead_code)]

use fmi2_export::testing::{resources_dir, TestInstance};
use fmi2_export::types::*;
use isolated_structure::*;
use semiactive::structure::StructureFile;

/// The plant driven in process, as an importer would.
pub type Plant = TestInstance<IsolatedStructureFmu>;

pub fn guid_for(structure: &StructureFile) -> String {
    fmi2_export::content_guid(&IsolatedStructureFmu::new(structure).0)
}

/// The ten-story lab structure and a resources folder `name` holding it, as the packer writes it.
pub fn ten_story_resources(name: &str) -> (StructureFile, std::path::PathBuf) {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../structures/ten_story_lab.toml"
    ))
    .unwrap();
    let dir = resources_dir(name, &[(STRUCTURE_RESOURCE, &text)]);
    (StructureFile::parse(&text).unwrap(), dir)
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

/// Whether two runs' outputs (of [`run`]) are the same bit for bit.
pub fn same_bits(a: &[Vec<f64>], b: &[Vec<f64>]) -> bool {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .all(|(x, y)| x.to_bits() == y.to_bits())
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
