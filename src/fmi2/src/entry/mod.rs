//! The guarded entry points. Every exported FMI function lands here: the
//! component pointer is checked against the registry of live instances of
//! this model, the state against the function's mask, raw pointers and
//! counts are turned into slices, and the body runs inside `catch_unwind`,
//! so neither a bad argument nor a panic can crash the host. This file holds that
//! guard and the conversions; the entry points themselves are in `lifecycle`,
//! `values`, `states` and `status`, one file per group of FMI functions.
//!
//! # Safety
//! Every `pub unsafe fn` here takes the raw arguments of one FMI 2.0 function
//! (FMI 2.0 section 2.1) and makes no other demand: the component and FMU-state
//! pointers may be anything (they are looked up in the registry of live ones
//! before use), array pointers may be NULL (refused when their count is not 0),
//! strings must be NUL-terminated or NULL. What the caller must still guarantee
//! is what FMI 2.0 asks of a host: an array pointer that is not NULL points to at
//! least as many elements as its count says, and nothing is freed during the call.

use std::any::{Any, TypeId};
use std::collections::BTreeMap;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Mutex;

use libc::{c_char, c_int, size_t};

use crate::abi::*;
use crate::fmu_state;
use crate::instance::{Instance, OpResult, Snapshot};
use crate::logger::Logger;
use crate::model::{Model, ModelError};
use crate::state::{Function, State};

mod lifecycle;
mod states;
mod status;
mod values;

pub use lifecycle::*;
pub use states::*;
pub use status::*;
pub use values::*;

/// Live instances: address -> model type. A pointer that is not here (null,
/// freed, or another FMU's) is refused without being dereferenced.
static INSTANCES: Mutex<BTreeMap<usize, TypeId>> = Mutex::new(BTreeMap::new());
/// Live FMU states: address -> (model type, owning instance).
static STATES: Mutex<BTreeMap<usize, (TypeId, usize)>> = Mutex::new(BTreeMap::new());

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn is_live<M: Model>(c: Fmi2Component) -> bool {
    !c.is_null() && lock(&INSTANCES).get(&(c as usize)) == Some(&TypeId::of::<M>())
}

fn is_our_state<M: Model>(s: Fmi2FmuState) -> bool {
    !s.is_null() && lock(&STATES).get(&(s as usize)).map(|e| e.0) == Some(TypeId::of::<M>())
}

fn panic_message(payload: &Box<dyn Any + Send>) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Turns the outcome of a body into the status returned to the host,
/// logging the message and moving the instance to Error or Fatal as the
/// standard prescribes. This is the one place where errors become statuses.
fn finish<M: Model>(
    inst: &mut Instance<M>,
    f: Function,
    outcome: std::thread::Result<OpResult>,
) -> c_int {
    match outcome {
        Ok(Ok(status)) => status.as_c(),
        Ok(Err(e)) => {
            let message = format!("{}: {}", f.c_name(), e.message);
            inst.logger.log(e.status, category_for(e.status), &message);
            match e.status {
                Status::Error => inst.state = State::Error,
                Status::Fatal => inst.state = State::Fatal,
                _ => {}
            }
            e.status.as_c()
        }
        Err(payload) => {
            inst.state = State::Fatal;
            inst.logger.log(
                Status::Fatal,
                crate::logger::CATEGORY_ERROR,
                &format!(
                    "{}: internal error: {}; this instance cannot be used any more (free it)",
                    f.c_name(),
                    panic_message(&payload)
                ),
            );
            Status::Fatal.as_c()
        }
    }
}

fn category_for(status: Status) -> &'static str {
    if status >= Status::Error {
        crate::logger::CATEGORY_ERROR
    } else {
        crate::logger::CATEGORY_WARNING
    }
}

/// Run `body` on the instance behind `c` if `c` is a live instance of `M`
/// and the call is legal in its state.
///
/// # Safety
/// `c` may be any pointer; it is only dereferenced when it is registered.
pub unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Instance<M>) -> OpResult,
) -> c_int {
    if !is_live::<M>(c) {
        // No instance, so no logger to explain it to; the status says it.
        return Status::Error.as_c();
    }
    let inst = &mut *(c as *mut Instance<M>);
    if !f.allowed().contains(inst.state) {
        let message = format!(
            "{}: illegal call sequence: called in state {}, allowed only in {}",
            f.c_name(),
            inst.state.name(),
            f.allowed().describe()
        );
        inst.logger.error(&message);
        if inst.state != State::Fatal {
            inst.state = State::Error;
        }
        return Status::Error.as_c();
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| body(&mut *inst)));
    finish(inst, f, outcome)
}

fn refuse(message: impl Into<String>) -> OpResult {
    Err(ModelError::error(message))
}

unsafe fn c_str(p: Fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

/// More values than any FMU of this project has, by far: a count beyond it
/// is a host error, refused before anything is allocated or read.
const MAX_COUNT: size_t = 1 << 24;

fn check_count(n: size_t, what: &str) -> Result<(), ModelError> {
    if n > MAX_COUNT {
        Err(ModelError::error(format!(
            "{what} has a count of {n}, more than the {MAX_COUNT} this FMU accepts"
        )))
    } else {
        Ok(())
    }
}

unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &str) -> Result<&'a [T], ModelError> {
    check_count(n, what)?;
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(ModelError::error(format!(
            "{what} is NULL but its count is {n}"
        )))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &str) -> Result<&'a mut [T], ModelError> {
    check_count(n, what)?;
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(ModelError::error(format!(
            "{what} is NULL but its count is {n}"
        )))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// Local folder of a `file:` resource URI (percent-decoded).
fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))
        .ok_or_else(|| format!("fmuResourceLocation '{uri}' is not a file: URI"))?;
    // file://host/path: only the local host is supported.
    let path = if rest.starts_with('/') {
        rest.to_string()
    } else if let Some(i) = rest.find('/') {
        let host = &rest[..i];
        if !host.is_empty() && host != "localhost" {
            return Err(format!(
                "fmuResourceLocation '{uri}' names a remote host '{host}'"
            ));
        }
        rest[i..].to_string()
    } else {
        return Err(format!("fmuResourceLocation '{uri}' has no path"));
    };
    Ok(PathBuf::from(percent_decode(&path)))
}

fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let Ok(v) = u8::from_str_radix(&s[i + 1..i + 3], 16) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

pub static TYPES_PLATFORM: &CStr = c"default";
pub static VERSION: &CStr = c"2.0";

pub fn types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}
pub fn version() -> *const c_char {
    VERSION.as_ptr()
}
