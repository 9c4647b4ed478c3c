//! The models behind the FMUs. Each module joins a model of the `semiactive` crate to the
//! `fmi2-export` layer through one variable table: [`plant`] is `IsolatedStructure`,
//! [`controller`] is `MRDamperController`,
//! [`damper`] is `MRDamper` (the damper alone).
//!
//! The C entry points are not here: each FMU's thin cdylib crate (`plant-fmu/`, `controller-fmu/`)
//! exports them with `export_fmi2_cs!`, so that tools linking several models (the packer) do not
//! get the same `fmi2*` symbol twice.

pub mod controller;
pub mod damper;
pub mod plant;
