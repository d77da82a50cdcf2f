//! The one way a message of this project prints a floating-point number.
//!
//! Rust's `{}` writes an f64 without an exponent, so a step size of 1e300
//! becomes 301 digits and 5e-324 a string of 324 zeros; `{:e}` alone writes
//! 60 m/s as `6e1`. [`Num`] writes plain notation for magnitudes from 1e-4 to
//! below 1e7 and scientific notation outside, like C's `%g`, but with the
//! shortest digits that read back to the same number (so nothing is rounded
//! away unless a precision is asked for):
//!
//! ```
//! use sft_fmi2::number::Num;
//! assert_eq!(format!("{}", Num(1e300)), "1e300");
//! assert_eq!(format!("{}", Num(5e-324)), "5e-324");
//! assert_eq!(format!("{}", Num(60.0)), "60");
//! assert_eq!(format!("{}", Num(0.001)), "0.001");
//! assert_eq!(format!("{:.3}", Num(2.0f64.sqrt())), "1.414");
//! assert_eq!(format!("{:.3}", Num(-1.5e30)), "-1.500e30");
//! assert_eq!(format!("{}", Num(f64::NEG_INFINITY)), "-inf");
//! ```

use std::fmt;

/// A number in a message; see the module documentation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

/// Plain notation from this magnitude up ...
const PLAIN_FROM: f64 = 1e-4;
/// ... to below this one.
const PLAIN_BELOW: f64 = 1e7;

impl Num {
    fn plain(self) -> bool {
        let a = self.0.abs();
        a == 0.0 || !a.is_finite() || (PLAIN_FROM..PLAIN_BELOW).contains(&a)
    }
}

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // A precision means significant decimals in both notations.
        match (self.plain(), f.precision()) {
            (true, None) => write!(f, "{}", self.0),
            (true, Some(p)) => write!(f, "{:.*}", p, self.0),
            (false, None) => write!(f, "{:e}", self.0),
            (false, Some(p)) => write!(f, "{:.*e}", p, self.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Num;

    #[test]
    fn extreme_values_stay_short() {
        for x in [1e300, -1e300, 5e-324, f64::MAX, f64::MIN_POSITIVE, 1e15, 1e7, 1e-5] {
            let s = Num(x).to_string();
            assert!(s.len() <= 24, "{x:e} printed as {s}");
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s} reads back");
        }
        assert_eq!(Num(1e300).to_string(), "1e300");
        assert_eq!(format!("{:.4}", Num(1e300)), "1.0000e300");
    }

    #[test]
    fn ordinary_values_read_as_usual() {
        assert_eq!(Num(0.0).to_string(), "0");
        assert_eq!(Num(-2.5).to_string(), "-2.5");
        assert_eq!(Num(1500000.0).to_string(), "1500000");
        assert_eq!(Num(1e-3).to_string(), "0.001");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
        assert_eq!(format!("{:.0}", Num(160000.4)), "160000");
    }
}
