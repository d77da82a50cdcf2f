//! Every exported entry point in every state a host can reach, through the
//! exported C functions: where FMI 2.0 (section 4.2.4, the Co-Simulation
//! state table) allows a call it does its job; where it does not, it returns
//! fmi2Error, logs "illegal call sequence" naming the function and the state,
//! and leaves the instance in Error (Fatal stays Fatal).
//!
//! The allowed states below are written from the standard's table, not read
//! from the layer's own masks, so a wrong mask fails here.

mod toy;

use std::ffi::{c_char, c_int};

use sft_fmi2::abi::*;
use toy::*;

sft_fmi2::export_fmi2!(Toy);
use fmi2_exports as fmi;

const ALL_BUT_START_FATAL: &[&str] =
    &["Instantiated", "InitializationMode", "StepComplete", "StepFailed", "StepCanceled", "Terminated", "Error"];
const GETTABLE: &[&str] = &["InitializationMode", "StepComplete", "StepFailed", "StepCanceled", "Terminated", "Error"];
const SETTABLE: &[&str] = &["Instantiated", "InitializationMode", "StepComplete"];
const STATUS: &[&str] = &["StepComplete", "StepInProgress", "StepFailed", "Terminated"];

/// What a call does where it is allowed.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Outcome {
    /// fmi2OK; the instance then is in this state ("" = unchanged).
    Done(&'static str),
    /// fmi2Discard, state unchanged (a status this FMU does not provide).
    Discard,
    /// fmi2Error with a message containing this (an unsupported capability).
    Unsupported,
}

struct Call {
    name: &'static str,
    allowed: &'static [&'static str],
    outcome: Outcome,
    run: fn(&mut Host) -> c_int,
}

const fn call(name: &'static str, allowed: &'static [&'static str], outcome: Outcome, run: fn(&mut Host) -> c_int) -> Call {
    Call { name, allowed, outcome, run }
}

use Outcome::*;

fn calls() -> Vec<Call> {
    vec![
        call("fmi2SetDebugLogging", &["Instantiated", "InitializationMode", "StepComplete", "StepInProgress", "StepFailed", "StepCanceled", "Terminated", "Error"], Done(""), |h| unsafe {
            let cat = cstring("logEvents");
            let cats = [cat.as_ptr()];
            fmi::fmi2SetDebugLogging(h.c, 1, 1, cats.as_ptr())
        }),
        call("fmi2SetupExperiment", &["Instantiated"], Done(""), |h| unsafe { fmi::fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 1, 10.0) }),
        call("fmi2EnterInitializationMode", &["Instantiated"], Done("InitializationMode"), |h| unsafe { fmi::fmi2EnterInitializationMode(h.c) }),
        call("fmi2ExitInitializationMode", &["InitializationMode"], Done("StepComplete"), |h| unsafe { fmi::fmi2ExitInitializationMode(h.c) }),
        call("fmi2Terminate", &["StepComplete", "StepFailed"], Done("Terminated"), |h| unsafe { fmi::fmi2Terminate(h.c) }),
        call("fmi2Reset", ALL_BUT_START_FATAL, Done("Instantiated"), |h| unsafe { fmi::fmi2Reset(h.c) }),
        call("fmi2GetReal", GETTABLE, Done(""), |h| unsafe {
            let (vr, mut v) = ([VR_Y, VR_U], [0.0; 2]);
            fmi::fmi2GetReal(h.c, vr.as_ptr(), 2, v.as_mut_ptr())
        }),
        call("fmi2GetInteger", GETTABLE, Done(""), |h| unsafe {
            let (vr, mut v) = ([VR_STEPS], [0; 1]);
            fmi::fmi2GetInteger(h.c, vr.as_ptr(), 1, v.as_mut_ptr())
        }),
        call("fmi2GetBoolean", GETTABLE, Done(""), |h| unsafe {
            let (vr, mut v) = ([VR_FLAG_OUT], [0; 1]);
            fmi::fmi2GetBoolean(h.c, vr.as_ptr(), 1, v.as_mut_ptr())
        }),
        call("fmi2GetString", GETTABLE, Done(""), |h| unsafe {
            let (vr, mut v) = ([VR_LABEL_OUT], [std::ptr::null(); 1]);
            fmi::fmi2GetString(h.c, vr.as_ptr(), 1, v.as_mut_ptr())
        }),
        call("fmi2SetReal", SETTABLE, Done(""), |h| unsafe { fmi::fmi2SetReal(h.c, &VR_U, 1, &0.5) }),
        call("fmi2SetInteger", SETTABLE, Done(""), |h| unsafe { fmi::fmi2SetInteger(h.c, &VR_K, 1, &2) }),
        call("fmi2SetBoolean", SETTABLE, Done(""), |h| unsafe { fmi::fmi2SetBoolean(h.c, &VR_FLAG, 1, &FMI2_TRUE) }),
        call("fmi2SetString", SETTABLE, Done(""), |h| unsafe {
            let s = cstring("b");
            fmi::fmi2SetString(h.c, &VR_LABEL, 1, &s.as_ptr())
        }),
        call("fmi2GetFMUstate", ALL_BUT_START_FATAL, Done(""), |h| unsafe {
            let mut s = std::ptr::null_mut();
            fmi::fmi2GetFMUstate(h.c, &mut s)
        }),
        // The prepared state was taken in Instantiated, so restoring it goes back there.
        call("fmi2SetFMUstate", ALL_BUT_START_FATAL, Done("Instantiated"), |h| unsafe { fmi::fmi2SetFMUstate(h.c, h.state) }),
        call("fmi2FreeFMUstate", ALL_BUT_START_FATAL, Done(""), |h| unsafe { fmi::fmi2FreeFMUstate(h.c, &mut h.state) }),
        call("fmi2SerializedFMUstateSize", ALL_BUT_START_FATAL, Done(""), |h| unsafe {
            let mut size = 0;
            fmi::fmi2SerializedFMUstateSize(h.c, h.state, &mut size)
        }),
        call("fmi2SerializeFMUstate", ALL_BUT_START_FATAL, Done(""), |h| unsafe {
            let mut out = vec![0u8; h.bytes.len()];
            fmi::fmi2SerializeFMUstate(h.c, h.state, out.as_mut_ptr() as *mut c_char, out.len())
        }),
        call("fmi2DeSerializeFMUstate", ALL_BUT_START_FATAL, Done(""), |h| unsafe {
            let mut s = std::ptr::null_mut();
            fmi::fmi2DeSerializeFMUstate(h.c, h.bytes.as_ptr() as *const c_char, h.bytes.len(), &mut s)
        }),
        call("fmi2GetDirectionalDerivative", GETTABLE, Unsupported, |h| unsafe {
            let (unknown, known, dv, mut out) = ([VR_Y], [VR_U], [1.0], [0.0]);
            fmi::fmi2GetDirectionalDerivative(h.c, unknown.as_ptr(), 1, known.as_ptr(), 1, dv.as_ptr(), out.as_mut_ptr())
        }),
        call("fmi2SetRealInputDerivatives", SETTABLE, Unsupported, |h| unsafe {
            fmi::fmi2SetRealInputDerivatives(h.c, &VR_U, 1, &1, &0.1)
        }),
        call("fmi2GetRealOutputDerivatives", &["StepComplete", "StepFailed", "StepCanceled", "Terminated", "Error"], Unsupported, |h| unsafe {
            let mut out = 0.0;
            fmi::fmi2GetRealOutputDerivatives(h.c, &VR_Y, 1, &1, &mut out)
        }),
        call("fmi2DoStep", &["StepComplete"], Done("StepComplete"), |h| unsafe { fmi::fmi2DoStep(h.c, 0.0, 0.1, 1) }),
        call("fmi2CancelStep", &["StepInProgress"], Done(""), |h| unsafe { fmi::fmi2CancelStep(h.c) }),
        call("fmi2GetStatus", STATUS, Done(""), |h| unsafe {
            let mut v = -1;
            fmi::fmi2GetStatus(h.c, FMI2_DO_STEP_STATUS, &mut v)
        }),
        call("fmi2GetRealStatus", STATUS, Done(""), |h| unsafe {
            let mut v = -1.0;
            fmi::fmi2GetRealStatus(h.c, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
        }),
        call("fmi2GetIntegerStatus", STATUS, Discard, |h| unsafe {
            let mut v = -1;
            fmi::fmi2GetIntegerStatus(h.c, FMI2_DO_STEP_STATUS, &mut v)
        }),
        call("fmi2GetBooleanStatus", STATUS, Done(""), |h| unsafe {
            let mut v = -1;
            fmi::fmi2GetBooleanStatus(h.c, FMI2_TERMINATED, &mut v)
        }),
        call("fmi2GetStringStatus", STATUS, Discard, |h| unsafe {
            let mut v = std::ptr::null();
            fmi::fmi2GetStringStatus(h.c, FMI2_PENDING_STATUS, &mut v)
        }),
    ]
}

/// One call in one state: checks it against the standard and returns the
/// cell of the report table.
fn check(c: &Call, state: &str) -> &'static str {
    let mut h = Host::in_state(state);
    let status = (c.run)(&mut h);
    let log = take(&h.log);
    let errors: Vec<&String> = log.iter().filter(|(s, _)| *s >= Status::Discard.as_c()).map(|(_, m)| m).collect();
    let at = format!("{} in {state}", c.name);
    if !c.allowed.contains(&state) {
        assert_eq!(status, Status::Error.as_c(), "{at}: {log:?}");
        let expected = format!("{}: illegal call sequence: called in state {state}, allowed only in", c.name);
        assert!(errors.iter().any(|m| m.starts_with(&expected)), "{at}: {log:?}");
        let after = if state == "Fatal" { "Fatal" } else { "Error" };
        assert_eq!(h.probe_state(), after, "{at}");
        return "Error (illegal)";
    }
    match c.outcome {
        Done(next) => {
            assert_eq!(status, 0, "{at}: {log:?}");
            assert!(errors.is_empty(), "{at}: {log:?}");
            assert_eq!(h.probe_state(), if next.is_empty() { state } else { next }, "{at}");
            "OK"
        }
        Discard => {
            assert_eq!(status, Status::Discard.as_c(), "{at}: {log:?}");
            assert!(errors.iter().any(|m| m.contains("is not available")), "{at}: {log:?}");
            assert_eq!(h.probe_state(), state, "{at}");
            "Discard"
        }
        Unsupported => {
            assert_eq!(status, Status::Error.as_c(), "{at}: {log:?}");
            assert!(errors.iter().any(|m| m.starts_with(c.name) && m.contains("not supported")), "{at}: {log:?}");
            "Error (unsupported)"
        }
    }
}

#[test]
fn every_entry_point_in_every_state() {
    let calls = calls();
    assert_eq!(calls.len(), 30, "every instance-bound function but fmi2FreeInstance");
    let mut table = format!("| function | {} |\n|---|{}\n", REACHABLE.join(" | "), "---|".repeat(REACHABLE.len()));
    for c in &calls {
        let cells: Vec<&str> = REACHABLE.iter().map(|s| check(c, s)).collect();
        table += &format!("| {} | {} |\n", c.name, cells.join(" | "));
    }
    println!("{table}");
}

/// fmi2FreeInstance works in every state, Fatal included (it is the only
/// way to release the instance), and the pointer is refused afterwards.
#[test]
fn free_instance_in_every_state() {
    for state in REACHABLE {
        let mut h = Host::in_state(state);
        // No other instance may take the freed address before the check.
        let _guard = ALLOC.write().unwrap_or_else(|e| e.into_inner());
        h.free();
        let mut v = 0.0;
        assert_eq!(unsafe { fmi::fmi2GetReal(h.c, &VR_Y, 1, &mut v) }, Status::Error.as_c(), "after free in {state}");
        assert_eq!(unsafe { fmi::fmi2DoStep(h.c, 0.0, 0.1, 1) }, Status::Error.as_c(), "after free in {state}");
        assert!(take(&h.log).is_empty(), "a freed instance has no logger to write to");
    }
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(fmi::fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(std::ffi::CStr::from_ptr(fmi::fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}
