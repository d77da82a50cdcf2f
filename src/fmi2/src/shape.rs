//! Is a deserialised model what this build would have made? The model state
//! read from a blob is compared with a reference the model builds afresh
//! from the parameters the state holds (after validating them as at
//! initialisation): every list must have the reference's length, every
//! variant the reference's, every integer (a dimension, a mode count, an
//! index) the reference's value unless the model names it as free (a step
//! counter), and every real number must be finite wherever the reference's
//! is. Dynamic values themselves (displacements, times) cannot be checked
//! against anything and are not.
//!
//! Both values are compared as serde data (through `serde_json::Value`, in
//! which a non-finite float is `null`), so the check follows the model's
//! fields as they change without code of its own per field.

use serde::Serialize;
use serde_json::Value;

/// `Ok` if `restored` has the shape of `reference`; otherwise what differs,
/// by its path (`tunnel.state.u[3]`). `free` lists integer fields that may
/// differ, by path without indices (`tunnel.state.last_contacts.track`).
pub fn check_like<T: Serialize>(restored: &T, reference: &T, free: &[&str]) -> Result<(), String> {
    let inspect = |x: &T| serde_json::to_value(x).map_err(|e| format!("the state cannot be inspected: {e}"));
    Walk { free, path: String::new() }.compare(&inspect(restored)?, &inspect(reference)?)
}

struct Walk<'a> {
    free: &'a [&'a str],
    path: String,
}

impl Walk<'_> {
    fn at(&self) -> &str {
        if self.path.is_empty() {
            "the state"
        } else {
            &self.path
        }
    }

    fn is_free(&self) -> bool {
        let mut plain = String::with_capacity(self.path.len());
        let mut in_index = false;
        for ch in self.path.chars() {
            match ch {
                '[' => in_index = true,
                ']' => in_index = false,
                _ if !in_index => plain.push(ch),
                _ => {}
            }
        }
        self.free.contains(&plain.as_str())
    }

    /// Run `f` with `step` (a field name or `[i]`) added to the path.
    fn descend(&mut self, step: &str, f: impl FnOnce(&mut Self) -> Result<(), String>) -> Result<(), String> {
        let len = self.path.len();
        if !self.path.is_empty() && !step.starts_with('[') {
            self.path.push('.');
        }
        self.path.push_str(step);
        let r = f(self);
        self.path.truncate(len);
        r
    }

    fn inside(&mut self, step: &str, a: &Value, b: &Value) -> Result<(), String> {
        self.descend(step, |w| w.compare(a, b))
    }

    fn compare(&mut self, a: &Value, b: &Value) -> Result<(), String> {
        match (a, b) {
            // The reference holds nothing here (None, or a number that is
            // not finite there either): any value, as long as it is finite.
            (_, Value::Null) => self.finite(a),
            (Value::Null, Value::Number(_)) => Err(format!("{} is not a finite number", self.at())),
            (Value::Number(x), Value::Number(y)) => {
                if x.is_f64() || y.is_f64() || x == y || self.is_free() {
                    Ok(())
                } else {
                    Err(format!("{} is {x}; a state of these parameters has {y}", self.at()))
                }
            }
            (Value::Array(x), Value::Array(y)) => {
                if x.len() != y.len() {
                    return Err(format!(
                        "{} has {} entries; a state of these parameters has {}",
                        self.at(),
                        x.len(),
                        y.len()
                    ));
                }
                for (i, (a, b)) in x.iter().zip(y).enumerate() {
                    self.inside(&format!("[{i}]"), a, b)?;
                }
                Ok(())
            }
            (Value::Object(x), Value::Object(y)) => {
                if x.len() != y.len() || x.keys().zip(y.keys()).any(|(a, b)| a != b) {
                    return Err(format!("{} is of another kind than in a state of these parameters", self.at()));
                }
                for ((k, a), b) in x.iter().zip(y.values()) {
                    self.inside(k, a, b)?;
                }
                Ok(())
            }
            (Value::String(_), Value::String(_)) | (Value::Bool(_), Value::Bool(_)) => Ok(()),
            _ => Err(format!("{} is of another kind than in a state of these parameters", self.at())),
        }
    }

    /// Every number in `a` is finite (a `null` inside a list or a record is
    /// a NaN or an infinity; a `null` alone is a None).
    fn finite(&mut self, a: &Value) -> Result<(), String> {
        let children: Vec<(String, &Value)> = match a {
            Value::Array(x) => x.iter().enumerate().map(|(i, v)| (format!("[{i}]"), v)).collect(),
            Value::Object(x) => x.iter().map(|(k, v)| (k.clone(), v)).collect(),
            _ => return Ok(()),
        };
        for (step, v) in children {
            self.descend(&step, |w| {
                if v.is_null() {
                    Err(format!("{} is not a finite number", w.at()))
                } else {
                    w.finite(v)
                }
            })?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::check_like;
    use serde::Serialize;

    #[derive(Serialize)]
    struct State {
        n: usize,
        steps: u64,
        u: Vec<f64>,
        history: Option<Vec<f64>>,
        note: String,
    }

    fn reference() -> State {
        State { n: 2, steps: 0, u: vec![0.0, 0.0], history: None, note: "a".into() }
    }

    #[test]
    fn a_state_like_the_reference_passes() {
        let s = State { n: 2, steps: 9, u: vec![1.0, -3.0], history: Some(vec![1.0]), note: "b".into() };
        assert_eq!(check_like(&s, &reference(), &["steps"]), Ok(()));
    }

    #[test]
    fn lengths_integers_and_non_finite_numbers_are_named() {
        let bad = |s: State| check_like(&s, &reference(), &["steps"]).unwrap_err();
        let e = bad(State { u: vec![0.0; 3], ..reference() });
        assert!(e.contains("u has 3 entries") && e.contains("has 2"), "{e}");
        let e = bad(State { n: 7, ..reference() });
        assert!(e.contains("n is 7") && e.contains("has 2"), "{e}");
        let e = bad(State { u: vec![0.0, f64::NAN], ..reference() });
        assert!(e.contains("u[1] is not a finite number"), "{e}");
        let e = bad(State { history: Some(vec![f64::INFINITY]), ..reference() });
        assert!(e.contains("history[0] is not a finite number"), "{e}");
        assert!(check_like(&State { steps: 3, ..reference() }, &reference(), &[]).is_err());
    }
}
