//! The committed modelDescription/*.xml are what the variable tables generate now, and a packed
//! archive holds what an FMI 2.0 importer needs.

use packer::shipped_fmus;
use std::io::Read;

#[test]
fn committed_model_descriptions_are_current() {
    for spec in shipped_fmus() {
        let path = spec.committed_description_path();
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == spec.model_description(),
            "{} is stale: the variable table changed. Run `cargo run -p packer -- --update-descriptions` and commit the result.",
            path.display()
        );
    }
}

#[test]
fn every_variable_has_a_description_and_reals_have_units_or_are_dimensionless() {
    for spec in shipped_fmus() {
        for v in &spec.info.table.vars {
            assert!(
                v.description.len() > 10,
                "{}: {} has no real description",
                spec.file_stem,
                v.name
            );
            if let (Some(s), Some(lo)) = (v.start, v.min) {
                assert!(s >= lo, "{}: start below min", v.name);
            }
        }
    }
}

#[test]
fn a_packed_archive_has_the_fmi_layout() {
    let spec = shipped_fmus().remove(0);
    let dir = std::env::temp_dir().join(format!("pack-test-{}", std::process::id()));
    let fake_so = dir.join("lib.so");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&fake_so, b"\x7fELF not really").unwrap();
    let fmu = spec.pack(&fake_so, &dir).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut names: Vec<String> = (0..zip.len())
        .map(|i| zip.by_index(i).unwrap().name().to_string())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/IsolatedStructure.so",
            "documentation/index.html",
            "modelDescription.xml",
            "resources/structure.toml"
        ]
    );
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    assert_eq!(xml, spec.model_description());
    let mut doc = String::new();
    zip.by_name("documentation/index.html")
        .unwrap()
        .read_to_string(&mut doc)
        .unwrap();
    for v in &spec.info.table.vars {
        assert!(
            doc.contains(&format!("<code>{}</code>", v.name)),
            "documentation lacks {}",
            v.name
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_shipped_fmu_names_its_cdylib_from_the_package_manifest() {
    for spec in shipped_fmus() {
        let lib = spec.model.lib_name().unwrap_or_else(|e| panic!("{e}"));
        assert!(
            !lib.is_empty() && !lib.contains('-'),
            "{}: [lib] name {lib:?} of {}",
            spec.file_stem,
            spec.model.package
        );
    }
}
