//! `--parameter-file FILE`: a parameter set file (`.ssv`, as `cosim fit` writes them) applied to the
//! plant and the controller FMU. A name `plant.NAME` or `ctrl.NAME` goes to that FMU; a bare
//! `NAME` to each of the two that has a parameter of that name (`vMax` and `sigma1` to both);
//! a name neither has is an error that names it.

use crate::cosim::Value;
use crate::fmu_file::{declared_variables, parameter_names};
use crate::ssv::{read_ssv_file, CONTROLLER, PLANT};
use std::path::{Path, PathBuf};

/// (name, value) assignments in the order to apply.
pub type Assignments = Vec<(String, Value)>;

/// The parameters of the files in `files`, in order, as (plant list, controller list). Without
/// a controller (`cosim plant`) every name must be the plant's.
pub fn route_parameter_files(
    files: &[PathBuf],
    plant_fmu: &Path,
    controller_fmu: Option<&Path>,
) -> Result<(Assignments, Assignments), String> {
    let (mut plant, mut ctrl) = (vec![], vec![]);
    if files.is_empty() {
        return Ok((plant, ctrl));
    }
    let plant_names = parameter_names("plant", plant_fmu)?;
    let ctrl_names = match controller_fmu {
        Some(fmu) => parameter_names("controller", fmu)?,
        None => vec![],
    };
    let neither = match controller_fmu {
        Some(_) => "neither the plant nor the controller FMU has it",
        None => "the plant FMU has no parameter of that name (and no controller runs)",
    };
    for file in files {
        for (name, value) in read_ssv_file(file)? {
            let in_plant = |n: &str| plant_names.iter().any(|p| p == n);
            let in_ctrl = |n: &str| ctrl_names.iter().any(|p| p == n);
            let unknown = |n: &str, which: &str| {
                format!(
                    "{}: unknown parameter \"{name}\": {which} has no parameter \"{n}\"",
                    file.display()
                )
            };
            if let Some(n) = name.strip_prefix(&format!("{PLANT}.")) {
                if !in_plant(n) {
                    return Err(unknown(n, "the plant FMU"));
                }
                plant.push((n.to_string(), value));
            } else if let Some(n) = name.strip_prefix(&format!("{CONTROLLER}.")) {
                if controller_fmu.is_none() {
                    return Err(format!(
                        "{}: \"{name}\" is a controller parameter, and no controller runs here",
                        file.display()
                    ));
                }
                if !in_ctrl(n) {
                    return Err(unknown(n, "the controller FMU"));
                }
                ctrl.push((n.to_string(), value));
            } else {
                let (p, c) = (in_plant(&name), in_ctrl(&name));
                if !p && !c {
                    return Err(format!(
                        "{}: unknown parameter \"{name}\": {neither}",
                        file.display()
                    ));
                }
                if p {
                    plant.push((name.clone(), value));
                }
                if c {
                    ctrl.push((name.clone(), value));
                }
            }
        }
    }
    Ok((plant, ctrl))
}

/// The name of `names` closest to `name` (edit distance, case ignored), if it is close enough to
/// be a likely typo.
pub fn closest_name<'a>(name: &str, names: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = name.to_lowercase();
    names
        .into_iter()
        .map(|n| (strsim::levenshtein(&lower, &n.to_lowercase()), n))
        .min_by_key(|(d, _)| *d)
        .filter(|(d, n)| *d <= 2.max(n.len() / 3))
        .map(|(_, n)| n)
}

/// Refuse an assignment of `list` (from `option`, e.g. `--controller-parameter`) that the FMU at `fmu` (the
/// `which` FMU, e.g. "controller") cannot take, by its model description: an unknown name (with
/// the closest one offered), a variable that is not a parameter or input, a value of another type
/// than the variable's, or one outside its declared min/max. Messages name the variable's type.
pub fn check_assignments(
    which: &str,
    option: &str,
    fmu: &Path,
    list: &[(String, Value)],
) -> Result<(), String> {
    if list.is_empty() {
        return Ok(());
    }
    let vars = declared_variables(fmu)?;
    for (name, value) in list {
        let shown = format!("{option} {name}={value}");
        let Some(v) = vars.iter().find(|v| v.name == *name) else {
            let settable = vars
                .iter()
                .filter(|v| matches!(v.causality.as_str(), "parameter" | "input"))
                .map(|v| v.name.as_str());
            let hint = closest_name(name, settable)
                .map(|n| format!("; did you mean \"{n}\"?"))
                .unwrap_or_default();
            return Err(format!(
                "{shown}: the {which} FMU {} has no parameter \"{name}\"{hint}",
                fmu.display()
            ));
        };
        if !matches!(v.causality.as_str(), "parameter" | "input") {
            return Err(format!(
                "{shown}: \"{name}\" of the {which} FMU is {} variable ({}), not a parameter",
                with_article(&v.causality),
                v.kind
            ));
        }
        let number = match (v.kind.as_str(), value) {
            ("Real", Value::Real(x)) => *x,
            ("Real", Value::Integer(i)) => *i as f64,
            ("Integer" | "Enumeration", Value::Integer(i)) => *i as f64,
            ("Boolean", Value::Boolean(_)) => continue,
            (kind, _) => {
                let want = match kind {
                    "Real" => "a number",
                    "Integer" | "Enumeration" => "an integer",
                    "Boolean" => "true or false",
                    _ => "a value the master cannot set",
                };
                return Err(format!(
                    "{shown}: \"{name}\" is {} parameter of the {which} FMU; give {want}",
                    with_article(kind)
                ));
            }
        };
        let below = v.min.is_some_and(|m| number < m);
        let above = v.max.is_some_and(|m| number > m);
        if below || above {
            let range = match (v.min, v.max) {
                (Some(a), Some(b)) => format!("in [{a}, {b}]"),
                (Some(a), None) => format!(">= {a}"),
                (None, Some(b)) => format!("<= {b}"),
                (None, None) => unreachable!("a bound was crossed"),
            };
            return Err(format!(
                "{shown}: \"{name}\" is {} parameter of the {which} FMU and must be {range} \
                 (its model description)",
                with_article(&v.kind)
            ));
        }
    }
    Ok(())
}

/// "a Real", "an Integer".
fn with_article(word: &str) -> String {
    let an = word.starts_with(['A', 'E', 'I', 'O', 'U', 'a', 'e', 'i', 'o', 'u']);
    format!("{} {word}", if an { "an" } else { "a" })
}
