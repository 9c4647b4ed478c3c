//! Parameter checks shared by every model: one error type that names the parameter, its value
//! and its allowed range.

use std::fmt;

#[derive(Clone, Debug, PartialEq)]
pub struct InvalidParameter {
    pub name: String,
    pub value: f64,
    /// The allowed range, e.g. "(0, inf)" or "[1, 50]".
    pub allowed: String,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter \"{}\" = {} is outside its allowed range {}",
            self.name, self.value, self.allowed
        )
    }
}

impl std::error::Error for InvalidParameter {}

/// `value` must be finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<(), InvalidParameter> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(InvalidParameter {
            name: name.into(),
            value,
            allowed: "(0, inf)".into(),
        })
    }
}

/// `value` must be finite and >= 0.
pub fn non_negative(name: &str, value: f64) -> Result<(), InvalidParameter> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(InvalidParameter {
            name: name.into(),
            value,
            allowed: "[0, inf)".into(),
        })
    }
}

/// `value` must lie in `[lo, hi]`.
pub fn within(name: &str, value: f64, lo: f64, hi: f64) -> Result<(), InvalidParameter> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(InvalidParameter {
            name: name.into(),
            value,
            allowed: format!("[{lo}, {hi}]"),
        })
    }
}

/// A saved state must hold exactly `expected` values; `name` says whose (e.g. "identifier
/// state length").
pub fn state_length(name: &str, len: usize, expected: usize) -> Result<(), InvalidParameter> {
    if len == expected {
        Ok(())
    } else {
        Err(InvalidParameter {
            name: name.into(),
            value: len as f64,
            allowed: format!("[{expected}, {expected}]"),
        })
    }
}

/// The values a model parameter may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Allowed {
    /// Finite and > 0.
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// Any finite value.
    Finite,
    /// Within `[lo, hi]`.
    Within(f64, f64),
}

impl Allowed {
    /// `Ok` if `value` is allowed, else the error naming `name`, its value and the range.
    pub fn check(self, name: &str, value: f64) -> Result<(), InvalidParameter> {
        match self {
            Allowed::Positive => positive(name, value),
            Allowed::NonNegative => non_negative(name, value),
            Allowed::Finite if value.is_finite() => Ok(()),
            Allowed::Finite => Err(InvalidParameter {
                name: name.into(),
                value,
                allowed: "(-inf, inf)".into(),
            }),
            Allowed::Within(lo, hi) => within(name, value, lo, hi),
        }
    }

    /// The (min, max) an FMU declares: FMI's bounds are inclusive, so "> 0" is declared as
    /// min = 0 and said in words ([`Allowed::note`]).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Allowed::Positive | Allowed::NonNegative => (Some(0.0), None),
            Allowed::Finite => (None, None),
            Allowed::Within(lo, hi) => (Some(lo), Some(hi)),
        }
    }

    /// What the declared bounds cannot say, for a description ("" when they say it all).
    pub fn note(self) -> &'static str {
        match self {
            Allowed::Positive => "; must be > 0",
            _ => "",
        }
    }
}

/// One parameter of a model, declared once: its name (the FMU variable's, the structure file's
/// `[damper]` key, the `.ssv` name), its SI unit as the FMUs declare it, the values it may
/// take, what it is, and the struct field that holds it. A model's table of these
/// (e.g. [`BoucWenParams::FIELDS`](crate::damper::BoucWenParams::FIELDS)) is the one place
/// every other list is built from.
pub struct Field<P> {
    pub name: &'static str,
    /// The unit's name in the FMUs' unit registry; `None`: dimensionless.
    pub unit: Option<&'static str>,
    pub allowed: Allowed,
    /// What the parameter is (without the model's name and without [`Allowed::note`]).
    pub description: &'static str,
    pub get: fn(&P) -> f64,
    pub get_mut: fn(&mut P) -> &mut f64,
}

impl<P> Field<P> {
    /// The unit as reports and `.ssv` comments write it: "1" for a dimensionless parameter.
    pub fn unit_label(&self) -> &'static str {
        self.unit.unwrap_or("1")
    }

    pub fn check(&self, p: &P) -> Result<(), InvalidParameter> {
        self.allowed.check(self.name, (self.get)(p))
    }
}

/// A [`Field`] for the parameter struct's field `$field`, which its `get` and `get_mut` read and
/// write, so that a table of fields is one line a parameter:
/// `param_field!(sigma1, "sigma1", Some("N.s/m"), Allowed::Positive, "damping of z'")`.
macro_rules! param_field {
    ($field:ident, $name:expr, $unit:expr, $allowed:expr, $description:expr $(,)?) => {
        $crate::params::Field {
            name: $name,
            unit: $unit,
            allowed: $allowed,
            description: $description,
            get: |p| p.$field,
            get_mut: |p| &mut p.$field,
        }
    };
}
pub(crate) use param_field;

/// Every field of `fields` checked on `p`, in table order (the first failure).
pub fn check_all<P>(fields: &[Field<P>], p: &P) -> Result<(), InvalidParameter> {
    fields.iter().try_for_each(|f| f.check(p))
}

/// (name, unit label, value) of every field of `p`, in table order.
pub fn named<P>(fields: &[Field<P>], p: &P) -> Vec<(&'static str, &'static str, f64)> {
    fields
        .iter()
        .map(|f| (f.name, f.unit_label(), (f.get)(p)))
        .collect()
}

/// The field of `fields` called `name`.
pub fn field<'a, P>(fields: &'a [Field<P>], name: &str) -> Option<&'a Field<P>> {
    fields.iter().find(|f| f.name == name)
}
