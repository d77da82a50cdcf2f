//! A model that panics on purpose: the layer must turn the panic into
//! fmi2Fatal with a logged message, keep the process alive, leave other
//! instances working, and still free the instance.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};
use sft_fmi2::abi::*;
use sft_fmi2::entry;
use sft_fmi2::variables::*;
use sft_fmi2::{Context, Model, ModelError, ModelTable};

static TABLE: ModelTable = ModelTable {
    model_identifier: "Panicky",
    model_name: "Panicky",
    guid: "{panicky}",
    log_categories: &["logStatusError", "logStatusWarning", "logEvents", "logCalls"],
    variables: &[
        VarSpec { name: "panic_at", vr: 0, ty: VarType::Real, slot: 0, causality: Causality::Parameter, variability: Variability::Fixed, initial: Some(Initial::Exact), start: Start::Real(1.0), unit: "s", range: sft_fmi2::range::Range::NONE },
        VarSpec { name: "y", vr: 1, ty: VarType::Real, slot: 1, causality: Causality::Output, variability: Variability::Continuous, initial: None, start: Start::None, unit: "1", range: sft_fmi2::range::Range::NONE },
    ],
    vr_index: &[0, 1],
    n_real: 2,
    n_integer: 0,
    n_boolean: 0,
    n_string: 0,
};

#[derive(Clone, Serialize, Deserialize)]
struct Panicky {
    t: f64,
}

impl Model for Panicky {
    const STATE_VERSION: u32 = 1;
    fn table() -> &'static ModelTable {
        &TABLE
    }
    fn instantiate(_: &Store, _: &Context) -> Result<Self, ModelError> {
        Ok(Panicky { t: 0.0 })
    }
    fn calculate(&mut self, s: &mut Store, _: &Context) -> Result<(), ModelError> {
        s.set_real(RealVar(1), self.t);
        Ok(())
    }
    fn exit_initialization(&mut self, _: &mut Store, t0: f64, _: &Context) -> Result<(), ModelError> {
        self.t = t0;
        Ok(())
    }
    fn do_step(&mut self, s: &mut Store, t: f64, h: f64, _: &Context) -> Result<(), ModelError> {
        if t + h > s.real(RealVar(0)) {
            panic!("deliberate panic at t = {}", t + h);
        }
        self.t = t + h;
        Ok(())
    }
}

static MESSAGES: Mutex<Vec<(c_int, String)>> = Mutex::new(Vec::new());

// Stable Rust cannot define a variadic function; a host's logger that reads
// only the fixed arguments (as ctypes-based hosts do) is ABI-compatible on
// x86-64, where the variadic argument travels in a register nobody reads.
unsafe extern "C" fn logger(_: *mut c_void, _: *const c_char, status: c_int, _: *const c_char, message: *const c_char) {
    let text = CStr::from_ptr(message).to_string_lossy().replace("%%", "%");
    MESSAGES.lock().unwrap().push((status, text));
}

fn callbacks() -> Fmi2CallbackFunctions {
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
        component_environment: std::ptr::null_mut(),
    }
}

unsafe fn started(name: &CStr) -> Fmi2Component {
    let cb = callbacks();
    let c = entry::instantiate::<Panicky>(name.as_ptr(), FMI2_COSIMULATION, c"{panicky}".as_ptr(), std::ptr::null(), &cb, 0, 0);
    assert!(!c.is_null());
    assert_eq!(entry::setup_experiment::<Panicky>(c, 0, 0.0, 0.0, 0, 0.0), 0);
    assert_eq!(entry::enter_initialization_mode::<Panicky>(c), 0);
    assert_eq!(entry::exit_initialization_mode::<Panicky>(c), 0);
    c
}

#[test]
fn a_panic_becomes_fmi2_fatal_and_the_process_lives_on() {
    unsafe {
        let c = started(c"victim");
        let other = started(c"bystander");
        let mut t = 0.0;
        let mut status = 0;
        for _ in 0..20 {
            status = entry::do_step::<Panicky>(c, t, 0.1, 1);
            if status != 0 {
                break;
            }
            t += 0.1;
        }
        assert_eq!(status, Status::Fatal.as_c(), "the panicking step returns fmi2Fatal");
        let logged = MESSAGES.lock().unwrap().clone();
        assert!(
            logged.iter().any(|(s, m)| *s == Status::Fatal.as_c() && m.contains("fmi2DoStep") && m.contains("deliberate panic")),
            "the panic is logged with the function's name: {logged:?}"
        );
        // Fatal: nothing but freeing is accepted any more.
        assert_eq!(entry::reset::<Panicky>(c), Status::Error.as_c());
        let vr = [1u32];
        let mut y = [0.0];
        assert_eq!(entry::get_real::<Panicky>(c, vr.as_ptr(), 1, y.as_mut_ptr()), Status::Error.as_c());
        // The other instance is untouched.
        assert_eq!(entry::do_step::<Panicky>(other, 0.0, 0.1, 1), 0);
        assert_eq!(entry::get_real::<Panicky>(other, vr.as_ptr(), 1, y.as_mut_ptr()), 0);
        assert!((y[0] - 0.1).abs() < 1e-15);
        entry::free_instance::<Panicky>(c);
        entry::free_instance::<Panicky>(other);
        // Freed pointers are refused, not dereferenced.
        assert_eq!(entry::do_step::<Panicky>(c, 0.0, 0.1, 1), Status::Error.as_c());
    }
}
