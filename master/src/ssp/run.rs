//! The runner: an archive's system through [`ClosedLoop`], in the order of SPEC section 4.

use super::{read_ssp, read_zip_entry};
use crate::cosim::{ClosedLoop, Connection, Fmu, Record, TimeGrid};
use crate::study::recorded;
use fmi::schema::fmi2::Causality;
use std::path::Path;

static RUN_COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Run an archive (see [`read_ssp`] for `selection`) with [`ClosedLoop`] over the ground
/// acceleration samples `ag` at step `h` (SPEC 4 order). The component whose `ag` the ground
/// motion drives (the GroundMotion element's output, or the system input of an older archive)
/// is the plant, the other the controller; `ag` takes the GroundMotion element's place (give the
/// same motion, e.g. `--motion kanai-tajimi --duration T` for the study's archive, to run what
/// the engines run). The record has the columns
/// of [`crate::study::recorded`] (those the FMUs have) and every other declared Real connector,
/// named `plant.NAME` and `ctrl.NAME`.
pub fn run_ssp(path: &Path, selection: &str, ag: &[f64], h: f64) -> Result<Record, String> {
    run_ssp_on(path, selection, ag, h, TimeGrid::Exact)
}

/// [`run_ssp`] with the communication points on `grid` ([`TimeGrid::Nanoseconds`]: those OSP
/// libcosim gives the FMUs).
pub fn run_ssp_on(
    path: &Path,
    selection: &str,
    ag: &[f64],
    h: f64,
    grid: TimeGrid,
) -> Result<Record, String> {
    let mut sys = read_ssp(path, selection)?;
    let what = format!("{}: {}", path.display(), sys.ssd);
    // The ground-motion element (a component whose ag drives the plant's ag): this master
    // drives plant.ag from `ag` in its place, so it is left out (its parameters with it).
    if let Some(g) = sys
        .connections
        .iter()
        .find(|c| c.from == "ag" && c.to == "ag")
        .cloned()
    {
        sys.components.retain(|c| c.name != g.from_element);
        sys.parameters.retain(|p| p.0 != g.from_element);
        sys.connections.retain(|c| c != &g);
        sys.inputs
            .push(("ag".into(), g.to_element.clone(), "ag".into()));
    }
    if sys.components.len() != 2 {
        return Err(format!(
            "{what}: {} components besides the ground motion; this master runs a plant and a controller",
            sys.components.len()
        ));
    }
    if sys.inputs.len() != 1 || sys.inputs[0].2 != "ag" {
        return Err(format!(
            "{what}: needs exactly one ground motion, connected to the plant's ag (found {:?})",
            sys.inputs
        ));
    }
    let plant_name = sys.inputs[0].1.clone();
    let pi = sys
        .components
        .iter()
        .position(|c| c.name == plant_name)
        .ok_or_else(|| {
            format!("{what}: the ground motion goes to \"{plant_name}\", which is not a component")
        })?;
    let (pc, cc) = (&sys.components[pi], &sys.components[1 - pi]);
    let mut to_ctrl = Vec::new();
    let mut to_plant = Vec::new();
    for c in &sys.connections {
        if c.from_element == pc.name && c.to_element == cc.name {
            to_ctrl.push(Connection::new(&c.from, &c.to));
        } else if c.from_element == cc.name && c.to_element == pc.name {
            to_plant.push(Connection::new(&c.from, &c.to));
        } else {
            return Err(format!(
                "{what}: connection {}.{} -> {}.{} is not between the plant and the controller",
                c.from_element, c.from, c.to_element, c.to
            ));
        }
    }
    // Extract the FMUs next to each other in a fresh directory, removed afterwards.
    let dir = std::env::temp_dir().join(format!(
        "ssp-run-{}-{}",
        std::process::id(),
        RUN_COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let result = (|| {
        let mut fmus = Vec::new();
        for (i, comp) in [pc, cc].into_iter().enumerate() {
            let file = dir.join(format!(
                "{i}-{}",
                Path::new(&comp.source)
                    .file_name()
                    .and_then(|s| s.to_str())
                    .unwrap_or("component.fmu")
            ));
            std::fs::write(&file, read_zip_entry(path, &comp.source)?)
                .map_err(|e| format!("cannot write {}: {e}", file.display()))?;
            let mut fmu = Fmu::load(&comp.name, &file)?;
            for (_, n, v) in sys.parameters.iter().filter(|p| p.0 == comp.name) {
                fmu.set_parameter(n, *v)
                    .map_err(|e| format!("{what}: parameter {}.{n}: {e}", comp.name))?;
            }
            fmus.push(fmu);
        }
        let ctrl = fmus.pop().unwrap();
        let plant = fmus.pop().unwrap();
        let (pr0, cr0) = recorded(plant.stories());
        let mut pr: Vec<String> = pr0.into_iter().filter(|s| plant.has(s)).collect();
        let mut cr: Vec<String> = cr0.into_iter().filter(|s| ctrl.has(s)).collect();
        let any = [Causality::Output, Causality::Input];
        for (list, fmu, comp) in [(&mut pr, &plant, pc), (&mut cr, &ctrl, cc)] {
            for (name, _) in &comp.connectors {
                if !list.contains(name) && fmu.real_vr(name, &any).is_ok() {
                    list.push(name.clone());
                }
            }
        }
        let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant)
            .map_err(|e| format!("{what}: {e}"))?;
        lp.time_grid = grid;
        lp.run(ag, h, &pr, &cr, 1)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}
