//! `cosim ground-motion`: a GroundMotion FMU that gives one motion by itself, for a Modelica or
//! Simulink user without this master. It is the shipped GroundMotion.fmu (the same binaries)
//! with the record, if the motion is one, in `resources/ground_motion.csv` and the parameters'
//! start values in `resources/start_values.txt`; its modelDescription.xml and documentation
//! are those the binary builds from that file at fmi2Instantiate (`fmu_models::ground`, so
//! that the GUIDs agree). The parameters are those of [`crate::motion::fmu_motion`]: the FMU
//! gives the samples of `cosim --motion M` with the same options.

use crate::archive::with_entries;
use crate::cosim::Value;
use crate::motion::FmuMotion;
use std::path::Path;

/// `resources/start_values.txt` of `motion`: one `name = value` line per parameter, and
/// `stopTime`, the DefaultExperiment's: the motion's duration as run, so that an importer runs
/// the whole motion by default (the shipped FMU's 10 s otherwise).
pub fn start_values_text(motion: &FmuMotion) -> String {
    let mut s = format!("# {}\n", motion.name);
    s.push_str(&format!("stopTime = {:?}\n", motion.duration));
    for (name, v) in &motion.parameters {
        let value = match v {
            Value::Real(x) => format!("{x:?}"),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
        };
        s.push_str(&format!("{name} = {value}\n"));
    }
    s
}

/// Write `out` from the shipped GroundMotion FMU `shipped`, set up for `motion`.
pub fn write_ground_motion_fmu(
    shipped: &Path,
    motion: &FmuMotion,
    out: &Path,
) -> Result<(), String> {
    let starts = start_values_text(motion);
    let (xml, docs) = fmu_models::ground::described_with(&starts)?;
    let fmu = std::fs::read(shipped).map_err(|e| {
        format!(
            "cannot read {}: {e} (the packer writes it: cargo run --release -p packer)",
            shipped.display()
        )
    })?;
    let resource = |name: &str| format!("resources/{name}");
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        ("documentation/index.html".into(), docs.into_bytes()),
        (
            resource(fmu_models::ground::variables::START_RESOURCE),
            starts.into_bytes(),
        ),
    ];
    if let Some(csv) = &motion.record_csv {
        entries.push((
            resource(fmu_models::ground::RECORD_RESOURCE),
            csv.clone().into_bytes(),
        ));
    }
    let bytes = with_entries(&fmu, &entries).map_err(|e| format!("{}: {e}", shipped.display()))?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(out, bytes).map_err(|e| format!("cannot write {}: {e}", out.display()))
}
