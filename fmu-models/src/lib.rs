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
pub mod damper_parameters;
pub mod plant;

/// The coupled system of SPEC section 4, drawn for the FMUs' documentation pages (HTML `<pre>`).
pub const CONNECTION_DIAGRAM: &str = r#"<h2>The coupled system (SPEC section 4)</h2>
<pre>
                      ag [m/s2] (ground acceleration)
                        |
                        v
  +-------------------------------+   x[i], xd[i]  ->  x[i], xd[i]   +-------------------------------+
  | IsolatedStructure  (plant)    | -------------------------------> | MRDamperController            |
  |  N-story shear building,      |   f            ->  f_meas        |  force law -> f_d             |
  |  MR damper at floor 1         | -------------------------------> |  voltage law -> v             |
  |                               | <------------------------------- |                               |
  +-------------------------------+   v            <-  v             +-------------------------------+
          ^ f_act  <-  f_d  (ideal active, damperModel = 0)  or  f_sa  (ideal semi-active)
</pre>
<p>At each communication point t_k: read the plant's outputs, set the controller's inputs, read the
controller's v, set the plant's v, then doStep both from t_k to t_k + h (h = 1 ms).</p>
"#;
