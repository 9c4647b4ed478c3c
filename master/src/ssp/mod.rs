//! SSP 1.0 archives (System Structure and Parameterization, `.ssp`) of the coupled system.
//!
//! [`write_ssp`] packs the plant and controller FMUs with an SSD per connection variant and one
//! parameter set (`.ssv`) per study case:
//!
//! ```text
//! SystemStructure.ssd        plant + ctrl, SPEC 4 connections (ctrl.v -> plant.v), binds case (d)
//! IdealActive.ssd            the same with ctrl.f_d -> plant.f_act (case (i))
//! IdealSemiActive.ssd        the same with ctrl.f_sa -> plant.f_act (case (j))
//! resources/IsolatedStructure.fmu, resources/MRDamperController.fmu (`cosim ssp write`: the
//!     delayed controller, see [`delayed_controller`]), resources/GroundMotion.fmu
//! resources/case_a.ssv ... resources/case_j.ssv   system-level names: plant.damperModel, ctrl.forceLaw, ...
//! ```
//!
//! The ground acceleration comes from an element of the system, the GroundMotion FMU
//! (`ground.ag` -> `plant.ag`), so that the archive runs as it is in any SSP engine; each
//! component also binds its own part of every case (`resources/case_X_COMPONENT.ssv`), since the
//! engines apply component-level bindings only (docs/ssp.md).
//!
//! [`read_ssp`] parses an archive (the SSD, its parameter bindings, inline or in `.ssv` files)
//! into a [`SspSystem`], and [`run_ssp`] runs it with [`crate::cosim::ClosedLoop`] in the order of SPEC
//! section 4, with its own ground-motion samples in the GroundMotion element's place (an older
//! archive's system input connector `ag` is read too). Only what that master can run is accepted:
//! one flat system of a plant and a controller besides the ground motion, plant <-> controller
//! connections without transformations, and parameter values of type Real, Integer or Boolean;
//! anything else is refused with a message rather than ignored.
//!
//! One file per concern: `write.rs` (the archive writer), `read.rs` (the SSD and SSV reader),
//! `run.rs` (the runner).

mod read;
mod run;
mod write;

pub use read::{read_ssp, read_ssv_file, SspComponent, SspConnection, SspSystem};
pub use run::{run_archive, run_ssp, run_ssp_on, ArchiveRun, Ground};
pub use write::{
    benchmark_ssv, ssv_text, write_ssp, BenchmarkSets, WriteOptions, Written, GROUND_MOTION_CSV,
};

use crate::study::Case;
use std::io::Read;
use std::path::{Path, PathBuf};

pub const SSD_DEFAULT: &str = "SystemStructure.ssd";
pub const SSD_IDEAL_ACTIVE: &str = "IdealActive.ssd";
pub const SSD_IDEAL_SEMI_ACTIVE: &str = "IdealSemiActive.ssd";
/// Component names in the SSD (also the prefixes of the parameter names in the `.ssv` files).
pub const PLANT: &str = "plant";
pub const CONTROLLER: &str = "ctrl";
pub const PLANT_SOURCE: &str = "resources/IsolatedStructure.fmu";
/// The ground-motion element: the GroundMotion FMU, whose `ag` drives the plant's.
pub const GROUND: &str = "ground";
pub const GROUND_MODEL: &str = "GroundMotion";
pub const GROUND_SOURCE: &str = "resources/GroundMotion.fmu";
pub const CONTROLLER_SOURCE: &str = "resources/MRDamperController.fmu";
/// The system's name (and the archive's default file stem).
pub const SYSTEM_NAME: &str = "IsolatedBuilding";

pub(crate) const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub(crate) const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub(crate) const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// The SSD of a case's connection variant (`ideal` = [`crate::study::CaseSetup::ideal_output`]).
pub fn ssd_for(ideal: Option<&str>) -> &'static str {
    match ideal {
        None => SSD_DEFAULT,
        Some("f_d") => SSD_IDEAL_ACTIVE,
        Some(_) => SSD_IDEAL_SEMI_ACTIVE,
    }
}

/// The archive entry of a component's part of the parameter set `set` (`case_d`), bound by that
/// component in the SSD (names without the component prefix).
pub fn component_ssv(set: &str, component: &str) -> String {
    format!("resources/{set}_{component}.ssv")
}

/// The archive entry of a case's parameter set.
pub fn ssv_for(case: Case) -> String {
    format!("resources/case_{}.ssv", case.letter())
}

/// The entry that marks the controller with a one-sample computation delay
/// (`fmu_models::controller::DELAY_RESOURCE`; the master reads FMUs as files and links no model).
pub const DELAY_RESOURCE_ENTRY: &str = "resources/computation_delay.txt";

/// Whether the controller FMU `fmu` is the delayed variant (no direct feedthrough, issue 14).
pub fn is_delayed_controller(fmu: &Path) -> Result<bool, String> {
    let f = std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
    let z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{} is not a zip archive: {e}", fmu.display()))?;
    Ok(z.index_for_name(DELAY_RESOURCE_ENTRY).is_some())
}

/// The delayed variant of the controller FMU `controller`: itself if it is one, else
/// `<stem>Delayed.fmu` beside it (the packer writes both, e.g. MRDamperControllerDelayed.fmu).
pub fn delayed_controller(controller: &Path) -> Result<PathBuf, String> {
    if is_delayed_controller(controller)? {
        return Ok(controller.to_path_buf());
    }
    let stem = controller
        .file_stem()
        .and_then(|s| s.to_str())
        .ok_or_else(|| format!("{}: no file name", controller.display()))?;
    let sibling = controller.with_file_name(format!("{stem}Delayed.fmu"));
    match is_delayed_controller(&sibling) {
        Ok(true) => Ok(sibling),
        Ok(false) => Err(format!(
            "{} has no {DELAY_RESOURCE_ENTRY}: not the delayed variant of {}",
            sibling.display(),
            controller.display()
        )),
        Err(e) => Err(format!(
            "{e} (the delayed variant of {}: the packer writes MRDamperControllerDelayed.fmu and MRDamperController10Delayed.fmu; for another controller give --feedthrough)",
            controller.display()
        )),
    }
}

pub(crate) fn read_zip_entry(zip_path: &Path, entry: &str) -> Result<Vec<u8>, String> {
    let f = std::fs::File::open(zip_path)
        .map_err(|e| format!("cannot open {}: {e}", zip_path.display()))?;
    let mut z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{} is not a zip archive: {e}", zip_path.display()))?;
    let mut file = z
        .by_name(entry)
        .map_err(|e| format!("{}: no entry {entry}: {e}", zip_path.display()))?;
    let mut buf = Vec::new();
    file.read_to_end(&mut buf)
        .map_err(|e| format!("{}: reading {entry}: {e}", zip_path.display()))?;
    Ok(buf)
}

pub(crate) fn zip_entry_text(zip_path: &Path, entry: &str) -> Result<String, String> {
    String::from_utf8(read_zip_entry(zip_path, entry)?)
        .map_err(|e| format!("{}: {entry} is not UTF-8: {e}", zip_path.display()))
}

#[cfg(test)]
mod tests {
    use super::read::parameter_set;
    use super::*;
    use crate::cosim::Value;
    use crate::study::{run_case, StudyConfig};

    #[test]
    fn parameter_set_round_trip() {
        let ps = vec![
            ("plant.damperModel".to_string(), Value::Integer(1)),
            ("plant.isolationLocked".into(), Value::Boolean(false)),
            ("ctrl.rho".into(), Value::Real(0.1)),
            ("ctrl.tiny".into(), Value::Real(1e-300)),
            ("a&b".into(), Value::Real(-36.2)),
        ];
        let text = ssv_text("s", "x < y", &ps).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        assert_eq!(parameter_set(doc.root_element(), "test").unwrap(), ps);
        assert!(ssv_text("s", "", &[("x".into(), Value::Real(f64::NAN))]).is_err());
    }

    #[test]
    fn archive_runs_like_the_study() {
        let (plant, ctrl) = (
            project_data::packed_fmu("IsolatedStructure"),
            project_data::packed_fmu("MRDamperController"),
        );
        let out = std::env::temp_dir().join(format!("ssp-unit-{}.ssp", std::process::id()));
        let opts = WriteOptions {
            plant_fmu: plant.clone(),
            controller_fmu: ctrl.clone(),
            stop_time: 1.0,
            ..Default::default()
        };
        let w = write_ssp(&out, &opts).unwrap();
        assert_eq!(w.stories, 4);
        let sys = read_ssp(&out, "").unwrap();
        // Each component binds its part of case (d) (the SSD's own set, listed first).
        let parts = |set: &str| -> Vec<String> {
            [GROUND, PLANT, CONTROLLER]
                .iter()
                .map(|c| component_ssv(set, c))
                .collect()
        };
        assert_eq!(sys.parameter_sources, parts("case_d"));
        assert_eq!(
            read_ssp(&out, "c").unwrap().parameter_sources,
            parts("case_c")
        );
        assert!(sys.inputs.is_empty(), "{:?}", sys.inputs);
        // ground.ag -> plant.ag, x[i], xd[i] and a[i] to the controller, f -> f_meas, v -> v
        assert_eq!(sys.connections.len(), 1 + 3 * 4 + 2);
        assert!(sys
            .parameters
            .contains(&(GROUND.into(), "motion".into(), Value::Integer(1))));
        assert_eq!(read_ssp(&out, "i").unwrap().ssd, SSD_IDEAL_ACTIVE);
        assert!(read_ssp(&out, "z").is_err() && read_ssp(&out, "resources/none.ssv").is_err());
        let h = 1e-3;
        let ag: Vec<f64> = semiactive::excitation::BandLimitedRandom {
            seed: 7,
            rms: 0.5,
            duration: 0.3,
            dt: h,
            ..Default::default()
        }
        .samples();
        let cfg = StudyConfig {
            plant_fmu: plant,
            controller_fmu: ctrl,
            stories: 4,
            ag: ag.clone(),
            h,
            plant_parameters: vec![],
            controller_parameters: vec![],
            v_max: w.v_max,
            time_grid: crate::cosim::TimeGrid::Exact,
        };
        for case in [Case::A, Case::D, Case::E, Case::J] {
            let (want, _) = run_case(&cfg, case).unwrap();
            let got = run_ssp(&out, &case.letter().to_string(), &ag, h).unwrap();
            assert_eq!(got.rows.len(), want.rows.len());
            for c in &want.columns {
                assert_eq!(
                    got.column(c),
                    want.column(c),
                    "case ({}) column {c}",
                    case.letter()
                );
            }
        }
        std::fs::remove_file(&out).unwrap();
    }
}
