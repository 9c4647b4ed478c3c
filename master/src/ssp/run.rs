//! The runner: an archive's system through [`ClosedLoop`], in the order of SPEC section 4, its
//! ground acceleration from the archive's own GroundMotion element (or from samples given in its
//! place).

use super::{read_ssp, SspComponent, SspSystem};
use crate::cases::recorded;
use crate::cosim::{ClosedLoop, Connection, Fmu, Record, Steps, TimeGrid, Value};
use crate::fmu_file::read_zip_entry;
use fmi::schema::fmi2::Causality;
use std::path::Path;

static RUN_COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Where [`run_archive`] takes the plant's ground acceleration from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ground<'a> {
    /// The archive's ground-motion element (a component whose `ag` drives the plant's) with its
    /// bindings of the selection, from t = 0 to the DefaultExperiment's stopTime at the step
    /// `h` (`None`: the element's bound `sampleStep`).
    Element { h: Option<f64> },
    /// These samples at step `h` in the element's place (the element and its parameters are left
    /// out), as for an older archive whose system input `ag` drives the plant.
    Samples { ag: &'a [f64], h: f64 },
}

/// What [`run_archive`] ran.
#[derive(Clone, Debug, PartialEq)]
pub struct ArchiveRun {
    pub record: Record,
    /// The ground-motion element's name, if the archive has one.
    pub element: Option<String>,
    /// With [`Ground::Element`]: the element's parameters as bound (in the order applied).
    pub element_parameters: Vec<(String, Value)>,
    /// The communication step \[s\].
    pub h: f64,
}

/// Run an archive (see [`read_ssp`] for `selection`) with [`ClosedLoop`] over the ground
/// acceleration samples `ag` at step `h` (SPEC 4 order), in the GroundMotion element's place
/// ([`Ground::Samples`] on [`TimeGrid::Exact`]). The record has the columns of
/// [`crate::cases::recorded`] (those the FMUs have) and every other declared Real connector,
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
    Ok(run_archive(path, selection, Ground::Samples { ag, h }, grid)?.record)
}

/// Run an archive as [`run_ssp`] does, the ground acceleration from `ground`: by default the
/// archive's own GroundMotion element, so that it runs as it is, as the SSP engines run it.
pub fn run_archive(
    path: &Path,
    selection: &str,
    ground: Ground,
    grid: TimeGrid,
) -> Result<ArchiveRun, String> {
    let mut sys = read_ssp(path, selection)?;
    let what = format!("{}: {}", path.display(), sys.ssd);
    // The ground-motion element: a component whose output ag drives the plant's ag.
    let element = sys
        .connections
        .iter()
        .find(|c| c.from == "ag" && c.to == "ag")
        .cloned();
    let mut ground_comp: Option<(SspComponent, Vec<(String, Value)>)> = None;
    if let Some(g) = &element {
        let comp = sys
            .components
            .iter()
            .find(|c| c.name == g.from_element)
            .cloned()
            .ok_or_else(|| {
                format!(
                    "{what}: the plant's ag comes from \"{}\", which is not a component",
                    g.from_element
                )
            })?;
        let parameters = sys
            .parameters
            .iter()
            .filter(|p| p.0 == comp.name)
            .map(|p| (p.1.clone(), p.2))
            .collect();
        sys.components.retain(|c| c.name != g.from_element);
        sys.parameters.retain(|p| p.0 != g.from_element);
        sys.connections.retain(|c| c != g);
        if let Some(c) = sys
            .connections
            .iter()
            .find(|c| c.to_element == g.from_element)
        {
            return Err(format!(
                "{what}: the ground-motion element \"{}\" has an input ({}.{} -> {}.{}); this master samples one without inputs",
                g.from_element, c.from_element, c.from, c.to_element, c.to
            ));
        }
        sys.inputs
            .push(("ag".into(), g.to_element.clone(), "ag".into()));
        ground_comp = Some((comp, parameters));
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
    let (h, points) = match (ground, &ground_comp) {
        (Ground::Samples { ag, h }, _) => (h, ag.len()),
        (Ground::Element { .. }, None) => {
            return Err(format!(
                "{what}: no ground-motion element (a component whose ag drives the plant's ag); \
                 give the ground motion in its place (cosim ssp run --motion M)"
            ))
        }
        (Ground::Element { h }, Some((comp, parameters))) => {
            let h = match h {
                Some(h) => h,
                None => match parameters.iter().rev().find(|p| p.0 == "sampleStep") {
                    Some((_, Value::Real(s))) => *s,
                    _ => {
                        return Err(format!(
                            "{what}: the ground-motion element \"{}\" binds no Real sampleStep: give the communication step (--step)",
                            comp.name
                        ))
                    }
                },
            };
            (h, element_points(&sys, &what, h)?)
        }
    };
    let steps = Steps::new(grid, h).map_err(|e| format!("{what}: {e}"))?;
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
        let load = |i: usize, comp: &SspComponent, parameters: &[(String, Value)]| {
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
            for (n, v) in parameters {
                fmu.set_parameter(n, *v)
                    .map_err(|e| format!("{what}: parameter {}.{n}: {e}", comp.name))?;
            }
            Ok::<Fmu, String>(fmu)
        };
        let own = |comp: &SspComponent| -> Vec<(String, Value)> {
            sys.parameters
                .iter()
                .filter(|p| p.0 == comp.name)
                .map(|p| (p.1.clone(), p.2))
                .collect()
        };
        let sampled;
        let ag: &[f64] = match (ground, &ground_comp) {
            (Ground::Samples { ag, .. }, _) => ag,
            (Ground::Element { .. }, Some((comp, parameters))) => {
                let fmu = load(2, comp, parameters)?;
                sampled = sample_element(fmu, &steps, points)
                    .map_err(|e| format!("{what}: the ground-motion element: {e}"))?;
                &sampled
            }
            (Ground::Element { .. }, None) => unreachable!("refused above"),
        };
        let plant = load(0, pc, &own(pc))?;
        let ctrl = load(1, cc, &own(cc))?;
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
        lp.run(ag, h, &pr, &cr, 1)?.complete()
    })();
    let _ = std::fs::remove_dir_all(&dir);
    Ok(ArchiveRun {
        record: result?,
        element: ground_comp.as_ref().map(|(c, _)| c.name.clone()),
        element_parameters: match ground {
            Ground::Element { .. } => ground_comp.map(|(_, p)| p).unwrap_or_default(),
            Ground::Samples { .. } => vec![],
        },
        h,
    })
}

/// The number of communication points t_0 .. t_n from 0 to the DefaultExperiment's stopTime at
/// step `h` (n = stopTime / h, a part step at the end dropped as the master's own samples of a
/// record drop it).
fn element_points(sys: &SspSystem, what: &str, h: f64) -> Result<usize, String> {
    let (start, stop) = sys.default_experiment;
    if start.is_some_and(|s| s != 0.0) {
        return Err(format!(
            "{what}: DefaultExperiment startTime = {}; this master starts at 0",
            start.unwrap_or(0.0)
        ));
    }
    let stop = stop.ok_or_else(|| {
        format!("{what}: no DefaultExperiment stopTime, which says how long to run the ground-motion element: give the ground motion in its place (--motion)")
    })?;
    if !(stop.is_finite() && stop >= h && h > 0.0) {
        return Err(format!(
            "{what}: DefaultExperiment stopTime = {stop} s: needs at least one step of {h} s"
        ));
    }
    Ok((stop / h * (1.0 + 1e-12) + 1e-9).floor() as usize + 1)
}

/// The element's output ag at the communication points t_0 .. t_(points-1) of `steps`. It has no
/// inputs, so sampling it over the grid first and then running [`ClosedLoop`] on these samples
/// gives the plant what stepping it alongside would: ag(t_k) as its doStep from t_(k-1) with the
/// grid's step gives it, as an engine steps it, and nothing of the loop can change it.
fn sample_element(mut fmu: Fmu, steps: &Steps, points: usize) -> Result<Vec<f64>, String> {
    let result = (|| {
        let vr = fmu.real_vr("ag", &[Causality::Output])?;
        fmu.initialize(0.0)?;
        let mut v = [0.0];
        let mut ag = Vec::with_capacity(points);
        fmu.get_reals(&[vr], &mut v, 0.0)?;
        ag.push(v[0]);
        for k in 0..points.saturating_sub(1) {
            fmu.do_step(steps.time(k), steps.step(k))?;
            fmu.get_reals(&[vr], &mut v, steps.time(k + 1))?;
            ag.push(v[0]);
        }
        Ok(ag)
    })();
    fmu.terminate();
    result
}
