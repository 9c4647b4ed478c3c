//! The plant: the shear building of [`crate::structure`] with an MR damper between the ground and
//! floor 1, as one first-order ODE (SPEC section 1).
//!
//! State y = [x_1..x_N, x'_1..x'_N, damper states]. Over a communication step the inputs (ground
//! acceleration ag, voltage v, actuator force f_act) are held; v is clipped to [0, vMax]. With
//! the isolation layer locked, x_1 = x'_1 = 0 for all time (the fixed-base building): the lock
//! carries floor 1, so the damper sees no motion.

use crate::damper::Damper;
use crate::integrator::{Dopri5, IntegrationError};
use crate::params::{non_negative, positive, InvalidParameter};
use crate::structure::ShearBuilding;

/// Default relative tolerance of the integrator. With [`DEFAULT_ABS_TOL`] the outputs agree with
/// an rtol-1e-10 SciPy reference to about 1e-7 relative RMS on the random 0-20 Hz excitation
/// (tests/python/test_plant_fmu.py; 1e-9/1e-9 reached only 2e-6 on x\[1\] with the LuGre damper).
pub const DEFAULT_REL_TOL: f64 = 1e-10;
/// Default absolute tolerance, multiplied by each state's typical magnitude.
pub const DEFAULT_ABS_TOL: f64 = 1e-10;

#[derive(Clone, Debug, PartialEq)]
pub struct PlantConfig {
    pub building: ShearBuilding,
    pub damper: Damper,
    pub isolation_locked: bool,
    /// Largest voltage the damper's driver applies \[V\]; v is clipped to [0, vMax].
    pub v_max: f64,
    pub rel_tol: f64,
    pub abs_tol: f64,
}

impl PlantConfig {
    /// `building` with `damper` driven up to `v_max` \[V\], the isolation layer free, the default
    /// integrator tolerances (the plant FMU's defaults but vMax).
    pub fn new(building: ShearBuilding, damper: Damper, v_max: f64) -> Self {
        PlantConfig {
            building,
            damper,
            isolation_locked: false,
            v_max,
            rel_tol: DEFAULT_REL_TOL,
            abs_tol: DEFAULT_ABS_TOL,
        }
    }

    pub fn validate(&self) -> Result<(), InvalidParameter> {
        self.building.validate()?;
        self.damper.validate()?;
        non_negative("vMax", self.v_max)?;
        positive("relTol", self.rel_tol)?;
        positive("absTol", self.abs_tol)?;
        if self.rel_tol > 0.1 {
            return Err(InvalidParameter {
                name: "relTol".into(),
                value: self.rel_tol,
                allowed: "(0, 0.1]".into(),
            });
        }
        Ok(())
    }
}

/// Inputs held over one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantInputs {
    /// Ground acceleration [m/s2].
    pub ag: f64,
    /// Damper voltage command \[V\] (clipped to [0, vMax] by the plant).
    pub v: f64,
    /// Ideal actuator force \[N\], same sign convention as the damper force.
    pub f_act: f64,
}

/// Outputs at one instant (SPEC section 3 names).
#[derive(Clone, Debug, PartialEq)]
pub struct PlantOutputs {
    pub x: Vec<f64>,
    pub xd: Vec<f64>,
    /// Absolute floor accelerations x_i'' + ag.
    pub a: Vec<f64>,
    /// Interstory drifts x_i - x_{i-1}.
    pub drift: Vec<f64>,
    /// Damper force (without f_act).
    pub f: f64,
    /// Damper internal variable.
    pub z: f64,
    /// sum m_i a_i.
    pub base_shear: f64,
}

impl PlantOutputs {
    pub fn zeros(n: usize) -> Self {
        PlantOutputs {
            x: vec![0.0; n],
            xd: vec![0.0; n],
            a: vec![0.0; n],
            drift: vec![0.0; n],
            f: 0.0,
            z: 0.0,
            base_shear: 0.0,
        }
    }
}

#[derive(Clone, Debug)]
pub struct IsolatedPlant {
    pub config: PlantConfig,
    y: Vec<f64>,
    backup: Vec<f64>,
    solver: Dopri5,
}

/// Right-hand side of the plant ODE; returns the damper force. `accel` receives x_i'' (without
/// ag), so that a_i = accel_i + ag.
#[inline]
fn rhs(cfg: &PlantConfig, u: &PlantInputs, y: &[f64], dy: &mut [f64]) -> f64 {
    let n = cfg.building.stories();
    let (x, rest) = y.split_at(n);
    let (xd, s) = rest.split_at(n);
    let (dx, drest) = dy.split_at_mut(n);
    let (dxd, ds) = drest.split_at_mut(n);
    let v = u.v.clamp(0.0, cfg.v_max);
    let f = cfg.damper.evaluate(x[0], xd[0], s, v, ds);
    let b = &cfg.building;
    for i in 0..n {
        dx[i] = xd[i];
        let applied = if i == 0 { -(f + u.f_act) } else { 0.0 };
        dxd[i] = (applied - b.restoring_force(i, x, xd)) / b.m[i] - u.ag;
    }
    if cfg.isolation_locked {
        dx[0] = 0.0;
        dxd[0] = 0.0;
    }
    f
}

impl IsolatedPlant {
    pub fn new(config: PlantConfig) -> Result<Self, InvalidParameter> {
        config.validate()?;
        let n = config.building.stories();
        let dim = 2 * n + config.damper.state_len();
        // Typical magnitudes for the absolute tolerance: 1 mm, 10 mm/s, and the damper's own.
        let mut scale = vec![1e-3; n];
        scale.extend(std::iter::repeat_n(1e-2, n));
        scale.extend_from_slice(&config.damper.state_scales()[..config.damper.state_len()]);
        let solver = Dopri5::new(scale, config.rel_tol, config.abs_tol);
        Ok(IsolatedPlant {
            config,
            y: vec![0.0; dim],
            backup: vec![0.0; dim],
            solver,
        })
    }

    pub fn stories(&self) -> usize {
        self.config.building.stories()
    }

    /// The full state vector [x, x', damper states].
    pub fn state(&self) -> &[f64] {
        &self.y
    }

    /// Set the state (length must match); also forgets the integrator's carried step size.
    pub fn set_state(&mut self, y: &[f64]) -> Result<(), String> {
        self.solver.restore("plant state", &mut self.y, y)
    }

    /// The integrator's step size to try next (part of the FMU state, so that a restored run
    /// repeats bit for bit).
    pub fn integrator_step(&self) -> f64 {
        self.solver.h_next()
    }

    pub fn set_integrator_step(&mut self, h: f64) {
        self.solver.set_h_next(h);
    }

    pub fn stats(&self) -> crate::integrator::Stats {
        self.solver.stats
    }

    /// Advance by `h` seconds with `inputs` held. On failure the state is as it was before.
    pub fn step(&mut self, inputs: &PlantInputs, h: f64) -> Result<(), IntegrationError> {
        self.backup.copy_from_slice(&self.y);
        let h_before = self.solver.h_next();
        let cfg = &self.config;
        let r = self.solver.integrate(&mut self.y, h, &mut |y, dy| {
            rhs(cfg, inputs, y, dy);
        });
        if r.is_err() {
            self.y.copy_from_slice(&self.backup);
            self.solver.set_h_next(h_before);
        }
        r
    }

    /// Outputs at the current state with `inputs` (those held over the step just taken).
    /// Uses `out`'s buffers, so it does not allocate.
    pub fn outputs(&self, inputs: &PlantInputs, out: &mut PlantOutputs, scratch: &mut [f64]) {
        let n = self.stories();
        let f = rhs(&self.config, inputs, &self.y, scratch);
        let b = &self.config.building;
        let mut shear = 0.0;
        for i in 0..n {
            out.x[i] = self.y[i];
            out.xd[i] = self.y[n + i];
            out.a[i] = scratch[n + i] + inputs.ag;
            out.drift[i] = self.y[i] - if i == 0 { 0.0 } else { self.y[i - 1] };
            shear += b.m[i] * out.a[i];
        }
        out.f = f;
        out.z = self.config.damper.internal_variable(&self.y[2 * n..]);
        out.base_shear = shear;
    }

    /// Length of the scratch buffer [`IsolatedPlant::outputs`] needs.
    pub fn dim(&self) -> usize {
        self.y.len()
    }

    /// Zeroed outputs and scratch buffer, sized for [`IsolatedPlant::outputs`].
    pub fn output_buffers(&self) -> (PlantOutputs, Vec<f64>) {
        (PlantOutputs::zeros(self.stories()), vec![0.0; self.dim()])
    }

    /// Kinetic plus strain energy of the building in relative coordinates \[J\].
    pub fn structural_energy(&self) -> f64 {
        let n = self.stories();
        let b = &self.config.building;
        let mut e = 0.0;
        for i in 0..n {
            let xd = self.y[n + i];
            let d = self.y[i] - if i == 0 { 0.0 } else { self.y[i - 1] };
            e += 0.5 * b.m[i] * xd * xd + 0.5 * b.k[i] * d * d;
        }
        e
    }

    /// Instantaneous powers at the current state with `inputs` held \[W\]:
    /// (ground input -x'^T M 1 ag, structural damping x'^T C x', damper + actuator f_total x'_1).
    pub fn powers(&self, inputs: &PlantInputs, scratch: &mut [f64]) -> (f64, f64, f64) {
        let n = self.stories();
        let f = rhs(&self.config, inputs, &self.y, scratch);
        let b = &self.config.building;
        let (x, xd) = (&self.y[..n], &self.y[n..2 * n]);
        let mut input = 0.0;
        let mut damping = 0.0;
        for i in 0..n {
            input -= b.m[i] * xd[i] * inputs.ag;
            let rel = xd[i] - if i == 0 { 0.0 } else { xd[i - 1] };
            damping += b.c[i] * rel * rel;
        }
        let _ = x;
        (input, damping, (f + inputs.f_act) * xd[0])
    }
}
