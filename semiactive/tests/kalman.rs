//! The Kalman estimator (semiactive::kalman, SPEC section 7) against closed forms, and the
//! structure files it is verified on.

use semiactive::structure::StructureFile;

fn structure(name: &str) -> StructureFile {
    let path = format!("{}/../structures/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    StructureFile::parse(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

#[test]
fn the_dyke_file_rebuilds_the_published_stiffness_and_damping_matrices() {
    // Dyke, Spencer, Sain & Carlson (1996), as SPEC section 8 prints them.
    let k_paper = [[12.0, -6.84, 0.0], [-6.84, 13.7, -6.84], [0.0, -6.84, 6.84]];
    let c_paper = [[175.0, -50.0, 0.0], [-50.0, 100.0, -50.0], [0.0, -50.0, 50.0]];
    let s = structure("dyke_1996");
    assert_eq!(s.name, "dyke_1996");
    assert_eq!(s.m, [98.3; 3]);
    let b = s.building().unwrap();
    let (k, c) = (b.stiffness_matrix(), b.damping_matrix());
    for i in 0..3 {
        for j in 0..3 {
            // The paper prints K to 3 digits (13.7 for k2 + k3 = 13.68): half its last digit.
            assert!((k[(i, j)] - 1e5 * k_paper[i][j]).abs() <= 0.05e5, "K[{i}][{j}]");
            assert!((c[(i, j)] - c_paper[i][j]).abs() < 1e-12, "C[{i}][{j}]");
        }
    }
}
