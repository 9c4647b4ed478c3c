//! The controller's Kalman estimate checked in closed loop (SPEC section 7): the packed plant and
//! controller FMUs with `feedback = kalman`, the SPEC 4 connections (the controller gets a\[i\],
//! x\[1\] and f_meas), optionally with Gaussian sensor noise on every measurement, and the true
//! isolation-layer states beside the estimates.

use crate::cosim::{standard_connections, ClosedLoop, Fmu, Measurement, Value};
use crate::metrics::rms;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// True and estimated states of floor 1 at every communication point.
#[derive(Clone, Debug, Default)]
pub struct EstimationRun {
    pub t: Vec<f64>,
    pub x1: Vec<f64>,
    pub x1_hat: Vec<f64>,
    pub xd1: Vec<f64>,
    pub xd1_hat: Vec<f64>,
}

impl EstimationRun {
    /// RMS(estimate - true) / RMS(true) of x\[1\] and xd\[1\] over the points with t >= `from`.
    pub fn relative_errors(&self, from: f64) -> (f64, f64) {
        let k0 = self
            .t
            .iter()
            .position(|&t| t >= from)
            .unwrap_or(self.t.len());
        let rel = |truth: &[f64], est: &[f64]| {
            let err: Vec<f64> = truth[k0..]
                .iter()
                .zip(&est[k0..])
                .map(|(a, b)| b - a)
                .collect();
            rms(&err) / rms(&truth[k0..])
        };
        (rel(&self.x1, &self.x1_hat), rel(&self.xd1, &self.xd1_hat))
    }

    /// The series as the estimation figure takes them, captioned with `errors`
    /// ([`EstimationRun::relative_errors`]).
    pub fn traces(&self, errors: (f64, f64)) -> crate::plots::EstimateTraces<'_> {
        crate::plots::EstimateTraces {
            t: &self.t,
            x1: &self.x1,
            x1_hat: &self.x1_hat,
            xd1: &self.xd1,
            xd1_hat: &self.xd1_hat,
            errors,
        }
    }
}

/// Gaussian noise of standard deviation `level * scale[j]` on measurement j (seeded).
struct SensorNoise {
    scale: Vec<f64>,
    rng: ChaCha8Rng,
}

impl Measurement for SensorNoise {
    fn measure(&mut self, _k: usize, values: &mut [f64]) {
        for (y, s) in values.iter_mut().zip(&self.scale) {
            // Box-Muller: a standard normal deviate from two uniform ones.
            let (u1, u2): (f64, f64) = (self.rng.gen::<f64>().max(1e-300), self.rng.gen());
            *y += s * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        }
    }
}

/// What a closed-loop estimation run is made of.
pub struct EstimationSetup<'a> {
    pub plant_fmu: &'a Path,
    pub controller_fmu: &'a Path,
    /// Plant parameters (e.g. `damperModel`) and controller parameters (laws, noise intensities);
    /// `feedback = kalman` is added to the latter.
    pub plant_parameters: &'a [(String, Value)],
    pub controller_parameters: &'a [(String, Value)],
    pub ag: &'a [f64],
    pub h: f64,
}

/// Run the loop with `feedback = kalman`. `noise`: sensor noise of standard deviation `noise`
/// times each measurement's RMS (taken from a first, noise-free run), seeded by `seed`; 0: none.
pub fn run_estimation(s: &EstimationSetup, noise: f64, seed: u64) -> Result<EstimationRun, String> {
    let n = crate::fmu_file::stories("plant", s.plant_fmu)?;
    let (to_ctrl, to_plant) = standard_connections(n, None);
    let load = |measurement: Option<Box<dyn Measurement>>| -> Result<ClosedLoop, String> {
        let mut plant = Fmu::load("plant", s.plant_fmu)?;
        let mut ctrl = Fmu::load("controller", s.controller_fmu)?;
        plant.set_parameters(s.plant_parameters)?;
        ctrl.set_parameters(s.controller_parameters)?;
        ctrl.set_parameter("feedback", Value::Integer(1))?;
        let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant)?;
        lp.measurement = measurement;
        Ok(lp)
    };
    let measured: Vec<&str> = to_ctrl.iter().map(|c| c.from.as_str()).collect();
    let ctrl_rec = ["x_hat[1]", "xd_hat[1]"];
    let noise_free = load(None)?
        .run(s.ag, s.h, &measured, &ctrl_rec, 1)?
        .complete()?;
    let rec = if noise > 0.0 {
        let scale = measured
            .iter()
            .map(|m| noise * rms(&noise_free.column(&format!("plant.{m}")).unwrap()))
            .collect();
        let hook = SensorNoise {
            scale,
            rng: ChaCha8Rng::seed_from_u64(seed),
        };
        load(Some(Box::new(hook)))?
            .run(s.ag, s.h, &measured, &ctrl_rec, 1)?
            .complete()?
    } else {
        noise_free
    };
    let col = |name: &str| rec.column(name).ok_or(format!("record lacks {name}"));
    Ok(EstimationRun {
        t: col("time")?,
        x1: col("plant.x[1]")?,
        x1_hat: col("ctrl.x_hat[1]")?,
        xd1: col("plant.xd[1]")?,
        xd1_hat: col("ctrl.xd_hat[1]")?,
    })
}
