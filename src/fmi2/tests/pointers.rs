//! Bad pointers and bad value references, through the exported C functions:
//! NULL, freed and foreign instance pointers are refused without being
//! dereferenced; NULL arrays with a count, unknown value references and
//! values of the wrong type are refused with a message naming them, and a
//! refused call writes nothing.

mod toy;

use std::ffi::{c_char, c_int};

use sft_fmi2::abi::*;
use sft_fmi2::entry;
use toy::*;

sft_fmi2::export_fmi2!(Toy);
use fmi2_exports as fmi;

/// Every instance-bound function called on `c` with harmless arguments;
/// each must return fmi2Error (FreeInstance returns nothing and must not crash).
unsafe fn every_call_on(c: Fmi2Component) -> Vec<(&'static str, c_int)> {
    let (vr, mut r, mut i, mut s) = ([VR_Y], [0.0], [0], [std::ptr::null::<c_char>()]);
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    let mut size = 0;
    let bytes = [0u8; 8];
    let label = cstring("x");
    let out = vec![
        ("fmi2SetDebugLogging", fmi::fmi2SetDebugLogging(c, 1, 0, std::ptr::null())),
        ("fmi2SetupExperiment", fmi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)),
        ("fmi2EnterInitializationMode", fmi::fmi2EnterInitializationMode(c)),
        ("fmi2ExitInitializationMode", fmi::fmi2ExitInitializationMode(c)),
        ("fmi2Terminate", fmi::fmi2Terminate(c)),
        ("fmi2Reset", fmi::fmi2Reset(c)),
        ("fmi2GetReal", fmi::fmi2GetReal(c, vr.as_ptr(), 1, r.as_mut_ptr())),
        ("fmi2GetInteger", fmi::fmi2GetInteger(c, vr.as_ptr(), 1, i.as_mut_ptr())),
        ("fmi2GetBoolean", fmi::fmi2GetBoolean(c, vr.as_ptr(), 1, i.as_mut_ptr())),
        ("fmi2GetString", fmi::fmi2GetString(c, vr.as_ptr(), 1, s.as_mut_ptr())),
        ("fmi2SetReal", fmi::fmi2SetReal(c, &VR_U, 1, &1.0)),
        ("fmi2SetInteger", fmi::fmi2SetInteger(c, &VR_K, 1, &1)),
        ("fmi2SetBoolean", fmi::fmi2SetBoolean(c, &VR_FLAG, 1, &1)),
        ("fmi2SetString", fmi::fmi2SetString(c, &VR_LABEL, 1, &label.as_ptr())),
        ("fmi2GetFMUstate", fmi::fmi2GetFMUstate(c, &mut state)),
        ("fmi2SetFMUstate", fmi::fmi2SetFMUstate(c, state)),
        ("fmi2FreeFMUstate", fmi::fmi2FreeFMUstate(c, &mut state)),
        ("fmi2SerializedFMUstateSize", fmi::fmi2SerializedFMUstateSize(c, state, &mut size)),
        ("fmi2SerializeFMUstate", fmi::fmi2SerializeFMUstate(c, state, bytes.as_ptr() as *mut c_char, 8)),
        ("fmi2DeSerializeFMUstate", fmi::fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, 8, &mut state)),
        ("fmi2GetDirectionalDerivative", fmi::fmi2GetDirectionalDerivative(c, vr.as_ptr(), 1, vr.as_ptr(), 1, r.as_ptr(), r.as_mut_ptr())),
        ("fmi2SetRealInputDerivatives", fmi::fmi2SetRealInputDerivatives(c, &VR_U, 1, &1, &0.0)),
        ("fmi2GetRealOutputDerivatives", fmi::fmi2GetRealOutputDerivatives(c, &VR_Y, 1, &1, r.as_mut_ptr())),
        ("fmi2DoStep", fmi::fmi2DoStep(c, 0.0, 0.1, 1)),
        ("fmi2CancelStep", fmi::fmi2CancelStep(c)),
        ("fmi2GetStatus", fmi::fmi2GetStatus(c, FMI2_DO_STEP_STATUS, i.as_mut_ptr())),
        ("fmi2GetRealStatus", fmi::fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, r.as_mut_ptr())),
        ("fmi2GetIntegerStatus", fmi::fmi2GetIntegerStatus(c, FMI2_DO_STEP_STATUS, i.as_mut_ptr())),
        ("fmi2GetBooleanStatus", fmi::fmi2GetBooleanStatus(c, FMI2_TERMINATED, i.as_mut_ptr())),
        ("fmi2GetStringStatus", fmi::fmi2GetStringStatus(c, FMI2_PENDING_STATUS, s.as_mut_ptr())),
    ];
    fmi::fmi2FreeInstance(c);
    out
}

fn assert_all_refused(what: &str, results: Vec<(&'static str, c_int)>) {
    assert_eq!(results.len(), 30);
    for (f, status) in results {
        assert_eq!(status, Status::Error.as_c(), "{f} on {what}");
    }
}

#[test]
fn null_instance_is_refused_by_every_entry_point() {
    assert_all_refused("NULL", unsafe { every_call_on(std::ptr::null_mut()) });
}

#[test]
fn freed_instance_is_refused_by_every_entry_point() {
    let mut h = Host::in_state("StepComplete");
    // No other instance may take the freed address before the calls.
    let _guard = ALLOC.write().unwrap_or_else(|e| e.into_inner());
    h.free();
    assert_all_refused("a freed instance", unsafe { every_call_on(h.c) });
    assert!(take(&h.log).is_empty(), "nothing is written through a freed instance's logger");
}

#[test]
fn foreign_pointers_are_refused_by_every_entry_point() {
    // Memory that is no instance at all: if it were dereferenced as one, the
    // calls would read garbage (and write, for the setters).
    let mut junk = vec![0xa5u8; 4096];
    let p = junk.as_mut_ptr() as Fmi2Component;
    assert_all_refused("a pointer to other memory", unsafe { every_call_on(p) });
    assert!(junk.iter().all(|b| *b == 0xa5), "the memory was written through");
    // A live instance of another model in the same process.
    let log: Box<Log> = Box::new(std::sync::Mutex::new(Vec::new()));
    let cb = callbacks(&log);
    let (name, guid) = (cstring("other"), cstring("{other-model}"));
    let other = unsafe {
        entry::instantiate::<Other>(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(!other.is_null());
    // every_call_on ends with Toy's fmi2FreeInstance, which must not free it either.
    assert_all_refused("an instance of another model", unsafe { every_call_on(other) });
    unsafe {
        assert_eq!(entry::setup_experiment::<Other>(other, 0, 0.0, 0.0, 0, 0.0), 0, "still alive");
        entry::free_instance::<Other>(other);
    }
    assert!(take(&log).is_empty(), "{:?}", take(&log));
}

/// The one message logged since the last take, with the status returned.
fn refused(h: &Host, status: c_int, expect: &str) {
    let log = take(&h.log);
    assert_eq!(status, Status::Error.as_c(), "{expect}: {log:?}");
    assert!(log.iter().any(|(s, m)| *s == Status::Error.as_c() && m.contains(expect)), "{expect}: {log:?}");
}

#[test]
fn null_arrays_with_a_count_are_refused() {
    let null_vr: *const u32 = std::ptr::null();
    let vr = [VR_U, VR_Y];
    type Probe = fn(&Host, *const u32) -> c_int;
    let cases: Vec<(&str, &str, Probe)> = vec![
        ("fmi2GetReal vr", "vr[] is NULL but its count is 2", |h, vr| unsafe { fmi::fmi2GetReal(h.c, vr, 2, [0.0; 2].as_mut_ptr()) }),
        ("fmi2GetReal value", "value[] is NULL but its count is 2", |h, vr| unsafe { fmi::fmi2GetReal(h.c, vr, 2, std::ptr::null_mut()) }),
        ("fmi2GetInteger value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2GetInteger(h.c, vr, 2, std::ptr::null_mut()) }),
        ("fmi2GetBoolean value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2GetBoolean(h.c, vr, 2, std::ptr::null_mut()) }),
        ("fmi2GetString value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2GetString(h.c, vr, 2, std::ptr::null_mut()) }),
        ("fmi2SetReal value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2SetReal(h.c, vr, 2, std::ptr::null()) }),
        ("fmi2SetInteger value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2SetInteger(h.c, vr, 2, std::ptr::null()) }),
        ("fmi2SetBoolean value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2SetBoolean(h.c, vr, 2, std::ptr::null()) }),
        ("fmi2SetString value", "value[] is NULL", |h, vr| unsafe { fmi::fmi2SetString(h.c, vr, 2, std::ptr::null()) }),
        ("fmi2SetReal vr", "vr[] is NULL but its count is 2", |h, vr| unsafe { fmi::fmi2SetReal(h.c, vr, 2, [1.0; 2].as_ptr()) }),
        ("fmi2SetDebugLogging categories", "categories[] is NULL but its count is 2", |h, _| unsafe {
            fmi::fmi2SetDebugLogging(h.c, 1, 2, std::ptr::null())
        }),
        ("fmi2DeSerializeFMUstate bytes", "serializedState[] is NULL but its count is 2", |h, _| unsafe {
            let mut s = std::ptr::null_mut();
            fmi::fmi2DeSerializeFMUstate(h.c, std::ptr::null(), 2, &mut s)
        }),
    ];
    for (what, expect, f) in cases {
        let h = Host::in_state("InitializationMode");
        let pointer = if what.ends_with(" vr") { null_vr } else { vr.as_ptr() };
        let status = f(&h, pointer);
        refused(&h, status, expect);
    }
    // A count of zero needs no array.
    let h = Host::in_state("InitializationMode");
    unsafe {
        assert_eq!(fmi::fmi2GetReal(h.c, std::ptr::null(), 0, std::ptr::null_mut()), 0);
        assert_eq!(fmi::fmi2SetReal(h.c, std::ptr::null(), 0, std::ptr::null()), 0);
    }
}

#[test]
fn null_elements_and_outputs_are_refused() {
    let h = Host::in_state("InitializationMode");
    let s = unsafe { fmi::fmi2SetString(h.c, &VR_LABEL, 1, &std::ptr::null()) };
    refused(&h, s, "value[0] is NULL");
    let h = Host::in_state("InitializationMode");
    let s = unsafe { fmi::fmi2SetDebugLogging(h.c, 1, 1, &std::ptr::null()) };
    refused(&h, s, "categories[0] is NULL");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2GetStatus(h.c, FMI2_DO_STEP_STATUS, std::ptr::null_mut()) };
    refused(&h, s, "value is NULL");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2GetRealStatus(h.c, 7, &mut 0.0) };
    refused(&h, s, "fmi2StatusKind 7 does not exist");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2GetFMUstate(h.c, std::ptr::null_mut()) };
    refused(&h, s, "FMUstate is NULL");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2SerializedFMUstateSize(h.c, h.state, std::ptr::null_mut()) };
    refused(&h, s, "size is NULL");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2GetReal(h.c, &VR_Y, (1usize << 24) + 1, &mut 0.0) };
    refused(&h, s, "more than the 16777216 this FMU accepts");
}

#[test]
fn bad_value_references_are_named_and_nothing_is_written() {
    let cases: [(u32, &str); 3] = [
        (VR_GAP, "unknown value reference 9: Toy has no such variable"),
        (11, "unknown value reference 11"),
        (VR_K, "value reference 3 is 'k', a Integer variable, not Real"),
    ];
    for (bad, expect) in cases {
        let h = Host::in_state("StepComplete");
        // The good one comes first: a refused call must not have written it.
        let vrs = [VR_U, bad];
        let s = unsafe { fmi::fmi2SetReal(h.c, vrs.as_ptr(), 2, [7.0, 7.0].as_ptr()) };
        refused(&h, s, expect);
        let h2 = Host::in_state("StepComplete");
        let mut out = [0.0; 2];
        let s = unsafe { fmi::fmi2GetReal(h2.c, vrs.as_ptr(), 2, out.as_mut_ptr()) };
        refused(&h2, s, expect);
        // Back in a usable state, the input still holds its start value.
        unsafe {
            assert_eq!(fmi::fmi2Reset(h.c), 0);
            assert_eq!(fmi::fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi::fmi2EnterInitializationMode(h.c), 0);
        }
        let mut u = f64::NAN;
        assert_eq!(unsafe { fmi::fmi2GetReal(h.c, &VR_U, 1, &mut u) }, 0);
        assert_eq!(u, 0.0);
    }
    // Within one call, nothing is written before everything is checked.
    let h = Host::in_state("StepComplete");
    let vrs = [VR_U, VR_GAIN];
    let s = unsafe { fmi::fmi2SetReal(h.c, vrs.as_ptr(), 2, [7.0, 3.0].as_ptr()) };
    refused(&h, s, "variable 'gain' (vr 0) cannot be set in state StepComplete");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2SetReal(h.c, &VR_U, 1, &f64::NAN) };
    refused(&h, s, "value NaN for 'u' (vr 1) is not a finite number");
    let h = Host::in_state("StepComplete");
    let s = unsafe { fmi::fmi2SetReal(h.c, &VR_Y, 1, &1.0) };
    refused(&h, s, "variable 'y' (vr 2) cannot be set in state StepComplete: it can be set never (it is an output)");
}

#[test]
fn instantiate_refuses_what_it_cannot_serve() {
    let log: Box<Log> = Box::new(std::sync::Mutex::new(Vec::new()));
    let cb = callbacks(&log);
    let (name, guid, wrong) = (cstring("toy"), cstring(GUID), cstring("{not-this-one}"));
    let null: *const c_char = std::ptr::null();
    unsafe {
        let c = fmi::fmi2Instantiate(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), null, std::ptr::null(), 0, 0);
        assert!(c.is_null(), "no callbacks");
        let cases: [(*const c_char, c_int, *const c_char, &str); 4] = [
            (name.as_ptr(), FMI2_COSIMULATION, wrong.as_ptr(), "fmuGUID '{not-this-one}' does not match"),
            (name.as_ptr(), FMI2_COSIMULATION, null, "fmuGUID is NULL"),
            (name.as_ptr(), FMI2_MODEL_EXCHANGE, guid.as_ptr(), "Co-Simulation FMU only"),
            (null, FMI2_COSIMULATION, guid.as_ptr(), "instanceName is NULL or empty"),
        ];
        for (n, kind, g, expect) in cases {
            let c = fmi::fmi2Instantiate(n, kind, g, null, &cb, 0, 0);
            assert!(c.is_null(), "{expect}");
            let logged = take(&log);
            assert!(logged.iter().any(|(s, m)| *s == Status::Error.as_c() && m.contains(expect)), "{expect}: {logged:?}");
        }
        let bad_uri = cstring("http://example.invalid/resources");
        let c = fmi::fmi2Instantiate(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), bad_uri.as_ptr(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(take(&log).iter().any(|(_, m)| m.contains("is not a file: URI")));
    }
}
