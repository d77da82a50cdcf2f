//! Property-based tests of an FMU against hostile FMU states and inputs,
//! shared by both FMUs: each crate's `tests/robust_fmu.rs` includes this file
//! (`#[path]`) and gives its [`Case`]. Fixed seeds and a fixed number of
//! cases, so a run is the same everywhere and bounded in time.
//!
//! The properties, as a host sees them through the guarded entry points:
//! - a blob with a correct header and checksum but a mutated payload is
//!   refused with fmi2Error and a message, or, if accepted, the next step
//!   gives finite outputs or an error with a message; never fmi2Fatal;
//! - inputs and step sizes of any value (NaN, infinities, 1e300, denormals)
//!   never give fmi2OK with a non-finite output and never fmi2Fatal;
//! - no message prints a number as a long run of digits.

use std::cell::Cell;

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use sft_fmi2::host::Host;
use sft_fmi2::{fmu_state, Model};

/// What an FMU's tests give: its parameters, the inputs a base run holds,
/// the inputs the fuzz may set, and the base run's step.
pub struct Case {
    pub reals: &'static [(&'static str, f64)],
    pub integers: &'static [(&'static str, i32)],
    pub held: Vec<(String, f64)>,
    pub inputs: Vec<String>,
    pub h: f64,
    pub warmup_steps: usize,
    /// A long communication step the FMU still takes in well under a second.
    pub long_step: f64,
}

const FATAL: i32 = 4;

fn runner(seed: u8, cases: u32) -> TestRunner {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]))
}

fn started<M: Model>(case: &Case, name: &str) -> Host<M> {
    let host = Host::<M>::new(name);
    for (n, x) in &case.held {
        assert_eq!(host.set_real(n, *x), 0, "{n} = {x}: {:?}", host.messages());
    }
    assert_eq!(host.init(case.reals, case.integers), 0, "{:?}", host.messages());
    host
}

/// No message writes a number as more than 20 digits in a row (17
/// significant digits, the most a shortest round trip needs, after at most
/// three leading zeros: plain notation starts at 1e-4).
fn numbers_are_short<M: Model>(host: &Host<M>) -> Result<(), TestCaseError> {
    for (_, m) in host.messages() {
        let longest = m.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0);
        prop_assert!(longest <= 20, "a message prints a {longest}-digit number: {m}");
    }
    Ok(())
}

/// After fmi2DoStep returned `st`: never Fatal; OK only with every output
/// finite; any other status explained by a message.
fn step_outcome<M: Model>(host: &Host<M>, st: i32, what: &str) -> Result<(), TestCaseError> {
    prop_assert!(st != FATAL, "{what}: fmi2Fatal: {}", host.last_message());
    if st == 0 {
        let (got, outputs) = host.outputs();
        let bad: Vec<_> = outputs.iter().filter(|(_, x)| !x.is_finite()).take(3).collect();
        prop_assert!(got == 0 && bad.is_empty(), "{what}: fmi2OK, but fmi2GetReal {got}, non-finite outputs {bad:?}");
    } else {
        prop_assert!(host.last_message().contains("fmi2DoStep"), "{what}: status {st} without a message: {:?}", host.messages());
    }
    numbers_are_short(host)
}

#[derive(Clone, Debug)]
pub enum Edit {
    Flip(u8),
    /// Eight bytes overwritten: a float, a length or a tag gone wrong.
    Word(u64),
}

fn edit() -> impl Strategy<Value = Edit> {
    let special = [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, -1e300, 5e-324, 0.0, -0.0];
    prop_oneof![
        (1u8..=255).prop_map(Edit::Flip),
        proptest::sample::select(special.to_vec()).prop_map(|x| Edit::Word(x.to_bits())),
        prop_oneof![0u64..64, Just(u64::MAX), Just(1 << 40)].prop_map(Edit::Word),
    ]
}

/// `base` with its payload edited and the blob sealed again, so the header
/// and the checksum are right and only the content is wrong.
fn mutated<M: Model>(base: &[u8], edits: &[(Index, Edit)]) -> Vec<u8> {
    let mut payload = fmu_state::open::<M>(base).expect("the base blob is valid").to_vec();
    for (at, e) in edits {
        let i = at.index(payload.len());
        match e {
            Edit::Flip(x) => payload[i] ^= x,
            Edit::Word(w) => {
                let end = (i + 8).min(payload.len());
                payload[i..end].copy_from_slice(&w.to_le_bytes()[..end - i]);
            }
        }
    }
    fmu_state::seal::<M>(&payload)
}

/// Mutated payloads of a state taken after the base run.
pub fn mutated_states<M: Model>(case: &Case, seed: u8, cases: u32) {
    let base = base_blob::<M>(case);
    let t = case.warmup_steps as f64 * case.h;
    let edits = proptest::collection::vec((any::<Index>(), edit()), 1..6);
    let (refused, accepted) = (Cell::new(0), Cell::new(0));
    runner(seed, cases)
        .run(&edits, |edits| {
            let blob = mutated::<M>(&base, &edits);
            let host = started::<M>(case, "victim");
            let st = host.load_blob(&blob);
            prop_assert!(st == 0 || st == 3, "the mutated state gave status {st}: {}", host.last_message());
            if st == 3 {
                refused.set(refused.get() + 1);
                prop_assert!(host.last_message().contains("FMUstate"), "refused without a message: {:?}", host.messages());
                return numbers_are_short(&host);
            }
            accepted.set(accepted.get() + 1);
            step_outcome(&host, host.do_step(t, case.h), "the step after the mutated state")
        })
        .unwrap();
    println!("{}: {cases} mutated states: {} refused, {} accepted", M::table().model_identifier, refused.get(), accepted.get());
}

fn value() -> impl Strategy<Value = f64> {
    let special = [f64::NAN, f64::INFINITY, -f64::INFINITY, f64::MAX, 1e300, -1e300, 1e20, 5e-324, -1e-310, 0.0];
    prop_oneof![
        3 => -1e4..1e4f64,
        2 => proptest::sample::select(special.to_vec()),
        1 => any::<f64>(),
    ]
}

fn step_size(long: f64) -> impl Strategy<Value = f64> {
    let special = [5e-324, 1e-300, long, 1e300, f64::NAN, f64::INFINITY, 0.0, -1e-3];
    prop_oneof![3 => 1e-4..0.05f64, 2 => proptest::sample::select(special.to_vec())]
}

/// A few steps, each after setting some inputs to arbitrary values.
pub fn hostile_inputs<M: Model>(case: &Case, seed: u8, cases: u32) {
    let step = (proptest::collection::vec((any::<Index>(), value()), 0..4), step_size(case.long_step));
    let steps = proptest::collection::vec(step, 1..4);
    let oks = Cell::new(0);
    runner(seed, cases)
        .run(&steps, |steps| {
            let host = started::<M>(case, "inputs");
            let mut t = 0.0;
            for (sets, h) in steps {
                for (i, x) in sets {
                    let name = &case.inputs[i.index(case.inputs.len())];
                    let st = host.set_real(name, x);
                    if !x.is_finite() {
                        prop_assert_eq!(st, 3, "{} = {} accepted", name, x);
                        return numbers_are_short(&host);
                    }
                    prop_assert_eq!(st, 0, "{} = {:e} refused: {}", name, x, host.last_message());
                }
                let st = host.do_step(t, h);
                step_outcome(&host, st, &format!("fmi2DoStep({t:e}, {h:e})"))?;
                if st != 0 {
                    return Ok(());
                }
                oks.set(oks.get() + 1);
                t += h;
            }
            Ok(())
        })
        .unwrap();
    println!("{}: {cases} runs of hostile inputs, {} steps OK", M::table().model_identifier, oks.get());
}

/// `blob` with its snapshot edited as serde data and sealed again: a blob
/// with a correct header and checksum whose content says what `edit` says.
pub fn edited<M: Model>(blob: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let snapshot = fmu_state::deserialize::<M>(blob).expect("the base blob is valid");
    let mut value = serde_json::to_value(&snapshot).expect("a snapshot is serde data");
    edit(&mut value);
    let snapshot: sft_fmi2::instance::Snapshot<M> = serde_json::from_value(value).expect("the edit keeps the types");
    fmu_state::serialize(&snapshot).expect("serialisable")
}

/// A state after the base run, as a blob.
pub fn base_blob<M: Model>(case: &Case) -> Vec<u8> {
    let host = started::<M>(case, "base");
    for i in 0..case.warmup_steps {
        assert_eq!(host.do_step(i as f64 * case.h, case.h), 0, "{:?}", host.messages());
    }
    host.state_blob()
}

/// The status and last message of fmi2DeSerializeFMUstate of `blob` in a
/// new instance, and, if it was accepted, of the next step.
pub fn load_and_step<M: Model>(case: &Case, blob: &[u8]) -> (i32, String) {
    let host = started::<M>(case, "victim");
    let st = host.load_blob(blob);
    if st != 0 {
        return (st, host.last_message());
    }
    let st = host.do_step(case.warmup_steps as f64 * case.h, case.h);
    let (got, outputs) = host.outputs();
    let bad = outputs.iter().filter(|(_, x)| !x.is_finite()).count();
    (st, format!("{}; then fmi2GetReal {got}, {bad} non-finite outputs", host.last_message()))
}

/// From a fresh start, `settings` then one step of `h`: its status and the
/// last message.
pub fn step_with<M: Model>(case: &Case, settings: &[(&str, f64)], h: f64) -> (i32, String) {
    let host = started::<M>(case, "step");
    for (n, x) in settings {
        assert_eq!(host.set_real(n, *x), 0);
    }
    let st = host.do_step(0.0, h);
    (st, host.last_message())
}
