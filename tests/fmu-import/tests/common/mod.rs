//! Loading a packed FMU with the `fmi` crate, shared by the tests of this crate.

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use project_data::packed_fmu;

/// The packed `<name>.fmu`, loaded by the fmi crate, with its FMI version checked.
pub fn import(name: &str) -> Fmi2Import {
    let import: Fmi2Import =
        fmi::import::from_path(packed_fmu(name)).expect("the fmi crate loads the FMU");
    assert_eq!(import.model_description().fmi_version, "2.0");
    import
}

/// The value reference of variable `name` in `import`'s model description.
pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| {
            panic!(
                "{} has no variable {name}",
                import.model_description().model_name
            )
        })
        .value_reference
}
