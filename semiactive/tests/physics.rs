//! Physics tests of the plant that compare with independent facts: the paper's matrices and
//! modal frequencies, the LuGre invariant set (eq. 7), steady sliding (eq. 8), the energy
//! balance of the equations of motion, and the Bouc-Wen damper's own energy balance.

use semiactive::damper::{BoucWenParams, BoucWenState, Damper, LuGreParams};
use semiactive::excitation::BandLimitedRandom;
use semiactive::plant::{IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs};
use semiactive::structure::{ShearBuilding, StructureFile};

fn config(damper: Damper) -> PlantConfig {
    PlantConfig::new(ShearBuilding::four_story_lab(), damper, LuGreParams::V_MAX)
}

/// A seeded random stepwise voltage in [0, vmax], a new level every 0.2 s.
fn voltage(k: usize, vmax: f64) -> f64 {
    let step = (k / 200) as u64;
    let h = step.wrapping_mul(0x9E37_79B9_7F4A_7C15).rotate_left(17) >> 11;
    vmax * (h as f64 / (1u64 << 53) as f64)
}

#[test]
fn default_building_rebuilds_the_papers_matrices() {
    let b = ShearBuilding::four_story_lab();
    // Section IV.D, Ks [x 1e3 N/m] and Cs [N s/m], printed to 3 significant digits.
    let ks = [
        [2.21, -1.32, 0.0, 0.0],
        [-1.32, 2.42, -1.10, 0.0],
        [0.0, -1.10, 2.27, -1.17],
        [0.0, 0.0, -1.17, 1.17],
    ];
    let cs: [[f64; 4]; 4] = [
        [8.46, -0.875, 0.0, 0.0],
        [-0.875, 0.899, -0.0240, 0.0],
        [0.0, -0.0240, 0.0817, -0.0577],
        [0.0, 0.0, -0.0577, 0.0577],
    ];
    let (k, c) = (b.stiffness_matrix(), b.damping_matrix());
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (k[(i, j)] / 1e3 - ks[i][j]).abs() <= 0.005,
                "K[{i}][{j}] = {}",
                k[(i, j)]
            );
            let tol = if cs[i][j].abs() >= 1.0 { 0.005 } else { 0.0005 };
            assert!(
                (c[(i, j)] - cs[i][j]).abs() <= tol,
                "C[{i}][{j}] = {}",
                c[(i, j)]
            );
        }
    }
}

#[test]
fn default_building_has_the_papers_modal_frequencies() {
    let f = ShearBuilding::four_story_lab().modal_frequencies_hz();
    for (got, want) in f.iter().zip([1.62, 4.55, 7.43, 9.35]) {
        assert!((got - want).abs() < 0.006, "modal frequencies {f:?}");
    }
}

#[test]
fn bad_structures_are_refused_with_the_parameter_named() {
    let e = ShearBuilding::new(vec![1.0, -1.0], vec![1.0, 1.0], vec![0.0, 0.0]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "parameter \"m[2]\" = -1 is outside its allowed range (0, inf)"
    );
    let e = ShearBuilding::new(vec![1.0], vec![0.0], vec![0.0]).unwrap_err();
    assert!(e.to_string().contains("\"k[1]\" = 0"), "{e}");
    let e = ShearBuilding::new(vec![1.0], vec![1.0], vec![-0.1]).unwrap_err();
    assert!(
        e.to_string()
            .contains("\"c[1]\" = -0.1 is outside its allowed range [0, inf)"),
        "{e}"
    );
    let e = ShearBuilding::new(vec![], vec![], vec![]).unwrap_err();
    assert!(e.to_string().contains("N (number of stories)"), "{e}");
    let big = vec![1.0; 51];
    assert!(ShearBuilding::new(big.clone(), big.clone(), big)
        .unwrap_err()
        .to_string()
        .contains("[1, 50]"));
    assert!(
        StructureFile::parse("name = \"x\"\nm = [1.0]\nk = [1.0, 2.0]\nc = [0.0]\n")
            .unwrap_err()
            .contains("k (length)")
    );
    let ten = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../structures/ten_story_lab.toml"
    ))
    .unwrap();
    assert_eq!(StructureFile::parse(&ten).unwrap().m.len(), 10);
}

/// Run the plant for `seconds` under the default random excitation; call `each` after every step.
fn run(
    cfg: PlantConfig,
    seconds: f64,
    ag_scale: f64,
    mut each: impl FnMut(usize, &IsolatedPlant, &PlantInputs, &PlantOutputs),
) {
    let ag = BandLimitedRandom::lasting(seconds).samples();
    let mut p = IsolatedPlant::new(cfg).unwrap();
    let mut out = PlantOutputs::zeros(p.stories());
    let mut scratch = vec![0.0; p.dim()];
    for (k, &a) in ag[..ag.len() - 1].iter().enumerate() {
        let u = PlantInputs {
            ag: ag_scale * a,
            v: voltage(k, LuGreParams::V_MAX),
            f_act: 0.0,
        };
        p.step(&u, 1e-3).unwrap();
        p.outputs(&u, &mut out, &mut scratch);
        each(k, &p, &u, &out);
    }
}

#[test]
fn lugre_state_stays_in_its_invariant_set() {
    let lg = LuGreParams::TABLE_I_CONVERGED;
    let bound = lg.fc / lg.sigma0a;
    let mut max_z: f64 = 0.0;
    run(config(Damper::LuGre(lg)), 20.0, 2.0, |_, _, _, o| {
        max_z = max_z.max(o.z.abs())
    });
    // The excitation must drive z into saturation, or the test shows nothing.
    assert!(
        max_z > 0.9 * bound,
        "max |z| = {max_z:e} never approached the bound {bound:e}"
    );
    println!("LuGre max |z| = {max_z:e}, bound Fc/s0a = {bound:e}");
    assert!(
        max_z <= bound * (1.0 + 1e-9),
        "max |z| = {max_z:e} exceeds Fc/s0a = {bound:e}"
    );
}

#[test]
fn lugre_force_in_steady_sliding_matches_eq_8() {
    let lg = LuGreParams::TABLE_I_CONVERGED;
    for &(xd, v) in &[(0.05, 0.0), (-0.02, 0.7), (0.1, 1.25), (-0.3, 0.3)] {
        // Integrate eq. (6) at constant velocity until z has saturated, then compare eq. (5).
        let mut s = semiactive::integrator::Dopri5::new(vec![1e-4], 1e-12, 1e-12);
        let mut z = [0.0];
        s.integrate(&mut z, 2.0, &mut |z, dz| dz[0] = lg.z_rate(xd, z[0]))
            .unwrap();
        let f = lg.force(z[0], xd, v);
        let f8 = lg.steady_sliding_force(xd, v);
        assert!(
            (f - f8).abs() <= 1e-9 * f8.abs(),
            "x' = {xd}, v = {v}: eq. (5) gives {f}, eq. (8) {f8}"
        );
    }
}

/// Input work = structural damping + damper work + change of stored energy, integrated with
/// Simpson's rule on a 0.1 ms grid (inputs held over each 1 ms step, as in co-simulation).
fn energy_balance(damper: Damper) -> (f64, f64) {
    let cfg = config(damper);
    let ag = BandLimitedRandom::lasting(10.0).samples();
    let mut p = IsolatedPlant::new(cfg).unwrap();
    let mut scratch = vec![0.0; p.dim()];
    let (mut w_in, mut w_c, mut w_d) = (0.0, 0.0, 0.0);
    let e0 = p.structural_energy();
    let sub = 10;
    let dt = 1e-3 / sub as f64;
    for (k, &a) in ag[..ag.len() - 1].iter().enumerate() {
        let u = PlantInputs {
            ag: a,
            v: voltage(k, 1.0),
            f_act: 0.0,
        };
        let mut prev = p.powers(&u, &mut scratch);
        for _ in 0..sub / 2 {
            let mut mid_p = p.clone();
            mid_p.step(&u, dt).unwrap();
            let mid = mid_p.powers(&u, &mut scratch);
            p = mid_p;
            p.step(&u, dt).unwrap();
            let end = p.powers(&u, &mut scratch);
            w_in += 2.0 * dt / 6.0 * (prev.0 + 4.0 * mid.0 + end.0);
            w_c += 2.0 * dt / 6.0 * (prev.1 + 4.0 * mid.1 + end.1);
            w_d += 2.0 * dt / 6.0 * (prev.2 + 4.0 * mid.2 + end.2);
            prev = end;
        }
    }
    let stored = p.structural_energy() - e0;
    let residual = w_in - w_c - w_d - stored;
    (residual / w_in, w_d / w_in)
}

#[test]
fn energy_balance_holds_without_damper() {
    let (rel, _) = energy_balance(Damper::None);
    println!("energy residual without damper: {rel:e} of the input work");
    assert!(rel.abs() < 1e-10, "relative energy residual {rel:e}");
}

/// The energy balance with `damper` (called `label`) closes, and the damper dissipates more
/// than `min_share` of the input work.
fn assert_energy_balance_with_damper(label: &str, damper: Damper, min_share: f64) {
    let (rel, share) = energy_balance(damper);
    println!("energy residual with {label}: {rel:e} of the input work; damper share {share:.3}");
    // |x'| has kinks where the velocity reverses: Simpson's rule loses order there (measured
    // residual ~1e-9 with LuGre, without damper ~1e-13).
    assert!(rel.abs() < 1e-7, "relative energy residual {rel:e}");
    assert!(
        share > min_share,
        "the damper should dissipate more than {min_share} of the input, got {share}"
    );
}

#[test]
fn energy_balance_holds_with_the_lugre_damper() {
    let lugre = Damper::LuGre(LuGreParams::TABLE_I_CONVERGED);
    assert_energy_balance_with_damper("LuGre", lugre, 0.1);
}

#[test]
fn energy_balance_holds_with_the_bouc_wen_damper() {
    let bw = BoucWenParams {
        x0: 0.0,
        ..BoucWenParams::SPENCER_1997
    };
    assert_energy_balance_with_damper("Bouc-Wen", Damper::BoucWen(bw), 0.05);
}

#[test]
fn locked_isolation_layer_keeps_floor_1_at_rest() {
    let mut cfg = config(Damper::LuGre(LuGreParams::TABLE_I_CONVERGED));
    cfg.isolation_locked = true;
    let mut moved = 0.0f64;
    run(cfg, 5.0, 1.0, |_, _, u, o| {
        assert_eq!(o.x[0], 0.0);
        assert_eq!(o.xd[0], 0.0);
        assert_eq!(o.a[0], u.ag, "floor 1 moves with the ground");
        assert_eq!(o.f, 0.0, "the damper sees no motion");
        moved = moved.max(o.x[3].abs());
    });
    assert!(
        moved > 1e-5,
        "the upper floors must still respond ({moved:e} m)"
    );
}

#[test]
fn no_damper_means_no_force() {
    let mut peak = 0.0f64;
    run(config(Damper::None), 5.0, 1.0, |_, _, _, o| {
        assert_eq!(o.f, 0.0);
        assert_eq!(o.z, 0.0);
        peak = peak.max(o.x[0].abs());
    });
    assert!(peak > 1e-4);
}

#[test]
fn voltage_is_clipped_to_zero_and_vmax() {
    let lg = LuGreParams::TABLE_I_CONVERGED;
    let mut a = IsolatedPlant::new(config(Damper::LuGre(lg))).unwrap();
    let mut b = a.clone();
    let mut c = a.clone();
    let mut d = a.clone();
    let u = |v| PlantInputs {
        ag: 1.0,
        v,
        f_act: 0.0,
    };
    for _ in 0..200 {
        a.step(&u(-3.0), 1e-3).unwrap();
        b.step(&u(0.0), 1e-3).unwrap();
        c.step(&u(9.0), 1e-3).unwrap();
        d.step(&u(LuGreParams::V_MAX), 1e-3).unwrap();
    }
    assert_eq!(a.state(), b.state());
    assert_eq!(c.state(), d.state());
    assert_ne!(b.state(), d.state());
}

/// Spencer's Bouc-Wen damper as a mechanical network, at the plant's current state with the
/// voltage `v`: (damper power f x1', viscous dissipation c1 y'^2 + c0 (x1' - y')^2, hysteretic
/// power alpha z (x1' - y'), stored spring energy k1 (x1 - x0)^2/2 + k0 (x1 - y)^2/2). The
/// damper power is the rate of the stored energy plus the two dissipations.
fn bouc_wen_energy(p: &IsolatedPlant, b: &BoucWenParams, v: f64) -> [f64; 4] {
    let n = p.stories();
    let s = p.state();
    let (x, xd) = (s[0], s[n]);
    let state = BoucWenState::from_slice(&s[2 * n..]);
    let r = b.rates(x, xd, state, v);
    let yd = r.state_rates[0];
    let u = state.u;
    let (alpha, c0, c1) = (
        b.alpha_a + b.alpha_b * u,
        b.c0a + b.c0b * u,
        b.c1a + b.c1b * u,
    );
    let rel = xd - yd;
    [
        r.force * xd,
        c1 * yd * yd + c0 * rel * rel,
        alpha * state.z * rel,
        0.5 * b.k1 * (x - b.x0).powi(2) + 0.5 * b.k0 * (x - state.y).powi(2),
    ]
}

#[test]
fn bouc_wen_damper_dissipates_and_stays_finite() {
    let bw = BoucWenParams {
        x0: 0.0,
        ..BoucWenParams::SPENCER_1997
    };
    let mut cfg = config(Damper::BoucWen(bw));
    cfg.v_max = BoucWenParams::V_MAX;
    let v = 1.0;
    // Simpson's rule on a 0.1 ms grid (inputs held over each 1 ms step).
    let sub = 10;
    let dt = 1e-3 / sub as f64;
    let mut p = IsolatedPlant::new(cfg).unwrap();
    let stored0 = bouc_wen_energy(&p, &bw, v)[3];
    let mut scratch = vec![0.0; p.dim()];
    // [input power, damper power f x1', viscous, hysteretic] at the current state.
    let mut powers = |p: &IsolatedPlant, u: &PlantInputs| {
        let (input, _, damper) = p.powers(u, &mut scratch);
        let e = bouc_wen_energy(p, &bw, v);
        [input, damper, e[1], e[2]]
    };
    let mut total = [0.0; 4];
    let ag = BandLimitedRandom::lasting(2.0).samples();
    for &a in &ag[..ag.len() - 1] {
        let u = PlantInputs {
            ag: 5.0 * a,
            v,
            f_act: 0.0,
        };
        let mut prev = powers(&p, &u);
        for _ in 0..sub / 2 {
            p.step(&u, dt).unwrap();
            let mid = powers(&p, &u);
            p.step(&u, dt).unwrap();
            let end = powers(&p, &u);
            for i in 0..4 {
                total[i] += 2.0 * dt / 6.0 * (prev[i] + 4.0 * mid[i] + end[i]);
            }
            prev = end;
        }
        assert!(p.state().iter().all(|v| v.is_finite()));
    }
    let [input, work, viscous, hysteretic] = total;
    let share = work / input;
    assert!(
        work > 0.0 && share > 0.0,
        "damper work {work}, share {share}"
    );
    // Independent of the plant's integration of f: the damper's work is its stored spring
    // energy plus the work of its dashpots and of its hysteretic element, with y, z, u as
    // integrated (measured residual ~5e-10; the hysteretic part is tiny at this amplitude, so
    // only its presence in the balance is checked, not its sign).
    let stored = bouc_wen_energy(&p, &bw, v)[3] - stored0;
    let residual = work - stored - viscous - hysteretic;
    println!(
        "Bouc-Wen damper: work {work:.4e} J = stored {stored:.3e} + viscous {viscous:.4e} + hysteretic {hysteretic:.4e}, residual {:.1e} of the work",
        residual / work
    );
    assert!(
        residual.abs() < 1e-7 * work,
        "damper energy residual {residual:e} J of {work:e} J"
    );
    assert!(
        viscous > 0.0,
        "the dashpots must dissipate, got {viscous:e} J"
    );
}
