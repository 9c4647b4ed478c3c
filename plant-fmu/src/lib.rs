//! The shared library of the FMU `IsolatedStructure`: the 34 FMI 2.0 Co-Simulation entry
//! points for [`fmu_models::plant::IsolatedStructureFmu`], and nothing else.

pub use fmu_models::plant::*;

fmi2_export::export_fmi2_cs!(fmu_models::plant::IsolatedStructureFmu);
