//! Cable station stiffness against Appendix B (eqs. B.5, B.8, B.12, B.16), the
//! sway-torsion coupling of eq. 4.19, Table 5.4 and the JSON layout.

use sft_tunnel::cables::{parse_layout_json, Cable, Station};
use sft_tunnel::TunnelParams;
use std::f64::consts::PI;

const EA: f64 = 210e9 * PI * 0.25 * 0.25 / 4.0; // 250 mm steel cable
const R: f64 = 9.0;

fn station(cables: Vec<Cable>) -> Station {
    let mut s = Station {
        x: 500.0,
        cables,
        k: [[0.0; 3]; 3],
    };
    s.update_stiffness();
    s
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn vertical_pair_sway_and_heave_b5_b8() {
    let l = 111.0;
    let t0 = 2.0e7;
    // two vertical cables at the bottom of the tube
    let s = station(vec![Cable::new(0.0, EA, l, 0.0, R, 2.0, Some(t0))]);
    // B.5: k_y = 2 T0 / L ; B.8: k_z = 2 EA / L
    assert!(
        close(s.k[0][0], 2.0 * t0 / l, 1e-12),
        "k_y {} vs B.5 {}",
        s.k[0][0],
        2.0 * t0 / l
    );
    assert!(
        close(s.k[1][1], 2.0 * EA / l, 1e-12),
        "k_z {} vs B.8 {}",
        s.k[1][1],
        2.0 * EA / l
    );
    assert!(s.k[0][1].abs() < 1e-9 * s.k[1][1]);
    // B.4 in full: the second term vanishes for small dy
    let dy: f64 = 1e-3;
    let b4 =
        2.0 * t0 / (dy * dy + l * l).sqrt() + 2.0 * EA / l * (1.0 - l / (dy * dy + l * l).sqrt());
    assert!(close(s.k[0][0], b4, 1e-6));
}

#[test]
fn inclined_pair_sway_and_heave_b12_b16() {
    for deg in [15.0f64, 30.0, 45.0, 60.0] {
        let th = deg.to_radians();
        let l = 111.0 / th.cos();
        // Appendix B neglects the pretension's transverse stiffness: T0 = 0 there.
        let s = station(vec![
            Cable::new(th, EA, l, th, R, 1.0, Some(0.0)),
            Cable::new(-th, EA, l, -th, R, 1.0, Some(0.0)),
        ]);
        let b12 = 2.0 * EA / l * th.sin().powi(2);
        let b16 = 2.0 * EA / l * th.cos().powi(2);
        assert!(
            close(s.k[0][0], b12, 1e-12),
            "{deg} deg: k_y {} vs B.12 {b12}",
            s.k[0][0]
        );
        assert!(
            close(s.k[1][1], b16, 1e-12),
            "{deg} deg: k_z {} vs B.16 {b16}",
            s.k[1][1]
        );
        assert!(
            s.k[0][1].abs() < 1e-9 * b12,
            "a symmetric pair does not couple y and z"
        );
        // radially attached: no sway-torsion coupling without pretension
        assert!(s.k[0][2].abs() < 1e-6 * b12 * R);
        // with pretension: the geometric terms 2 T0/l cos^2 and 2 T0/l sin^2 add
        let t0 = 1.4e7;
        let s = station(vec![
            Cable::new(th, EA, l, th, R, 1.0, Some(t0)),
            Cable::new(-th, EA, l, -th, R, 1.0, Some(t0)),
        ]);
        assert!(close(
            s.k[0][0],
            b12 + 2.0 * t0 / l * th.cos().powi(2),
            1e-12
        ));
        assert!(close(
            s.k[1][1],
            b16 + 2.0 * t0 / l * th.sin().powi(2),
            1e-12
        ));
        // radial: torsion only from the pretension, T0/l R^2 + T0 R per cable;
        // coupling T0/l R cos(theta) per cable
        assert!(close(s.k[2][2], 2.0 * (t0 / l * R * R + t0 * R), 1e-12));
        assert!(close(s.k[0][2], 2.0 * t0 / l * R * th.cos(), 1e-12));
    }
}

#[test]
fn bottom_attachment_gives_the_thesis_sway_torsion_coupling() {
    // Cables attached at the bottom point: the attachment moves by w_y + R phi, so
    // k_y,phi = k_y R and k_phi = k_y R^2 (eq. 4.19, D.5g, D.7e: k_phi / R = k_y R),
    // plus the pretension's pendulum stiffness sum T0 R cos(theta).
    let th = 45f64.to_radians();
    let l = 111.0 / th.cos();
    let t0 = 1.0e7;
    let s = station(vec![
        Cable::new(th, EA, l, 0.0, R, 2.0, Some(t0)),
        Cable::new(-th, EA, l, 0.0, R, 2.0, Some(t0)),
    ]);
    let ky = s.k[0][0];
    assert!(
        close(s.k[0][2], ky * R, 1e-12),
        "k_y,phi {} vs k_y R {}",
        s.k[0][2],
        ky * R
    );
    assert!(close(s.k[2][0], ky * R, 1e-12));
    let pendulum = 4.0 * t0 * R * th.cos();
    assert!(
        close(s.k[2][2], ky * R * R + pendulum, 1e-12),
        "k_phi {} vs k_y R^2 + pendulum",
        s.k[2][2]
    );
    assert!(
        s.k[1][2].abs() < 1e-9 * s.k[1][1] * R,
        "symmetric: no heave-torsion coupling"
    );
    // a single inclined cable couples heave and sway: k_yz = -EA/l sin cos (+ T0/l sin cos)
    let one = station(vec![Cable::new(th, EA, l, th, R, 1.0, Some(0.0))]);
    assert!(close(one.k[0][1], -EA / l * th.sin() * th.cos(), 1e-12));
}

#[test]
fn table_5_4_rows_are_two_pairs_of_cables() {
    // Table 5.4: theta 0, L_c 111 m, k_z 3.71e8; theta 45, L_c 156.98, k_y = k_z = 1.31e8.
    // Both are 4 EA/L (cos^2, sin^2): two pairs. Eq. 4.4 (2 EA/l) is one pair: 1.857e8.
    let kz0 = 4.0 * EA / 111.0;
    assert!(close(kz0, 3.71e8, 0.005), "{kz0}");
    let l45 = 111.0 / 45f64.to_radians().cos();
    assert!(close(l45, 156.98, 1e-4));
    let k45 = 4.0 * EA / l45 * 0.5;
    assert!(close(k45, 1.31e8, 0.005), "{k45}");
    // Section 6.3 quotes 6.57e7 N/m at 45 deg (one pair) and 6.97e7 at 60 deg:
    assert!(close(2.0 * EA / l45 * 0.5, 6.57e7, 0.002));
    let l60 = 111.0 / 60f64.to_radians().cos();
    assert!(close(2.0 * EA / l60 * 0.75, 6.97e7, 0.002));
}

#[test]
fn json_layout_parses_stations_and_patterns() {
    let p = TunnelParams::default();
    let json = r#"{
        "stations": [
            { "x": 200.0, "cables": [ { "angle_deg": 0, "EA": 1.0e10, "length": 111.0, "count": 2, "pretension": 2e7 } ] }
        ],
        "pattern": { "start": 100.0, "spacing": 200.0, "end": 900.0,
            "groups": [ [ { "angle_deg": 45, "diameter": 0.25, "count": 2 },
                          { "angle_deg": -45, "diameter": 0.25, "count": 2 } ] ] }
    }"#;
    let st = parse_layout_json(json, &p).unwrap();
    let xs: Vec<f64> = st.iter().map(|s| s.x).collect();
    assert_eq!(xs, vec![100.0, 200.0, 300.0, 500.0, 700.0, 900.0]);
    // the explicit station: B.8
    assert!(close(st[1].k[1][1], 2.0 * 1.0e10 / 111.0, 1e-12));
    // the pattern: anchor on the seabed (150 m), radial attachment at 45 deg:
    // vertical drop = 150 - 30 - 9 cos 45 ; l = drop / cos 45
    let drop = 150.0 - 30.0 - 9.0 * 45f64.to_radians().cos();
    let l = drop / 45f64.to_radians().cos();
    assert!(close(st[0].cables[0].length, l, 1e-12));
    assert!(
        close(st[0].k[0][0], 4.0 * EA / l * 0.5, 1e-9),
        "pretension absent: computed later (0 now)"
    );
    // a bare array is a station list
    let st =
        parse_layout_json(r#"[{"x": 10, "cables": [{"EA": 1e9, "length": 100}]}]"#, &p).unwrap();
    assert_eq!(st.len(), 1);
}

#[test]
fn json_layout_errors_name_the_parameter_and_the_problem() {
    let p = TunnelParams::default();
    let cases = [
        ("not json", "not valid JSON"),
        (
            r#"{"stations": [{"x": 1200, "cables": [{"EA": 1e9, "length": 100}]}]}"#,
            "strictly inside",
        ),
        (
            r#"{"stations": [{"x": 100, "cables": [{"EA": 1e9, "lenght": 100}]}]}"#,
            "lenght",
        ),
        (
            r#"{"stations": [{"x": 100, "cables": [{"length": 100}]}]}"#,
            "EA",
        ),
        (
            r#"{"stations": [{"x": 100, "cables": [{"EA": 1e9, "angle_deg": 95}]}]}"#,
            "angle_deg",
        ),
        (
            r#"{"stations": [{"x": 100, "cables": [{"EA": 1e9, "anchor_depth": 20}]}]}"#,
            "anchor_depth",
        ),
    ];
    for (json, needle) in cases {
        let e = parse_layout_json(json, &p).unwrap_err();
        assert_eq!(e.name, "cables.layout_json");
        assert!(
            e.reason.contains(needle),
            "'{}' should mention '{needle}'",
            e.reason
        );
    }
}
