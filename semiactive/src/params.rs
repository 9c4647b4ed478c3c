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
