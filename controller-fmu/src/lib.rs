//! The shared library of the FMU `MRDamperController`: the 34 FMI 2.0 Co-Simulation entry
//! points for [`fmu_models::controller::MrDamperControllerFmu`], and nothing else.

pub use fmu_models::controller::*;

fmi2_export::export_fmi2_cs!(fmu_models::controller::MrDamperControllerFmu);
