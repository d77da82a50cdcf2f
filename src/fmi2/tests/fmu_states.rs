//! FMU states through the exported C functions: a state taken, restored and
//! continued from gives the same results bit for bit; so does one serialised,
//! deserialised (in another instance) and restored. Truncated, corrupted and
//! foreign blobs are refused with a message, and nothing crashes.

mod toy;

use std::ffi::c_char;

use sft_fmi2::abi::*;
use toy::*;

sft_fmi2::export_fmi2!(Toy);
use fmi2_exports as fmi;

/// One test at a time in this file: the dangling-state check frees a state
/// whose address a state made meanwhile by another test could take.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// Every Real, Integer, Boolean and String output after `n` steps of 0.1 s
/// from time `t`, with the input varying, as bits.
unsafe fn run(h: &Host, mut t: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for i in 0..n {
        let u = 0.3 + 0.1 * i as f64;
        assert_eq!(fmi::fmi2SetReal(h.c, &VR_U, 1, &u), 0);
        assert_eq!(fmi::fmi2DoStep(h.c, t, 0.1, 1), 0, "{:?}", take(&h.log));
        t += 0.1;
        let (vr, mut r) = ([VR_Y, VR_TIME], [0.0; 2]);
        assert_eq!(fmi::fmi2GetReal(h.c, vr.as_ptr(), 2, r.as_mut_ptr()), 0);
        let mut k = 0;
        assert_eq!(fmi::fmi2GetInteger(h.c, &VR_STEPS, 1, &mut k), 0);
        out.extend(r.iter().map(|x| x.to_bits()));
        out.push(k as u64);
    }
    out
}

/// A started instance that has run a few steps with non-default inputs, so
/// its state holds more than start values.
unsafe fn advanced() -> (Host, f64) {
    let h = Host::in_state("StepComplete");
    let label = cstring("state test");
    assert_eq!(fmi::fmi2SetString(h.c, &VR_LABEL, 1, &label.as_ptr()), 0);
    assert_eq!(fmi::fmi2SetBoolean(h.c, &VR_FLAG, 1, &FMI2_TRUE), 0);
    run(&h, 0.0, 7);
    (h, 0.7)
}

unsafe fn serialize(h: &Host, s: Fmi2FmuState) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(fmi::fmi2SerializedFMUstateSize(h.c, s, &mut size), 0);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmi::fmi2SerializeFMUstate(h.c, s, bytes.as_mut_ptr() as *mut c_char, size), 0);
    bytes
}

#[test]
fn get_set_round_trip_is_bit_exact() {
    let _serial = serial();
    unsafe {
        let (h, t) = advanced();
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut s), 0);
        let first = run(&h, t, 9);
        assert_eq!(fmi::fmi2SetFMUstate(h.c, s), 0);
        let again = run(&h, t, 9);
        assert_eq!(first, again);
        // Overwriting an existing state in place, then restoring it.
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut s), 0);
        let third = run(&h, t + 0.9, 3);
        assert_eq!(fmi::fmi2SetFMUstate(h.c, s), 0);
        assert_eq!(run(&h, t + 0.9, 3), third);
        assert_eq!(fmi::fmi2FreeFMUstate(h.c, &mut s), 0);
        assert!(s.is_null(), "fmi2FreeFMUstate sets the state to NULL");
    }
}

#[test]
fn serialised_state_round_trip_is_bit_exact_in_another_instance() {
    let _serial = serial();
    unsafe {
        let (h, t) = advanced();
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut s), 0);
        let bytes = serialize(&h, s);
        let expected = run(&h, t, 9);

        let other = Host::new();
        let mut restored = std::ptr::null_mut();
        assert_eq!(fmi::fmi2DeSerializeFMUstate(other.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut restored), 0);
        assert_eq!(serialize(&other, restored), bytes, "serialise(deserialise(b)) == b");
        assert_eq!(fmi::fmi2SetFMUstate(other.c, restored), 0);
        assert_eq!(run(&other, t, 9), expected);
        // The strings and booleans came along too.
        let (mut flag, mut label) = (0, std::ptr::null());
        assert_eq!(fmi::fmi2GetBoolean(other.c, &VR_FLAG_OUT, 1, &mut flag), 0);
        assert_eq!(fmi::fmi2GetString(other.c, &VR_LABEL_OUT, 1, &mut label), 0);
        assert_eq!((flag, std::ffi::CStr::from_ptr(label).to_str().unwrap()), (FMI2_FALSE, "state test!"));
    }
}

/// fmi2DeSerializeFMUstate on `bytes` in a fresh instance: the status and
/// the messages logged.
fn deserialize(bytes: &[u8]) -> (i32, Vec<String>) {
    let h = Host::new();
    let mut s = std::ptr::null_mut();
    let status = unsafe { fmi::fmi2DeSerializeFMUstate(h.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) };
    let log = take(&h.log).into_iter().map(|(_, m)| m).collect();
    (status, log)
}

fn assert_refused(bytes: &[u8], what: &str) {
    let (status, log) = deserialize(bytes);
    assert_eq!(status, Status::Error.as_c(), "{what}");
    // The reason is named (bad magic, format, version, GUID, length, checksum ...).
    assert!(
        log.iter().any(|m| m.starts_with("fmi2DeSerializeFMUstate: ") && m.len() > 40),
        "{what}: {log:?}"
    );
}

#[test]
fn truncated_blobs_are_refused_at_every_length() {
    let _serial = serial();
    let bytes = unsafe {
        let (h, _) = advanced();
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut s), 0);
        serialize(&h, s)
    };
    assert!(bytes.len() > 100);
    for n in 0..bytes.len() {
        assert_refused(&bytes[..n], &format!("the first {n} of {} bytes", bytes.len()));
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_refused(&longer, "one byte too many");
    assert_eq!(deserialize(&bytes).0, 0, "the whole blob is accepted");
}

#[test]
fn every_corrupted_byte_is_refused() {
    let _serial = serial();
    let bytes = unsafe {
        let (h, _) = advanced();
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut s), 0);
        serialize(&h, s)
    };
    for i in 0..bytes.len() {
        let mut bad = bytes.clone();
        bad[i] ^= 0x5a;
        assert_refused(&bad, &format!("byte {i} of {} flipped", bytes.len()));
    }
}

#[test]
fn foreign_and_dangling_states_are_refused() {
    let _serial = serial();
    unsafe {
        // A blob of another model (same layout, other GUID).
        let log: Box<Log> = Box::new(std::sync::Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        let (name, guid) = (cstring("other"), cstring("{other-model}"));
        let other = sft_fmi2::entry::instantiate::<Other>(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        let mut os = std::ptr::null_mut();
        assert_eq!(sft_fmi2::entry::get_fmu_state::<Other>(other, &mut os), 0);
        let mut size = 0;
        assert_eq!(sft_fmi2::entry::serialized_fmu_state_size::<Other>(other, os, &mut size), 0);
        let mut blob = vec![0u8; size];
        assert_eq!(sft_fmi2::entry::serialize_fmu_state::<Other>(other, os, blob.as_mut_ptr() as *mut c_char, size), 0);
        let (status, log_toy) = deserialize(&blob);
        assert_eq!(status, Status::Error.as_c());
        assert!(log_toy.iter().any(|m| m.contains("belongs to another FMU (GUID {other-model})")), "{log_toy:?}");

        // Another model's live state pointer handed to Toy.
        let h = Host::in_state("StepComplete");
        assert_eq!(fmi::fmi2SetFMUstate(h.c, os), Status::Error.as_c());
        assert!(take(&h.log).iter().any(|(_, m)| m.contains("not a live FMU state of this FMU")));
        let h = Host::in_state("StepComplete");
        let mut slot = os;
        assert_eq!(fmi::fmi2GetFMUstate(h.c, &mut slot), Status::Error.as_c(), "would overwrite another model's state");
        assert!(take(&h.log).iter().any(|(_, m)| m.contains("neither NULL nor an FMU state of this FMU")));
        sft_fmi2::entry::free_instance::<Other>(other);

        // A state freed with its instance is refused afterwards.
        let mut owner = Host::in_state("StepComplete");
        let mut s = std::ptr::null_mut();
        assert_eq!(fmi::fmi2GetFMUstate(owner.c, &mut s), 0);
        let user = Host::in_state("StepComplete");
        {
            let _guard = ALLOC.write().unwrap_or_else(|e| e.into_inner());
            owner.free();
            assert_eq!(fmi::fmi2SetFMUstate(user.c, s), Status::Error.as_c());
        }
        assert!(take(&user.log).iter().any(|(_, m)| m.contains("not a live FMU state")));

        // A serialised size that is not the real one.
        let h = Host::in_state("StepComplete");
        let mut out = vec![0u8; h.bytes.len() - 1];
        assert_eq!(fmi::fmi2SerializeFMUstate(h.c, h.state, out.as_mut_ptr() as *mut c_char, out.len()), Status::Error.as_c());
        assert!(take(&h.log).iter().any(|(_, m)| m.contains("is not the") && m.contains("fmi2SerializedFMUstateSize reports")));
        // Freeing a NULL state is ignored, as the standard says.
        let h = Host::in_state("StepComplete");
        let mut none: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi::fmi2FreeFMUstate(h.c, &mut none), 0);
        assert_eq!(fmi::fmi2FreeFMUstate(h.c, std::ptr::null_mut()), 0);
    }
}
