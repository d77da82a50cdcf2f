//! Section properties (Table 5.3), the static heave (Section 8.1), the smeared
//! foundation (BOEF) under a uniform load, and the natural frequencies (Tables 5.5, 5.6),
//! each against a result computed here from first principles.

use nalgebra::{DMatrix, SymmetricEigen};
use sft_tunnel::params::SUPPORT_SMEARED;
use sft_tunnel::{Tunnel, TunnelParams};
use std::f64::consts::PI;

const EA: f64 = 210e9 * PI * 0.25 * 0.25 / 4.0;

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Table 5.5 (wet) and 5.6 (dry), modes sorted per field (H = sway, V = heave).
const WET_H: [f64; 10] = [
    0.292, 0.305, 0.356, 0.467, 0.640, 0.871, 1.155, 1.489, 1.871, 2.312,
];
const WET_V: [f64; 10] = [
    0.427, 0.436, 0.473, 0.561, 0.712, 0.925, 1.197, 1.521, 1.897, 2.318,
];
const DRY_H: [f64; 10] = [
    0.459, 0.480, 0.560, 0.735, 1.008, 1.371, 1.818, 2.343, 2.945, 3.640,
];
const DRY_V: [f64; 10] = [
    0.672, 0.686, 0.745, 0.884, 1.121, 1.457, 1.883, 2.394, 2.985, 3.649,
];
/// Torsion, Table 5.6 (Table 5.5's first torsion value 2.313 Hz is a misprint: torsion
/// has no added mass, and every other torsion frequency is the same wet and dry).
const THESIS_T: [f64; 10] = [
    1.898, 3.602, 5.347, 7.104, 8.865, 10.628, 12.392, 14.157, 15.923, 17.699,
];

#[test]
fn section_reproduces_table_5_3_within_2_percent() {
    let t = Tunnel::new(TunnelParams::default()).unwrap();
    let c = t.calculated();
    // independent: rings 7.75 / 8.95 / 9.0 m
    let (r1, r2, r3): (f64, f64, f64) = (7.75, 8.95, 9.0);
    let ic = PI / 4.0 * (r2.powi(4) - r1.powi(4));
    let is = PI / 4.0 * (r3.powi(4) - r2.powi(4));
    let ac = PI * (r2 * r2 - r1 * r1);
    let as_ = PI * (r3 * r3 - r2 * r2);
    assert!(
        (ac - 62.96).abs() < 0.01 && (as_ - 2.82).abs() < 0.01,
        "Table 5.2 with the columns swapped back"
    );
    assert!(rel(c.ei, 30e9 * ic + 210e9 * is).abs() < 1e-12);
    assert!(rel(c.gj, 2.0 * (13e9 * ic + 81e9 * is)).abs() < 1e-12);
    let w = (2400.0 * ac + 7500.0 * as_) * 9.81;
    let b = 1000.0 * 9.81 * PI * 81.0;
    assert!(rel(c.weight, w).abs() < 1e-12 && rel(c.buoyancy, b).abs() < 1e-12);
    for (name, got, table) in [
        ("EI", c.ei, 9e13),
        ("GJ", c.gj, 7.6e13),
        ("weight", c.weight, 1.69e6),
        ("buoyancy", c.buoyancy, 2.5e6),
        ("BWR", c.bwr, 1.48),
    ] {
        println!(
            "{name}: {got:.4e} vs Table 5.3 {table:.3e} ({:+.2} %)",
            100.0 * rel(got, table)
        );
        assert!(rel(got, table).abs() < 0.02, "{name}");
    }
}

/// Station heave stiffness of the default layout from B.8 / B.16 (the pretension's
/// geometric part, 0.1 %, left out here), inclined at odd multiples of 50 m.
fn heave_stations(l: f64) -> Vec<(f64, f64)> {
    let th = 45f64.to_radians();
    let lc = 111.0 / th.cos();
    let mut v = Vec::new();
    let mut i = 1;
    while (i as f64) * 50.0 < l - 1e-9 {
        let k = if i % 2 == 1 {
            4.0 * EA / lc * th.cos().powi(2)
        } else {
            2.0 * EA / 111.0
        };
        v.push((i as f64 * 50.0, k));
        i += 1;
    }
    v
}

fn modal_k(stations: &[(f64, f64)], ei: f64, l: f64, n: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |a, b| {
        let (ka, kb) = ((a + 1) as f64 * PI / l, (b + 1) as f64 * PI / l);
        let mut s: f64 = stations
            .iter()
            .map(|(x, k)| k * (ka * x).sin() * (kb * x).sin())
            .sum();
        if a == b {
            s += ei * ka.powi(4) * l / 2.0;
        }
        s
    })
}

#[test]
fn static_heave_of_the_thesis_preset() {
    let t = Tunnel::new(TunnelParams::default()).unwrap();
    let c = t.calculated();
    let l = 1000.0;
    let n = 10;
    let k = modal_k(&heave_stations(l), c.ei, l, n);
    let f = nalgebra::DVector::from_fn(n, |a, _| {
        let m = a + 1;
        if m % 2 == 1 {
            c.residual_buoyancy * 2.0 * l / (m as f64 * PI)
        } else {
            0.0
        }
    });
    let q = k.lu().solve(&f).unwrap();
    let mid: f64 = (0..n)
        .map(|a| q[a] * ((a + 1) as f64 * PI / 2.0).sin())
        .sum();
    println!(
        "static heave at midspan: {:.4} m (independent BOES solve {mid:.4} m; thesis Section 8.1: 0.26 m, {:+.1} %)",
        c.static_heave_midspan,
        100.0 * rel(c.static_heave_midspan, 0.26)
    );
    assert!(rel(c.static_heave_midspan, mid).abs() < 0.005);
    assert!(rel(c.static_heave_midspan, 0.26).abs() < 0.05);
    // the monitors start there
    assert!((t.monitors()[1].w_z - c.static_heave_midspan).abs() < 1e-12);
}

#[test]
fn uniform_load_on_the_smeared_foundation_is_q_over_kf_away_from_the_ends() {
    let p = TunnelParams {
        tunnel_support_model: SUPPORT_SMEARED,
        tunnel_n_modes_z: 40,
        ..Default::default()
    };
    let t = Tunnel::new(p).unwrap();
    let c = t.calculated();
    let l = 1000.0;
    let kf: f64 = heave_stations(l).iter().map(|s| s.1).sum::<f64>() / l;
    assert!(rel(c.kf_z, kf).abs() < 0.003, "k_f {} vs {kf}", c.kf_z);
    let q = c.residual_buoyancy;
    let w_mid = t.displacement_at(0.5 * l)[1];
    println!(
        "BOEF midspan {w_mid:.5} m vs q/k_f {:.5} m ({:+.3} %)",
        q / c.kf_z,
        100.0 * rel(w_mid, q / c.kf_z)
    );
    assert!(rel(w_mid, q / c.kf_z).abs() < 0.005);
    // the whole profile against the hinged-end boundary layers of a beam on an elastic
    // foundation, w = q/k (1 - e^{-bx} cos bx - e^{-b(L-x)} cos b(L-x)), b = (k/4EI)^(1/4)
    let b = (c.kf_z / (4.0 * c.ei)).powf(0.25);
    for i in 2..=8 {
        let x = l * i as f64 / 10.0;
        let xr = l - x;
        let w_ref =
            q / c.kf_z * (1.0 - (-b * x).exp() * (b * x).cos() - (-b * xr).exp() * (b * xr).cos());
        let w = t.displacement_at(x)[1];
        assert!(
            (w - w_ref).abs() < 0.005 * q / c.kf_z,
            "x = {x}: {w} vs {w_ref}"
        );
    }
    // Sato's relative stiffness (eq. 4.7) is far below 0.05: BOES and BOEF agree
    assert!(c.sato_kv_z < 0.05 && c.sato_kv_y < 0.05);
}

fn eig_hz(k: &DMatrix<f64>, m: f64) -> Vec<f64> {
    let e = SymmetricEigen::new(k / m);
    let mut f: Vec<f64> = e
        .eigenvalues
        .iter()
        .map(|v| v.sqrt() / (2.0 * PI))
        .collect();
    f.sort_by(|a, b| a.partial_cmp(b).unwrap());
    f
}

#[test]
fn sway_and_heave_frequencies_against_tables_5_5_and_5_6() {
    let t = Tunnel::new(TunnelParams::default()).unwrap();
    let c = t.calculated();
    let l = 1000.0;
    // independent heave eigenproblem (BOES, 10 modes)
    let kz = modal_k(&heave_stations(l), c.ei, l, 10);
    // sway: inclined stations 4 EA/l sin^2 (B.12) + vertical 2 T0/l (B.5) from the model's tensions
    let th = 45f64.to_radians();
    let sway: Vec<(f64, f64)> = t
        .stations()
        .iter()
        .map(|s| {
            let k: f64 = s
                .cables
                .iter()
                .map(|cb| {
                    let (sn, cs) = cb.angle.sin_cos();
                    cb.count * (cb.ea / cb.length * sn * sn + cb.t0 / cb.length * cs * cs)
                })
                .sum();
            (s.x, k)
        })
        .collect();
    assert!((t.stations()[0].cables[0].angle - th).abs() < 1e-12);
    let ky = modal_k(&sway, c.ei, l, 10);
    let m_wet = c.mass + c.added_mass;
    let cases = [
        (
            "sway wet",
            &c.freq_y_wet,
            eig_hz(&ky, m_wet * l / 2.0),
            WET_H,
        ),
        (
            "heave wet",
            &c.freq_z_wet,
            eig_hz(&kz, m_wet * l / 2.0),
            WET_V,
        ),
        (
            "sway dry",
            &c.freq_y_dry,
            eig_hz(&ky, c.mass * l / 2.0),
            DRY_H,
        ),
        (
            "heave dry",
            &c.freq_z_dry,
            eig_hz(&kz, c.mass * l / 2.0),
            DRY_V,
        ),
    ];
    for (name, model, indep, thesis) in cases {
        assert_eq!(model.len(), 10);
        let mut worst = 0.0f64;
        for i in 0..10 {
            let e = rel(model[i], thesis[i]);
            worst = worst.max(e.abs());
            println!(
                "{name} {:2}: model {:.4} Hz  independent {:.4}  thesis {:.3}  ({:+.2} %)",
                i + 1,
                model[i],
                indep[i],
                thesis[i],
                100.0 * e
            );
            assert!(
                rel(model[i], indep[i]).abs() < 0.005,
                "{name} mode {}: model vs independent",
                i + 1
            );
            assert!(
                e.abs() < 0.05,
                "{name} mode {}: {:.2} % from the thesis",
                i + 1,
                100.0 * e
            );
        }
        println!("{name}: worst {:.2} %", 100.0 * worst);
    }
}

#[test]
fn torsion_frequencies_from_the_section() {
    let t = Tunnel::new(TunnelParams::default()).unwrap();
    let c = t.calculated();
    let l = 1000.0;
    // independent: polar mass moment of the rings and the cables' torsional stiffness
    // (radial attachment: pendulum T0 R + geometric T0/l R^2 per cable)
    let (r1, r2, r3): (f64, f64, f64) = (7.75, 8.95, 9.0);
    let jm = 2400.0 * PI / 2.0 * (r2.powi(4) - r1.powi(4))
        + 7500.0 * PI / 2.0 * (r3.powi(4) - r2.powi(4));
    assert!(rel(c.torsional_inertia, jm).abs() < 1e-12);
    let r = 9.0;
    let tors: Vec<(f64, f64)> = t
        .stations()
        .iter()
        .map(|s| {
            (
                s.x,
                s.cables
                    .iter()
                    .map(|cb| cb.count * (cb.t0 * r + cb.t0 / cb.length * r * r))
                    .sum(),
            )
        })
        .collect();
    let k = DMatrix::from_fn(10, 10, |a, b| {
        let (ka, kb) = ((a + 1) as f64 * PI / l, (b + 1) as f64 * PI / l);
        let mut s: f64 = tors
            .iter()
            .map(|(x, k)| k * (ka * x).sin() * (kb * x).sin())
            .sum();
        if a == b {
            s += c.gj * ka * ka * l / 2.0;
        }
        s
    });
    let f = eig_hz(&k, jm * l / 2.0);
    for i in 0..10 {
        println!(
            "torsion {:2}: model {:.3} Hz  independent {:.3}  thesis {:.3}  (model/thesis {:.3})",
            i + 1,
            c.freq_phi[i],
            f[i],
            THESIS_T[i],
            c.freq_phi[i] / THESIS_T[i]
        );
        assert!(
            rel(c.freq_phi[i], f[i]).abs() < 0.01,
            "torsion mode {}",
            i + 1
        );
    }
    // The thesis' values follow from J_m = m (R_e^2 + R_i^2)/4 (half the polar moment)
    // and a cable torsional stiffness k_y R^2: check that reading of Table 5.6 here.
    let jm_thesis = c.mass * (r3 * r3 + r1 * r1) / 4.0;
    let kf_y = 1.424e6; // the sway foundation stiffness Tables 5.5/5.6 imply (docs)
    for (i, ft) in THESIS_T.iter().enumerate() {
        let kn = (i + 1) as f64 * PI / l;
        let fr = ((c.gj * kn * kn + kf_y * r * r) / jm_thesis).sqrt() / (2.0 * PI);
        assert!(
            rel(fr, *ft).abs() < 0.01,
            "thesis torsion {}: {fr} vs {ft}",
            i + 1
        );
    }
}
