//! Waves and Morison forces: Airy kinematics (eq. 5.1 and finite depth), the force per
//! length on a held structure, its modal projection, and irregular seas (variance and
//! spectrum).

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use sft_tunnel::params::*;
use sft_tunnel::sea::{jonswap, pierson_moskowitz, Sea};
use sft_tunnel::{Tunnel, TunnelParams};
use std::f64::consts::PI;

fn regular(h: f64, t: f64) -> TunnelParams {
    TunnelParams {
        waves_type: WAVES_REGULAR,
        waves_height: h,
        waves_period: t,
        waves_ramp_duration: 0.0,
        ..Default::default()
    }
}

#[test]
fn deep_water_kinematics_are_eq_5_1() {
    for (h, tp) in [(5.0, 8.0), (4.5, 12.0)] {
        let mut p = regular(h, tp);
        p.waves_finite_depth = false;
        let sea = Sea::new(&p);
        let (a, w) = (0.5 * h, 2.0 * PI / tp);
        let k = w * w / 9.81;
        let z = -30.0;
        let e = (k * z).exp();
        for i in 0..50 {
            let t = 0.37 * i as f64;
            let kin = sea.wave_kinematics(0.0, t);
            // eq. 5.1
            let vy = w * a * e * (w * t).sin();
            let vz = w * a * e * (w * t).cos();
            let ay = w * w * a * e * (w * t).cos();
            let az = -w * w * a * e * (w * t).sin();
            for (g, r) in [(kin.uy, vy), (kin.uz, vz), (kin.ay, ay), (kin.az, az)] {
                assert!((g - r).abs() < 1e-12 * (w * w * a), "{g} vs {r}");
            }
        }
        // Table 5.8: wavelength 100 / 225 m, k 0.063 / 0.028; Table 5.9: D/lambda 0.18 / 0.08
        let lam = 2.0 * PI / k;
        assert!((lam - if tp == 8.0 { 100.0 } else { 225.0 }).abs() < 1.0);
        assert!((18.0 / lam - if tp == 8.0 { 0.18 } else { 0.08 }).abs() < 0.005);
    }
}

#[test]
fn finite_depth_kinematics_and_the_deep_water_limit() {
    for (h, tp) in [(5.0, 8.0), (4.5, 12.0), (3.0, 20.0)] {
        let p = regular(h, tp);
        let sea = Sea::new(&p);
        let (a, w, d, z, g) = (0.5 * h, 2.0 * PI / tp, 150.0, -30.0, 9.81);
        // dispersion by bisection (independent of the model's Newton iteration)
        let (mut lo, mut hi): (f64, f64) = (1e-6, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g * mid * (mid * d).tanh() > w * w {
                hi = mid
            } else {
                lo = mid
            }
        }
        let k = 0.5 * (lo + hi);
        let ch = (k * (z + d)).cosh() / (k * d).sinh();
        let cv = (k * (z + d)).sinh() / (k * d).sinh();
        let ed = (k * z).exp();
        for i in 0..20 {
            let t = 0.91 * i as f64;
            let kin = sea.wave_kinematics(0.0, t);
            let th = PI / 2.0 - w * t;
            assert!((kin.uy - a * w * ch * th.cos()).abs() < 1e-10 * a * w);
            assert!((kin.uz - a * w * cv * th.sin()).abs() < 1e-10 * a * w);
            assert!((kin.ay - a * w * w * ch * th.sin()).abs() < 1e-10 * a * w * w);
            assert!((kin.az + a * w * w * cv * th.cos()).abs() < 1e-10 * a * w * w);
        }
        // deep-water limit: d/lambda = 1.5 and 0.67 (Table 5.8) are within 0.3 % of eq. 5.1
        if tp <= 12.0 {
            assert!(
                ((ch - ed) / ed).abs() < 3e-3 && ((cv - ed) / ed).abs() < 3e-3,
                "T {tp}: {ch} {cv} {ed}"
            );
        }
    }
}

#[test]
fn morison_force_per_length_on_a_held_structure() {
    for dir in [90.0, 60.0] {
        let mut p = TunnelParams::load_case(8).unwrap(); // H 4.5 m T 12 s + 1.5 m/s
        p.waves_ramp_duration = 0.0;
        p.waves_direction_deg = dir;
        let mut t = Tunnel::new(p).unwrap();
        t.initialize(0.0, &[]);
        assert!(
            t.modal_velocity().iter().all(|&v| v == 0.0),
            "held: at rest"
        );
        let c = t.calculated();
        assert!(
            c.morison_valid && c.d_over_lambda < 0.2,
            "{}",
            c.morison_note
        );
        let (rho, d, ca, cd) = (1000.0, 18.0, 1.0, 0.7);
        let area = PI * d * d / 4.0;
        let sea = t.sea().unwrap().clone();
        let beta = dir.to_radians();
        for (x, time) in [(0.0, 0.0), (333.0, 3.3), (777.0, 7.1)] {
            let kin = sea.wave_kinematics(x, time);
            let uy = 1.5 + kin.uy;
            let uz = kin.uz;
            let m = (uy * uy + uz * uz).sqrt();
            let fy = rho * (1.0 + ca) * area * kin.ay + 0.5 * rho * cd * d * m * uy;
            let fz = rho * (1.0 + ca) * area * kin.az + 0.5 * rho * cd * d * m * uz;
            let f = t.hydro_force_per_length(x, time);
            assert!(
                (f[0] - fy).abs() < 1e-9 * fy.abs().max(1.0)
                    && (f[1] - fz).abs() < 1e-9 * fz.abs().max(1.0)
            );
            // inertia and drag terms are both present
            let inertia = rho * (1.0 + ca) * area * kin.ay;
            assert!(inertia.abs() > 1e3 && (0.5 * rho * cd * d * m * uy).abs() > 1e3);
            // the kinematics' phase runs along x for oblique seas: k cos(beta) x
            if dir != 90.0 {
                let k = sea.components[0].k;
                let th = k * beta.cos() * x - sea.components[0].omega * time + PI / 2.0;
                let uh = 2.25 * sea.components[0].omega * sea.components[0].ch * th.cos();
                assert!((kin.uy - uh * beta.sin()).abs() < 1e-9);
            }
        }
        // modal projection: fine midpoint quadrature of f(x) sin(n pi x/L) here
        let time = 5.0;
        let fm = t.modal_hydro_force(time);
        let [ny, nz, _] = t.mode_counts();
        let l = 1000.0;
        let nq = 20000;
        for n in 1..=ny.max(nz) {
            let (mut py, mut pz) = (0.0, 0.0);
            for i in 0..nq {
                let x = (i as f64 + 0.5) * l / nq as f64;
                let f = t.hydro_force_per_length(x, time);
                let s = (n as f64 * PI * x / l).sin() * l / nq as f64;
                py += f[0] * s;
                pz += f[1] * s;
            }
            let scale = fm[..ny]
                .iter()
                .chain(&fm[ny..ny + nz])
                .fold(0.0f64, |a, b| a.max(b.abs()));
            assert!(
                (fm[n - 1] - py).abs() < 2e-3 * scale,
                "dir {dir} y mode {n}: {} vs {py}",
                fm[n - 1]
            );
            assert!(
                (fm[ny + n - 1] - pz).abs() < 2e-3 * scale,
                "dir {dir} z mode {n}: {} vs {pz}",
                fm[ny + n - 1]
            );
        }
    }
}

#[test]
fn kc_and_d_over_lambda_are_reported_and_the_range_is_flagged() {
    let t = Tunnel::new(TunnelParams::load_case(1).unwrap()).unwrap();
    let c = t.calculated();
    // H 5 m, T 8 s at 30 m: u = a w e^{kz}; KC = u T / D
    let (a, w) = (2.5, 2.0 * PI / 8.0);
    let k = c.wavenumber;
    let kc = a * w * (k * -30.0f64).exp() * 8.0 / 18.0;
    assert!((c.kc - kc).abs() < 2e-3 * kc, "{} vs {kc}", c.kc);
    assert!((c.d_over_lambda - 0.18).abs() < 0.005);
    assert!(c.morison_valid);
    // a 4 s wave: lambda 25 m, D/lambda 0.72: outside Morison's range
    let mut p = regular(2.0, 4.0);
    p.waves_period = 4.0;
    let t = Tunnel::new(p).unwrap();
    assert!(!t.calculated().morison_valid);
    assert!(t.calculated().morison_note.contains("WARNING"));
}

fn variance(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64
}

#[test]
fn irregular_sea_variance_and_spectrum() {
    for kind in [WAVES_JONSWAP, WAVES_PIERSON_MOSKOWITZ] {
        let p = TunnelParams {
            waves_type: kind,
            waves_height: 4.5,
            waves_period: 12.0,
            waves_seed: 7,
            ..Default::default()
        };
        let sea = Sea::new(&p);
        let (dt, eta) = sea.eta_record().unwrap();
        let var = variance(eta);
        let target = 4.5f64.powi(2) / 16.0;
        println!(
            "kind {kind}: variance {var:.5} m2 vs Hs^2/16 = {target:.5} ({:+.2} %)",
            100.0 * (var / target - 1.0)
        );
        assert!((var / target - 1.0).abs() < 0.03);
        // periodogram of the record, band-averaged, against the spectrum formula
        let n = eta.len();
        let mut buf: Vec<Complex<f64>> = eta.iter().map(|&v| Complex::new(v, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buf);
        let dw = 2.0 * PI / (n as f64 * dt);
        // a_i = 2 |X_i| / n and S(w_i) = a_i^2 / (2 dw)
        let s_est = |i: usize| 2.0 * buf[i].norm_sqr() / (n as f64 * n as f64) / dw;
        let wp = 2.0 * PI / 12.0;
        for ratio in [0.8, 0.9, 1.0, 1.1, 1.3, 1.6, 2.0] {
            let w0 = ratio * wp;
            let i0 = (w0 / dw).round() as usize;
            let band = 10;
            let est: f64 = (i0 - band..=i0 + band).map(s_est).sum::<f64>() / (2 * band + 1) as f64;
            let th: f64 = (i0 - band..=i0 + band)
                .map(|i| {
                    let w = i as f64 * dw;
                    if kind == WAVES_JONSWAP {
                        jonswap(w, 4.5, wp, 3.3)
                    } else {
                        pierson_moskowitz(w, 4.5, wp)
                    }
                })
                .sum::<f64>()
                / (2 * band + 1) as f64;
            assert!(
                (est / th - 1.0).abs() < 0.02,
                "kind {kind} w/wp {ratio}: {est} vs {th}"
            );
        }
        // the interpolated kinematics at the tunnel depth against a direct sum
        for tt in [1.23, 456.7, 3999.9] {
            let kin = sea.wave_kinematics(0.0, tt);
            let (mut u, mut w) = (0.0, 0.0);
            for c in &sea.components {
                let th = c.phase - c.omega * tt;
                u += c.amplitude * c.omega * c.ch * th.cos();
                w += c.amplitude * c.omega * c.cv * th.sin();
            }
            assert!(
                (kin.uy - u).abs() < 2e-4 * (var.sqrt()),
                "u {} vs {u}",
                kin.uy
            );
            assert!((kin.uz - w).abs() < 2e-4 * (var.sqrt()));
        }
    }
    // another seed gives another sea, the same seed the same
    let mut p = TunnelParams {
        waves_type: WAVES_JONSWAP,
        waves_height: 4.5,
        waves_period: 12.0,
        ..Default::default()
    };
    let a = Sea::new(&p).wave_kinematics(0.0, 10.0);
    let b = Sea::new(&p).wave_kinematics(0.0, 10.0);
    p.waves_seed = 2;
    let c = Sea::new(&p).wave_kinematics(0.0, 10.0);
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn oblique_irregular_sea_runs_and_refines_the_quadrature() {
    let mut p = TunnelParams::load_case(6).unwrap();
    p.waves_type = WAVES_JONSWAP;
    p.waves_direction_deg = 60.0;
    p.waves_record_length = 1024.0;
    p.waves_ramp_duration = 0.0;
    let mut t = Tunnel::new(p).unwrap();
    let c = t.calculated().clone();
    let sea = t.sea().unwrap().clone();
    let lx = sea.shortest_wavelength_along_x();
    assert!(lx.is_finite() && lx > 10.0);
    assert!(
        c.quadrature_intervals as f64 >= 8.0 * 1000.0 / lx,
        "{} intervals, lambda_x {lx}",
        c.quadrature_intervals
    );
    assert!(
        sea.n_active() < sea.n_components(),
        "components that do not reach 30 m are skipped"
    );
    for k in 0..200 {
        t.step(k as f64 * 0.005, 0.005, &[]).unwrap();
    }
    let m = &t.monitors()[1];
    assert!(m.w_y.is_finite() && m.a_z.is_finite() && m.a_y.abs() > 0.0);
}

#[test]
fn tunnel_is_send_and_sync() {
    fn check<T: Send + Sync + Clone + 'static>() {}
    check::<Tunnel>();
}
