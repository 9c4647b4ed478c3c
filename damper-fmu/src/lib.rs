//! The shared library of the FMU `MRDamper`: the 34 FMI 2.0 Co-Simulation entry points for
//! [`fmu_models::damper::MrDamperFmu`], and nothing else.

pub use fmu_models::damper::*;

fmi2_export::export_fmi2_cs!(fmu_models::damper::MrDamperFmu);
