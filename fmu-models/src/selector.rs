//! The FMU side of a selector enum ([`semiactive::choice::Selector`]): its EnumerationType, the
//! variable that selects it and the check of that variable's value, all from the enum's one table
//! (or the part of it an FMU accepts).

use fmi2_export::{EnumerationType, Values, VariableTable, Vr};
use semiactive::choice::{allowed_text, not_allowed, Choice, Selector};

/// The items of `S` an FMU accepts, and the name and description of its EnumerationType.
#[derive(Clone, Debug)]
pub struct Selection<S: Selector> {
    pub items: Vec<Choice<S>>,
    pub type_name: &'static str,
    pub type_description: &'static str,
}

impl<S: Selector> Selection<S> {
    /// Every item of `S`.
    pub fn all(type_name: &'static str, type_description: &'static str) -> Self {
        Selection {
            items: S::ITEMS.to_vec(),
            type_name,
            type_description,
        }
    }

    /// Every item of `S` but `excluded`.
    pub fn without(mut self, excluded: S) -> Self {
        self.items.retain(|c| c.value != excluded);
        self
    }

    pub fn enumeration_type(&self) -> EnumerationType {
        EnumerationType {
            name: self.type_name,
            description: self.type_description,
            items: self
                .items
                .iter()
                .map(|c| (c.name, c.index, c.description))
                .collect(),
        }
    }

    /// The fixed parameter `S::VARIABLE` of this enumeration type, described as
    /// "`what`: 0 none, 1 ..." from the items.
    pub fn parameter(&self, t: &mut VariableTable, what: &str, start: S) -> Vr {
        t.enum_parameter(
            S::VARIABLE,
            &self.enumeration_type(),
            start.index(),
            &format!("{what}: {}", allowed_text(&self.items)),
        )
    }

    /// The item the parameter at `vr` selects, or an error naming the accepted items.
    pub fn read(&self, values: &Values, vr: Vr) -> Result<S, String> {
        let index = values[vr] as i64;
        self.items
            .iter()
            .find(|c| i64::from(c.index) == index)
            .map(|c| c.value)
            .ok_or_else(|| not_allowed(S::VARIABLE, index, &self.items))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semiactive::damper::DamperModel;

    #[test]
    fn a_selection_declares_checks_and_refuses_from_its_items_only() {
        let models = Selection::<DamperModel>::all("T", "d").without(DamperModel::None);
        let ty = models.enumeration_type();
        assert_eq!(ty.items.iter().map(|i| i.1).collect::<Vec<_>>(), [1, 2]);
        let mut t = VariableTable::new();
        let vr = models.parameter(&mut t, "Damper model", DamperModel::LuGre);
        let var = t.get(vr.0).unwrap();
        assert_eq!(var.name, "damperModel");
        assert_eq!(
            var.description,
            "Damper model: 1 modified LuGre, 2 Spencer Bouc-Wen"
        );
        assert_eq!(
            (var.start, var.min, var.max),
            (Some(1.0), Some(1.0), Some(2.0))
        );
        let mut values = t.start_values();
        assert_eq!(models.read(&values, vr), Ok(DamperModel::LuGre));
        values[vr] = 2.0;
        assert_eq!(models.read(&values, vr), Ok(DamperModel::BoucWen));
        // "none" is a DamperModel, but not one this selection accepts.
        values[vr] = 0.0;
        let e = models.read(&values, vr).unwrap_err();
        assert!(
            e.contains("\"damperModel\" = 0")
                && e.contains("1 modified LuGre")
                && !e.contains("none"),
            "{e}"
        );
    }
}
