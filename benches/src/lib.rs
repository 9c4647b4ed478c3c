//! Shared set-up of the criterion benchmarks in `benches/benches/`: the in-process models
//! configured as the FMUs' defaults, a realistic excitation, and controller inputs recorded from
//! the plant's response to it.

use semiactive::controller::{ControllerConfig, ControllerInputs, ForceLaw, MrDamperController};
use semiactive::damper::{BoucWenParams, Damper, LuGreParams};
use semiactive::excitation::BandLimitedRandom;
use semiactive::kalman::Feedback;
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::structure::{ShearBuilding, StructureFile};
use semiactive::voltage::VoltageLaw;
use std::path::PathBuf;

/// The packed FMUs of `cargo run --release -p packer` (in `project_data::fmu_dir()`, or in
/// $BENCH_FMU_DIR: copy them there to keep a concurrent packer run from replacing them during the
/// benchmarks), or a panic that says how to build them.
pub fn fmus() -> (PathBuf, PathBuf) {
    let dir = std::env::var_os("BENCH_FMU_DIR").map_or_else(project_data::fmu_dir, PathBuf::from);
    (
        project_data::packed_fmu_in(&dir, "IsolatedStructure"),
        project_data::packed_fmu_in(&dir, "MRDamperController"),
    )
}

/// The study of the four-story FMUs of [`fmus`] with their own parameters, on `ag` at 1 kHz.
pub fn study_config(ag: Vec<f64>) -> master::study::StudyConfig {
    let (plant_fmu, controller_fmu) = fmus();
    master::study::StudyConfig {
        plant_fmu,
        controller_fmu,
        stories: 4,
        ag,
        h: 1e-3,
        plant_parameters: vec![],
        controller_parameters: vec![],
        v_max: 1.25,
        time_grid: master::cosim::TimeGrid::Exact,
    }
}

/// The built-in band-limited random ground acceleration (0-20 Hz, 0.5 m/s2 RMS, seed 1) over
/// `duration` seconds at 1 kHz. Its components have periods dividing the duration, so cycling
/// through the samples is a continuous signal.
pub fn excitation(duration: f64) -> Vec<f64> {
    BandLimitedRandom::lasting(duration).samples()
}

pub fn four_story() -> ShearBuilding {
    StructureFile::four_story_lab().building().unwrap()
}

/// An N-story lab-scale building: the four-story model's isolation layer under N - 1 equal
/// stories whose stiffness tapers with height (like structures/ten_story_lab.toml).
pub fn building(n: usize) -> ShearBuilding {
    if n == 4 {
        return four_story();
    }
    let mut m = vec![1.38];
    let mut k = vec![0.89e3];
    let mut c = vec![7.585];
    for i in 1..n {
        let taper = 1.0 - 0.5 * (i - 1) as f64 / (n - 1) as f64;
        m.push(1.2);
        k.push(6.0e3 * taper);
        c.push(0.40 * taper);
    }
    ShearBuilding::new(m, k, c).unwrap()
}

/// `none`, `lugre` (Table I converged) or `bouc_wen` (Spencer 1997).
pub fn damper(name: &str) -> Damper {
    match name {
        "none" => Damper::None,
        "lugre" => Damper::LuGre(LuGreParams::TABLE_I_CONVERGED),
        "bouc_wen" => Damper::BoucWen(BoucWenParams::SPENCER_1997),
        _ => panic!("unknown damper {name}"),
    }
}

/// The plant FMU's defaults (default tolerances) with `damper`, four-story.
pub fn plant(damper: Damper) -> IsolatedPlant {
    plant_of(four_story(), damper)
}

/// The plant FMU's defaults (default tolerances) with `damper` on `building`.
pub fn plant_of(building: ShearBuilding, damper: Damper) -> IsolatedPlant {
    let v_max = if matches!(damper, Damper::BoucWen(_)) {
        2.25
    } else {
        LuGreParams::V_MAX
    };
    IsolatedPlant::new(PlantConfig::new(building, damper, v_max)).unwrap()
}

/// The controller FMU's defaults with `force_law`, `voltage_law`, on the N-story `design_model`.
pub fn controller(
    design_model: ShearBuilding,
    force_law: ForceLaw,
    voltage_law: VoltageLaw,
) -> MrDamperController {
    controller_with(design_model, force_law, voltage_law, Feedback::FullState)
}

/// As [`controller`], with the states from `feedback`.
pub fn controller_with(
    design_model: ShearBuilding,
    force_law: ForceLaw,
    voltage_law: VoltageLaw,
    feedback: Feedback,
) -> MrDamperController {
    let mut cfg = ControllerConfig {
        design_model,
        force_law,
        feedback,
        ..ControllerConfig::default()
    };
    cfg.voltage.law = voltage_law;
    MrDamperController::new(cfg).unwrap()
}

/// One sample of the controller's inputs.
#[derive(Clone, Debug)]
pub struct Sample {
    pub x: Vec<f64>,
    pub xd: Vec<f64>,
    /// Absolute floor accelerations (the Kalman estimator's measurements).
    pub a: Vec<f64>,
    pub f: f64,
}

impl Sample {
    pub fn inputs(&self) -> ControllerInputs<'_> {
        ControllerInputs {
            x: &self.x,
            xd: &self.xd,
            a: &self.a,
            f_meas: self.f,
            v_meas: 0.0,
        }
    }
}

/// The four-story plant with the LuGre damper at 0.5 V under `ag`: its outputs x, xd, f at every
/// communication point (what the controller sees in the study).
pub fn recorded_samples(ag: &[f64]) -> Vec<Sample> {
    recorded_samples_of(four_story(), ag)
}

/// As [`recorded_samples`], for the plant on `building`.
pub fn recorded_samples_of(building: ShearBuilding, ag: &[f64]) -> Vec<Sample> {
    let mut p = plant_of(building, damper("lugre"));
    let n = p.stories();
    let mut out = PlantOutputs::zeros(n);
    let mut scratch = vec![0.0; p.dim()];
    let mut rec = Vec::with_capacity(ag.len());
    for &a in ag {
        let u = PlantInputs {
            ag: a,
            v: 0.5,
            f_act: 0.0,
        };
        p.step(&u, 1e-3).unwrap();
        p.outputs(&u, &mut out, &mut scratch);
        rec.push(Sample {
            x: out.x.clone(),
            xd: out.xd.clone(),
            a: out.a.clone(),
            f: out.f,
        });
    }
    rec
}
