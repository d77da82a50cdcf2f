//! The declared range of a Real or Integer variable (`min`, `max`,
//! `nominal` of its modelDescription), the one check every model runs its
//! parameters through, and short number formatting for its messages.
//!
//! FMI 2.0 bounds are inclusive (`min <= value <= max`). A strict bound is
//! declared as the neighbouring double: `min="5e-324"` (the smallest
//! positive double) is exactly `> 0`, `max="0.9999999999999999"` exactly
//! `< 1`. [`Range`]'s `Display` shows such a bound as the strict one.

use std::fmt;

use crate::variables::{IntVar, ModelTable, RealVar, VarSpec, VarType};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Typical magnitude, for hosts that scale; not checked.
    pub nominal: Option<f64>,
}

impl Range {
    /// No declared bounds.
    pub const NONE: Range = Range { min: None, max: None, nominal: None };

    /// Whether `x` lies within the bounds (NaN never does when one is declared).
    pub fn contains(&self, x: f64) -> bool {
        // `all` over the Option, not is_none_or: rust-version 1.80
        self.min.into_iter().all(|lo| x >= lo) && self.max.into_iter().all(|hi| x <= hi)
    }
}

/// A number as messages write it: the project's one number format
/// ([`Num`](crate::number::Num)).
pub fn short(x: f64) -> String {
    crate::number::Num(x).to_string()
}

/// The adjacent double, away from zero's side given by `up`.
fn adjacent(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    let away_from_zero = (x > 0.0) == up;
    f64::from_bits(if away_from_zero { bits + 1 } else { bits - 1 })
}

/// A bound as written for a reader: `(text, strict)`. A bound one double
/// inside a much shorter number is that number, exclusive.
fn bound(b: f64, lower: bool) -> (String, bool) {
    let own = short(b);
    let outside = short(adjacent(b, !lower));
    if outside.len() + 3 < own.len() {
        (outside, true)
    } else {
        (own, false)
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.min.map(|b| bound(b, true)), self.max.map(|b| bound(b, false))) {
            (None, None) => write!(f, "a finite number"),
            (Some((lo, s)), None) => write!(f, "{} {lo}", if s { ">" } else { ">=" }),
            (None, Some((hi, s))) => write!(f, "{} {hi}", if s { "<" } else { "<=" }),
            (Some((lo, s1)), Some((hi, s2))) => {
                write!(f, "in {}{lo}, {hi}{}", if s1 { "(" } else { "[" }, if s2 { ")" } else { "]" })
            }
        }
    }
}

impl VarSpec {
    /// Refuse a value that is not finite or lies outside the declared range;
    /// the reason names the value and the range (the caller names the
    /// variable), e.g. `= -1 m is out of range: it must be > 0`.
    pub fn check_range(&self, x: f64) -> Result<(), String> {
        if x.is_finite() && self.range.contains(x) {
            return Ok(());
        }
        let unit = if self.unit.is_empty() || self.unit == "1" { String::new() } else { format!(" {}", self.unit) };
        let bounded = self.range.min.is_some() || self.range.max.is_some();
        let finite = if bounded && !x.is_finite() { "finite and " } else { "" };
        Err(format!("= {}{unit} is out of range: it must be {finite}{}", short(x), self.range))
    }
}

impl ModelTable {
    fn spec_of(&self, ty: VarType, slot: usize) -> &'static VarSpec {
        self.variables
            .iter()
            .find(|v| v.ty == ty && v.slot == slot)
            .expect("a generated handle names a variable of its table")
    }

    /// The variable a generated Real handle stands for (its name, unit, range).
    pub fn real_spec(&self, v: RealVar) -> &'static VarSpec {
        self.spec_of(VarType::Real, v.0)
    }

    /// The variable a generated Integer handle stands for.
    pub fn integer_spec(&self, v: IntVar) -> &'static VarSpec {
        self.spec_of(VarType::Integer, v.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(min: Option<f64>, max: Option<f64>) -> Range {
        Range { min, max, nominal: None }
    }

    #[test]
    fn neighbouring_doubles_read_as_strict_bounds() {
        assert_eq!(r(Some(f64::from_bits(1)), None).to_string(), "> 0");
        assert_eq!(r(Some(0.0), Some(0.9999999999999999)).to_string(), "in [0, 1)");
        assert_eq!(r(Some(1.0000000000000002), None).to_string(), "> 1");
        assert_eq!(r(Some(-88.99999999999999), Some(88.99999999999999)).to_string(), "in (-89, 89)");
        assert_eq!(r(Some(1.0), Some(8192.0)).to_string(), "in [1, 8192]");
        assert_eq!(r(Some(1e-7), None).to_string(), ">= 1e-7");
        assert_eq!(r(None, None).to_string(), "a finite number");
    }

    #[test]
    fn strict_bounds_are_exact() {
        let positive = r(Some(f64::from_bits(1)), None);
        assert!(!positive.contains(0.0) && !positive.contains(-0.0) && positive.contains(f64::from_bits(1)));
        let below_one = r(None, Some(0.9999999999999999));
        assert!(!below_one.contains(1.0) && below_one.contains(0.9999999999999999));
        assert!(!positive.contains(f64::NAN));
    }

    #[test]
    fn refusals_name_the_value_and_the_range() {
        let spec = |unit: &'static str, range: Range| VarSpec {
            name: "x",
            vr: 0,
            ty: VarType::Real,
            slot: 0,
            causality: crate::variables::Causality::Parameter,
            variability: crate::variables::Variability::Fixed,
            initial: None,
            start: crate::variables::Start::None,
            unit,
            range,
        };
        let positive = spec("m", r(Some(f64::from_bits(1)), None));
        assert_eq!(positive.check_range(-1e300).unwrap_err(), "= -1e300 m is out of range: it must be > 0");
        assert_eq!(positive.check_range(f64::INFINITY).unwrap_err(), "= inf m is out of range: it must be finite and > 0");
        assert!(positive.check_range(1e-300).is_ok());
        let free = spec("1", Range::NONE);
        assert_eq!(free.check_range(f64::NAN).unwrap_err(), "= NaN is out of range: it must be a finite number");
        assert!(free.check_range(-1e300).is_ok());
    }

    #[test]
    fn numbers_are_short() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(-2.5e-9), "-2.5e-9");
        assert_eq!(short(210e9), "2.1e11");
        assert_eq!(short(0.02), "0.02");
        assert_eq!(short(1000.0), "1000");
        assert_eq!(short(0.0), "0");
    }
}
