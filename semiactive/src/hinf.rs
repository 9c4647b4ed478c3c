//! The bilinear H-infinity force law (paper section IV.A; SPEC section 2.1). The LQR law the
//! paper compares with is in [`crate::lqr`]; both start from [`crate::design_model`].
//!
//! # Generalized plant (paper eqs. 20-24, SPEC 2.1)
//!
//! From a design model (a [`ShearBuilding`] with N stories) and the weights:
//!
//! ```text
//! x_p  = [x; x']                                      (2N)
//! A_p  = [[0, I], [-M^-1 K, -M^-1 C]],   b_p1 = [0; -1]   (ground acceleration ag, eq. 3)
//! b_p2(x_p) = -(x1'/m1) e_{N+1}                       (damping input c_d, f_d = c_d x1')
//! y_p  = C_p x_p = absolute accelerations of floors 2..N
//!      = rows 2..N of [-M^-1 K, -M^-1 C]              (floor 1 excluded: its acceleration
//!                                                      feeds through the damper force)
//! W1(s) = wc/(s + wc) per channel (eq. 20), wc = 2 pi wc_hz in rad/s, realized as
//!      A_w = -wc I, B_w = wc I, C_w = I, D_w = 0       (x_w = the filtered accelerations, m/s^2)
//! W2   = rho (constant, eq. 21 with c_u = 0, so z_u = rho c_d; SPEC errata 4)
//! x_s  = [x_p; x_w]                                   (2N + N - 1 states, eq. 22)
//! A    = [[A_p, 0], [B_w C_p, A_w]],  b1 = [b_p1; 0],  b2(x_s) = [b_p2; 0]   (eq. 23)
//! C11  = [D_w C_p, C_w] = [0, I]                      (eq. 24)
//! ```
//!
//! **N = 1** (a single isolated mass): floors 2..N do not exist, so y_p would be empty. This
//! module then weights the only floor's acceleration without its damper-force part,
//! C_p = [-k1/m1, -c1/m1] (one filter state; x_s has 3 states), and documents it in
//! [`GeneralizedPlant::weighted_floors`]. For N >= 2 the weighted floors are 2..N as in SPEC.
//!
//! # Riccati equation and gamma_min (eq. 25, SPEC 2.1)
//!
//! P is the stabilizing solution of
//!
//! ```text
//! P A + A^T P + (1/gamma^2) P b1 b1^T P + C11^T C11 + eps I = 0                 (25, strict)
//! ```
//!
//! which exists iff gamma > gamma_min = || C_eps (sI - A)^-1 b1 ||_inf, C_eps = [C11; sqrt(eps) I].
//! eps = `epsRel` * ||C11^T C11||_2; with the realization above ||C11^T C11||_2 = 1, so eps =
//! `epsRel` (default 1e-6): it weights the states x \[m\], x' [m/s] by 1e-6 against the filtered
//! accelerations [m/s^2] -- enough to make (25) strict and P positive definite, far too small to
//! shape the design. gamma = `gammaFactor` * gamma_min (default factor 1.2) unless `gamma` > 0 is
//! given.
//!
//! # Control law (eqs. 27, 29, 30)
//!
//! ```text
//! c_d = -(1/rho^2) (1 + m0 |C11 x_s|^2) b2(x_s)^T P x_s,   f_d = c_d x1'
//!     = (1/(rho^2 m1)) (1 + m0 |C11 x_s|^2) x1' (P x_s)_{N+1}
//! ```
//!
//! (1/a^2 = 1 + m0 |C11 x_s|^2 from eq. 30; W2 = rho puts 1/rho^2 in front.) [`BilinearHinfLaw`]
//! evaluates it without allocating; [`WeightFilter`] advances x_w exactly over a sample step.
//!
//! # Defaults (and why)
//!
//! - `rho`: the FMU's default is derived from the structure and its damper
//!   ([`crate::derived::DesignLevel`], SPEC 2.4): along the design response the law asks for a
//!   first-mode damping ratio of [`crate::derived::DESIGN_DAMPING_RATIO`]. The
//!   library's [`HinfWeights::default`] keeps 0.1, the lab model's tuned value (`cosim tune`,
//!   docs/tuning.md), for the tests that pin it. With the paper's rho = 1
//!   in SI units the law is gentle: for the 4-story model under 1 m/s^2 RMS band-limited (0-20 Hz)
//!   ground acceleration, along the uncontrolled response, f_d is about 0.2 N RMS, far below the
//!   paper's damper at 0 V (about 4-9 N), so the voltage law never acts. f_d scales with 1/rho^2;
//!   at 0.1 it reaches the damper's range, and smaller rho only adds force (smaller isolator
//!   drift, larger floor accelerations).
//! - `m0` = 0: the paper calls m0 "an arbitrary positive scalar" and gives no value; 0 keeps
//!   the plain bilinear law and leaves the amplitude-dependent gain of (29)-(30) opt-in.
//! - `wc` = 20 Hz (paper IV.D), `gammaFactor` = 1.2 (clearly above gamma_min, where P is well
//!   conditioned, yet close enough to keep the H-infinity character), `gamma` = 0 (automatic),
//!   `epsRel` = 1e-6 (see above).

use crate::design_model::{ground_input, state_matrix, DesignError};
use crate::linalg::{self, hinf_norm, solve_riccati, NormResult, RiccatiSolution};
use crate::math;
use crate::params::{non_negative, positive, InvalidParameter};
use crate::structure::ShearBuilding;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// Weights and design options of the bilinear H-infinity law. Field docs give the FMU
/// parameter names (SPEC 3).
#[derive(Clone, Debug, PartialEq)]
pub struct HinfWeights {
    /// `rho`: constant input weight W2 (> 0). Default 0.1 (tuning study; the paper's 1 gives
    /// forces far below the damper's 0-V force).
    pub rho: f64,
    /// `m0`: the nonlinear-weight constant of eqs. (29)-(30) (>= 0) [s^4/m^2, since C11 x_s is
    /// a filtered acceleration]. 0 gives the plain bilinear law c_d = -(1/rho^2) b2^T P x_s.
    pub m0: f64,
    /// `wc`: cutoff of the low-pass weight W1 \[Hz\] (> 0). Default 20 Hz (paper IV.D).
    pub wc_hz: f64,
    /// `gammaFactor`: gamma = gammaFactor * gamma_min when `gamma` is 0 (> 1). Default 1.2.
    pub gamma_factor: f64,
    /// `gamma`: explicit attenuation level (>= 0; 0 = automatic). Must exceed gamma_min.
    pub gamma: f64,
    /// `epsRel`: eps = epsRel * ||C11^T C11||_2 in eq. (25) (> 0). Default 1e-6.
    pub eps_rel: f64,
}

impl Default for HinfWeights {
    fn default() -> Self {
        HinfWeights {
            rho: 0.1,
            m0: 0.0,
            wc_hz: 20.0,
            gamma_factor: 1.2,
            gamma: 0.0,
            eps_rel: 1e-6,
        }
    }
}

impl HinfWeights {
    /// Range checks; errors name the FMU parameter.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        positive("rho", self.rho)?;
        non_negative("m0", self.m0)?;
        positive("wc", self.wc_hz)?;
        if !(self.gamma_factor.is_finite() && self.gamma_factor > 1.0) {
            return Err(InvalidParameter {
                name: "gammaFactor".into(),
                value: self.gamma_factor,
                allowed: "(1, inf)".into(),
            });
        }
        non_negative("gamma", self.gamma)?;
        positive("epsRel", self.eps_rel)?;
        Ok(())
    }

    /// Cutoff of W1 in rad/s.
    pub fn wc_rad_s(&self) -> f64 {
        2.0 * PI * self.wc_hz
    }
}

/// The generalized plant of SPEC 2.1 (paper eqs. 20-24) for a design model.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneralizedPlant {
    /// Number of stories N.
    pub stories: usize,
    /// Mass of floor 1 \[kg\] (enters b_p2 and b_f).
    pub m1: f64,
    /// 1-based floor numbers whose absolute accelerations form y_p: 2..N, or `[1]` for N = 1.
    pub weighted_floors: Vec<usize>,
    /// Cutoff of W1 [rad/s].
    pub wc_rad_s: f64,
    /// A_p (2N x 2N).
    pub a_p: DMatrix<f64>,
    /// b_p1 = [0; -1] (2N).
    pub b_p1: DVector<f64>,
    /// C_p (N_w x 2N): the force-free absolute accelerations of the weighted floors.
    pub c_p: DMatrix<f64>,
    /// W1 realization: A_w = -wc I, B_w = wc I, C_w = I, D_w = 0 (N_w x N_w each).
    pub a_w: DMatrix<f64>,
    pub b_w: DMatrix<f64>,
    pub c_w: DMatrix<f64>,
    pub d_w: DMatrix<f64>,
    /// A (n x n), n = 2N + N_w.
    pub a: DMatrix<f64>,
    /// b1 (n).
    pub b1: DVector<f64>,
    /// C11 (N_w x n).
    pub c11: DMatrix<f64>,
}

impl GeneralizedPlant {
    /// Builds the plant; `wc_hz` is the W1 cutoff in Hz.
    pub fn new(building: &ShearBuilding, wc_hz: f64) -> Result<Self, DesignError> {
        building.validate()?;
        positive("wc", wc_hz)?;
        let n = building.stories();
        let wc_rad_s = 2.0 * PI * wc_hz;
        let a_p = state_matrix(building);
        let b_p1 = ground_input(building);
        let weighted_floors: Vec<usize> = if n == 1 { vec![1] } else { (2..=n).collect() };
        let nw = weighted_floors.len();
        let c_p = DMatrix::from_fn(nw, 2 * n, |r, j| a_p[(n + weighted_floors[r] - 1, j)]);
        let a_w = DMatrix::identity(nw, nw) * (-wc_rad_s);
        let b_w = DMatrix::identity(nw, nw) * wc_rad_s;
        let c_w = DMatrix::identity(nw, nw);
        let d_w = DMatrix::zeros(nw, nw);
        let ns = 2 * n + nw;
        let mut a = DMatrix::zeros(ns, ns);
        a.view_mut((0, 0), (2 * n, 2 * n)).copy_from(&a_p);
        a.view_mut((2 * n, 0), (nw, 2 * n))
            .copy_from(&(&b_w * &c_p));
        a.view_mut((2 * n, 2 * n), (nw, nw)).copy_from(&a_w);
        let mut b1 = DVector::zeros(ns);
        b1.rows_mut(0, 2 * n).copy_from(&b_p1);
        let mut c11 = DMatrix::zeros(nw, ns);
        c11.view_mut((0, 0), (nw, 2 * n)).copy_from(&(&d_w * &c_p));
        c11.view_mut((0, 2 * n), (nw, nw)).copy_from(&c_w);
        Ok(GeneralizedPlant {
            stories: n,
            m1: building.m[0],
            weighted_floors,
            wc_rad_s,
            a_p,
            b_p1,
            c_p,
            a_w,
            b_w,
            c_w,
            d_w,
            a,
            b1,
            c11,
        })
    }

    /// 2N.
    pub fn plant_states(&self) -> usize {
        2 * self.stories
    }

    /// N_w = number of weighted floors = filter states (N - 1, or 1 for N = 1).
    pub fn filter_states(&self) -> usize {
        self.weighted_floors.len()
    }

    /// n = 2N + N_w, the length of x_s.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// Index of x1' in x_s (0-based N).
    pub fn xd1_index(&self) -> usize {
        self.stories
    }

    /// b2(x_s) = [-(x1'/m1) e_{N+1}; 0] (allocating; for checks).
    pub fn b2(&self, x_s: &[f64]) -> DVector<f64> {
        let mut b = DVector::zeros(self.states());
        b[self.stories] = -x_s[self.stories] / self.m1;
        b
    }

    /// eps = eps_rel * ||C11^T C11||_2.
    pub fn eps(&self, eps_rel: f64) -> f64 {
        let ctc = self.c11.transpose() * &self.c11;
        eps_rel
            * ctc
                .symmetric_eigenvalues()
                .iter()
                .copied()
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE)
    }

    /// C_eps = [C11; sqrt(eps) I].
    pub fn c_eps(&self, eps: f64) -> DMatrix<f64> {
        let n = self.states();
        let nw = self.c11.nrows();
        let mut c = DMatrix::zeros(nw + n, n);
        c.view_mut((0, 0), (nw, n)).copy_from(&self.c11);
        for i in 0..n {
            c[(nw + i, i)] = eps.sqrt();
        }
        c
    }

    /// Q = C11^T C11 + eps I.
    pub fn q(&self, eps: f64) -> DMatrix<f64> {
        self.c11.transpose() * &self.c11 + DMatrix::identity(self.states(), self.states()) * eps
    }

    /// R = b1 b1^T / gamma^2.
    pub fn r(&self, gamma: f64) -> DMatrix<f64> {
        (&self.b1 * self.b1.transpose()) / (gamma * gamma)
    }

    /// The Riccati Hamiltonian H = [[A, b1 b1^T/gamma^2], [-(C11^T C11 + eps I), -A^T]]: it has
    /// imaginary-axis eigenvalues iff gamma <= gamma_min.
    pub fn hamiltonian(&self, gamma: f64, eps: f64) -> DMatrix<f64> {
        linalg::hamiltonian(&self.a, &self.r(gamma), &self.q(eps))
    }
}

/// The bilinear H-infinity design: gamma_min, gamma and P.
#[derive(Clone, Debug, PartialEq)]
pub struct HinfDesign {
    pub plant: GeneralizedPlant,
    pub weights: HinfWeights,
    /// eps of eq. (25).
    pub eps: f64,
    /// gamma_min = ||C_eps (sI - A)^-1 b1||_inf, with its bracket and iteration count.
    pub gamma_min: f64,
    pub norm: NormResult,
    /// The gamma used.
    pub gamma: f64,
    /// Stabilizing Riccati solution P (n x n, symmetric).
    pub p: DMatrix<f64>,
    /// Solver report: residual ||lhs||_F / ||C11^T C11 + eps I||_F, iteration counts.
    pub riccati: RiccatiSolution,
}

impl HinfDesign {
    /// Validates the weights, builds the generalized plant, computes gamma_min, chooses gamma
    /// and solves eq. (25). Errors: invalid parameter, A not Hurwitz (with the numbers),
    /// gamma <= gamma_min (with both), solver failure (with iterations and residual).
    pub fn new(building: &ShearBuilding, weights: &HinfWeights) -> Result<Self, DesignError> {
        weights.validate()?;
        let plant = GeneralizedPlant::new(building, weights.wc_hz)?;
        linalg::require_hurwitz(&plant.a, "A of the generalized plant (design model + W1)")?;
        let eps = plant.eps(weights.eps_rel);
        let b1 = DMatrix::from_column_slice(plant.states(), 1, plant.b1.as_slice());
        let norm = hinf_norm(&plant.a, &b1, &plant.c_eps(eps))?;
        let gamma_min = norm.norm;
        let gamma = if weights.gamma > 0.0 {
            weights.gamma
        } else {
            weights.gamma_factor * gamma_min
        };
        // The norm is known to +-1e-10 relative; a gamma inside that bracket is "at" gamma_min.
        if gamma.is_nan() || gamma <= norm.upper {
            return Err(DesignError::GammaTooSmall { gamma, gamma_min });
        }
        let riccati = solve_riccati(&plant.a, &plant.r(gamma), &plant.q(eps))?;
        Ok(HinfDesign {
            p: riccati.x.clone(),
            plant,
            weights: weights.clone(),
            eps,
            gamma_min,
            norm,
            gamma,
            riccati,
        })
    }

    /// Riccati left side P A + A^T P + P b1 b1^T P / gamma^2 + C11^T C11 + eps I.
    pub fn riccati_lhs(&self) -> DMatrix<f64> {
        linalg::riccati_lhs(
            &self.plant.a,
            &self.plant.r(self.gamma),
            &self.plant.q(self.eps),
            &self.p,
        )
    }

    /// Closed loop of the worst-case disturbance, A + b1 b1^T P / gamma^2 (Hurwitz).
    pub fn closed_loop(&self) -> DMatrix<f64> {
        &self.plant.a + self.plant.r(self.gamma) * &self.p
    }

    /// The allocation-free control law.
    pub fn law(&self) -> BilinearHinfLaw {
        BilinearHinfLaw::new(&self.plant, &self.p, self.weights.rho, self.weights.m0)
    }

    /// The exact discrete W1 update for sample step `h` \[s\].
    pub fn weight_filter(&self, h: f64) -> Result<WeightFilter, InvalidParameter> {
        WeightFilter::new(&self.plant, h)
    }
}

/// What the bilinear law asks of the damper at one state: f_d = c_d x1'.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DesiredDamping {
    /// Desired damping coefficient c_d [N s/m].
    pub c_d: f64,
    /// Desired force f_d \[N\].
    pub f_d: f64,
}

/// Eq. (27) with (29)-(30), precomputed for evaluation without heap allocation.
#[derive(Clone, Debug, PartialEq)]
pub struct BilinearHinfLaw {
    stories: usize,
    states: usize,
    /// Row N (0-based) of P: (P x_s)_{N+1} = p_row . x_s.
    p_row: Vec<f64>,
    /// C11 row-major (rows x states).
    c11: Vec<f64>,
    c11_rows: usize,
    /// 1 / (rho^2 m1).
    gain: f64,
    m0: f64,
}

impl BilinearHinfLaw {
    pub fn new(plant: &GeneralizedPlant, p: &DMatrix<f64>, rho: f64, m0: f64) -> Self {
        let n = plant.states();
        let xd1 = plant.xd1_index();
        let rows = plant.c11.nrows();
        BilinearHinfLaw {
            stories: plant.stories,
            states: n,
            p_row: (0..n).map(|j| p[(xd1, j)]).collect(),
            c11: (0..rows * n).map(|k| plant.c11[(k / n, k % n)]).collect(),
            c11_rows: rows,
            gain: 1.0 / (rho * rho * plant.m1),
            m0,
        }
    }

    /// Length of x_s.
    pub fn states(&self) -> usize {
        self.states
    }

    #[inline]
    fn eval(&self, x: impl Fn(usize) -> f64) -> DesiredDamping {
        let n = self.states;
        let xd1 = x(self.stories);
        let mut px = 0.0;
        for j in 0..n {
            px += self.p_row[j] * x(j);
        }
        let mut z2 = 0.0;
        if self.m0 != 0.0 {
            for r in 0..self.c11_rows {
                let row = &self.c11[r * n..(r + 1) * n];
                let mut z = 0.0;
                for (j, &cj) in row.iter().enumerate() {
                    if cj != 0.0 {
                        z += cj * x(j);
                    }
                }
                z2 += z * z;
            }
        }
        // c_d = -(1/rho^2)(1 + m0 |C11 x_s|^2) b2^T P x_s,  b2^T P x_s = -(x1'/m1)(P x_s)_{N+1}
        let c_d = self.gain * (1.0 + self.m0 * z2) * xd1 * px;
        DesiredDamping {
            c_d,
            f_d: c_d * xd1,
        }
    }

    /// c_d and f_d for the generalized state x_s = [x; x'; x_w].
    #[inline]
    pub fn desired_damping(&self, x_s: &[f64]) -> DesiredDamping {
        assert_eq!(x_s.len(), self.states, "x_s has the wrong length");
        self.eval(|j| x_s[j])
    }

    /// Same, with x_s given in its parts x (N), x' (N) and x_w (N_w).
    #[inline]
    pub fn desired_damping_parts(&self, x: &[f64], xd: &[f64], x_w: &[f64]) -> DesiredDamping {
        let n = self.stories;
        assert!(
            x.len() == n && xd.len() == n && x_w.len() == self.states - 2 * n,
            "wrong lengths"
        );
        self.eval(|j| {
            if j < n {
                x[j]
            } else if j < 2 * n {
                xd[j - n]
            } else {
                x_w[j - 2 * n]
            }
        })
    }
}

/// Exact zero-order-hold discretization of W1 (eq. 20), x_w' = A_w x_w + B_w C_p x_p with x_p
/// held over the step h: x_w <- e^{-wc h} x_w + (1 - e^{-wc h}) C_p x_p (A_w = -wc I, B_w = wc I).
#[derive(Clone, Debug, PartialEq)]
pub struct WeightFilter {
    plant_states: usize,
    rows: usize,
    /// C_p row-major (rows x 2N).
    c_p: Vec<f64>,
    decay: f64,
    wc_rad_s: f64,
    /// Sample step \[s\].
    pub h: f64,
}

impl WeightFilter {
    pub fn new(plant: &GeneralizedPlant, h: f64) -> Result<Self, InvalidParameter> {
        positive("h (sample step)", h)?;
        let np = plant.plant_states();
        let rows = plant.c_p.nrows();
        Ok(WeightFilter {
            plant_states: np,
            rows,
            c_p: (0..rows * np)
                .map(|k| plant.c_p[(k / np, k % np)])
                .collect(),
            decay: math::exp(-plant.wc_rad_s * h),
            wc_rad_s: plant.wc_rad_s,
            h,
        })
    }

    /// Use sample step `h` from now on (a master may change the communication step); no
    /// allocation. Non-positive or non-finite `h` is ignored.
    #[inline]
    pub fn set_step(&mut self, h: f64) {
        if h != self.h && h.is_finite() && h > 0.0 {
            self.decay = math::exp(-self.wc_rad_s * h);
            self.h = h;
        }
    }

    /// Number of filter states N_w.
    pub fn states(&self) -> usize {
        self.rows
    }

    /// y_p,r = (C_p x_p)_r, the weighted floor's absolute acceleration (force-free part).
    #[inline]
    pub fn input(&self, r: usize, x_p: &[f64]) -> f64 {
        let np = self.plant_states;
        self.c_p[r * np..(r + 1) * np]
            .iter()
            .zip(x_p)
            .map(|(c, x)| c * x)
            .sum()
    }

    /// One step: x_w <- e^{-wc h} x_w + (1 - e^{-wc h}) C_p x_p.
    #[inline]
    pub fn step(&self, x_p: &[f64], x_w: &mut [f64]) {
        assert!(
            x_p.len() == self.plant_states && x_w.len() == self.rows,
            "wrong lengths"
        );
        for (r, xw) in x_w.iter_mut().enumerate() {
            let y = self.input(r, x_p);
            *xw = self.decay * *xw + (1.0 - self.decay) * y;
        }
    }

    /// One step with x_p in its parts x and x' (N each).
    #[inline]
    pub fn step_parts(&self, x: &[f64], xd: &[f64], x_w: &mut [f64]) {
        let n = self.plant_states / 2;
        assert!(
            x.len() == n && xd.len() == n && x_w.len() == self.rows,
            "wrong lengths"
        );
        for (r, xw) in x_w.iter_mut().enumerate() {
            let row = &self.c_p[r * 2 * n..(r + 1) * 2 * n];
            let (rx, rv) = row.split_at(n);
            let y: f64 = rx.iter().zip(x).map(|(c, v)| c * v).sum::<f64>()
                + rv.iter().zip(xd).map(|(c, v)| c * v).sum::<f64>();
            *xw = self.decay * *xw + (1.0 - self.decay) * y;
        }
    }
}
