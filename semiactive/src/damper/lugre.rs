//! The modified LuGre model of the paper, section III.A:
//!
//! ```text
//! f  = s0a z + s0b z v + s1 z' + s2a x' + s2b x' v        (5)
//! z' = x' - (s0a / Fc) |x'| z                             (6)
//! ```
//!
//! Every parameter is declared once, in [`LuGreParams::FIELDS`].

use crate::math;
use crate::params::{check_all, param_field, Allowed, Field, InvalidParameter};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LuGreParams {
    /// Stiffness of z at 0 V [N/m].
    pub sigma0a: f64,
    /// Voltage-dependent stiffness of z [N/(m V)].
    pub sigma0b: f64,
    /// Damping of z' [N s/m].
    pub sigma1: f64,
    /// Viscous damping at 0 V [N s/m].
    pub sigma2a: f64,
    /// Voltage-dependent viscous damping [N s/(m V)].
    pub sigma2b: f64,
    /// Coulomb friction force at 0 V \[N\].
    pub fc: f64,
}

impl LuGreParams {
    /// Table I, "converged values": the paper's identified small damper (Lord RD-1097-01).
    pub const TABLE_I_CONVERGED: LuGreParams = LuGreParams {
        sigma0a: 3.11e4,
        sigma0b: 5.20e4,
        sigma1: 36.2,
        sigma2a: 71.2,
        sigma2b: 28.2,
        fc: 7.25,
    };

    /// Table I, "initial values", with sigma1 = 36.2 as the known value (SPEC erratum 6).
    pub const TABLE_I_INITIAL: LuGreParams = LuGreParams {
        sigma0a: 3.20e4,
        sigma0b: 5.26e4,
        sigma1: 36.2,
        sigma2a: 10.2,
        sigma2b: 5.95,
        fc: 7.20,
    };

    /// The largest voltage of the paper's Fig. 5 \[V\].
    pub const V_MAX: f64 = 1.25;

    /// Every parameter: its FMU name, SI unit, allowed values, what it is, and the field (see
    /// [`BoucWenParams::FIELDS`](super::BoucWenParams::FIELDS), which it mirrors).
    #[rustfmt::skip]
    pub const FIELDS: [Field<LuGreParams>; 6] = [
        param_field!(sigma0a, "sigma0a", Some("N/m"), Allowed::Positive, "stiffness of the internal state z at 0 V (eq. 5)"),
        param_field!(sigma0b, "sigma0b", Some("N/(m.V)"), Allowed::Positive, "voltage-dependent stiffness of z (eq. 5)"),
        param_field!(sigma1, "sigma1", Some("N.s/m"), Allowed::Positive, "damping of z' (eq. 5)"),
        param_field!(sigma2a, "sigma2a", Some("N.s/m"), Allowed::Positive, "viscous damping at 0 V (eq. 5)"),
        param_field!(sigma2b, "sigma2b", Some("N.s/(m.V)"), Allowed::Positive, "voltage-dependent viscous damping (eq. 5)"),
        param_field!(fc, "Fc", Some("N"), Allowed::Positive, "Coulomb friction force at 0 V (eq. 6)"),
    ];

    /// Each parameter within its allowed values ([`FIELDS`](Self::FIELDS)), in table order.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        check_all(&Self::FIELDS, self)
    }

    /// a0 = s0a / Fc, the inverse of the bound of the invariant set of z [1/m].
    pub fn a0(&self) -> f64 {
        self.sigma0a / self.fc
    }

    /// Eq. (6).
    #[inline]
    pub fn z_rate(&self, xd: f64, z: f64) -> f64 {
        xd - self.sigma0a / self.fc * xd.abs() * z
    }

    /// Eq. (5), given z' from eq. (6).
    #[inline]
    pub fn force_with_rate(&self, z: f64, zd: f64, xd: f64, v: f64) -> f64 {
        (self.sigma0a + self.sigma0b * v) * z
            + self.sigma1 * zd
            + (self.sigma2a + self.sigma2b * v) * xd
    }

    /// Eq. (5).
    pub fn force(&self, z: f64, xd: f64, v: f64) -> f64 {
        self.force_with_rate(z, self.z_rate(xd, z), xd, v)
    }

    /// Eq. (8): the force in steady sliding, where z has saturated at sgn(x') Fc / s0a.
    pub fn steady_sliding_force(&self, xd: f64, v: f64) -> f64 {
        xd.signum() * self.fc * (1.0 + self.sigma0b / self.sigma0a * v)
            + (self.sigma2a + self.sigma2b * v) * xd
    }
}

/// z after a step `dt` with x' held at `xd`: eq. (6) solved exactly, z relaxing towards
/// sgn(x') / a0 at the rate a0 |x'| (the LuGre fits' discretization, for any a0 they try).
pub fn z_after_held_step(z: f64, xd: f64, a0: f64, dt: f64) -> f64 {
    let rate = a0 * xd.abs();
    if rate > 0.0 {
        let z_eq = xd.signum() / a0;
        z_eq + (z - z_eq) * math::exp(-rate * dt)
    } else {
        z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// As `bouc_wen::tests::the_table_has_every_field_once`.
    #[test]
    fn the_table_has_every_field_once() {
        let mut p = LuGreParams::TABLE_I_CONVERGED;
        for (k, f) in LuGreParams::FIELDS.iter().enumerate() {
            *(f.get_mut)(&mut p) = k as f64 + 0.5;
        }
        let LuGreParams {
            sigma0a,
            sigma0b,
            sigma1,
            sigma2a,
            sigma2b,
            fc,
        } = p;
        assert_eq!(
            [sigma0a, sigma0b, sigma1, sigma2a, sigma2b, fc],
            [0.5, 1.5, 2.5, 3.5, 4.5, 5.5]
        );
        let e = LuGreParams { fc: 0.0, ..p }.validate().unwrap_err();
        assert_eq!((e.name.as_str(), e.allowed.as_str()), ("Fc", "(0, inf)"));
    }
}
