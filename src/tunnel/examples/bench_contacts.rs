//! Wall time per simulated second of the tunnel FMU against the number of contacts on
//! the tunnel, through the whole FMI layer: each step the inputs of the contacts in use
//! are set and their rail outputs read, as a master does that connects only those.
//!
//! `cargo run --release -p sft-tunnel --example bench_contacts` (add `-- quick` for
//! shorter runs). The tunnel is the thesis' 1 km tunnel in load case 8 (H 4.5 m / T 12 s
//! regular beam sea + 1.5 m/s current), 10 modes per field, communication step 5 ms with
//! one 5 ms Newmark substep (the harness' setting); `n` contacts of 160 kN each run at
//! 100 m/s on track 1, 2.5 m apart, all on the tunnel for the whole run; the other
//! declared contacts stay at their start values (x = -1 m, off the tunnel, no force):
//! idle. The first line says how many contacts the FMU declares, so the same program
//! measures any build of it.

use std::time::Instant;

use sft_fmi2::instance::Instance;
use sft_fmi2::logger::Logger;
use sft_fmi2::Model;
use sft_tunnel::fmu::TunnelFmu;

/// The value reference of a variable by name.
fn vr(name: &str) -> u32 {
    let t = TunnelFmu::table();
    t.variables.iter().find(|v| v.name == name).map(|v| v.vr).unwrap_or_else(|| panic!("no variable {name}"))
}

fn declared() -> usize {
    (1..).take_while(|k| TunnelFmu::table().variables.iter().any(|v| v.name == format!("contact[{k}].x"))).count()
}

/// Seconds of wall time per simulated second with `active` contacts on the tunnel.
fn run(active: usize, sim: f64) -> f64 {
    let n = declared();
    let mut inst = Instance::<TunnelFmu>::new(Logger::detached("bench", TunnelFmu::table().log_categories), None).unwrap();
    let set_i = |inst: &mut Instance<TunnelFmu>, name: &str, v: i32| inst.set_values(&[vr(name)], &[v]).map(drop).unwrap();
    let set_r = |inst: &mut Instance<TunnelFmu>, name: &str, v: f64| inst.set_values(&[vr(name)], &[v]).map(drop).unwrap();
    set_i(&mut inst, "waves.type", 1);
    set_r(&mut inst, "waves.height", 4.5);
    set_r(&mut inst, "waves.period", 12.0);
    set_r(&mut inst, "current.speed", 1.5);
    set_r(&mut inst, "solver.max_substep", 0.005);
    let q = |k: usize, s: &str| vr(&format!("contact[{k}].{s}"));
    assert!(active <= n);
    let xs: Vec<u32> = (1..=active).map(|k| q(k, "x")).collect();
    let ins: Vec<u32> = (1..=active).flat_map(|k| ["vx", "Fz", "Fy"].map(|s| q(k, s))).collect();
    let outs: Vec<u32> = (1..=active).flat_map(|k| ["z", "vz", "y", "vy"].map(|s| q(k, s))).collect();
    let (v, h) = (100.0, 0.005);
    let x0: Vec<f64> = (0..active).map(|k| 600.0 - 2.5 * k as f64).collect();
    let other: Vec<f64> = (0..active).flat_map(|_| [v, 1.6e5, 0.0]).collect();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_values(&xs, &x0).unwrap();
    inst.set_values(&ins, &other).unwrap();
    inst.exit_initialization_mode().unwrap();
    let steps = (sim / h).round() as usize;
    let mut x = x0.clone();
    let mut out = vec![0.0; outs.len()];
    let start = Instant::now();
    for k in 0..steps {
        inst.set_values(&xs, &x).unwrap();
        inst.set_values(&ins, &other).unwrap();
        inst.do_step(k as f64 * h, h).unwrap();
        inst.get_values(&outs, &mut out).unwrap();
        for xi in x.iter_mut() {
            *xi += v * h;
        }
    }
    std::hint::black_box(&out);
    start.elapsed().as_secs_f64() / sim
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let sim = if quick { 2.0 } else { 4.0 };
    let n = declared();
    println!("SftTunnel FMU declaring {n} contacts: 1 km, LC8, 10 modes/field, h = 5 ms, {sim} s simulated per case");
    println!("{:>16} {:>22}", "active contacts", "ms wall / s simulated");
    for active in [0, 1, 4, 8, 16, 32, 64, 128].into_iter().filter(|a| *a <= n) {
        // best of three: the machine's other load only ever adds time
        let best = (0..3).map(|_| run(active, sim)).fold(f64::INFINITY, f64::min);
        println!("{active:>16} {:>22.2}", 1e3 * best);
    }
}
