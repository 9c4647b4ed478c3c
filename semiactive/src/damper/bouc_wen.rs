//! Spencer, Dyke, Sain and Carlson (1997) phenomenological Bouc-Wen model of an MR damper
//! (SPEC section 1, damper model 2), in SI units:
//!
//! ```text
//! c1 y' = alpha z + c0 (x' - y') + k0 (x - y)
//! z'    = -gamma |x' - y'| z |z|^(n-1) - beta (x' - y') |z|^n + A (x' - y')
//! f     = c1 y' + k1 (x - x0)
//! alpha = alpha_a + alpha_b g(u),  c1 = c1a + c1b g(u),  c0 = c0a + c0b g(u),  u' = -eta (u - v)
//! ```
//!
//! The voltage dependence g is Spencer's linear one, g(u) = u, unless `kappa` > 0 (the FMU
//! parameter `bw_kappa`): then it saturates, g(u) = (1 - exp(-kappa u)) / kappa, with slope 1 at
//! 0 V (so alpha_b, c0b, c1b keep their meaning there) and levelling off at 1/kappa volts
//! ([`BoucWenParams::voltage_effect`]; docs/model.md section 1 gives the source).
//!
//! Every parameter is declared once, in [`BoucWenParams::FIELDS`].

use crate::math;
use crate::params::{check_all, param_field, Allowed, Field, InvalidParameter};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoucWenParams {
    pub c0a: f64,
    pub c0b: f64,
    pub k0: f64,
    pub c1a: f64,
    pub c1b: f64,
    pub k1: f64,
    pub x0: f64,
    pub alpha_a: f64,
    pub alpha_b: f64,
    pub gamma: f64,
    pub beta: f64,
    pub a: f64,
    pub n: f64,
    pub eta: f64,
    /// Saturation of the voltage dependence \[1/V\] ([`voltage_effect`](Self::voltage_effect));
    /// 0: Spencer's linear form.
    pub kappa: f64,
}

/// The internal state of the Bouc-Wen model.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BoucWenState {
    /// Internal displacement y \[m\].
    pub y: f64,
    /// Evolutionary variable z \[m\].
    pub z: f64,
    /// Filtered voltage u \[V\].
    pub u: f64,
}

impl BoucWenState {
    /// From the flat state [y, z, u] the integrators hold.
    #[inline]
    pub fn from_slice(s: &[f64]) -> Self {
        BoucWenState {
            y: s[0],
            z: s[1],
            u: s[2],
        }
    }

    pub fn to_array(self) -> [f64; 3] {
        [self.y, self.z, self.u]
    }
}

/// Force and state rates of the Bouc-Wen model at one instant.
pub struct BoucWenRates {
    pub force: f64,
    /// [y', z', u']
    pub state_rates: [f64; 3],
}

impl BoucWenParams {
    /// Spencer et al. (1997), prototype damper, converted from cm-based units to SI
    /// (N s/cm -> x100 N s/m, N/cm -> x100 N/m, cm -> /100 m, cm^-2 -> x1e4 m^-2).
    pub const SPENCER_1997: BoucWenParams = BoucWenParams {
        c0a: 2100.0,
        c0b: 350.0,
        k0: 4690.0,
        c1a: 28300.0,
        c1b: 295.0,
        k1: 500.0,
        x0: 0.143,
        alpha_a: 14000.0,
        alpha_b: 69500.0,
        gamma: 3.63e6,
        beta: 3.63e6,
        a: 301.0,
        n: 2.0,
        eta: 190.0,
        kappa: 0.0,
    };

    /// The largest voltage of Spencer's tests \[V\].
    pub const V_MAX: f64 = 2.25;

    /// Every parameter: its FMU name (`bw_` prefix), SI unit, allowed values, what it is, and the
    /// field. The FMUs' variables, the structure file's `[damper]` keys, [`validate`](Self::validate),
    /// the fit's named output and the `.ssv` files it writes are built from this table.
    #[rustfmt::skip]
    pub const FIELDS: [Field<BoucWenParams>; 15] = [
        param_field!(c0a, "bw_c0a", Some("N.s/m"), Allowed::Positive, "viscous damping c0 at 0 V"),
        param_field!(c0b, "bw_c0b", Some("N.s/(m.V)"), Allowed::NonNegative, "voltage-dependent part of c0"),
        param_field!(k0, "bw_k0", Some("N/m"), Allowed::NonNegative, "stiffness k0 at large velocity"),
        param_field!(c1a, "bw_c1a", Some("N.s/m"), Allowed::Positive, "viscous damping c1 at 0 V (roll-off at low velocity)"),
        param_field!(c1b, "bw_c1b", Some("N.s/(m.V)"), Allowed::NonNegative, "voltage-dependent part of c1"),
        param_field!(k1, "bw_k1", Some("N/m"), Allowed::NonNegative, "accumulator stiffness k1"),
        param_field!(x0, "bw_x0", Some("m"), Allowed::Finite, "initial displacement x0 of the accumulator spring k1"),
        param_field!(alpha_a, "bw_alpha_a", Some("N/m"), Allowed::NonNegative, "evolutionary stiffness alpha at 0 V"),
        param_field!(alpha_b, "bw_alpha_b", Some("N/(m.V)"), Allowed::NonNegative, "voltage-dependent part of alpha"),
        param_field!(gamma, "bw_gamma", Some("1/m2"), Allowed::NonNegative, "hysteresis shape parameter gamma"),
        param_field!(beta, "bw_beta", Some("1/m2"), Allowed::NonNegative, "hysteresis shape parameter beta"),
        param_field!(a, "bw_A", None, Allowed::Positive, "hysteresis parameter A (dimensionless)"),
        param_field!(n, "bw_n", None, Allowed::Within(1.0, 10.0), "hysteresis exponent n (dimensionless)"),
        param_field!(eta, "bw_eta", Some("1/s"), Allowed::Positive, "rate of the first-order lag u' = -eta (u - v)"),
        param_field!(kappa, "bw_kappa", Some("1/V"), Allowed::NonNegative, "saturation of the voltage dependence: alpha, c0 and c1 are a + b g(u) \
                          with g(u) = (1 - exp(-kappa u)) / kappa, slope 1 at 0 V, levelling off \
                          at 1/kappa V (exponential saturation, docs/model.md section 1); 0 \
                          (default): g(u) = u, Spencer's linear form"),
    ];

    /// Each parameter within its allowed values ([`FIELDS`](Self::FIELDS)), in table order.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        check_all(&Self::FIELDS, self)
    }

    /// g(u), the voltage's effect on alpha, c0 and c1: u itself (Spencer's linear form) when
    /// kappa = 0, else the exponential saturation (1 - exp(-kappa u)) / kappa.
    #[inline]
    pub fn voltage_effect(&self, u: f64) -> f64 {
        if self.kappa == 0.0 {
            u
        } else {
            -math::exp_m1(-self.kappa * u) / self.kappa
        }
    }

    #[inline]
    pub fn rates(&self, x: f64, xd: f64, state: BoucWenState, v: f64) -> BoucWenRates {
        let BoucWenState { y, z, u } = state;
        let g = self.voltage_effect(u);
        let alpha = self.alpha_a + self.alpha_b * g;
        let c1 = self.c1a + self.c1b * g;
        let c0 = self.c0a + self.c0b * g;
        let yd = (alpha * z + c0 * xd + self.k0 * (x - y)) / (c0 + c1);
        let rel = xd - yd;
        let az = z.abs();
        let (zn1, zn) = if self.n == 2.0 {
            (az, az * az)
        } else {
            (math::powf(az, self.n - 1.0), math::powf(az, self.n))
        };
        let zd = -self.gamma * rel.abs() * z * zn1 - self.beta * rel * zn + self.a * rel;
        let ud = -self.eta * (u - v);
        BoucWenRates {
            force: c1 * yd + self.k1 * (x - self.x0),
            state_rates: [yd, zd, ud],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The table names every field of the struct once (the destructuring below has no `..`, so a
    /// new field does not compile until it is listed), each entry reads and writes its own field.
    #[test]
    fn the_table_has_every_field_once() {
        let mut p = BoucWenParams::SPENCER_1997;
        for (k, f) in BoucWenParams::FIELDS.iter().enumerate() {
            *(f.get_mut)(&mut p) = k as f64 + 0.5;
        }
        for (k, f) in BoucWenParams::FIELDS.iter().enumerate() {
            assert_eq!((f.get)(&p), k as f64 + 0.5, "{}", f.name);
        }
        let BoucWenParams {
            c0a,
            c0b,
            k0,
            c1a,
            c1b,
            k1,
            x0,
            alpha_a,
            alpha_b,
            gamma,
            beta,
            a,
            n,
            eta,
            kappa,
        } = p;
        let mut all = vec![
            c0a, c0b, k0, c1a, c1b, k1, x0, alpha_a, alpha_b, gamma, beta, a, n, eta, kappa,
        ];
        all.sort_by(f64::total_cmp);
        let want: Vec<f64> = (0..BoucWenParams::FIELDS.len())
            .map(|k| k as f64 + 0.5)
            .collect();
        assert_eq!(all, want);
        let mut names: Vec<&str> = BoucWenParams::FIELDS.iter().map(|f| f.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), BoucWenParams::FIELDS.len());
    }

    #[test]
    fn validate_names_the_parameter_and_its_range() {
        let bad = BoucWenParams {
            n: 11.0,
            ..BoucWenParams::SPENCER_1997
        };
        let e = bad.validate().unwrap_err();
        assert_eq!((e.name.as_str(), e.allowed.as_str()), ("bw_n", "[1, 10]"));
        let bad = BoucWenParams {
            x0: f64::NAN,
            ..BoucWenParams::SPENCER_1997
        };
        assert_eq!(bad.validate().unwrap_err().name, "bw_x0");
        assert!(BoucWenParams::SPENCER_1997.validate().is_ok());
    }

    /// Spencer's equations written out again (SPEC section 1), for the checks below.
    fn spencer(p: &BoucWenParams, x: f64, xd: f64, s: BoucWenState, v: f64, g: f64) -> [f64; 4] {
        let alpha = p.alpha_a + p.alpha_b * g;
        let c1 = p.c1a + p.c1b * g;
        let c0 = p.c0a + p.c0b * g;
        let yd = (alpha * s.z + c0 * xd + p.k0 * (x - s.y)) / (c0 + c1);
        let r = xd - yd;
        let zd =
            -p.gamma * r.abs() * s.z * s.z.abs() - p.beta * r * (s.z.abs() * s.z.abs()) + p.a * r;
        [c1 * yd + p.k1 * (x - p.x0), yd, zd, -p.eta * (s.u - v)]
    }

    /// [force, y', z', u'], in the order of [`spencer`].
    fn force_and_rates(r: BoucWenRates) -> [f64; 4] {
        let [yd, zd, ud] = r.state_rates;
        [r.force, yd, zd, ud]
    }

    fn states() -> impl Iterator<Item = (f64, f64, BoucWenState, f64)> {
        (0..40).map(|k| {
            let t = k as f64 * 0.37;
            let s = BoucWenState {
                y: 0.004 * t.sin(),
                z: 2e-3 * (1.7 * t).cos(),
                u: 1.1 + 1.1 * (0.6 * t).sin(),
            };
            (
                0.01 * t.cos(),
                0.2 * (2.3 * t).sin(),
                s,
                2.25 * (k % 3) as f64 / 2.0,
            )
        })
    }

    /// With bw_kappa = 0 (the default) the model is Spencer's linear form to the last bit.
    #[test]
    fn at_kappa_zero_the_rates_are_spencers_to_the_bit() {
        let p = BoucWenParams::SPENCER_1997;
        for (x, xd, s, v) in states() {
            let got = force_and_rates(p.rates(x, xd, s, v));
            let want = spencer(&p, x, xd, s, v, s.u);
            assert_eq!(
                got.map(f64::to_bits),
                want.map(f64::to_bits),
                "{got:?} vs {want:?}"
            );
        }
    }

    /// The saturating form: g(u) = (1 - e^(-kappa u)) / kappa (here from the standard
    /// library's exp), slope 1 at 0 V, below u, towards 1/kappa; and the rates follow it.
    #[test]
    fn the_saturating_form_levels_off_at_one_over_kappa() {
        let p = BoucWenParams {
            kappa: 0.8,
            ..BoucWenParams::SPENCER_1997
        };
        for u in [0.0f64, 1e-6, 0.3, 1.0, 2.25, 10.0] {
            let want = (1.0 - (-0.8 * u).exp()) / 0.8;
            assert!((p.voltage_effect(u) - want).abs() <= 1e-15, "{u}");
            assert!(p.voltage_effect(u) <= u && p.voltage_effect(u) < 1.25);
        }
        assert!((p.voltage_effect(1e-6) / 1e-6 - 1.0).abs() < 1e-6);
        assert!(1.25 - p.voltage_effect(20.0) < 1e-6);
        for (x, xd, s, v) in states() {
            let got = force_and_rates(p.rates(x, xd, s, v));
            let want = spencer(&p, x, xd, s, v, (1.0 - (-0.8 * s.u).exp()) / 0.8);
            for (g, w) in got.iter().zip(want) {
                assert!(
                    (g - w).abs() <= 1e-12 * w.abs().max(1.0),
                    "{got:?} vs {want:?}"
                );
            }
        }
        let bad = BoucWenParams {
            kappa: -0.1,
            ..BoucWenParams::SPENCER_1997
        };
        assert_eq!(bad.validate().unwrap_err().name, "bw_kappa");
    }
}
