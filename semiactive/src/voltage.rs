//! Voltage laws: the command voltage v that should make the damper force follow a desired force
//! f_d (paper IV.B, SPEC 2 and 2.3).
//!
//! - **Adaptive inverse**, eq. (31), with the identifier's current estimates:
//!
//!   ```text
//!   rho1 = s0b_hat z_hat + s2b_hat x'
//!   rho2 = rho1 if |rho1| > delta, else delta
//!   v_c  = (f_d - [s0a_hat z_hat - th3_hat |x'| z_hat + th4_hat x']) / rho2
//!   v    = clip(v_c, 0, vMax)
//!   ```
//!
//!   With `theta = [s0a, s0b, s1 a0, s1 + s2a, s2b]` the bracket is the model force (5) at 0 V,
//!   `s0a z + s1 z' + s2a x'`, and rho1 its slope in v, so for v_c inside `[0, vMax]` the model
//!   force at v equals f_d exactly.
//! - **Fixed inverse**: the same formula with the initial parameters and no adaptation. It still
//!   needs z_hat: it runs its own observer (17) with the parameters frozen at their initial values
//!   (the same [`IdentifierConfig`] with Gamma = 0, so the same L and the same intersample rule).
//! - **Clipped on-off** (Dyke et al. 1996): `v = vMax if (f_d - f_meas) f_meas > 0, else 0`.
//! - **Constant**: `v = vConst` (passive-off with 0, passive-on with vMax).
//!
//! [`VoltageController`] bundles the law with the adaptive identifier and the frozen observer, in
//! the sampled-data form of SPEC 4: [`VoltageController::command`] gives v at a sample from the
//! state and that sample's inputs, [`VoltageController::update`] then advances the states.

use crate::choice::selector;
use crate::damper::LuGreParams;
use crate::identification::{Identifier, IdentifierConfig, NUM_PARAMS, STATE_LEN};
use crate::params::{positive, state_length, within, InvalidParameter};

selector! {
    /// Which voltage law (the controller FMU's `voltageLaw`, see its [`Selector::ITEMS`](crate::choice::Selector::ITEMS)).
    #[derive(Default)]
    pub enum VoltageLaw: "voltageLaw" {
        /// v = vConst.
        Constant => 0, "constant", "constant", "v = vConst (passive-off with 0, passive-on with vMax)";
        /// Eq. (31) with the adapted estimates (the paper).
        #[default]
        AdaptiveInverse => 1, "adaptiveInverse", "adaptive inverse", "Adaptive inverse, paper eq. (31) with on-line identified LuGre parameters";
        /// Eq. (31) with the initial estimates, observer with frozen parameters.
        FixedInverse => 2, "fixedInverse", "fixed inverse", "Eq. (31) with the initial parameters, no adaptation";
        /// Dyke et al. (1996).
        ClippedOnOff => 3, "clippedOnOff", "clipped on-off", "Clipped on-off (Dyke et al. 1996): vMax if (f_d - f_meas) f_meas > 0, else 0";
    }
}

/// Default delta of eq. (31) [N/V]: about 1 % of rho1 in sliding for the Table I damper
/// (`s0b Fc/s0a = 12 N/V`). It only matters where the force barely depends on v (z_hat and x'
/// both near 0); there v_c takes the sign of its numerator and is clipped. Scale it with the
/// damper (e.g. x40 for the NEES damper).
pub const DEFAULT_DELTA: f64 = 0.1;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VoltageLawConfig {
    pub law: VoltageLaw,
    /// Saturation voltage vMax > 0 \[V\].
    pub v_max: f64,
    /// delta > 0 of eq. (31) [N/V].
    pub delta: f64,
    /// Voltage of the constant law, in [0, vMax] \[V\].
    pub v_const: f64,
}

impl Default for VoltageLawConfig {
    /// Adaptive inverse, vMax = 1.25 V (Table I damper), delta = [`DEFAULT_DELTA`], vConst = 0.
    fn default() -> Self {
        VoltageLawConfig {
            law: VoltageLaw::AdaptiveInverse,
            v_max: LuGreParams::V_MAX,
            delta: DEFAULT_DELTA,
            v_const: 0.0,
        }
    }
}

impl VoltageLawConfig {
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("vMax", self.v_max)?;
        positive("delta", self.delta)?;
        within("vConst", self.v_const, 0.0, self.v_max)
    }
}

/// Eq. (31) in full, for diagnostics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseOutput {
    /// The clipped voltage \[V\].
    pub v: f64,
    /// The unclipped voltage v_c \[V\].
    pub v_c: f64,
    pub rho1: f64,
    pub rho2: f64,
}

/// Eq. (31): the voltage that makes the identified model's force equal `f_d` \[N\] at velocity
/// `xd` [m/s], with `theta` = theta_hat of eq. (13) and the observer state `z_hat` \[m\].
/// Non-finite inputs give v = 0.
#[inline]
pub fn inverse_voltage(
    f_d: f64,
    xd: f64,
    theta: &[f64; NUM_PARAMS],
    z_hat: f64,
    v_max: f64,
    delta: f64,
) -> InverseOutput {
    let rho1 = theta[1] * z_hat + theta[4] * xd;
    let rho2 = if rho1.abs() > delta { rho1 } else { delta };
    let f0 = theta[0] * z_hat - theta[2] * xd.abs() * z_hat + theta[3] * xd;
    let v_c = (f_d - f0) / rho2;
    let v = if v_c.is_nan() {
        0.0
    } else {
        v_c.clamp(0.0, v_max)
    };
    InverseOutput { v, v_c, rho1, rho2 }
}

/// Clipped on-off law of Dyke et al. (1996): vMax when the measured force `f_meas` should grow
/// in magnitude towards `f_d`, else 0.
#[inline]
pub fn clipped_on_off(f_d: f64, f_meas: f64, v_max: f64) -> f64 {
    if (f_d - f_meas) * f_meas > 0.0 {
        v_max
    } else {
        0.0
    }
}

/// Length of [`VoltageController::state`]: the adaptive identifier's state, then the frozen
/// observer's.
pub const VOLTAGE_STATE_LEN: usize = 2 * STATE_LEN;

/// A voltage law with the adaptive identifier and the frozen-parameter observer of the fixed
/// inverse. Both run at every sample whatever the law, so the identifier's outputs (f_hat,
/// theta, ...) are available with every law. Allocation-free after construction.
#[derive(Clone, Debug, PartialEq)]
pub struct VoltageController {
    cfg: VoltageLawConfig,
    adaptive: Identifier,
    fixed: Identifier,
}

impl VoltageController {
    pub fn new(law: VoltageLawConfig, id: IdentifierConfig) -> Result<Self, InvalidParameter> {
        law.validate()?;
        let fixed = Identifier::new(id.frozen())?;
        let adaptive = Identifier::new(id)?;
        Ok(VoltageController {
            cfg: law,
            adaptive,
            fixed,
        })
    }

    pub fn config(&self) -> &VoltageLawConfig {
        &self.cfg
    }

    /// The adaptive identifier (its estimates are the controller's identification outputs).
    pub fn identifier(&self) -> &Identifier {
        &self.adaptive
    }

    /// Mutable access, e.g. to set the estimates in a test.
    pub fn identifier_mut(&mut self) -> &mut Identifier {
        &mut self.adaptive
    }

    /// The frozen-parameter observer used by the fixed inverse.
    pub fn fixed_observer(&self) -> &Identifier {
        &self.fixed
    }

    /// Back to the initial state.
    pub fn reset(&mut self) {
        self.adaptive.reset();
        self.fixed.reset();
    }

    /// The command voltage at a sample, from the current state and this sample's desired force
    /// `f_d` \[N\], velocity `xd` [m/s], measured force `f_meas` \[N\] and the voltage `v_prev` \[V\]
    /// that acted while f_meas built up (the same value [`update`](Self::update) will get).
    /// Changes nothing; always in [0, vMax].
    #[inline]
    pub fn command(&self, f_d: f64, xd: f64, f_meas: f64, v_prev: f64) -> f64 {
        let c = &self.cfg;
        match c.law {
            VoltageLaw::Constant => c.v_const,
            VoltageLaw::ClippedOnOff => clipped_on_off(f_d, f_meas, c.v_max),
            VoltageLaw::AdaptiveInverse | VoltageLaw::FixedInverse => {
                let id = if c.law == VoltageLaw::AdaptiveInverse {
                    &self.adaptive
                } else {
                    &self.fixed
                };
                let z = id.z_hat_at(xd, v_prev, f_meas);
                inverse_voltage(f_d, xd, &id.theta(), z, c.v_max, c.delta).v
            }
        }
    }

    /// The change of the damper force the law's model gives for a voltage step from `v_from` to
    /// `v_to` at this sample (velocity `xd` [m/s], measured force `f_meas` \[N\]), z and x'
    /// held: (theta_2 z_hat + theta_5 x') (v_to - v_from), the voltage terms of eq. (13)'s
    /// regressor phi = [z, z v, -|x'| z, x', x' v] (sigma0b z + sigma2b x' per volt). The
    /// model is the one the law inverts: the frozen observer's with the fixed inverse, else the
    /// adaptive identifier's. Changes nothing.
    pub fn force_change_with_voltage(&self, xd: f64, f_meas: f64, v_from: f64, v_to: f64) -> f64 {
        let id = if self.cfg.law == VoltageLaw::FixedInverse {
            &self.fixed
        } else {
            &self.adaptive
        };
        let theta = id.theta();
        let z = id.z_hat_at(xd, v_from, f_meas);
        (theta[1] * z + theta[4] * xd) * (v_to - v_from)
    }

    /// Advance the identifier and the frozen observer over one sample (see
    /// [`Identifier::update`]).
    pub fn update(&mut self, xd: f64, v: f64, f_meas: f64, dt: f64) {
        self.adaptive.update(xd, v, f_meas, dt);
        self.fixed.update(xd, v, f_meas, dt);
    }

    /// Both observers' states, adaptive first.
    pub fn state(&self) -> [f64; VOLTAGE_STATE_LEN] {
        let mut s = [0.0; VOLTAGE_STATE_LEN];
        s[..STATE_LEN].copy_from_slice(&self.adaptive.state());
        s[STATE_LEN..].copy_from_slice(&self.fixed.state());
        s
    }

    /// Restore a state written by [`state`](Self::state); on error nothing changes.
    pub fn set_state(&mut self, s: &[f64]) -> Result<(), InvalidParameter> {
        state_length("controller state length", s.len(), VOLTAGE_STATE_LEN)?;
        let mut a = self.adaptive.clone();
        a.set_state(&s[..STATE_LEN])?;
        self.fixed.set_state(&s[STATE_LEN..])?;
        self.adaptive = a;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::choice::Selector;

    #[test]
    fn validation() {
        let ok = VoltageLawConfig::default();
        assert!(ok.validate().is_ok());
        let e = VoltageLawConfig { v_max: 0.0, ..ok }
            .validate()
            .unwrap_err();
        assert_eq!(e.name, "vMax");
        let e = VoltageLawConfig { delta: -1.0, ..ok }
            .validate()
            .unwrap_err();
        assert_eq!(e.name, "delta");
        let e = VoltageLawConfig { v_const: 2.0, ..ok }
            .validate()
            .unwrap_err();
        assert_eq!(e.name, "vConst");
        assert!(e.allowed.contains("1.25"), "{e}");
        let e = VoltageLaw::parse(4).unwrap_err();
        assert!(
            e.contains("\"voltageLaw\" = 4") && e.contains("3 clipped on-off"),
            "{e}"
        );
        assert_eq!(VoltageLaw::parse(2).unwrap(), VoltageLaw::FixedInverse);
    }

    #[test]
    fn clipped_on_off_quadrants() {
        assert_eq!(clipped_on_off(10.0, 5.0, 1.25), 1.25);
        assert_eq!(clipped_on_off(-10.0, -5.0, 1.25), 1.25);
        assert_eq!(clipped_on_off(2.0, 5.0, 1.25), 0.0);
        assert_eq!(clipped_on_off(-10.0, 5.0, 1.25), 0.0);
        assert_eq!(clipped_on_off(10.0, 0.0, 1.25), 0.0);
    }

    #[test]
    fn delta_guards_the_division() {
        let th = [3e4, 5e4, 1.5e5, 100.0, 28.0];
        let o = inverse_voltage(5.0, 0.0, &th, 0.0, 1.25, 0.1);
        assert_eq!(o.rho2, 0.1);
        assert_eq!(o.v_c, 50.0);
        assert_eq!(o.v, 1.25);
        let o = inverse_voltage(-5.0, 0.0, &th, 0.0, 1.25, 0.1);
        assert_eq!(o.v, 0.0);
        assert_eq!(inverse_voltage(f64::NAN, 0.0, &th, 0.0, 1.25, 0.1).v, 0.0);
    }
}
