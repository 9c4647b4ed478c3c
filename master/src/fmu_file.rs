//! Facts about an `.fmu` file read from the archive itself, without loading the FMU: its entries,
//! the variables its modelDescription.xml declares (names, causality, type, range, start value),
//! N (the stories), and whether a controller is the delayed variant. Every check of a command's
//! arguments against the FMUs goes through here, before any FMU is loaded.

use std::io::Read;
use std::path::{Path, PathBuf};

/// The bytes of the archive entry `entry` of the zip file `zip_path`.
pub fn read_zip_entry(zip_path: &Path, entry: &str) -> Result<Vec<u8>, String> {
    let f = std::fs::File::open(zip_path)
        .map_err(|e| format!("cannot open {}: {e}", zip_path.display()))?;
    let mut z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{} is not a zip archive: {e}", zip_path.display()))?;
    let mut file = z
        .by_name(entry)
        .map_err(|e| format!("{}: no entry {entry}: {e}", zip_path.display()))?;
    let mut buf = Vec::new();
    file.read_to_end(&mut buf)
        .map_err(|e| format!("{}: reading {entry}: {e}", zip_path.display()))?;
    Ok(buf)
}

/// The archive entry `entry` of `zip_path` as UTF-8 text.
pub fn zip_entry_text(zip_path: &Path, entry: &str) -> Result<String, String> {
    String::from_utf8(read_zip_entry(zip_path, entry)?)
        .map_err(|e| format!("{}: {entry} is not UTF-8: {e}", zip_path.display()))
}

/// The modelDescription.xml of the `which` FMU (e.g. "plant") at `fmu`: a missing file and an
/// archive [`crate::archive::check_archive`] refuses are named as when the FMU is loaded.
pub fn model_description(which: &str, fmu: &Path) -> Result<String, String> {
    if !fmu.exists() {
        return Err(format!(
            "{which}: FMU file {} does not exist",
            fmu.display()
        ));
    }
    crate::archive::check_archive(fmu).map_err(|e| format!("{which}: {e}"))?;
    zip_entry_text(fmu, "modelDescription.xml")
}

/// A scalar variable as an FMU's modelDescription.xml declares it: what parameter assignments are
/// checked against before anything runs.
#[derive(Clone, Debug, PartialEq)]
pub struct DeclaredVariable {
    pub name: String,
    /// `parameter`, `input`, `output`, ...
    pub causality: String,
    /// The type element: `Real`, `Integer`, `Boolean`, `Enumeration` or `String`.
    pub kind: String,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The start value as written, if any.
    pub start: Option<String>,
}

impl DeclaredVariable {
    /// A parameter or an input: what a user may set.
    pub fn settable(&self) -> bool {
        matches!(self.causality.as_str(), "parameter" | "input")
    }
}

/// The scalar variables of the FMU at `fmu`, read from its modelDescription.xml (the archive is
/// neither extracted nor loaded).
pub fn declared_variables(fmu: &Path) -> Result<Vec<DeclaredVariable>, String> {
    declared("FMU", fmu)
}

fn declared(which: &str, fmu: &Path) -> Result<Vec<DeclaredVariable>, String> {
    let text = model_description(which, fmu)?;
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| format!("{}: modelDescription.xml: {e}", fmu.display()))?;
    Ok(doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .filter_map(|v| {
            // The type element (Real, Integer, Boolean, Enumeration, String) holds the range and
            // the start.
            let t = v.children().find(|c| c.is_element())?;
            let num = |a: &str| t.attribute(a).and_then(|x| x.parse().ok());
            Some(DeclaredVariable {
                name: v.attribute("name")?.to_string(),
                causality: v.attribute("causality").unwrap_or("local").to_string(),
                kind: t.tag_name().name().to_string(),
                min: num("min"),
                max: num("max"),
                start: t.attribute("start").map(String::from),
            })
        })
        .collect())
}

/// The start value of the parameter `name` in the model description of the FMU at `fmu`.
pub fn parameter_start<T: std::str::FromStr>(fmu: &Path, name: &str) -> Result<T, String> {
    declared("FMU", fmu)?
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| v.start.as_deref())
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| {
            format!(
                "{}: modelDescription.xml: no parameter {name} with a start value",
                fmu.display()
            )
        })
}

/// N of the `which` FMU (plant or controller) at `fmu`: how many of the variables x\[1\], x\[2\], ...
/// it declares.
pub fn stories(which: &str, fmu: &Path) -> Result<usize, String> {
    let vars = declared(which, fmu)?;
    Ok((1..)
        .take_while(|i| {
            let x = format!("x[{i}]");
            vars.iter().any(|v| v.name == x)
        })
        .count())
}

/// The names of the parameters (causality parameter) of the `which` FMU at `fmu`.
pub fn parameter_names(which: &str, fmu: &Path) -> Result<Vec<String>, String> {
    Ok(declared(which, fmu)?
        .into_iter()
        .filter(|v| v.causality == "parameter")
        .map(|v| v.name)
        .collect())
}

/// The entry that marks the controller with a one-sample computation delay
/// (`fmu_models::controller::DELAY_RESOURCE`; the master reads FMUs as files and links no model).
pub const DELAY_RESOURCE_ENTRY: &str = "resources/computation_delay.txt";

/// Whether the controller FMU `fmu` is the delayed variant (no direct feedthrough, issue 14).
pub fn is_delayed_controller(fmu: &Path) -> Result<bool, String> {
    let f = std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
    let z = zip::ZipArchive::new(f)
        .map_err(|e| format!("{} is not a zip archive: {e}", fmu.display()))?;
    Ok(z.index_for_name(DELAY_RESOURCE_ENTRY).is_some())
}

/// Which variant of a controller FMU runs: the words of `ssp write --controller-variant` and of
/// the three runs of `study --controller-delay`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerVariant {
    /// The FMU as given: direct feedthrough, outputs at t_k from the inputs at t_k (SPEC 4 order,
    /// which Jacobi engines cannot follow)
    Feedthrough,
    /// Its `<stem>Delayed.fmu`: a one-sample computation delay, no feedthrough (the same
    /// results in every engine)
    #[default]
    Delayed,
    /// The delayed variant with delayCompensation = true (its one-step state prediction)
    Compensated,
}

impl ControllerVariant {
    /// The FMU of this variant of `controller` ([`delayed_controller`] for the delayed two).
    pub fn fmu(self, controller: &Path) -> Result<PathBuf, String> {
        match self {
            ControllerVariant::Feedthrough => Ok(controller.to_path_buf()),
            _ => delayed_controller(controller),
        }
    }

    /// The controller parameters this variant binds.
    pub fn parameters(self) -> Vec<(String, crate::cosim::Value)> {
        match self {
            ControllerVariant::Compensated => {
                vec![(
                    "delayCompensation".into(),
                    crate::cosim::Value::Boolean(true),
                )]
            }
            _ => vec![],
        }
    }
}

/// The delayed variant of the controller FMU `controller`: itself if it is one, else
/// `<stem>Delayed.fmu` beside it (the packer writes both, e.g. MRDamperControllerDelayed.fmu).
pub fn delayed_controller(controller: &Path) -> Result<PathBuf, String> {
    if is_delayed_controller(controller)? {
        return Ok(controller.to_path_buf());
    }
    let stem = controller
        .file_stem()
        .and_then(|s| s.to_str())
        .ok_or_else(|| format!("{}: no file name", controller.display()))?;
    let sibling = controller.with_file_name(format!("{stem}Delayed.fmu"));
    match is_delayed_controller(&sibling) {
        Ok(true) => Ok(sibling),
        Ok(false) => Err(format!(
            "{} has no {DELAY_RESOURCE_ENTRY}: not the delayed variant of {}",
            sibling.display(),
            controller.display()
        )),
        Err(e) => Err(format!(
            "{e} (the delayed variant of {}: the packer writes MRDamperControllerDelayed.fmu and MRDamperController10Delayed.fmu; for another controller give --controller-variant feedthrough)",
            controller.display()
        )),
    }
}
