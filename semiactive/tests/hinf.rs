//! Tests of the bilinear H-infinity and LQR designs (semiactive::hinf) against independent
//! results: closed-form norms, frequency sweeps of hand-derived transfer functions, Riccati
//! residuals, optimality of the LQR gain by perturbation, an RK4 integration of the weighting
//! filter, and the hand-written matrices of SPEC 2.1.

use nalgebra::{Complex, DMatrix, DVector};
use semiactive::design_model::DesignError;
use semiactive::hinf::{DesiredDamping, GeneralizedPlant, HinfDesign, HinfWeights};
use semiactive::linalg::{
    eigenvalues, hinf_norm, imaginary_axis_eigenvalues, is_hurwitz, riccati_residuals,
    solve_lyapunov, solve_riccati,
};
use semiactive::lqr::{LqrDesign, LqrWeights};
use semiactive::structure::ShearBuilding;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::PI;

// ---- allocation counter (per thread, so parallel tests do not interfere) ----

struct Counting;
thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;
fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

// ---- models ----

fn four_story() -> ShearBuilding {
    ShearBuilding::four_story_lab()
}

/// structures/ten_story_lab.toml
fn ten_story() -> ShearBuilding {
    ShearBuilding::new(
        vec![1.38, 1.2, 1.2, 1.2, 1.2, 1.2, 1.2, 1.2, 1.2, 1.2],
        vec![
            0.89e3, 6.0e3, 5.7e3, 5.4e3, 5.1e3, 4.8e3, 4.5e3, 4.2e3, 3.9e3, 3.6e3,
        ],
        vec![7.585, 0.40, 0.38, 0.36, 0.34, 0.32, 0.30, 0.28, 0.26, 0.24],
    )
    .unwrap()
}

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Max of g on [lo, hi] by a log-spaced sweep and golden-section refinement.
fn sweep_max(g: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let n = 20000;
    let ws: Vec<f64> = (0..=n)
        .map(|i| lo * (hi / lo).powf(i as f64 / n as f64))
        .collect();
    let (mut best_i, mut best) = (0, f64::NEG_INFINITY);
    for (i, &w) in ws.iter().enumerate() {
        let v = g(w);
        if v > best {
            best = v;
            best_i = i;
        }
    }
    let (mut a, mut b) = (ws[best_i.saturating_sub(1)], ws[(best_i + 1).min(n)]);
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if g(c) > g(d) {
            b = d;
        } else {
            a = c;
        }
    }
    best.max(g(0.5 * (a + b)))
}

// ---- linear algebra ----

#[test]
fn eigenvalues_of_known_matrices() {
    // companion matrix of (s - 1)(s + 2)(s^2 - 6 s + 25)(s + 0.5): roots 1, -2, 3 +- 4i, -0.5
    let roots = [
        Complex::new(1.0, 0.0),
        Complex::new(-2.0, 0.0),
        Complex::new(3.0, 4.0),
        Complex::new(3.0, -4.0),
        Complex::new(-0.5, 0.0),
    ];
    let mut poly = vec![Complex::new(1.0, 0.0)];
    for r in roots {
        let mut next = vec![Complex::new(0.0, 0.0); poly.len() + 1];
        for (i, c) in poly.iter().enumerate() {
            next[i] += *c;
            next[i + 1] -= *c * r;
        }
        poly = next;
    }
    let n = roots.len();
    let comp = DMatrix::from_fn(n, n, |i, j| {
        if i == 0 {
            -poly[j + 1].re
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    let ev = eigenvalues(&comp).unwrap();
    assert_eq!(ev.len(), n);
    for r in roots {
        let d = ev
            .iter()
            .map(|z| (z - r).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(d < 1e-10, "root {r} missed by {d}");
    }
    // a 40x40 random matrix: sum = trace, product = det
    let mut seed = 3;
    let m = DMatrix::from_fn(40, 40, |_, _| lcg(&mut seed));
    let ev = eigenvalues(&m).unwrap();
    let sum: Complex<f64> = ev.iter().sum();
    assert!((sum.re - m.trace()).abs() < 1e-10 && sum.im.abs() < 1e-10);
    let prod: Complex<f64> = ev.iter().product();
    let det = m.clone().lu().determinant();
    assert!((prod.re - det).abs() < 1e-8 * det.abs() && prod.im.abs() < 1e-8 * det.abs());
    // a cluster of 25 equal eigenvalues coupled to a random block (the W1 filter structure)
    let k = 25;
    let cl = DMatrix::from_fn(2 * k, 2 * k, |i, j| {
        if i >= k && j >= k {
            if i == j {
                -125.0
            } else {
                0.0
            }
        } else if i < k && j >= k {
            0.0
        } else {
            1e3 * lcg(&mut seed)
        }
    });
    let ev = eigenvalues(&cl).unwrap();
    let near = ev
        .iter()
        .filter(|z| (*z - Complex::new(-125.0, 0.0)).norm() < 1e-6)
        .count();
    assert!(near >= k, "only {near} of {k} clustered eigenvalues found");
}

#[test]
fn lyapunov_solution_has_tiny_residual() {
    let mut seed = 11;
    let n = 12;
    let a = DMatrix::from_fn(n, n, |i, j| {
        lcg(&mut seed) + if i == j { -6.0 } else { 0.0 }
    });
    assert!(is_hurwitz(&a).unwrap());
    let g = DMatrix::from_fn(n, n, |_, _| lcg(&mut seed));
    let q = &g * g.transpose();
    let (x, _) = solve_lyapunov(&a, &q).unwrap();
    let res = a.transpose() * &x + &x * &a + &q;
    assert!(
        res.norm() < 1e-12 * q.norm(),
        "Lyapunov residual {}",
        res.norm()
    );
}

#[test]
fn first_order_hinf_norm_is_c_over_a() {
    // c/(s + a): norm |c|/a at w = 0
    for (a, c) in [(2.0, 3.0), (0.01, -5.0), (1e3, 1.0)] {
        let r = hinf_norm(
            &DMatrix::from_element(1, 1, -a),
            &DMatrix::from_element(1, 1, 1.0),
            &DMatrix::from_element(1, 1, c),
        )
        .unwrap();
        assert!(
            rel(r.norm, c.abs() / a) < 1e-9,
            "c/(s+a) = {c}/(s+{a}): {} vs {}",
            r.norm,
            c.abs() / a
        );
    }
}

#[test]
fn resonant_second_order_hinf_norm() {
    // wn^2 / (s^2 + 2 z wn s + wn^2): peak 1 / (2 z sqrt(1 - z^2)) at wn sqrt(1 - 2 z^2)
    for (wn, z) in [(10.0, 0.01), (50.0, 0.2), (3.0, 0.001)] {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -wn * wn, -2.0 * z * wn]);
        let b = DMatrix::from_column_slice(2, 1, &[0.0, 1.0]);
        let c = DMatrix::from_row_slice(1, 2, &[wn * wn, 0.0]);
        let r = hinf_norm(&a, &b, &c).unwrap();
        let exact = 1.0 / (2.0 * z * (1.0 - z * z).sqrt());
        assert!(
            rel(r.norm, exact) < 1e-8,
            "wn {wn} z {z}: {} vs {exact}",
            r.norm
        );
        assert!(rel(r.peak_frequency, wn * (1.0 - 2.0 * z * z).sqrt()) < 1e-3);
    }
    // MIMO: diag(1/(s+1), 2/(s+3)) has norm max(1, 2/3) = 1
    let a = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -3.0]);
    let b = DMatrix::identity(2, 2);
    let c = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 2.0]);
    assert!(rel(hinf_norm(&a, &b, &c).unwrap().norm, 1.0) < 1e-9);
}

// ---- generalized plant ----

#[test]
fn generalized_plant_matches_spec_by_hand() {
    let bld = four_story();
    let (m, k, c) = (&bld.m, &bld.k, &bld.c);
    let p = GeneralizedPlant::new(&bld, 20.0).unwrap();
    let wc = 2.0 * PI * 20.0;
    assert_eq!(p.states(), 11);
    assert_eq!(p.filter_states(), 3);
    assert_eq!(p.weighted_floors, vec![2, 3, 4]);
    let a = &p.a;
    let e = 1e-12;
    // kinematics
    for i in 0..4 {
        for j in 0..11 {
            let want = if j == 4 + i { 1.0 } else { 0.0 };
            assert!((a[(i, j)] - want).abs() < e);
        }
    }
    // floor 1 row: m1 x1'' = -(k1 + k2) x1 + k2 x2 - (c1 + c2) x1' + c2 x2'
    assert!((a[(4, 0)] + (k[0] + k[1]) / m[0]).abs() < e);
    assert!((a[(4, 1)] - k[1] / m[0]).abs() < e);
    assert!((a[(4, 4)] + (c[0] + c[1]) / m[0]).abs() < e);
    assert!((a[(4, 5)] - c[1] / m[0]).abs() < e);
    // floor 4 (top) row
    assert!((a[(7, 2)] - k[3] / m[3]).abs() < e);
    assert!((a[(7, 3)] + k[3] / m[3]).abs() < e);
    assert!((a[(7, 7)] + c[3] / m[3]).abs() < e);
    // filter rows: x_w,r' = wc (a_{r+2} - x_w,r), a_{floor} = row N + floor - 1 of A_p
    for r in 0..3 {
        for j in 0..8 {
            assert!((a[(8 + r, j)] - wc * a[(5 + r, j)]).abs() < 1e-9);
        }
        for j in 8..11 {
            let want = if j == 8 + r { -wc } else { 0.0 };
            assert!((a[(8 + r, j)] - want).abs() < 1e-9);
        }
        for j in 8..11 {
            assert_eq!(a[(r, j)], 0.0);
            assert_eq!(a[(4 + r, j)], 0.0);
        }
    }
    // b1 = [0; -1; 0], C11 = [0, I]
    for i in 0..11 {
        assert_eq!(p.b1[i], if (4..8).contains(&i) { -1.0 } else { 0.0 });
        for r in 0..3 {
            assert_eq!(p.c11[(r, i)], if i == 8 + r { 1.0 } else { 0.0 });
        }
    }
    // b2 = -(x1'/m1) e_{N+1}
    let xs: Vec<f64> = (0..11).map(|i| i as f64 + 1.0).collect();
    let b2 = p.b2(&xs);
    assert!(
        (b2[4] + xs[4] / m[0]).abs() < e && b2.iter().enumerate().all(|(i, v)| i == 4 || *v == 0.0)
    );
}

#[test]
fn single_story_weights_its_only_floor_and_matches_a_frequency_sweep() {
    // N = 1: y_p = a_1 without the force, G_a(s) = (c s + k) / (m s^2 + c s + k)
    let (m, k, c) = (1.38, 890.0, 7.585);
    let bld = ShearBuilding::new(vec![m], vec![k], vec![c]).unwrap();
    let w = HinfWeights::default();
    let d = HinfDesign::new(&bld, &w).unwrap();
    assert_eq!(d.plant.weighted_floors, vec![1]);
    assert_eq!(d.plant.states(), 3);
    let wc = 2.0 * PI * w.wc_hz;
    let eps = d.eps;
    assert!(
        rel(eps, 1e-6) < 1e-12,
        "eps = {eps}: ||C11^T C11|| is 1 for C11 = [0, I]"
    );
    // |z|^2 over ag for z = [x_w; sqrt(eps) x; sqrt(eps) x'; sqrt(eps) x_w]
    let g = |om: f64| {
        let s = Complex::new(0.0, om);
        let den = s * s * m + s * c + k;
        let x = -m / den; // x = -ag / (s^2 + c/m s + k/m)
        let v = s * x;
        let acc = (s * c + k) / den;
        let xw = acc * wc / (s + wc);
        (xw.norm_sqr() * (1.0 + eps) + eps * (x.norm_sqr() + v.norm_sqr())).sqrt()
    };
    let reference = sweep_max(g, 1e-2, 1e4);
    assert!(
        rel(d.gamma_min, reference) < 1e-8,
        "gamma_min {} vs sweep {reference}",
        d.gamma_min
    );
    assert!(d.riccati.residual_normalized < 1e-14);
}

// ---- Riccati / gamma ----

fn check_design(bld: &ShearBuilding, label: &str) -> HinfDesign {
    let d = HinfDesign::new(bld, &HinfWeights::default()).unwrap();
    let r = &d.riccati;
    // residual: relative to ||Q|| (limited by cancellation in P A, ||P|| ||A|| >> ||Q||) and
    // normalized (backward-error-like)
    assert!(
        r.residual < 1e-6,
        "{label}: residual rel. to ||Q|| = {}",
        r.residual
    );
    assert!(
        r.residual_normalized < 1e-15,
        "{label}: normalized residual = {}",
        r.residual_normalized
    );
    // recomputed here
    let lhs = d.riccati_lhs();
    assert!(lhs.norm() / d.plant.q(d.eps).norm() < 1e-6);
    // symmetric, positive definite
    assert!((&d.p - d.p.transpose()).norm() <= 1e-14 * d.p.norm());
    assert!(
        d.p.clone().cholesky().is_some(),
        "{label}: P not positive definite"
    );
    // worst-case closed loop Hurwitz
    assert!(
        is_hurwitz(&d.closed_loop()).unwrap(),
        "{label}: A + b1 b1^T P / gamma^2 not Hurwitz"
    );
    assert!(rel(d.gamma, 1.2 * d.gamma_min) < 1e-15);
    d
}

#[test]
fn riccati_residual_tiny_four_story() {
    let d = check_design(&four_story(), "4-story");
    // gamma_min against a sweep of sigma_max(C_eps (jwI - A)^-1 b1) (no Hamiltonian involved)
    let b1 = DMatrix::from_column_slice(d.plant.states(), 1, d.plant.b1.as_slice());
    let ce = d.plant.c_eps(d.eps);
    let sweep = sweep_max(
        |w| semiactive::linalg::gain_at(&d.plant.a, &b1, &ce, w).unwrap(),
        0.1,
        1e4,
    );
    assert!(
        rel(d.gamma_min, sweep) < 1e-7,
        "gamma_min {} vs sweep {sweep}",
        d.gamma_min
    );
}

#[test]
fn riccati_residual_tiny_ten_story() {
    let d = check_design(&ten_story(), "10-story");
    assert_eq!(d.plant.states(), 29);
}

#[test]
fn gamma_just_above_gamma_min_solves_and_just_below_fails() {
    let bld = four_story();
    let auto = HinfDesign::new(&bld, &HinfWeights::default()).unwrap();
    let gmin = auto.gamma_min;
    let eps = auto.eps;
    let plant = &auto.plant;

    let above = 1.0 + 1e-4;
    let w = HinfWeights {
        gamma: above * gmin,
        ..HinfWeights::default()
    };
    let d = HinfDesign::new(&bld, &w).unwrap();
    assert_eq!(d.gamma, above * gmin);
    assert!(d.riccati.residual_normalized < 1e-14);
    assert!(is_hurwitz(&d.closed_loop()).unwrap());
    assert!(d.p.clone().cholesky().is_some());

    // the Hamiltonian: no imaginary-axis eigenvalues above gamma_min, a pair below
    let on_axis = |g: f64| imaginary_axis_eigenvalues(&plant.hamiltonian(g, eps), 1e-9).unwrap();
    assert!(
        on_axis(above * gmin).is_empty(),
        "{:?}",
        on_axis(above * gmin)
    );
    let below = on_axis((1.0 - 1e-4) * gmin);
    assert!(below.len() >= 2, "{below:?}");
    // ... at the peak frequency
    assert!(below
        .iter()
        .any(|z| rel(z.im.abs(), auto.norm.peak_frequency) < 1e-2));

    // explicit gamma below: clear error with both numbers
    let w = HinfWeights {
        gamma: (1.0 - 1e-4) * gmin,
        ..HinfWeights::default()
    };
    match HinfDesign::new(&bld, &w) {
        Err(DesignError::GammaTooSmall { gamma, gamma_min }) => {
            assert_eq!(gamma, w.gamma);
            assert_eq!(gamma_min, gmin);
            let msg = HinfDesign::new(&bld, &w).unwrap_err().to_string();
            assert!(
                msg.contains(&format!("{gmin}")) && msg.contains(&format!("{}", w.gamma)),
                "{msg}"
            );
        }
        other => panic!("expected GammaTooSmall, got {other:?}"),
    }
    // and the solver itself refuses (no stabilizing solution below gamma_min)
    let r = solve_riccati(&plant.a, &plant.r((1.0 - 1e-4) * gmin), &plant.q(eps));
    assert!(r.is_err(), "solver returned a solution below gamma_min");
}

#[test]
fn riccati_matches_its_own_definition_for_several_gammas() {
    // P from the sign function with Newton refinement: residual tiny over two decades of gamma
    let d0 = HinfDesign::new(&ten_story(), &HinfWeights::default()).unwrap();
    for f in [1.01, 1.5, 3.0, 100.0] {
        let g = f * d0.gamma_min;
        let s = solve_riccati(&d0.plant.a, &d0.plant.r(g), &d0.plant.q(d0.eps)).unwrap();
        let (res_q, res_n) =
            riccati_residuals(&d0.plant.a, &d0.plant.r(g), &d0.plant.q(d0.eps), &s.x);
        assert!(res_n < 1e-15 && res_q < 1e-6, "factor {f}: {res_q} {res_n}");
        assert!(
            s.sign_iterations < 40,
            "factor {f}: {} sign iterations",
            s.sign_iterations
        );
    }
}

#[test]
fn design_model_without_damping_is_a_clear_error() {
    let bld = ShearBuilding::new(vec![1.0, 1.0], vec![100.0, 100.0], vec![0.0, 0.0]).unwrap();
    let e = HinfDesign::new(&bld, &HinfWeights::default()).unwrap_err();
    assert!(matches!(e, DesignError::NotHurwitz { .. }), "{e:?}");
    let msg = e.to_string();
    assert!(
        msg.contains("not Hurwitz") && msg.contains("real part"),
        "{msg}"
    );
    let e = LqrDesign::new(&bld, &LqrWeights::for_stories(2)).unwrap_err();
    assert!(matches!(e, DesignError::NotHurwitz { .. }), "{e:?}");
}

/// A change to valid defaults that makes one parameter invalid.
type Invalidate<W> = fn(&mut W);

/// `design` refused with a parameter error naming `name`, its message the name and the range.
fn assert_parameter_refused<D: std::fmt::Debug>(design: Result<D, DesignError>, name: &str) {
    match design {
        Err(DesignError::Parameter(p)) => {
            assert_eq!(p.name, name);
            let msg = DesignError::Parameter(p).to_string();
            assert!(msg.contains(name) && msg.contains("allowed range"), "{msg}");
        }
        other => panic!("{name}: expected a parameter error, got {other:?}"),
    }
}

#[test]
fn invalid_weights_name_parameter_value_and_range() {
    let bld = four_story();
    // each: the parameter refused and the change to the defaults that makes it invalid
    let cases: [(&str, Invalidate<HinfWeights>); 7] = [
        ("rho", |w| w.rho = 0.0),
        ("rho", |w| w.rho = f64::NAN),
        ("m0", |w| w.m0 = -1.0),
        ("wc", |w| w.wc_hz = 0.0),
        ("gammaFactor", |w| w.gamma_factor = 1.0),
        ("gamma", |w| w.gamma = -2.0),
        ("epsRel", |w| w.eps_rel = 0.0),
    ];
    for (name, change) in cases {
        let mut w = HinfWeights::default();
        change(&mut w);
        assert_parameter_refused(HinfDesign::new(&bld, &w), name);
    }
    // per floor: the refused entry is named with its index
    let lcases: [(&str, Invalidate<LqrWeights>); 5] = [
        ("qAccel[1]", |w| w.q_accel[0] = -1.0),
        ("qDrift[3]", |w| w.q_drift[2] = -1.0),
        ("qVel[4]", |w| w.q_vel[3] = f64::INFINITY),
        ("qAccel[2]", |w| w.q_accel[1] = f64::NAN),
        ("rForce", |w| w.r_force = 0.0),
    ];
    for (name, change) in lcases {
        let mut w = LqrWeights::for_stories(4);
        change(&mut w);
        assert_parameter_refused(LqrDesign::new(&bld, &w), name);
    }
    // nothing weighted, or the wrong number of weights: a design error saying so
    let none = LqrWeights::uniform(4, 0.0, 0.0, 0.0, 1e-3);
    match LqrDesign::new(&bld, &none) {
        Err(e @ DesignError::Weights(_)) => {
            let msg = e.to_string();
            assert!(
                msg.contains("every LQR state weight") && msg.contains("qAccel[i]"),
                "{msg}"
            );
        }
        other => panic!("all-zero weights: expected a weights error, got {other:?}"),
    }
    match LqrDesign::new(&bld, &LqrWeights::for_stories(3)) {
        Err(e @ DesignError::Weights(_)) => {
            let msg = e.to_string();
            assert!(
                msg.contains("3 LQR weights qAccel[i] for a 4-story"),
                "{msg}"
            );
        }
        other => panic!("3 weights for 4 floors: expected a weights error, got {other:?}"),
    }
}

// ---- control law and filter ----

#[test]
fn law_equals_eq_27_and_does_not_allocate() {
    let bld = ten_story();
    let w = HinfWeights {
        rho: 0.7,
        m0: 0.3,
        ..HinfWeights::default()
    };
    let d = HinfDesign::new(&bld, &w).unwrap();
    let law = d.law();
    let n = d.plant.stories;
    let mut seed = 5;
    let states: Vec<Vec<f64>> = (0..20)
        .map(|_| (0..d.plant.states()).map(|_| lcg(&mut seed)).collect())
        .collect();
    for xs in &states {
        let x = DVector::from_column_slice(xs);
        let z = &d.plant.c11 * &x;
        let b2 = d.plant.b2(xs);
        let want =
            -(1.0 / (w.rho * w.rho)) * (1.0 + w.m0 * z.norm_squared()) * b2.dot(&(&d.p * &x));
        let DesiredDamping { c_d, f_d } = law.desired_damping(xs);
        assert!(
            (c_d - want).abs() <= 1e-12 * want.abs().max(1e-300),
            "{c_d} vs {want}"
        );
        assert_eq!(f_d, c_d * xs[n]);
        let parts = law.desired_damping_parts(&xs[..n], &xs[n..2 * n], &xs[2 * n..]);
        assert_eq!(parts, DesiredDamping { c_d, f_d });
    }
    // pure velocity of floor 1: c_d = P_{N+1,N+1} x1'^2 / (rho^2 m1) > 0 (dissipative)
    let mut xs = vec![0.0; d.plant.states()];
    xs[n] = 0.1;
    let DesiredDamping { c_d, f_d } = law.desired_damping(&xs);
    assert!(c_d > 0.0 && f_d > 0.0);
    assert!(rel(c_d, d.p[(n, n)] * 0.01 / (w.rho * w.rho * bld.m[0])) < 1e-12);
    // no heap allocation per call
    let filter = d.weight_filter(1e-3).unwrap();
    let lqr = LqrDesign::new(&bld, &LqrWeights::for_stories(bld.stories()))
        .unwrap()
        .law();
    let mut xw = vec![0.0; d.plant.filter_states()];
    let before = allocations();
    let mut acc = 0.0;
    for xs in &states {
        acc += law.desired_damping(xs).c_d;
        acc += law
            .desired_damping_parts(&xs[..n], &xs[n..2 * n], &xs[2 * n..])
            .f_d;
        filter.step(&xs[..2 * n], &mut xw);
        filter.step_parts(&xs[..n], &xs[n..2 * n], &mut xw);
        acc += lqr.desired_force(&xs[..2 * n]) + lqr.desired_force_parts(&xs[..n], &xs[n..2 * n]);
    }
    assert_eq!(allocations(), before, "the per-sample functions allocated");
    assert!(acc.is_finite());
}

#[test]
fn weight_filter_step_is_exact_for_held_input() {
    let d = HinfDesign::new(&four_story(), &HinfWeights::default()).unwrap();
    let p = &d.plant;
    let h = 1e-3;
    let f = d.weight_filter(h).unwrap();
    let mut seed = 9;
    let xp: Vec<f64> = (0..p.plant_states())
        .map(|_| 0.05 * lcg(&mut seed))
        .collect();
    let xw0: Vec<f64> = (0..p.filter_states()).map(|_| lcg(&mut seed)).collect();
    let mut xw = xw0.clone();
    f.step(&xp, &mut xw);
    // RK4 on x_w' = A_w x_w + B_w C_p x_p with x_p held
    let y = &p.c_p * DVector::from_column_slice(&xp);
    let rhs = |v: &DVector<f64>| &p.a_w * v + &p.b_w * &y;
    let mut v = DVector::from_column_slice(&xw0);
    let steps = 2000;
    let dt = h / steps as f64;
    for _ in 0..steps {
        let k1 = rhs(&v);
        let k2 = rhs(&(&v + &k1 * (dt / 2.0)));
        let k3 = rhs(&(&v + &k2 * (dt / 2.0)));
        let k4 = rhs(&(&v + &k3 * dt));
        v += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    for r in 0..p.filter_states() {
        assert!(
            (xw[r] - v[r]).abs() < 1e-10 * (1.0 + v[r].abs()),
            "{} vs {}",
            xw[r],
            v[r]
        );
        assert!((f.input(r, &xp) - y[r]).abs() < 1e-12 * (1.0 + y[r].abs()));
    }
    let mut xw2 = xw0.clone();
    f.step_parts(&xp[..4], &xp[4..], &mut xw2);
    assert_eq!(xw, xw2);
}

// ---- LQR ----

/// J(K) = trace X_K, (A - bK)^T X_K + X_K (A - bK) + Q - S K - K^T S^T + K^T R K = 0.
fn lqr_cost(l: &LqrDesign, k: &DVector<f64>) -> f64 {
    let kt = k.transpose();
    let acl = &l.a - &l.b * &kt;
    let w = &l.q - &l.s * &kt - k * l.s.transpose() + k * &kt * l.r;
    if !is_hurwitz(&acl).unwrap() {
        return f64::INFINITY;
    }
    let (x, _) = solve_lyapunov(&acl, &w).unwrap();
    x.trace()
}

#[test]
fn lqr_gain_solves_its_care_and_is_optimal() {
    for bld in [four_story(), ten_story()] {
        let n = bld.stories();
        let weights = LqrWeights::uniform(n, 1.0, 1e3, 1.0, 0.1);
        // per floor: the top floor's acceleration alone (Dyke et al.'s regulated output), and
        // weights that differ floor by floor
        let top = {
            let mut w = LqrWeights::uniform(n, 0.0, 0.0, 0.0, 1e-6);
            w.q_accel[n - 1] = 1.0;
            w
        };
        let mixed = LqrWeights {
            q_accel: (0..n).map(|i| 0.5 + i as f64).collect(),
            q_drift: (0..n).map(|i| 1e2 * (n - i) as f64).collect(),
            q_vel: (0..n).map(|i| if i % 2 == 0 { 1.0 } else { 0.0 }).collect(),
            r_force: 1e-2,
        };
        for w in [LqrWeights::for_stories(n), weights, top, mixed] {
            let l = LqrDesign::new(&bld, &w).unwrap();
            assert!(l.residual < 1e-12, "CARE residual {}", l.residual);
            // recompute the CARE residual and K from X here
            let xb_s = &l.x * &l.b + &l.s;
            let lhs = l.a.transpose() * &l.x + &l.x * &l.a - &xb_s * xb_s.transpose() / l.r + &l.q;
            assert!(lhs.norm() < 1e-12 * l.q.norm());
            assert!((&l.k - &xb_s / l.r).norm() < 1e-12 * l.k.norm());
            assert!(is_hurwitz(&l.closed_loop()).unwrap());
            // R includes the force feedthrough of floor 1's acceleration
            assert!(rel(l.r, w.r_force + w.q_accel[0] / (bld.m[0] * bld.m[0])) < 1e-14);
            assert!(rel(l.b[n], -1.0 / bld.m[0]) < 1e-15);
            // optimality: J(K) <= J(K + delta), strictly for nonzero perturbations
            let j0 = lqr_cost(&l, &l.k);
            let mut seed = 21;
            for _ in 0..6 {
                // 1e-3 of each gain entry (gains differ by orders of magnitude)
                let dk = DVector::from_fn(2 * n, |i, _| 1e-3 * lcg(&mut seed) * l.k[i].abs());
                let j1 = lqr_cost(&l, &(&l.k + &dk));
                assert!(
                    j1 > j0 * (1.0 + 1e-12),
                    "perturbed gain is better: {j1} vs {j0}"
                );
            }
            // the optimal cost matrix is X itself
            assert!(rel(j0, l.x.trace()) < 1e-9, "{j0} vs {}", l.x.trace());
        }
    }
}
