//! Issue 24 point 1 through the C interface: fmi2Instantiate describes the controller from its
//! resources/structure.toml by the code the packer runs. The six-story building with a 20 kN
//! Bouc-Wen damper (whose LuGre equivalent made it panic) instantiates, initializes and steps; a
//! structure file it cannot describe gives a null instance and an error naming the entry, never a
//! panic.

use fmi2_export::testing::{last_error, resources_dir, TestInstance};
use fmi2_export::types::*;
use mr_damper_controller::*;

type Ctrl = TestInstance<MrDamperControllerFmu>;

fn resources(name: &str, toml: &str) -> std::path::PathBuf {
    resources_dir(
        &format!("ctrl-structure-{name}"),
        &[(STRUCTURE_RESOURCE, toml)],
    )
}

fn repo_structure(name: &str) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::fs::read_to_string(root.join(format!("structures/{name}.toml"))).unwrap()
}

#[test]
fn the_six_story_building_with_a_bouc_wen_damper_instantiates_and_runs() {
    let dir = resources("six", &repo_structure("six_story_isolated"));
    let c = Ctrl::try_instantiate("six", Some(&dir), &Ctrl::guid(Some(&dir)))
        .unwrap_or_else(|| panic!("refused: {:?}", last_error("six")));
    assert_eq!(c.set("xd[1]", 0.1), fmi2OK);
    c.init();
    for k in 0..10 {
        assert_eq!(c.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let (f_d, v) = (c.get("f_d"), c.get("v"));
    assert!(f_d.is_finite() && f_d.abs() > 0.0, "{f_d}");
    assert!((0.0..=2.25).contains(&v), "{v}");
    // the identifier's model is the constrained fit's: valid
    for name in [
        "sigma0a_init",
        "sigma0b_init",
        "sigma2a_init",
        "sigma2b_init",
        "Fc_init",
        "sigma1",
    ] {
        assert!(c.get(name) > 0.0, "{name}");
    }
}

#[test]
fn a_structure_file_it_cannot_describe_is_refused_by_name() {
    let six = repo_structure("six_story_isolated");
    for (name, toml, words) in [
        (
            "zero-mass",
            six.replace("m = [6800.0", "m = [0.0"),
            vec!["m[1]"],
        ),
        (
            "init",
            six.replace("bw_x0 = 0.0", "bw_x0 = 0.0\nFc_init = -5.0"),
            vec!["Fc_init"],
        ),
        (
            "level",
            six.replace("groundRms = 1.5", "groundRms = 80.0"),
            vec!["groundRms"],
        ),
        (
            "stiff",
            six.replace("k = [2.3e6, 1.2e8", "k = [2.3e6, 1e300"),
            vec!["k[2]", "modal frequency"],
        ),
    ] {
        let dir = resources(name, &toml);
        // the GUID cannot be computed for a file that cannot be described: any GUID will do
        let c = Ctrl::try_instantiate(name, Some(&dir), "{00000000-0000-0000-0000-000000000000}");
        assert!(c.is_none(), "{name}: instantiated");
        let e = last_error(name).unwrap_or_default();
        assert!(
            words.iter().any(|w| e.contains(w)),
            "{name}: {words:?} not in {e:?}"
        );
    }
}
