//! A small model for testing the FMI layer on its own, and a host for it:
//! one variable of every type and causality the layer handles, a step that
//! can succeed, discard, fail or panic on request, and a logger callback
//! that keeps each instance's messages apart.
//!
//! `Toy` steps `x <- x + h (gain u - x) + sin(t)` and counts `k` per step:
//! - `u < 0` discards the step (the instance goes to StepFailed),
//! - `k < 0` fails it with fmi2Error (Error),
//! - `u > 1e6` panics (Fatal).
//!
//! Each test binary that uses it invokes `sft_fmi2::export_fmi2!(Toy)` at
//! its root, so the calls go through the exported C functions themselves.

#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};
use sft_fmi2::abi::*;
use sft_fmi2::range::Range;
use sft_fmi2::variables::*;
use sft_fmi2::{Context, Model, ModelError, ModelTable};

pub const GUID: &str = "{toy-model}";
pub const VR_GAIN: u32 = 0;
pub const VR_U: u32 = 1;
pub const VR_Y: u32 = 2;
pub const VR_K: u32 = 3;
pub const VR_STEPS: u32 = 4;
pub const VR_FLAG: u32 = 5;
pub const VR_FLAG_OUT: u32 = 6;
pub const VR_LABEL: u32 = 7;
pub const VR_LABEL_OUT: u32 = 8;
/// A gap in the value references: no variable has it.
pub const VR_GAP: u32 = 9;
pub const VR_TIME: u32 = 10;

const fn var(name: &'static str, vr: u32, ty: VarType, slot: usize, causality: Causality, start: Start) -> VarSpec {
    let (variability, initial) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
        _ => (Variability::Continuous, None),
    };
    VarSpec { name, vr, ty, slot, causality, variability, initial, start, unit: "1", range: Range::NONE }
}

pub static TABLE: ModelTable = ModelTable {
    model_identifier: "Toy",
    model_name: "Toy",
    guid: GUID,
    log_categories: &["logStatusError", "logStatusWarning", "logEvents", "logCalls"],
    variables: &[
        var("gain", VR_GAIN, VarType::Real, 0, Causality::Parameter, Start::Real(2.0)),
        var("u", VR_U, VarType::Real, 1, Causality::Input, Start::Real(0.0)),
        var("y", VR_Y, VarType::Real, 2, Causality::Output, Start::None),
        var("k", VR_K, VarType::Integer, 0, Causality::Input, Start::Integer(1)),
        var("steps", VR_STEPS, VarType::Integer, 1, Causality::Output, Start::None),
        var("flag", VR_FLAG, VarType::Boolean, 0, Causality::Input, Start::Boolean(false)),
        var("flag_out", VR_FLAG_OUT, VarType::Boolean, 1, Causality::Output, Start::None),
        var("label", VR_LABEL, VarType::String, 0, Causality::Input, Start::String("a")),
        var("label_out", VR_LABEL_OUT, VarType::String, 1, Causality::Output, Start::None),
        var("time", VR_TIME, VarType::Real, 3, Causality::Output, Start::None),
    ],
    vr_index: &[0, 1, 2, 3, 4, 5, 6, 7, 8, u32::MAX, 9],
    n_real: 4,
    n_integer: 2,
    n_boolean: 2,
    n_string: 2,
};

#[derive(Clone, Serialize, Deserialize)]
pub struct Toy {
    x: f64,
    t: f64,
    steps: i32,
    /// Every x so far, so a serialised state has a payload of some size.
    history: Vec<f64>,
}

impl Model for Toy {
    const STATE_VERSION: u32 = 3;
    fn table() -> &'static ModelTable {
        &TABLE
    }
    fn instantiate(_: &Store, _: &Context) -> Result<Self, ModelError> {
        Ok(Toy { x: 0.0, t: 0.0, steps: 0, history: Vec::new() })
    }
    fn calculate(&mut self, s: &mut Store, _: &Context) -> Result<(), ModelError> {
        s.set_real(RealVar(2), self.x);
        s.set_real(RealVar(3), self.t);
        s.set_integer(IntVar(1), self.steps);
        let flag = s.boolean(BoolVar(0));
        s.set_boolean(BoolVar(1), !flag);
        let label = format!("{}!", s.string(StrVar(0)));
        s.set_string(StrVar(1), &label);
        Ok(())
    }
    fn exit_initialization(&mut self, _: &mut Store, t0: f64, _: &Context) -> Result<(), ModelError> {
        self.t = t0;
        Ok(())
    }
    fn do_step(&mut self, s: &mut Store, t: f64, h: f64, _: &Context) -> Result<(), ModelError> {
        let (gain, u, k) = (s.real(RealVar(0)), s.real(RealVar(1)), s.integer(IntVar(0)));
        if u > 1e6 {
            panic!("toy panic: u = {u}");
        }
        if u < 0.0 {
            return Err(ModelError::discard(format!("toy discard: u = {u} < 0")));
        }
        if k < 0 {
            return Err(ModelError::error(format!("toy error: k = {k} < 0")));
        }
        self.x += h * (gain * u - self.x) + (t * 1.7).sin() * 1e-3;
        self.t = t + h;
        self.steps += k;
        self.history.push(self.x);
        Ok(())
    }
}

/// Another model, for foreign instances and foreign FMU states.
#[derive(Clone, Serialize, Deserialize)]
pub struct Other {
    z: f64,
}

pub static OTHER_TABLE: ModelTable = ModelTable {
    model_identifier: "Other",
    model_name: "Other",
    guid: "{other-model}",
    log_categories: &["logStatusError", "logStatusWarning", "logEvents", "logCalls"],
    variables: &[var("z", 0, VarType::Real, 0, Causality::Output, Start::None)],
    vr_index: &[0],
    n_real: 1,
    n_integer: 0,
    n_boolean: 0,
    n_string: 0,
};

impl Model for Other {
    const STATE_VERSION: u32 = 3;
    fn table() -> &'static ModelTable {
        &OTHER_TABLE
    }
    fn instantiate(_: &Store, _: &Context) -> Result<Self, ModelError> {
        Ok(Other { z: 1.0 })
    }
    fn calculate(&mut self, s: &mut Store, _: &Context) -> Result<(), ModelError> {
        s.set_real(RealVar(0), self.z);
        Ok(())
    }
    fn exit_initialization(&mut self, _: &mut Store, _: f64, _: &Context) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64, _: &Context) -> Result<(), ModelError> {
        Ok(())
    }
}

/// What the logger callback received for one instance: (status, message).
pub type Log = Mutex<Vec<(c_int, String)>>;

// Stable Rust cannot define a variadic function; a logger that reads only the
// fixed arguments is ABI-compatible on x86-64 (the variadic one travels in a
// register nobody reads). The format is the message with '%' doubled.
unsafe extern "C" fn logger(env: *mut c_void, _: *const c_char, status: c_int, _: *const c_char, message: *const c_char) {
    let log = &*(env as *const Log);
    let text = CStr::from_ptr(message).to_string_lossy().replace("%%", "%");
    log.lock().unwrap().push((status, text));
}

/// Callbacks whose logger writes into `log`.
pub fn callbacks(log: &Log) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: Some(unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
                unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...),
            >(logger)
        }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// The states a host can drive an instance into (StepInProgress and
/// StepCanceled are never entered: every step completes before it returns).
pub const REACHABLE: [&str; 7] =
    ["Instantiated", "InitializationMode", "StepComplete", "StepFailed", "Terminated", "Error", "Fatal"];

pub fn cstring(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// The messages logged so far, and forget them.
pub fn take(log: &Log) -> Vec<(c_int, String)> {
    std::mem::take(&mut *log.lock().unwrap())
}

/// Instantiation waits while a test holds this for writing, so no new
/// instance can take the address of one a test has just freed.
pub static ALLOC: std::sync::RwLock<()> = std::sync::RwLock::new(());

/// One instance of `Toy` with its own log, created through the exported
/// fmi2Instantiate; freed on drop unless a test freed it itself.
pub struct Host {
    pub log: Box<Log>,
    pub c: Fmi2Component,
    pub freed: bool,
    /// An FMU state taken in Instantiated, and its serialised bytes, for the
    /// calls that need one.
    pub state: Fmi2FmuState,
    pub bytes: Vec<u8>,
}

use crate::fmi2_exports as fmi;

/// The deliberate panics are caught by the layer; keep them out of the
/// test output, and report every other panic as usual.
fn quiet_deliberate_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            let deliberate = info.payload().downcast_ref::<String>().is_some_and(|m| m.starts_with("toy panic"));
            if !deliberate {
                default(info);
            }
        }));
    });
}

impl Host {
    pub fn new() -> Host {
        quiet_deliberate_panics();
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        let (name, guid) = (cstring("toy"), cstring(GUID));
        let c = {
            let _guard = ALLOC.read().unwrap_or_else(|e| e.into_inner());
            unsafe { fmi::fmi2Instantiate(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), std::ptr::null(), &cb, 0, 0) }
        };
        assert!(!c.is_null(), "instantiate: {:?}", take(&log));
        let mut h = Host { log, c, freed: false, state: std::ptr::null_mut(), bytes: Vec::new() };
        unsafe {
            assert_eq!(fmi::fmi2GetFMUstate(c, &mut h.state), 0);
            let mut size = 0;
            assert_eq!(fmi::fmi2SerializedFMUstateSize(c, h.state, &mut size), 0);
            h.bytes = vec![0u8; size];
            assert_eq!(fmi::fmi2SerializeFMUstate(c, h.state, h.bytes.as_mut_ptr() as *mut c_char, size), 0);
        }
        h
    }

    /// A fresh instance driven into `state` (one of [`REACHABLE`]) by the calls
    /// a host would make, its log emptied.
    pub fn in_state(state: &str) -> Host {
        let h = Host::new();
        unsafe {
            let c = h.c;
            if state != "Instantiated" {
                assert_eq!(fmi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
                assert_eq!(fmi::fmi2EnterInitializationMode(c), 0);
            }
            if !matches!(state, "Instantiated" | "InitializationMode") {
                assert_eq!(fmi::fmi2ExitInitializationMode(c), 0);
            }
            let step_with = |vr: u32, u: f64, k: c_int| -> c_int {
                if vr == VR_K {
                    assert_eq!(fmi::fmi2SetInteger(c, &vr, 1, &k), 0);
                } else {
                    assert_eq!(fmi::fmi2SetReal(c, &vr, 1, &u), 0);
                }
                fmi::fmi2DoStep(c, 0.0, 0.1, 1)
            };
            match state {
                "StepFailed" => assert_eq!(step_with(VR_U, -1.0, 0), Status::Discard.as_c()),
                "Terminated" => assert_eq!(fmi::fmi2Terminate(c), 0),
                "Error" => assert_eq!(step_with(VR_K, 0.0, -1), Status::Error.as_c()),
                "Fatal" => assert_eq!(step_with(VR_U, 2e6, 0), Status::Fatal.as_c()),
                _ => {}
            }
        }
        take(&h.log);
        h
    }

    /// The state the instance is in, read from the message an always-illegal
    /// call (fmi2CancelStep) logs; the probe itself moves it to Error.
    pub fn probe_state(&self) -> String {
        take(&self.log);
        let status = unsafe { fmi::fmi2CancelStep(self.c) };
        assert_eq!(status, Status::Error.as_c());
        let log = take(&self.log);
        let m = &log.last().expect("fmi2CancelStep logs why it is refused").1;
        let after = m.split("called in state ").nth(1).unwrap_or_else(|| panic!("{m}"));
        after.split(',').next().unwrap().to_string()
    }

    pub fn free(&mut self) {
        if !self.freed {
            unsafe { fmi::fmi2FreeInstance(self.c) };
            self.freed = true;
        }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        self.free();
    }
}
