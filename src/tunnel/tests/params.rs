//! Parameter validation and the load-case presets of Table 6.1.

use sft_tunnel::params::*;
use sft_tunnel::{Tunnel, TunnelParams};

#[test]
fn load_cases_of_table_6_1() {
    let expect = [
        (1, 5.0, 8.0, 0.0),
        (2, 4.5, 12.0, 0.0),
        (3, 0.0, 0.0, 1.0),
        (4, 0.0, 0.0, 1.5),
        (5, 5.0, 8.0, 1.0),
        (6, 4.5, 12.0, 1.0),
        (7, 5.0, 8.0, 1.5),
        (8, 4.5, 12.0, 1.5),
    ];
    for (n, h, t, v) in expect {
        let p = TunnelParams::load_case(n).unwrap();
        assert_eq!(p.current_speed, v, "LC{n}");
        if h > 0.0 {
            assert_eq!(
                (p.waves_type, p.waves_height, p.waves_period),
                (WAVES_REGULAR, h, t),
                "LC{n}"
            );
            assert_eq!(p.waves_direction_deg, 90.0);
        } else {
            assert_eq!(p.waves_type, WAVES_NONE);
        }
        p.validate().unwrap();
    }
    assert_eq!(TunnelParams::load_case(0).unwrap(), TunnelParams::default());
    assert_eq!(TunnelParams::load_case(9).unwrap_err().name, "load_case");
}

#[test]
fn refused_parameters_are_named_with_the_fmu_name() {
    type Edit = Box<dyn Fn(&mut TunnelParams)>;
    let cases: Vec<(&str, Edit)> = vec![
        ("tunnel.length", Box::new(|p| p.tunnel_length = -1.0)),
        ("tunnel.n_modes_z", Box::new(|p| p.tunnel_n_modes_z = 0)),
        (
            "tunnel.damping_ratio",
            Box::new(|p| p.tunnel_damping_ratio = 1.5),
        ),
        (
            "tunnel.support_model",
            Box::new(|p| p.tunnel_support_model = 7),
        ),
        ("tunnel.axis_depth", Box::new(|p| p.tunnel_axis_depth = 5.0)),
        ("water.depth", Box::new(|p| p.water_depth = 35.0)),
        (
            "waves.period",
            Box::new(|p| {
                p.waves_type = WAVES_REGULAR;
                p.waves_height = 2.0;
                p.waves_period = 0.0;
            }),
        ),
        (
            "waves.gamma",
            Box::new(|p| {
                p.waves_type = WAVES_JONSWAP;
                p.waves_height = 2.0;
                p.waves_gamma = 0.5;
            }),
        ),
        ("cables.n_inclined", Box::new(|p| p.cables_n_inclined = 3)),
        (
            "cables.layout_json",
            Box::new(|p| p.cables_layout = CABLES_JSON),
        ),
        ("irregularity.kind", Box::new(|p| p.irregularity_kind = 5)),
        (
            "monitors.x",
            Box::new(|p| p.monitors_x = "100, 2000".into()),
        ),
        ("monitors.x", Box::new(|p| p.monitors_x = "abc".into())),
        (
            "solver.max_substep",
            Box::new(|p| p.solver_max_substep = 0.0),
        ),
        ("profile.n_points", Box::new(|p| p.profile_n_points = 1)),
    ];
    for (name, f) in cases {
        let mut p = TunnelParams::default();
        f(&mut p);
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(!e.reason.is_empty());
        assert_eq!(Tunnel::new(p).unwrap_err().name, name);
    }
    // bad JSON is caught by Tunnel::new with the parameter's name
    let p = TunnelParams {
        cables_layout: CABLES_JSON,
        cables_layout_json: "{\"stations\": 3}".into(),
        ..Default::default()
    };
    assert_eq!(Tunnel::new(p).unwrap_err().name, "cables.layout_json");
}

#[test]
fn monitors_accept_metres_and_fractions_of_l() {
    let mut p = TunnelParams {
        tunnel_length: 30_000.0,
        tunnel_n_modes_z: 60,
        tunnel_n_modes_y: 60,
        tunnel_n_modes_phi: 20,
        monitors_x: "0.25L, 15000; 0.75 L".into(),
        ..Default::default()
    };
    let t = Tunnel::new(p.clone()).unwrap();
    let xs: Vec<f64> = t.monitors().iter().map(|m| m.x).collect();
    assert_eq!(xs, vec![7500.0, 15000.0, 22500.0]);
    p.monitors_x = String::new();
    let t = Tunnel::new(p).unwrap();
    let xs: Vec<f64> = t.monitors().iter().map(|m| m.x).collect();
    assert_eq!(xs, vec![7500.0, 15000.0, 22500.0]);
    // nothing assumes 1 km: 599 stations, static heave about the same as on 1 km
    assert_eq!(t.calculated().n_stations, 599);
    assert!((t.calculated().static_heave_midspan - 0.255).abs() < 0.02);
    assert_eq!(t.profile().x.len(), 41);
    assert_eq!(*t.profile().x.last().unwrap(), 30_000.0);
}
