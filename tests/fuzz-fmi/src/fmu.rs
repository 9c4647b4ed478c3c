//! A packed .fmu opened the way an importer would: the archive extracted into a temporary
//! folder, modelDescription.xml read for the GUID, the variables and the log categories, and the
//! shared library of binaries/linux64 loaded with dlopen (`libloading`), every FMI 2.0 entry point
//! resolved by name.

use fmi2_export::types::*;
use libloading::Library;
use std::ffi::CString;
use std::os::raw::c_char;
use std::path::{Path, PathBuf};

/// The variable type as addressed by the fmi2Get/Set families.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Enumeration,
    Boolean,
    String,
}

impl Ty {
    /// The fmi2Get/Set family of this type (enumerations use fmi2GetInteger).
    pub fn family(self) -> Ty {
        match self {
            Ty::Enumeration => Ty::Integer,
            t => t,
        }
    }
}

#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub ty: Ty,
    pub causality: String,
    pub variability: String,
    /// The `initial` attribute, or the FMI 2.0 default for the causality when absent.
    pub initial: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Var {
    /// Whether `value` is a value this variable may hold (finite, in [min, max], integral for
    /// Integer and Enumeration).
    pub fn accepts(&self, value: f64) -> bool {
        value.is_finite()
            && self.min.is_none_or(|m| value >= m)
            && self.max.is_none_or(|m| value <= m)
            && (!matches!(self.ty, Ty::Integer | Ty::Enumeration) || value.fract() == 0.0)
    }
}

/// The FMI 2.0 C entry points of one shared library.
#[allow(clippy::type_complexity)]
pub struct Api {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub free_instance: unsafe extern "C" fn(fmi2Component),
    pub setup_experiment: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    pub enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub get_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Integer,
    ) -> fmi2Status,
    pub get_boolean: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Boolean,
    ) -> fmi2Status,
    pub get_string: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2String,
    ) -> fmi2Status,
    pub set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
    ) -> fmi2Status,
    pub set_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
    ) -> fmi2Status,
    pub set_boolean: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Boolean,
    ) -> fmi2Status,
    pub set_string: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2String,
    ) -> fmi2Status,
    pub get_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub set_fmu_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    pub free_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    pub deserialize_fmu_state: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2Byte,
        usize,
        *mut fmi2FMUstate,
    ) -> fmi2Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub set_real_input_derivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *const fmi2Real,
    ) -> fmi2Status,
    pub get_real_output_derivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub cancel_step: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    pub get_real_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status,
    pub get_integer_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status,
    pub get_boolean_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
    pub get_string_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
    // Unloaded in Fmu's Drop (unless FUZZ_FMI_KEEP_LOADED is set, so that valgrind can still
    // symbolize the library's frames at exit).
    lib: std::mem::ManuallyDrop<Library>,
}

pub struct Fmu {
    /// The .fmu file name without extension.
    pub name: String,
    pub identifier: String,
    pub guid: CString,
    pub vars: Vec<Var>,
    pub categories: Vec<String>,
    /// `file://` URI of the extracted resources folder.
    pub resource_uri: CString,
    pub resource_dir: PathBuf,
    pub api: Api,
    /// Real parameters set to other start values ([`Fmu::set_start`]), by value reference.
    pub setup: Vec<(u32, f64)>,
    dir: PathBuf,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if std::env::var_os("FUZZ_FMI_KEEP_LOADED").is_none() {
            // SAFETY: dropped once, and no function pointer of the API is used afterwards.
            unsafe { std::mem::ManuallyDrop::drop(&mut self.api.lib) };
        }
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Extract `fmu` into `dir`, refusing entry names that would leave it.
fn extract(fmu: &Path, dir: &Path) -> Result<(), String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| format!("{}: {e}", fmu.display()))?;
        let Some(rel) = entry.enclosed_name() else {
            return Err(format!(
                "{}: unsafe entry name {:?}",
                fmu.display(),
                entry.name()
            ));
        };
        let out = dir.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
        }
        let mut w = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        std::io::copy(&mut entry, &mut w).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    Ok(())
}

fn num(node: roxmltree::Node, attr: &str) -> Option<f64> {
    node.attribute(attr).and_then(|s| match s {
        "true" => Some(1.0),
        "false" => Some(0.0),
        s => s.parse().ok(),
    })
}

fn parse_description(xml: &str) -> Result<(String, String, Vec<Var>, Vec<String>), String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let root = doc.root_element();
    let guid = root
        .attribute("guid")
        .ok_or("no guid attribute")?
        .to_string();
    let identifier = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .and_then(|n| n.attribute("modelIdentifier"))
        .ok_or("no CoSimulation modelIdentifier")?
        .to_string();
    let categories = root
        .descendants()
        .filter(|n| n.has_tag_name("Category"))
        .filter_map(|n| n.attribute("name").map(String::from))
        .collect();
    let mut vars = Vec::new();
    for sv in root
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        let elem = sv
            .children()
            .find(|n| n.is_element())
            .ok_or("ScalarVariable without type element")?;
        let ty = match elem.tag_name().name() {
            "Real" => Ty::Real,
            "Integer" => Ty::Integer,
            "Enumeration" => Ty::Enumeration,
            "Boolean" => Ty::Boolean,
            _ => Ty::String,
        };
        let causality = sv.attribute("causality").unwrap_or("local").to_string();
        let variability = sv
            .attribute("variability")
            .unwrap_or("continuous")
            .to_string();
        let initial = sv
            .attribute("initial")
            .map(String::from)
            .unwrap_or_else(|| {
                match causality.as_str() {
                    "parameter" => "exact",
                    "calculatedParameter" | "output" | "local" => "calculated",
                    _ => "",
                }
                .to_string()
            });
        vars.push(Var {
            name: sv.attribute("name").unwrap_or("").to_string(),
            vr: sv
                .attribute("valueReference")
                .and_then(|s| s.parse().ok())
                .ok_or("ScalarVariable without valueReference")?,
            ty,
            causality,
            variability,
            initial,
            start: num(elem, "start"),
            min: num(elem, "min"),
            max: num(elem, "max"),
        });
    }
    Ok((identifier, guid, vars, categories))
}

macro_rules! sym {
    ($lib:expr, $name:literal) => {{
        // SAFETY: the symbol is an FMI 2.0 entry point, with the type of the field it fills.
        let s = unsafe { $lib.get(concat!($name, "\0").as_bytes()) }
            .map_err(|e| format!("{}: {e}", $name))?;
        *s
    }};
}

impl Fmu {
    /// Extract and load `path` (a .fmu file).
    pub fn open(path: &Path) -> Result<Fmu, String> {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or("bad FMU file name")?
            .to_string();
        // One folder per open, not per process: two campaigns of one process (the tests run in
        // parallel) must not rewrite a library the other has loaded (SIGBUS).
        static OPENED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = OPENED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("fuzz-fmi-{}-{n}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        extract(path, &dir)?;
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
            .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?;
        let (identifier, guid, vars, categories) = parse_description(&xml)?;
        let so = dir
            .join("binaries/linux64")
            .join(format!("{identifier}.so"));
        // SAFETY: loading the FMU's own shared library, whose initializers are Rust's.
        let lib = unsafe { Library::new(&so) }.map_err(|e| format!("{}: {e}", so.display()))?;
        let api = Api {
            get_types_platform: sym!(lib, "fmi2GetTypesPlatform"),
            get_version: sym!(lib, "fmi2GetVersion"),
            set_debug_logging: sym!(lib, "fmi2SetDebugLogging"),
            instantiate: sym!(lib, "fmi2Instantiate"),
            free_instance: sym!(lib, "fmi2FreeInstance"),
            setup_experiment: sym!(lib, "fmi2SetupExperiment"),
            enter_initialization_mode: sym!(lib, "fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!(lib, "fmi2ExitInitializationMode"),
            terminate: sym!(lib, "fmi2Terminate"),
            reset: sym!(lib, "fmi2Reset"),
            get_real: sym!(lib, "fmi2GetReal"),
            get_integer: sym!(lib, "fmi2GetInteger"),
            get_boolean: sym!(lib, "fmi2GetBoolean"),
            get_string: sym!(lib, "fmi2GetString"),
            set_real: sym!(lib, "fmi2SetReal"),
            set_integer: sym!(lib, "fmi2SetInteger"),
            set_boolean: sym!(lib, "fmi2SetBoolean"),
            set_string: sym!(lib, "fmi2SetString"),
            get_fmu_state: sym!(lib, "fmi2GetFMUstate"),
            set_fmu_state: sym!(lib, "fmi2SetFMUstate"),
            free_fmu_state: sym!(lib, "fmi2FreeFMUstate"),
            serialized_fmu_state_size: sym!(lib, "fmi2SerializedFMUstateSize"),
            serialize_fmu_state: sym!(lib, "fmi2SerializeFMUstate"),
            deserialize_fmu_state: sym!(lib, "fmi2DeSerializeFMUstate"),
            get_directional_derivative: sym!(lib, "fmi2GetDirectionalDerivative"),
            set_real_input_derivatives: sym!(lib, "fmi2SetRealInputDerivatives"),
            get_real_output_derivatives: sym!(lib, "fmi2GetRealOutputDerivatives"),
            do_step: sym!(lib, "fmi2DoStep"),
            cancel_step: sym!(lib, "fmi2CancelStep"),
            get_status: sym!(lib, "fmi2GetStatus"),
            get_real_status: sym!(lib, "fmi2GetRealStatus"),
            get_integer_status: sym!(lib, "fmi2GetIntegerStatus"),
            get_boolean_status: sym!(lib, "fmi2GetBooleanStatus"),
            get_string_status: sym!(lib, "fmi2GetStringStatus"),
            lib: std::mem::ManuallyDrop::new(lib),
        };
        let resource_dir = dir.join("resources");
        let resource_uri = CString::new(format!("file://{}", resource_dir.display()))
            .map_err(|e| e.to_string())?;
        Ok(Fmu {
            name,
            identifier,
            guid: CString::new(guid).map_err(|e| e.to_string())?,
            vars,
            categories,
            resource_uri,
            resource_dir,
            api,
            setup: Vec::new(),
            dir,
        })
    }

    /// Give the Real parameter `name` the start value `value` for the campaign: the fuzzer sets it
    /// after each fmi2Instantiate and fmi2Reset, and draws the parameter's values around it. For a
    /// start value that costs less, e.g. a GroundMotion of 2 s, whose 60 s default takes most of
    /// a campaign under valgrind in arithmetic the campaign does not test.
    pub fn set_start(&mut self, name: &str, value: f64) -> Result<(), String> {
        let fmu = &self.name;
        let var = self
            .vars
            .iter_mut()
            .find(|v| v.name == name)
            .ok_or_else(|| format!("{fmu} has no variable {name}"))?;
        if var.ty != Ty::Real || var.causality != "parameter" {
            return Err(format!("{fmu}.{name} is not a Real parameter"));
        }
        if !var.accepts(value) {
            return Err(format!("{fmu}.{name} = {value} is outside its range"));
        }
        var.start = Some(value);
        self.setup.retain(|(vr, _)| *vr != var.vr);
        self.setup.push((var.vr, value));
        Ok(())
    }

    pub fn var(&self, vr: u32) -> Option<&Var> {
        self.vars.iter().find(|v| v.vr == vr)
    }
}
