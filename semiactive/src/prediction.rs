//! The delayed controller's compensation of its one-sample computation delay (issue 14): the
//! force its prediction holds over a step ([`PredictionForce`], the controller FMU's
//! `predictionForce`) and the one-step prediction of the design model's state
//! ([`StatePredictor`]), on the design model sampled as the Kalman filter samples it
//! ([`crate::sampling`]). [`crate::controller::MrDamperController`] runs them when
//! `delay_compensation` is set; docs/model.md section 3.2 has the measurements behind the
//! choices.

use crate::choice::selector;
use crate::design_model::{force_input, ground_input, state_matrix};
use crate::sampling::{same_step, saved_state, zero_order_hold};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};

selector! {
    /// The force the delay compensation's prediction holds over the step [t_k, t_k+1] (the
    /// controller FMU's `predictionForce`): the one that acts there, as far as the controller knows
    /// it ([`crate::controller::MrDamperController::force_over_step`]). With the delayed controller
    /// the plant is driven over that step by the outputs published in the previous doStep, so an
    /// ideal actuator's force is known exactly (the controller's own f_d or f_sa), while every master
    /// gives as f_meas(t_k) the force of the step before. The MR damper's force under the new
    /// voltage is not measured yet: its force at t_k plus the identified model's change for the
    /// voltage step estimates it.
    #[derive(Default)]
    pub enum PredictionForce: "predictionForce" {
        /// f_meas(t_k), the force at the last sample.
        Measured => 0, "measured", "measured force", "f_meas at t_k, the force at the last sample";
        /// f_meas(t_k) plus the identified model's change of the damper force for the voltage step
        /// at t_k (the MR damper driven by v).
        #[default]
        Identified => 1, "identified", "measured force + identified voltage effect", "f_meas at t_k plus the identified damper model's change of force for the voltage step at t_k (the MR damper driven by v)";
        /// The controller's f_d published for this step (an ideal actuator driven by f_d, case (i)).
        Desired => 2, "desired", "published f_d", "The f_d this controller published for the step (f_d drives an ideal actuator)";
        /// The controller's f_sa published for this step (an ideal device driven by f_sa, case (j)).
        SemiActive => 3, "semiActive", "published f_sa", "The f_sa this controller published for the step (f_sa drives an ideal device)";
    }
}

/// The one-step state prediction of the delayed controller's compensation:
/// s(k+1|k) = Phi s_k + gamma_f f_k + gamma_ag ag_hat(k), the design model sampled with the step h
/// ([`zero_order_hold`], the sampled Kalman filter's Phi and gamma), the damper force held at its
/// sample and the ground acceleration held at ag_hat(k), the one the miss of the previous
/// prediction implies: e = s_k - (Phi s_(k-1) + gamma_f f_(k-1)), ag_hat the weighted
/// least-squares solution of gamma_ag ag_hat = e (see [`StatePredictor::predict`]). ag_hat = 0 at the first step and
/// after a step-size change (no previous prediction over the same step). Sampled when a step size
/// is first seen or changes by more than [`SAME_STEP`](crate::sampling::SAME_STEP) (allocates
/// once), allocation-free otherwise.
#[derive(Clone, Debug)]
pub struct StatePredictor {
    a: DMatrix<f64>,
    b: DVector<f64>,
    e: DVector<f64>,
    /// The step Phi and the gammas are for (NaN: none yet).
    h: f64,
    phi: DMatrix<f64>,
    gamma: DVector<f64>,
    gamma_ag: DVector<f64>,
    /// W gamma_ag: the rows of floors 2..N (all rows for one story), see [`StatePredictor::predict`].
    weighted_ag: DVector<f64>,
    /// 1 / (gamma_ag^T W gamma_ag), the least-squares normalization.
    inv_norm_ag: f64,
    now: DVector<f64>,
    /// Phi s_k + gamma_f f_k of the last step, the reference of the next step's miss.
    previous: DVector<f64>,
    /// The step `previous` was predicted over (0: none, ag_hat = 0 next).
    previous_h: f64,
    ag_hat: f64,
    predicted: DVector<f64>,
}

impl StatePredictor {
    /// For a validated design model.
    pub fn new(building: &ShearBuilding) -> Self {
        let nx = 2 * building.stories();
        StatePredictor {
            a: state_matrix(building),
            b: force_input(building),
            e: ground_input(building),
            h: f64::NAN,
            phi: DMatrix::zeros(nx, nx),
            gamma: DVector::zeros(nx),
            gamma_ag: DVector::zeros(nx),
            weighted_ag: DVector::zeros(nx),
            inv_norm_ag: 0.0,
            now: DVector::zeros(nx),
            previous: DVector::zeros(nx),
            previous_h: 0.0,
            ag_hat: 0.0,
            predicted: DVector::zeros(nx),
        }
    }

    /// Phi, gamma_f (the sampled Kalman filter's, bit for bit) and gamma_ag for `h` (allocates).
    fn sample(&mut self, h: f64) {
        (self.phi, self.gamma) = zero_order_hold(&self.a, &self.b, h);
        self.gamma_ag = zero_order_hold(&self.a, &self.e, h).1;
        let n = self.gamma_ag.len() / 2;
        self.weighted_ag = self.gamma_ag.clone();
        if n > 1 {
            self.weighted_ag[0] = 0.0;
            self.weighted_ag[n] = 0.0;
        }
        self.inv_norm_ag = 1.0 / self.weighted_ag.dot(&self.gamma_ag);
        self.h = h;
    }

    /// The prediction over `h` of the state s_k = (x, xd) with the force `f` held; read it with
    /// [`StatePredictor::predicted`]. ag_hat is the least-squares solution of gamma_ag ag_hat = e
    /// over the rows of floors 2..N (weight 0 on x\[1\], xd\[1\]; all rows with one story): the
    /// damper acts on floor 1, so its miss holds, besides -ag h, the error of the force held at
    /// its sample, which is large where the force jumps within a step (a switching voltage law);
    /// the other floors miss by about -ag h alone. Their entries are about -h in the velocity
    /// rows and -h^2/2 in the displacement rows, so in effect each upper floor's velocity miss
    /// counts alike. Measured on the study's trajectories (docs/model.md 3.2): against all rows
    /// alike, xd\[1\] of the clipped on-off case (f) 1.15 instead of 1.40 of the one-step change
    /// and xd\[2..4\] 0.03 instead of 0.10, xd\[1\] of (d), (g) 2-9 % worse.
    pub fn predict(&mut self, x: &[f64], xd: &[f64], f: f64, h: f64) {
        let continues = self.previous_h > 0.0 && same_step(self.previous_h, h);
        if !same_step(self.h, h) {
            self.sample(h);
        }
        let n = x.len();
        self.now.as_mut_slice()[..n].copy_from_slice(x);
        self.now.as_mut_slice()[n..].copy_from_slice(xd);
        self.ag_hat = if continues {
            // gamma_ag^T e / |gamma_ag|^2, the miss e = s_k - previous formed first (`predicted`
            // as scratch) so that no cancellation of two large products enters.
            self.predicted.copy_from(&self.now);
            self.predicted.axpy(-1.0, &self.previous, 1.0);
            self.weighted_ag.dot(&self.predicted) * self.inv_norm_ag
        } else {
            0.0
        };
        self.previous.gemv(1.0, &self.phi, &self.now, 0.0);
        self.previous.axpy(f, &self.gamma, 1.0);
        self.previous_h = self.h;
        self.predicted.copy_from(&self.previous);
        self.predicted.axpy(self.ag_hat, &self.gamma_ag, 1.0);
    }

    /// The last prediction [x; xd] (2N; zeros before any).
    pub fn predicted(&self) -> &[f64] {
        self.predicted.as_slice()
    }

    /// The ground acceleration the last prediction held [m/s2] (0 before any).
    pub fn ag_hat(&self) -> f64 {
        self.ag_hat
    }

    /// Forget the previous prediction (the next ag_hat is 0; the sampled matrices are kept).
    pub fn reset(&mut self) {
        self.previous.fill(0.0);
        self.previous_h = 0.0;
        self.ag_hat = 0.0;
        self.predicted.fill(0.0);
    }

    /// Length of [`StatePredictor::state`]: the previous prediction (2N) and its step.
    pub fn state_len(&self) -> usize {
        self.previous.len() + 1
    }

    /// [Phi s_k + gamma_f f_k of the last step (2N), its step (0: none)]: what the next ag_hat
    /// needs (the published prediction is an output, restored with the outputs).
    pub fn state(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.previous.as_slice());
        out.push(self.previous_h);
    }

    /// Set the state [`StatePredictor::state`] wrote (samples the model for its step if needed).
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        let (x, h) = saved_state("state prediction", "predictor", s, self.previous.len())?;
        if h > 0.0 && self.h.to_bits() != h.to_bits() {
            self.sample(h);
        }
        self.previous.copy_from_slice(x);
        self.previous_h = h;
        Ok(())
    }
}
