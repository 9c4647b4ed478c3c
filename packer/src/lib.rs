//! Packaging: one [`FmuSpec`] per .fmu this project ships. The model description comes from the
//! FMU crate's variable table (the same code the binary runs at fmi2Instantiate), so the archive's
//! modelDescription.xml, the committed copy in `modelDescription/` and the binary always agree.

use fmi2_export::{model_description_xml, ModelInfo};
use semiactive::structure::StructureFile;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The repository root (this crate lives one level below it).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("packer/ has a parent")
        .to_path_buf()
}

/// One FMU to pack.
pub struct FmuSpec {
    /// File name without `.fmu`, also the name of the committed modelDescription copy.
    pub file_stem: String,
    pub info: ModelInfo,
    pub documentation: String,
    /// Cargo library name of the cdylib (lib<name>.so).
    pub lib_name: &'static str,
    /// (path inside resources/, content)
    pub resources: Vec<(String, String)>,
}

/// The plant FMU for a structure file.
pub fn plant_spec(file_stem: &str, structure_toml: &str) -> Result<FmuSpec, String> {
    let structure = StructureFile::parse(structure_toml)?;
    let (info, _) = fmu_models::plant::IsolatedStructureFmu::new(&structure);
    Ok(FmuSpec {
        file_stem: file_stem.to_string(),
        documentation: fmu_models::plant::docs::index_html(&info),
        info,
        lib_name: "isolated_structure",
        resources: vec![(
            fmu_models::plant::STRUCTURE_RESOURCE.to_string(),
            structure_toml.to_string(),
        )],
    })
}

/// The controller FMU for a structure file (its design model defaults).
pub fn controller_spec(file_stem: &str, structure_toml: &str) -> Result<FmuSpec, String> {
    let structure = StructureFile::parse(structure_toml)?;
    let (info, _) = fmu_models::controller::MrDamperControllerFmu::new(&structure);
    Ok(FmuSpec {
        file_stem: file_stem.to_string(),
        documentation: fmu_models::controller::docs::index_html(&info),
        info,
        lib_name: "mr_damper_controller",
        resources: vec![(
            fmu_models::controller::STRUCTURE_RESOURCE.to_string(),
            structure_toml.to_string(),
        )],
    })
}

/// The damper-alone FMU (no structure: nothing in resources/).
pub fn damper_spec(file_stem: &str) -> FmuSpec {
    let (info, _) = fmu_models::damper::MrDamperFmu::new();
    FmuSpec {
        file_stem: file_stem.to_string(),
        documentation: fmu_models::damper::docs::index_html(&info),
        info,
        lib_name: "mr_damper",
        resources: vec![],
    }
}

/// Every FMU the project ships.
pub fn shipped_fmus() -> Vec<FmuSpec> {
    let root = repo_root();
    let read = |p: &str| {
        std::fs::read_to_string(root.join(p)).unwrap_or_else(|e| panic!("cannot read {p}: {e}"))
    };
    let (four, ten) = (
        read("structures/four_story_lab.toml"),
        read("structures/ten_story_lab.toml"),
    );
    vec![
        plant_spec("IsolatedStructure", &four).expect("valid structure"),
        plant_spec("IsolatedStructure10", &ten).expect("valid structure"),
        controller_spec("MRDamperController", &four).expect("valid structure"),
        controller_spec("MRDamperController10", &ten).expect("valid structure"),
        damper_spec("MRDamper"),
    ]
}

impl FmuSpec {
    pub fn model_description(&self) -> String {
        model_description_xml(&self.info)
    }

    /// Where the committed copy of the model description lives.
    pub fn committed_description_path(&self) -> PathBuf {
        repo_root()
            .join("modelDescription")
            .join(format!("{}.xml", self.file_stem))
    }

    /// Write `<out>/<file_stem>.fmu` with the shared library at `so_path`.
    pub fn pack(&self, so_path: &Path, out_dir: &Path) -> Result<PathBuf, String> {
        let binary = std::fs::read(so_path).map_err(|e| {
            format!(
                "cannot read {}: {e} (was the cdylib built?)",
                so_path.display()
            )
        })?;
        std::fs::create_dir_all(out_dir)
            .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
        let path = out_dir.join(format!("{}.fmu", self.file_stem));
        let file = std::fs::File::create(&path)
            .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(0o644);
        let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
            (
                "modelDescription.xml".into(),
                self.model_description().into_bytes(),
                0o644,
            ),
            (
                format!("binaries/linux64/{}.so", self.info.model_identifier),
                binary,
                0o755,
            ),
            (
                "documentation/index.html".into(),
                self.documentation.clone().into_bytes(),
                0o644,
            ),
        ];
        for (name, content) in &self.resources {
            entries.push((
                format!("resources/{name}"),
                content.clone().into_bytes(),
                0o644,
            ));
        }
        for (name, bytes, mode) in entries {
            zip.start_file(name.as_str(), opts.unix_permissions(mode))
                .map_err(|e| format!("{}: {e}", path.display()))?;
            zip.write_all(&bytes)
                .map_err(|e| format!("{}: {e}", path.display()))?;
        }
        zip.finish()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    }
}

/// Build the FMU cdylibs with cargo in `profile` and return the directory holding them.
pub fn build_libraries(profile: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let root = repo_root();
    let status = std::process::Command::new(cargo)
        .current_dir(&root)
        .args([
            "build",
            // errors and warnings still show; the "Compiling"/"Finished" lines do not
            "--quiet",
            "--profile",
            profile,
            "--lib",
            "-p",
            "plant-fmu",
            "-p",
            "controller-fmu",
            "-p",
            "damper-fmu",
        ])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build of the FMU libraries failed ({status})"
        ));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    Ok(target.join(if profile == "dev" { "debug" } else { profile }))
}
