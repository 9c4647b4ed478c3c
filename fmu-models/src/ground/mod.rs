//! The FMU `GroundMotion`: a ground acceleration source with one output `ag` [m/s2], so that an
//! SSP archive (and a Modelica or Simulink user) drives the plant from an element inside the
//! system. Joins [`semiactive::ground_motion`] to [`fmi2_export`] through the table of
//! [`variables`].
//!
//! The samples are built once at fmi2ExitInitializationMode (the built-in excitations from their
//! seed, or `resources/ground_motion.csv` read from the FMU's resources folder); doStep only
//! looks up ag at t + h (no allocation). ag at a communication point on the sample grid is the
//! sample itself, as the master's `--motion` gives it, so the same motion drives the plant
//! whether it comes from this FMU or from the master.

pub mod docs;
pub mod variables;

use fmi2_export::{Model, ModelInfo, Start, Step, StepOutcome, Values};
use semiactive::ground_motion::{samples, value_at, MotionKind, MotionSpec};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use variables::{Layout, Starts, START_RESOURCE};

pub const MODEL_IDENTIFIER: &str = "GroundMotion";

/// The record a `motion = record` reads, in the resources folder.
pub const RECORD_RESOURCE: &str = "ground_motion.csv";

/// What a GroundMotion FMU with the start values `starts_text` (`resources/start_values.txt`,
/// see [`Starts::parse`]) carries besides its binaries: its modelDescription.xml and
/// documentation/index.html, as its binary describes itself at fmi2Instantiate (the GUID is
/// that of this description). For `cosim ground-motion`, which writes such FMUs.
pub fn described_with(starts_text: &str) -> Result<(String, String), String> {
    let (info, _) = GroundMotionFmu::with_starts(None, &Starts::parse(starts_text)?);
    Ok((
        fmi2_export::model_description_xml(&info),
        docs::index_html(&info),
    ))
}

/// More samples than this are refused (a 1e5 s excitation at 1 ms has 1e8: 800 MB).
const MAX_SAMPLES: f64 = 2e7;

/// The samples as run (shared: a saved FMU state only refers to them) and their step.
#[derive(Clone)]
pub struct Running {
    samples: Arc<[f64]>,
    step: f64,
}

#[derive(Clone)]
pub struct GroundMotionFmu {
    layout: Layout,
    resources: Option<PathBuf>,
}

impl GroundMotionFmu {
    /// The shipped FMU: the default start values.
    pub fn new(resources: Option<&Path>) -> (ModelInfo, Self) {
        Self::with_starts(resources, &Starts::default())
    }

    /// An FMU whose parameters start at `starts` (a written FMU's `resources/start_values.txt`).
    pub fn with_starts(resources: Option<&Path>, starts: &Starts) -> (ModelInfo, Self) {
        let (info, layout) = variables::describe(starts);
        let resources = resources.map(Path::to_path_buf);
        (info, GroundMotionFmu { layout, resources })
    }

    fn spec(&self, v: &Values) -> Result<MotionSpec, String> {
        let l = &self.layout;
        let kind = l.motion.read(v)?;
        let positive = |vr, name: &str| {
            if v[vr] > 0.0 {
                Ok(v[vr])
            } else {
                Err(format!("parameter \"{name}\" = {} must be > 0", v[vr]))
            }
        };
        let spec = MotionSpec {
            kind,
            seed: v[l.seed] as u64,
            rms: v[l.rms],
            duration: positive(l.duration, "duration")?,
            step: v[l.sample_step],
            time_scale: positive(l.time_scale, "timeScale")?,
            pga: v[l.pga],
        };
        if kind != MotionKind::Record && spec.duration / (spec.step / spec.time_scale) > MAX_SAMPLES
        {
            return Err(format!(
                "duration {} s at sampleStep {} s / timeScale {} would need more than {MAX_SAMPLES:e} samples",
                spec.duration, spec.step, spec.time_scale
            ));
        }
        Ok(spec)
    }

    fn build(&self, v: &Values) -> Result<Running, String> {
        let spec = self.spec(v)?;
        let record = match spec.kind {
            MotionKind::Record => {
                let path = self
                    .resources
                    .as_ref()
                    .map(|r| r.join(RECORD_RESOURCE))
                    .ok_or("motion = 2 (record): the importer gave no resources folder")?;
                Some(std::fs::read_to_string(&path).map_err(|e| {
                    format!("motion = 2 (record): cannot read {}: {e}", path.display())
                })?)
            }
            _ => None,
        };
        let s = samples(&spec, record.as_deref())?;
        Ok(Running {
            samples: s.into(),
            step: spec.step,
        })
    }
}

impl Model for GroundMotionFmu {
    type Running = Running;

    fn describe(resources: Option<&Path>) -> Result<(ModelInfo, Self), String> {
        let file = resources
            .map(|r| r.join(START_RESOURCE))
            .filter(|p| p.is_file());
        let starts = match file {
            Some(p) => Starts::parse(
                &std::fs::read_to_string(&p)
                    .map_err(|e| format!("cannot read {}: {e}", p.display()))?,
            )?,
            None => Starts::default(),
        };
        Ok(Self::with_starts(resources, &starts))
    }

    fn initialize(&self, values: &mut Values, start: Start) -> Result<Running, String> {
        let r = self.build(values)?;
        let l = &self.layout;
        values[l.peak] = semiactive::excitation::peak_abs(&r.samples);
        values[l.length] = r.step * r.samples.len().saturating_sub(1) as f64;
        values[l.ag] = value_at(&r.samples, r.step, start.t);
        start.log.event(&format!(
            "GroundMotion: {} samples at {} s, PGA {} m/s2",
            r.samples.len(),
            r.step,
            values[l.peak]
        ));
        Ok(r)
    }

    fn do_step(&self, r: &mut Running, values: &mut Values, step: Step) -> StepOutcome {
        values[self.layout.ag] = value_at(&r.samples, r.step, step.t + step.h);
        StepOutcome::Done
    }

    fn save_state(&self, _r: &Running, _out: &mut Vec<f64>) {}

    fn restore_state(
        &self,
        current: Option<&Running>,
        values: &Values,
        data: &[f64],
    ) -> Result<Running, String> {
        if !data.is_empty() {
            return Err(format!("expected no state values, got {}", data.len()));
        }
        // The samples follow from the (fixed) parameters saved with the state.
        match current {
            Some(r) => Ok(r.clone()),
            None => self.build(values),
        }
    }
}
