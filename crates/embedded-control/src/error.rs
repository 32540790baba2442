//! The one error of the crate: a parameter outside its valid range, named with its value and
//! the range, without allocation (the desktop crates turn it into `mrdamp_core::Error` with
//! the same text).

use core::fmt;

/// What a parameter must be: the valid range, in words when displayed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expected {
    /// Finite.
    Finite,
    /// Finite and > 0, in the unit given.
    Positive {
        /// The unit (e.g. `V/N`).
        unit: &'static str,
    },
    /// Finite and ≥ 0, in the unit given.
    NonNegative {
        /// The unit.
        unit: &'static str,
    },
    /// Finite and ≥ `lo` (dimensionless).
    AtLeast {
        /// The lower bound.
        lo: f64,
    },
    /// Within `[lo, hi]`, in the unit given (none for a count).
    Within {
        /// The lower bound.
        lo: f64,
        /// The upper bound.
        hi: f64,
        /// The unit, or `None` for a count.
        unit: Option<&'static str>,
    },
    /// The signum method's `K`: `< 0` and `> bound = −1/(N − 1)`.
    NegativeAbove {
        /// The bound `−1/(N − 1)` (`−∞` for `N = 1`).
        bound: f64,
    },
    /// Exactly `count` (a length or a size).
    Count {
        /// The required value.
        count: usize,
        /// What is counted (e.g. `weights (595 for the thesis network)`).
        what: &'static str,
    },
}

impl fmt::Display for Expected {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Finite => f.write_str("must be finite"),
            Self::Positive { unit } => write!(f, "must be finite and > 0 ({unit})"),
            Self::NonNegative { unit } => write!(f, "must be finite and >= 0 ({unit})"),
            Self::AtLeast { lo } => write!(f, "must be finite and >= {lo}"),
            Self::Within { lo, hi, unit: Some(unit) } => write!(f, "must be within [{lo}, {hi}] ({unit})"),
            Self::Within { lo, hi, unit: None } => write!(f, "must be within [{lo}, {hi}]"),
            Self::NegativeAbove { bound } => {
                write!(f, "must be < 0 and > -1/(n-1) = {bound} (so that every threshold 1 + jK is > 0)")
            }
            Self::Count { count, what } => write!(f, "must be {count} ({what})"),
        }
    }
}

/// A parameter outside its valid range: `field = value: expected` when displayed, the same
/// text as `mrdamp_core::Error::InvalidParameter`, into which it converts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterError {
    /// The parameter or field (e.g. `v_max`).
    pub field: &'static str,
    /// The offending value (counts are exact up to 2⁵³).
    pub value: f64,
    /// The valid range.
    pub expected: Expected,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.field, self.value, self.expected)
    }
}

impl core::error::Error for ParameterError {}

impl ParameterError {
    /// An error for `field` holding `value`, which must be `expected`.
    pub const fn new(field: &'static str, value: f64, expected: Expected) -> Self {
        Self { field, value, expected }
    }
    /// `Ok` when `value` is finite.
    ///
    /// # Errors
    /// When it is not.
    pub fn ensure_finite(field: &'static str, value: f64) -> Result<(), Self> {
        if value.is_finite() { Ok(()) } else { Err(Self::new(field, value, Expected::Finite)) }
    }
    /// `Ok` when `value` is finite and > 0; `unit` names its unit in the message.
    ///
    /// # Errors
    /// When it is not.
    pub fn ensure_positive(field: &'static str, value: f64, unit: &'static str) -> Result<(), Self> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(Self::new(field, value, Expected::Positive { unit }))
        }
    }
    /// `Ok` when `value` is finite and ≥ 0.
    ///
    /// # Errors
    /// When it is not.
    pub fn ensure_non_negative(field: &'static str, value: f64, unit: &'static str) -> Result<(), Self> {
        if value.is_finite() && value >= 0.0 {
            Ok(())
        } else {
            Err(Self::new(field, value, Expected::NonNegative { unit }))
        }
    }
    /// `Ok` when `lo ≤ value ≤ hi`.
    ///
    /// # Errors
    /// When it is not.
    pub fn ensure_range(
        field: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
        unit: &'static str,
    ) -> Result<(), Self> {
        if value.is_finite() && value >= lo && value <= hi {
            Ok(())
        } else {
            Err(Self::new(field, value, Expected::Within { lo, hi, unit: Some(unit) }))
        }
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    #[test]
    fn messages_read_like_the_desktop_errors() {
        let e = ParameterError::ensure_positive("dt", -1.0, "s").unwrap_err();
        assert_eq!(std::format!("{e}"), "dt = -1: must be finite and > 0 (s)");
        let e = ParameterError::ensure_range("alpha", 1.5, 0.0, 1.0, "dimensionless").unwrap_err();
        assert_eq!(std::format!("{e}"), "alpha = 1.5: must be within [0, 1] (dimensionless)");
        let e = ParameterError::new("n", 0.0, Expected::Within { lo: 1.0, hi: 1000.0, unit: None });
        assert_eq!(std::format!("{e}"), "n = 0: must be within [1, 1000]");
        assert!(ParameterError::ensure_non_negative("t", f64::NAN, "s").is_err());
        assert!(ParameterError::ensure_finite("x", f64::INFINITY).is_err());
    }
}
