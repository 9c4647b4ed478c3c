//! The packed plant and controller FMUs in closed loop (SPEC section 4), for every forceLaw x
//! voltageLaw combination, over 60 s of the random 0-20 Hz excitation and over El Centro 1940:
//! no NaN, bounded, and each law doing what it claims.

use master::cosim::{standard_connections, ClosedLoop, Fmu, Value};
use project_data::packed_fmu;
use semiactive::excitation::{BandLimitedRandom, GroundMotion};

/// El Centro at 1 kHz; a failure in CI and a skip elsewhere when the record is missing.
fn el_centro() -> Option<Vec<f64>> {
    let p = project_data::require(
        project_data::el_centro_path(&project_data::repo_root()),
        "the El Centro AT2 record",
        project_data::EL_CENTRO_HOW,
    )?;
    let text = std::fs::read_to_string(&p).unwrap();
    Some(
        GroundMotion::from_at2("El Centro", &text)
            .unwrap()
            .resampled(1e-3),
    )
}

struct Run {
    x1: Vec<f64>,
    v: Vec<f64>,
    f: Vec<f64>,
    f_d: Vec<f64>,
    a4: Vec<f64>,
}

fn closed_loop(force_law: i32, voltage_law: i32, ag: &[f64]) -> Run {
    let mut plant = Fmu::load("plant", &packed_fmu("IsolatedStructure")).unwrap();
    let mut ctrl = Fmu::load("controller", &packed_fmu("MRDamperController")).unwrap();
    plant
        .set_parameter("damperModel", Value::Integer(1))
        .unwrap();
    ctrl.set_parameter("forceLaw", Value::Integer(force_law))
        .unwrap();
    ctrl.set_parameter("voltageLaw", Value::Integer(voltage_law))
        .unwrap();
    let (to_ctrl, to_plant) = standard_connections(4, None);
    let mut lp = ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant).unwrap();
    let rec = lp
        .run(ag, 1e-3, &["x[1]", "f", "a[4]"], &["v", "f_d"], 1)
        .and_then(|o| o.complete())
        .unwrap();
    Run {
        x1: rec.column("plant.x[1]").unwrap(),
        v: rec.column("ctrl.v").unwrap(),
        f: rec.column("plant.f").unwrap(),
        f_d: rec.column("ctrl.f_d").unwrap(),
        a4: rec.column("plant.a[4]").unwrap(),
    }
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

fn check_all(ag: &[f64], label: &str) {
    let passive = closed_loop(0, 0, ag);
    for force_law in 0..3 {
        for voltage_law in 0..4 {
            let r = closed_loop(force_law, voltage_law, ag);
            let all =
                r.x1.iter()
                    .chain(&r.v)
                    .chain(&r.f)
                    .chain(&r.f_d)
                    .chain(&r.a4);
            assert!(
                all.into_iter().all(|v| v.is_finite()),
                "{label} forceLaw {force_law} voltageLaw {voltage_law}: NaN or inf"
            );
            assert!(
                r.v.iter().all(|&v| (0.0..=1.25).contains(&v)),
                "{label}: v outside [0, vMax]"
            );
            // Bounded: never more than 3 times the passive-off response.
            assert!(
                peak(&r.x1) < 3.0 * peak(&passive.x1),
                "{label} {force_law}/{voltage_law}: x1 peak {} vs passive {}",
                peak(&r.x1),
                peak(&passive.x1)
            );
            assert!(
                peak(&r.a4) < 3.0 * peak(&passive.a4),
                "{label} {force_law}/{voltage_law}: a4 peak {}",
                peak(&r.a4)
            );
            if force_law == 0 {
                assert!(
                    r.f_d.iter().all(|&f| f == 0.0),
                    "forceLaw none gives f_d = 0"
                );
            }
            if voltage_law == 0 {
                assert!(
                    r.v.iter().all(|&v| v == 0.0),
                    "constant law with vConst = 0 gives v = 0"
                );
            }
            if voltage_law == 3 {
                assert!(
                    r.v.iter().all(|&v| v == 0.0 || v == 1.25),
                    "clipped on-off gives 0 or vMax"
                );
            }
            println!(
                "{label} forceLaw {force_law} voltageLaw {voltage_law}: peak x1 {:.3e} m, peak a4 {:.3} m/s2, rms f {:.3} N, rms f_d {:.3} N",
                peak(&r.x1),
                peak(&r.a4),
                (r.f.iter().map(|f| f * f).sum::<f64>() / r.f.len() as f64).sqrt(),
                (r.f_d.iter().map(|f| f * f).sum::<f64>() / r.f_d.len() as f64).sqrt()
            );
        }
    }
}

#[test]
fn every_law_combination_is_finite_and_bounded_on_the_random_excitation() {
    let ag = BandLimitedRandom {
        duration: 60.0,
        ..Default::default()
    }
    .samples();
    check_all(&ag, "random");
}

#[test]
fn every_law_combination_is_finite_and_bounded_on_el_centro() {
    let Some(ag) = el_centro() else {
        return;
    };
    check_all(&ag, "El Centro");
}
