//! Spencer, Dyke, Sain and Carlson (1997) phenomenological Bouc-Wen model of an MR damper
//! (SPEC section 1, damper model 2), in SI units:
//!
//! ```text
//! c1 y' = alpha z + c0 (x' - y') + k0 (x - y)
//! z'    = -gamma |x' - y'| z |z|^(n-1) - beta (x' - y') |z|^n + A (x' - y')
//! f     = c1 y' + k1 (x - x0)
//! alpha = alpha_a + alpha_b u,  c1 = c1a + c1b u,  c0 = c0a + c0b u,  u' = -eta (u - v)
//! ```

use crate::math;
use crate::params::{non_negative, positive, within, InvalidParameter};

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
    };

    /// The largest voltage of Spencer's tests \[V\].
    pub const V_MAX: f64 = 2.25;

    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("bw_c0a", self.c0a)?;
        non_negative("bw_c0b", self.c0b)?;
        non_negative("bw_k0", self.k0)?;
        positive("bw_c1a", self.c1a)?;
        non_negative("bw_c1b", self.c1b)?;
        non_negative("bw_k1", self.k1)?;
        if !self.x0.is_finite() {
            return Err(InvalidParameter {
                name: "bw_x0".into(),
                value: self.x0,
                allowed: "(-inf, inf)".into(),
            });
        }
        non_negative("bw_alpha_a", self.alpha_a)?;
        non_negative("bw_alpha_b", self.alpha_b)?;
        non_negative("bw_gamma", self.gamma)?;
        non_negative("bw_beta", self.beta)?;
        positive("bw_A", self.a)?;
        within("bw_n", self.n, 1.0, 10.0)?;
        positive("bw_eta", self.eta)
    }

    #[inline]
    pub fn rates(&self, x: f64, xd: f64, state: BoucWenState, v: f64) -> BoucWenRates {
        let BoucWenState { y, z, u } = state;
        let alpha = self.alpha_a + self.alpha_b * u;
        let c1 = self.c1a + self.c1b * u;
        let c0 = self.c0a + self.c0b * u;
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
