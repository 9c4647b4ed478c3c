//! The packed IsolatedStructure .fmu, loaded by the `fmi` crate (0.8) as any importer would,
//! stepped, and compared bit for bit with the in-process `semiactive` plant: what the FMU
//! computes is exactly the library's physics, through a real dlopen of the packed binary.

mod common;

use fmi::fmi2::instance::{CoSimulation, Common};
use project_data::repo_root;
use semiactive::damper::{Damper, LuGreParams};
use semiactive::plant::{
    IsolatedPlant, PlantConfig, PlantInputs, PlantOutputs, DEFAULT_ABS_TOL, DEFAULT_REL_TOL,
};
use semiactive::structure::StructureFile;

fn compare(fmu: &str, structure_file: &str, steps: usize) {
    let import = common::import(fmu);
    let vr = |name: &str| common::vr(&import, name);
    let structure =
        StructureFile::parse(&std::fs::read_to_string(repo_root().join(structure_file)).unwrap())
            .unwrap();
    let n = structure.m.len();
    let names: Vec<String> = (1..=n)
        .flat_map(|i| ["x", "xd", "a", "drift"].map(|s| format!("{s}[{i}]")))
        .chain(["f", "z", "base_shear"].map(String::from))
        .collect();
    let out_vrs: Vec<u32> = names.iter().map(|s| vr(s)).collect();
    let (ag_vr, v_vr) = (vr("ag"), vr("v"));

    let mut inst = import
        .instantiate_cs("packed", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();

    // The same plant in process, configured from the structure file and the published defaults.
    let mut plant = IsolatedPlant::new(PlantConfig {
        building: structure.building().unwrap(),
        damper: Damper::LuGre(LuGreParams::TABLE_I_CONVERGED),
        isolation_locked: false,
        v_max: LuGreParams::V_MAX,
        rel_tol: DEFAULT_REL_TOL,
        abs_tol: DEFAULT_ABS_TOL,
    })
    .unwrap();
    let mut out = PlantOutputs::zeros(n);
    let mut scratch = vec![0.0; plant.dim()];
    let mut got = vec![0.0; out_vrs.len()];
    let mut max_x1: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        let u = PlantInputs {
            ag: 1.5 * (2.0 * std::f64::consts::PI * 1.7 * t).sin()
                + 0.5 * (2.0 * std::f64::consts::PI * 11.0 * t).cos(),
            v: [0.0, 1.25, 0.5, 0.9][(k / 250) % 4],
            f_act: 0.0,
        };
        inst.set_real(&[ag_vr, v_vr], &[u.ag, u.v]).unwrap();
        inst.do_step(t, 1e-3, true).unwrap();
        inst.get_real(&out_vrs, &mut got).unwrap();
        plant.step(&u, 1e-3).unwrap();
        plant.outputs(&u, &mut out, &mut scratch);
        let want: Vec<f64> = (0..n)
            .flat_map(|i| [out.x[i], out.xd[i], out.a[i], out.drift[i]])
            .chain([out.f, out.z, out.base_shear])
            .collect();
        for (j, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(
                g.to_bits(),
                w.to_bits(),
                "{fmu} step {k}: {} = {g:e} from the FMU, {w:e} in process",
                names[j]
            );
        }
        max_x1 = max_x1.max(out.x[0].abs());
    }
    assert!(
        max_x1 > 1e-4,
        "the run must move the building ({max_x1:e} m)"
    );
    Common::terminate(&mut inst).unwrap();
}

#[test]
fn packed_four_story_plant_matches_the_library_bit_for_bit() {
    compare("IsolatedStructure", "structures/four_story_lab.toml", 5000);
}

#[test]
fn packed_ten_story_plant_matches_the_library_bit_for_bit() {
    compare("IsolatedStructure10", "structures/ten_story_lab.toml", 3000);
}
