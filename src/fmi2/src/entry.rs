//! The guarded entry points. Every exported FMI function lands here: the
//! component pointer is checked against the registry of live instances of
//! this model, the state against the function's mask, raw pointers and
//! counts are turned into slices, and the body runs inside `catch_unwind`,
//! so neither a bad argument nor a panic can crash the host.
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

/// fmi2Instantiate. Returns NULL (after logging why, when a logger was
/// given) for anything but a Co-Simulation instance of exactly this FMU.
///
/// # Safety
/// Pointer arguments may be NULL; non-NULL ones must be what the standard says.
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let callbacks = *functions;
        let name = c_str(instance_name).unwrap_or_default();
        let logger = Logger::new(callbacks, &name, M::table().log_categories, logging_on != 0);
        match check_instantiation::<M>(&name, fmu_type, guid, resource_location, &logger) {
            Err(message) => {
                logger.error(&format!("fmi2Instantiate: {message}"));
                std::ptr::null_mut()
            }
            Ok(resources) => match Instance::<M>::new(logger, resources) {
                Ok(inst) => {
                    let p = Box::into_raw(Box::new(inst));
                    lock(&INSTANCES).insert(p as usize, TypeId::of::<M>());
                    p as Fmi2Component
                }
                Err(e) => {
                    let logger = Logger::new(callbacks, &name, M::table().log_categories, true);
                    logger.error(&format!("fmi2Instantiate: {}", e.message));
                    std::ptr::null_mut()
                }
            },
        }
    }));
    outcome.unwrap_or(std::ptr::null_mut())
}

unsafe fn check_instantiation<M: Model>(
    name: &str,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    logger: &Logger,
) -> Result<Option<PathBuf>, String> {
    let table = M::table();
    if name.is_empty() {
        return Err("instanceName is NULL or empty".into());
    }
    if fmu_type != FMI2_COSIMULATION {
        return Err(format!(
            "{} is a Co-Simulation FMU only; fmuType {fmu_type} was requested",
            table.model_identifier
        ));
    }
    let guid = c_str(guid).ok_or("fmuGUID is NULL")?;
    if guid != table.guid {
        return Err(format!(
            "fmuGUID '{guid}' does not match this binary's '{}': the modelDescription.xml and the binary are from different versions",
            table.guid
        ));
    }
    match c_str(resource_location).filter(|s| !s.is_empty()) {
        None => Ok(None),
        Some(uri) => {
            let path = resource_path(&uri)?;
            if !path.is_dir() {
                logger.warning(&format!(
                    "fmi2Instantiate: resource folder '{}' does not exist; resource files are unavailable",
                    path.display()
                ));
                return Ok(None);
            }
            Ok(Some(path))
        }
    }
}

/// fmi2FreeInstance: frees the instance and every FMU state it created.
///
/// # Safety
/// `c` may be any pointer; only a registered instance is freed.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    if !is_live::<M>(c) {
        return;
    }
    lock(&INSTANCES).remove(&(c as usize));
    let owned: Vec<usize> = {
        let mut states = lock(&STATES);
        let owned: Vec<usize> = states
            .iter()
            .filter(|(_, (_, owner))| *owner == c as usize)
            .map(|(p, _)| *p)
            .collect();
        owned.iter().for_each(|p| {
            states.remove(p);
        });
        owned
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        for p in owned {
            drop(Box::from_raw(p as *mut Snapshot<M>));
        }
        drop(Box::from_raw(c as *mut Instance<M>));
    }));
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: size_t,
    categories: *const Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::SetDebugLogging, |inst| {
        let raw = slice(categories, n, "categories[]")?;
        let mut names = Vec::with_capacity(raw.len());
        for (i, p) in raw.iter().enumerate() {
            match c_str(*p) {
                Some(s) => names.push(s),
                None => return refuse(format!("categories[{i}] is NULL")),
            }
        }
        inst.set_debug_logging(on != 0, &names)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> c_int {
    with_instance::<M>(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::EnterInitializationMode, |i| {
        i.enter_initialization_mode()
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::ExitInitializationMode, |i| {
        i.exit_initialization_mode()
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::Terminate, |i| i.terminate())
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::Reset, |i| i.reset())
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut f64,
) -> c_int {
    with_instance::<M>(c, Function::GetReal, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        inst.get_values(vrs, out)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetInteger, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        inst.get_values(vrs, out)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetBoolean, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        let mut values = vec![false; vrs.len()];
        let status = inst.get_values(vrs, &mut values)?;
        for (o, v) in out.iter_mut().zip(values) {
            *o = if v { FMI2_TRUE } else { FMI2_FALSE };
        }
        Ok(status)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    out: *mut Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::GetString, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(out, n, "value[]")?;
        let ptrs = inst.get_string(vrs)?;
        out.copy_from_slice(&ptrs);
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_real<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const f64,
) -> c_int {
    with_instance::<M>(c, Function::SetReal, |inst| {
        inst.set_values(slice(vr, n, "vr[]")?, slice(values, n, "value[]")?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_integer<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const c_int,
) -> c_int {
    with_instance::<M>(c, Function::SetInteger, |inst| {
        inst.set_values(slice(vr, n, "vr[]")?, slice(values, n, "value[]")?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_boolean<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const c_int,
) -> c_int {
    with_instance::<M>(c, Function::SetBoolean, |inst| {
        let values: Vec<bool> = slice(values, n, "value[]")?
            .iter()
            .map(|v| *v != 0)
            .collect();
        inst.set_values(slice(vr, n, "vr[]")?, &values)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const u32,
    n: size_t,
    values: *const Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::SetString, |inst| {
        let raw = slice(values, n, "value[]")?;
        let mut strings = Vec::with_capacity(n);
        for (i, p) in raw.iter().enumerate() {
            match c_str(*p) {
                Some(s) => strings.push(s),
                None => return refuse(format!("value[{i}] is NULL")),
            }
        }
        inst.set_values(slice(vr, n, "vr[]")?, &strings)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: f64, h: f64, _no_prior: Fmi2Boolean) -> c_int {
    with_instance::<M>(c, Function::DoStep, |inst| inst.do_step(t, h))
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> c_int {
    // Legal only while a step is in progress, which never happens here.
    with_instance::<M>(c, Function::CancelStep, |_| {
        refuse("no asynchronous step to cancel")
    })
}

fn register_state<M: Model>(owner: Fmi2Component, s: Snapshot<M>) -> Fmi2FmuState {
    let p = Box::into_raw(Box::new(s)) as Fmi2FmuState;
    lock(&STATES).insert(p as usize, (TypeId::of::<M>(), owner as usize));
    p
}

/// Put `s` where `*slot` says: into the existing FMU state it points to, or
/// into a new one.
unsafe fn store_state<M: Model>(
    c: Fmi2Component,
    slot: *mut Fmi2FmuState,
    s: Snapshot<M>,
) -> OpResult {
    if slot.is_null() {
        return refuse("FMUstate is NULL");
    }
    let existing = *slot;
    if existing.is_null() {
        *slot = register_state::<M>(c, s);
    } else if is_our_state::<M>(existing) {
        *(existing as *mut Snapshot<M>) = s;
    } else {
        return refuse("*FMUstate is neither NULL nor an FMU state of this FMU");
    }
    Ok(Status::Ok)
}

unsafe fn snapshot_ref<'a, M: Model>(s: Fmi2FmuState) -> Result<&'a Snapshot<M>, ModelError> {
    if is_our_state::<M>(s) {
        Ok(&*(s as *const Snapshot<M>))
    } else {
        Err(ModelError::error(
            "FMUstate is not a live FMU state of this FMU",
        ))
    }
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_fmu_state<M: Model>(c: Fmi2Component, slot: *mut Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::GetFmuState, |inst| {
        store_state::<M>(c, slot, inst.snapshot())
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, s: Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::SetFmuState, |inst| {
        inst.restore(snapshot_ref::<M>(s)?)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn free_fmu_state<M: Model>(c: Fmi2Component, slot: *mut Fmi2FmuState) -> c_int {
    with_instance::<M>(c, Function::FreeFmuState, |_| {
        // The standard: "If a null pointer is provided, the call is ignored."
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        let s = *slot;
        if s.is_null() {
            return Ok(Status::Ok);
        }
        if lock(&STATES).remove(&(s as usize)).is_none() {
            return refuse("*FMUstate is not a live FMU state of this FMU");
        }
        drop(Box::from_raw(s as *mut Snapshot<M>));
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    size: *mut size_t,
) -> c_int {
    with_instance::<M>(c, Function::SerializedFmuStateSize, |_| {
        if size.is_null() {
            return refuse("size is NULL");
        }
        let bytes = fmu_state::serialize(snapshot_ref::<M>(s)?).map_err(ModelError::error)?;
        *size = bytes.len();
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    out: *mut Fmi2Byte,
    size: size_t,
) -> c_int {
    with_instance::<M>(c, Function::SerializeFmuState, |_| {
        let bytes = fmu_state::serialize(snapshot_ref::<M>(s)?).map_err(ModelError::error)?;
        if size != bytes.len() {
            return refuse(format!(
                "size {size} is not the {} bytes fmi2SerializedFMUstateSize reports",
                bytes.len()
            ));
        }
        let out = slice_mut(out as *mut u8, size, "serializedState[]")?;
        out.copy_from_slice(&bytes);
        Ok(Status::Ok)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    slot: *mut Fmi2FmuState,
) -> c_int {
    with_instance::<M>(c, Function::DeSerializeFmuState, |inst| {
        let bytes = slice(bytes as *const u8, size, "serializedState[]")?;
        let s = fmu_state::deserialize::<M>(bytes).map_err(ModelError::error)?;
        inst.check_restored(&s)?;
        store_state::<M>(c, slot, s)
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_directional_derivative<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::GetDirectionalDerivative, |_| {
        refuse("not supported: this FMU declares providesDirectionalDerivative=\"false\"")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn set_real_input_derivatives<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::SetRealInputDerivatives, |_| {
        refuse("not supported: this FMU declares canInterpolateInputs=\"false\"; it holds each input with the rate given in its paired input (interface.md)")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real_output_derivatives<M: Model>(c: Fmi2Component) -> c_int {
    with_instance::<M>(c, Function::GetRealOutputDerivatives, |_| {
        refuse("not supported: this FMU declares maxOutputDerivativeOrder=\"0\"")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut c_int) -> c_int {
    with_instance::<M>(c, Function::GetStatus, |inst| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_DO_STEP_STATUS => {
                *value = inst.last_step_status().as_c();
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_real_status<M: Model>(c: Fmi2Component, kind: c_int, value: *mut f64) -> c_int {
    with_instance::<M>(c, Function::GetRealStatus, |inst| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => {
                *value = inst.time();
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetRealStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_integer_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetIntegerStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        not_available(kind, "fmi2GetIntegerStatus")
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut c_int,
) -> c_int {
    with_instance::<M>(c, Function::GetBooleanStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        match kind {
            FMI2_TERMINATED => {
                // The slave never asks to end the simulation early.
                *value = FMI2_FALSE;
                Ok(Status::Ok)
            }
            _ => not_available(kind, "fmi2GetBooleanStatus"),
        }
    })
}

/// # Safety
/// Called by the exported FMI function of the same name with the host's
/// arguments as they are; see the module documentation, "Safety".
pub unsafe fn get_string_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2String,
) -> c_int {
    with_instance::<M>(c, Function::GetStringStatus, |_| {
        check_kind(kind)?;
        if value.is_null() {
            return refuse("value is NULL");
        }
        not_available(kind, "fmi2GetStringStatus")
    })
}

fn check_kind(kind: c_int) -> Result<(), ModelError> {
    if (FMI2_DO_STEP_STATUS..=FMI2_TERMINATED).contains(&kind) {
        Ok(())
    } else {
        Err(ModelError::error(format!(
            "fmi2StatusKind {kind} does not exist (0 to 3)"
        )))
    }
}

/// The standard's answer for a status this FMU does not provide: Discard.
fn not_available(kind: c_int, f: &str) -> OpResult {
    Err(ModelError {
        status: Status::Discard,
        message: format!(
            "status kind {kind} is not available through {f}: steps are never asynchronous"
        ),
    })
}

pub static TYPES_PLATFORM: &CStr = c"default";
pub static VERSION: &CStr = c"2.0";

pub fn types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}
pub fn version() -> *const c_char {
    VERSION.as_ptr()
}
