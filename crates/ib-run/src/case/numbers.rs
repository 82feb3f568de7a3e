//! Checked numbers for case files: a bad value is refused while the file is parsed, so the
//! error points at its line and column.

use serde::{Deserialize, Deserializer, de::Error as _};
use std::ops::Deref;

macro_rules! checked {
    ($name:ident, $inner:ty, $ok:expr, $allowed:literal) => {
        #[doc = concat!("A number that must be ", $allowed, ".")]
        #[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
        pub struct $name(pub $inner);

        impl $name {
            /// What values are allowed, for error messages.
            pub const ALLOWED: &'static str = $allowed;

            /// Checks a value.
            pub fn new(v: $inner) -> Result<Self, String> {
                let ok: fn($inner) -> bool = $ok;
                if ok(v) {
                    Ok(Self(v))
                } else {
                    Err(format!("value {v} is not allowed: must be {}", $allowed))
                }
            }

            /// The value.
            pub fn get(self) -> $inner {
                self.0
            }
        }

        impl Deref for $name {
            type Target = $inner;
            fn deref(&self) -> &$inner {
                &self.0
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let v = <$inner>::deserialize(d)?;
                Self::new(v).map_err(D::Error::custom)
            }
        }
    };
}

checked!(
    Positive,
    f64,
    |v| v.is_finite() && v > 0.0,
    "a positive finite number"
);
checked!(
    NonNegative,
    f64,
    |v| v.is_finite() && v >= 0.0,
    "a finite number >= 0"
);
checked!(AtLeast3, usize, |v| v >= 3, "an integer >= 3");
checked!(Finite, f64, |v| v.is_finite(), "a finite number");

impl Default for NonNegative {
    fn default() -> Self {
        Self(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checked_numbers_refuse_bad_values() {
        assert!(Positive::new(0.0).is_err());
        assert!(Positive::new(f64::NAN).is_err());
        assert!(Positive::new(f64::INFINITY).is_err());
        assert_eq!(*Positive::new(2.0).unwrap(), 2.0);
        assert!(NonNegative::new(0.0).is_ok());
        assert!(NonNegative::new(-1e-300).is_err());
        assert!(AtLeast3::new(2).is_err());
    }
}
