//! Messages to the host's logger callback, honouring fmi2SetDebugLogging and
//! the log categories the modelDescription declares.

use std::ffi::CString;

use std::borrow::Cow;

use crate::abi::{Fmi2CallbackFunctions, Status};
use crate::number::Num;

/// The categories every FMU of this project declares, in this order, in
/// `<LogCategories>`; a model may declare more after them.
pub const CATEGORY_ERROR: &str = "logStatusError";
pub const CATEGORY_WARNING: &str = "logStatusWarning";
pub const CATEGORY_EVENTS: &str = "logEvents";
pub const CATEGORY_CALLS: &str = "logCalls";

pub struct Logger {
    callbacks: Fmi2CallbackFunctions,
    instance_name: CString,
    categories: &'static [&'static str],
    enabled: Vec<bool>,
    debug_logging: bool,
}

impl Logger {
    pub fn new(
        callbacks: Fmi2CallbackFunctions,
        instance_name: &str,
        categories: &'static [&'static str],
        logging_on: bool,
    ) -> Logger {
        Logger {
            callbacks,
            instance_name: to_c_string(instance_name),
            categories,
            enabled: vec![true; categories.len()],
            debug_logging: logging_on,
        }
    }

    /// A logger with no host callback (for models driven from Rust: tests,
    /// benchmarks): messages go nowhere.
    pub fn detached(instance_name: &str, categories: &'static [&'static str]) -> Logger {
        let callbacks = Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        Logger::new(callbacks, instance_name, categories, false)
    }

    /// fmi2SetDebugLogging: with no categories, every category follows
    /// `on`; otherwise only the named ones do. Unknown names are refused.
    pub fn configure(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.debug_logging = on;
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut indices = Vec::with_capacity(names.len());
        for n in names {
            match self.categories.iter().position(|c| c == n) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "unknown log category '{}'; this FMU declares: {}",
                        n,
                        self.categories.join(", ")
                    ))
                }
            }
        }
        if on {
            self.debug_logging = true;
        }
        for i in indices {
            self.enabled[i] = on;
        }
        Ok(())
    }

    fn category_enabled(&self, category: &str) -> bool {
        self.categories
            .iter()
            .position(|c| *c == category)
            .map(|i| self.enabled[i])
            .unwrap_or(false)
    }

    /// Discards, errors and fatal errors always reach the host: they explain
    /// a status the host has to act on. Everything else is debug logging.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let always = status >= Status::Discard;
        if !(always || (self.debug_logging && self.category_enabled(category))) {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let category = to_c_string(category);
        let message = &*compact_numbers(message);
        let message_c = to_c_string(message);
        // The format is the message with every '%' doubled: it holds no
        // conversion, so a printf-style host prints it exactly and never
        // reads an argument (no format injection), while a host that prints
        // the format as it is (fmpy and other ctypes-based loggers, which
        // cannot read C varargs) still shows the message. The message also
        // follows as the one variadic argument, as with a "%s" format.
        let format = to_c_string(&message.replace('%', "%%"));
        // SAFETY: the host gave us this callback for this purpose; every
        // pointer passed is a valid NUL-terminated string that outlives the
        // call, and the format contains no conversion that reads arguments.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status.as_c(),
                category.as_ptr(),
                format.as_ptr(),
                message_c.as_ptr(),
            );
        }
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, CATEGORY_ERROR, message);
    }
    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, CATEGORY_WARNING, message);
    }
    pub fn event(&self, message: &str) {
        self.log(Status::Ok, CATEGORY_EVENTS, message);
    }
}

/// More digits in a row than any number this project prints through
/// [`Num`] (17 significant digits after at most three leading zeros).
const LONGEST_NUMBER: usize = 20;

/// Every number in `message` written with more than [`LONGEST_NUMBER`]
/// digits (a float printed with plain `{}` somewhere: 1e300 as 301 digits)
/// rewritten through [`Num`]: the same value, short. Messages should use
/// `Num` themselves; this keeps the host's log readable when one does not.
pub fn compact_numbers(message: &str) -> Cow<'_, str> {
    let bytes = message.as_bytes();
    let is_num = |b: u8| b.is_ascii_digit() || b == b'.';
    let mut out = String::new();
    let (mut copied, mut i) = (0, 0);
    while i < bytes.len() {
        if !bytes[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        let start = i;
        while i < bytes.len() && is_num(bytes[i]) {
            i += 1;
        }
        let token = message[start..i].trim_end_matches('.');
        let digits = token.bytes().filter(u8::is_ascii_digit).count();
        if let (true, Ok(x)) = (digits > LONGEST_NUMBER, token.parse::<f64>()) {
            out.push_str(&message[copied..start]);
            out.push_str(&Num(x).to_string());
            copied = start + token.len();
        }
    }
    if copied == 0 {
        return Cow::Borrowed(message);
    }
    out.push_str(&message[copied..]);
    Cow::Owned(out)
}

/// A C string from any Rust string: interior NULs (which C cannot carry)
/// become '?' instead of truncating or failing.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "?")).expect("NULs were replaced")
}

#[cfg(test)]
mod tests {
    use super::compact_numbers;

    #[test]
    fn long_numbers_are_shortened_and_others_left_alone() {
        let huge = format!("h = {} s, n = {}", 1e300, -1e25);
        assert_eq!(compact_numbers(&huge), "h = 1e300 s, n = -1e25");
        let tiny = format!("x = {}.", 5e-324);
        assert_eq!(compact_numbers(&tiny), "x = 5e-324.");
        let plain = "t = 0.017792079087165805 s, vr 12, GUID {3f18dc0a-3c67}, u64 18446744073709551615";
        assert_eq!(compact_numbers(plain), plain);
    }
}
