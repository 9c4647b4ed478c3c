//! `--time-grid nanoseconds` (issue 14 point 5): the closed loop on OSP libcosim's clock, which
//! counts integer nanoseconds and gives the FMUs t_k = n / 1e9 and steps t_(k+1) - t_k.

use master::cosim::{standard_connections, ClosedLoop, Fmu, Record, Steps, TimeGrid, Value};
use project_data::packed_fmu;
use semiactive::excitation::BandLimitedRandom;

const H: f64 = 1e-3;
const H_NS: u64 = 1_000_000;
const PLANT_REC: [&str; 3] = ["x[1]", "a[1]", "f"];
const CTRL_REC: [&str; 1] = ["v"];

fn ag() -> Vec<f64> {
    BandLimitedRandom {
        duration: 2.0,
        ..Default::default()
    }
    .samples()
}

/// The plant with its damper and the controller (defaults: the law switches the voltage).
fn closed_loop() -> ClosedLoop {
    let mut plant = Fmu::load("plant", &packed_fmu("IsolatedStructure")).unwrap();
    let ctrl = Fmu::load("controller", &packed_fmu("MRDamperController")).unwrap();
    plant
        .set_parameter("damperModel", Value::Integer(1))
        .unwrap();
    let (to_ctrl, to_plant) = standard_connections(4, None);
    ClosedLoop::new(plant, ctrl, &to_ctrl, &to_plant).unwrap()
}

fn run_on(grid: TimeGrid, ag: &[f64]) -> Record {
    let mut lp = closed_loop();
    lp.time_grid = grid;
    lp.run(ag, H, &PLANT_REC, &CTRL_REC, 1)
        .and_then(|o| o.complete())
        .unwrap()
}

/// libcosim's time point k as its time.hpp converts it: k * 1 ms in integer nanoseconds, then a
/// duration<double> cast (the count divided by 1e9).
fn libcosim_time(k: usize) -> f64 {
    (k as u64 * H_NS) as f64 / 1e9
}

/// The value references of the outputs `names` of `fmu`.
fn output_vrs(fmu: &Fmu, names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| {
            fmu.real_vr(n, &[fmi::schema::fmi2::Causality::Output])
                .unwrap()
        })
        .collect()
}

/// The same loop stepped here, from the building blocks, on libcosim's points.
fn stepped_on_libcosims_points(ag: &[f64]) -> Vec<Vec<f64>> {
    let mut lp = closed_loop();
    let p_vrs = output_vrs(&lp.plant, &PLANT_REC);
    let c_vrs = output_vrs(&lp.controller, &CTRL_REC);
    lp.initialize().unwrap();
    let mut rows = vec![];
    for (k, &a) in ag.iter().enumerate() {
        let t = libcosim_time(k);
        lp.exchange(k, t, a).unwrap();
        let mut pv = vec![0.0; p_vrs.len()];
        let mut cv = vec![0.0; c_vrs.len()];
        lp.plant.get_reals(&p_vrs, &mut pv, t).unwrap();
        lp.controller.get_reals(&c_vrs, &mut cv, t).unwrap();
        rows.push([vec![t, a], pv, cv].concat());
        if k + 1 < ag.len() {
            lp.advance(t, libcosim_time(k + 1) - t).unwrap();
        }
    }
    lp.terminate();
    rows
}

#[test]
fn on_the_nanosecond_grid_the_fmus_step_on_libcosims_time_points() {
    let ag = ag();
    let ns = run_on(TimeGrid::Nanoseconds, &ag);
    let time = ns.column("time").unwrap();
    assert_eq!(time.len(), ag.len());
    assert!(time.iter().enumerate().all(|(k, &t)| t == libcosim_time(k)));
    // Those steps are not all h in the last bits (else the grid would change nothing).
    let off = (0..ag.len() - 1)
        .filter(|&k| libcosim_time(k + 1) - libcosim_time(k) != H)
        .count();
    assert!(off > ag.len() / 2, "{off} steps differ from h");
    // What the FMUs computed: the same, bit for bit, as the loop stepped here on those points...
    assert_eq!(ns.rows, stepped_on_libcosims_points(&ag));
    // ...and not what they compute on the exact grid (t_k = k h, every step h).
    let exact = run_on(TimeGrid::Exact, &ag);
    let a1 = |r: &Record| r.column("plant.a[1]").unwrap();
    let moved = a1(&ns)
        .iter()
        .zip(a1(&exact))
        .filter(|(x, y)| *x != y)
        .count();
    assert!(moved > 0, "the grid did not reach the FMUs");
    assert!(on_exact_grid(&exact));
}

#[test]
fn a_step_that_is_not_a_whole_number_of_nanoseconds_is_refused() {
    for h in [1e-3, 2.5e-4, 0.02, 1e-9] {
        assert!(Steps::new(TimeGrid::Nanoseconds, h).is_ok(), "{h}");
    }
    for h in [1.0000000005e-3, 1.0 / 1024.0, 1e-10, 1e-3 / 3.0] {
        let e = Steps::new(TimeGrid::Nanoseconds, h).unwrap_err();
        assert!(e.contains("not a whole number of nanoseconds"), "{h}: {e}");
        assert!(Steps::new(TimeGrid::Exact, h).is_ok());
    }
    // The loop refuses it before the first step.
    let mut lp = closed_loop();
    lp.time_grid = TimeGrid::Nanoseconds;
    let e = lp
        .run(&ag()[..10], 1.0000000005e-3, &PLANT_REC, &CTRL_REC, 1)
        .unwrap_err();
    assert!(e.contains("0.0010000000005 s is not a whole number"), "{e}");
}

#[test]
fn the_study_steps_its_cases_on_the_grid_it_is_given() {
    let ag = ag()[..500].to_vec();
    let cfg = master::study::StudyConfig {
        plant_fmu: packed_fmu("IsolatedStructure"),
        controller_fmu: packed_fmu("MRDamperController"),
        stories: 4,
        ag: ag.clone(),
        h: H,
        plant_parameters: vec![],
        controller_parameters: vec![],
        v_max: 2.25,
        time_grid: TimeGrid::Nanoseconds,
    };
    let case = master::cases::Case::D;
    let (ns, _) = master::study::run_case(&cfg, case).unwrap();
    let time = ns.column("time").unwrap();
    assert_eq!(time.len(), ag.len());
    assert!(time.iter().enumerate().all(|(k, &t)| t == libcosim_time(k)));
    let exact_cfg = master::study::StudyConfig {
        time_grid: TimeGrid::Exact,
        ..cfg
    };
    let (exact, _) = master::study::run_case(&exact_cfg, case).unwrap();
    assert!(on_exact_grid(&exact));
    assert_ne!(
        ns.column("plant.a[1]"),
        exact.column("plant.a[1]"),
        "the grid did not reach the FMUs"
    );
}

/// Whether a run's time column is t_k = k h exactly (the default grid).
fn on_exact_grid(record: &master::cosim::Record) -> bool {
    record
        .column("time")
        .unwrap()
        .iter()
        .enumerate()
        .all(|(k, &t)| t == k as f64 * H)
}
