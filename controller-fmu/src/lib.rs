//! Placeholder for the FMU `MRDamperController` (SPEC sections 2-3): the bilinear H-infinity force
//! law, the adaptive inverse voltage law and the baselines. Not packed yet; see the controller
//! issue. It will follow plant-fmu: a variable table in `variables.rs` and a `Model` impl over
//! the algorithms of the `semiactive` crate.
