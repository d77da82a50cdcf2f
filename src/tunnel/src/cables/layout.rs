//! Where the cable stations are: the thesis pattern, or the JSON layout of
//! `cables.layout_json`.
//!
//! # JSON layout schema (`cables.layout_json`; also docs/tunnel-cables.md)
//!
//! ```json
//! {
//!   "stations": [
//!     { "x": 50.0, "cables": [
//!         { "angle_deg": 45.0, "diameter": 0.25, "count": 2 },
//!         { "angle_deg": -45.0, "diameter": 0.25, "count": 2 } ] },
//!     { "x": 100.0, "cables": [ { "angle_deg": 0.0, "EA": 1.03e10, "length": 111.0, "count": 2 } ] }
//!   ],
//!   "pattern": {
//!     "start": 50.0, "spacing": 50.0, "end": 950.0,
//!     "groups": [
//!       [ { "angle_deg": 45.0, "diameter": 0.25, "count": 2 }, { "angle_deg": -45.0, "diameter": 0.25, "count": 2 } ],
//!       [ { "angle_deg": 0.0, "diameter": 0.25, "count": 2 } ]
//!     ]
//!   }
//! }
//! ```
//!
//! Top level: an object with `stations` (explicit list) and/or `pattern` (stations at
//! `start + i spacing` up to `end`, default `L - spacing/2`, cycling through `groups`), or a
//! bare array, read as `stations`. Stations must lie strictly inside (0, L); two stations
//! at the same x are merged. Each cable object:
//!
//! | key | unit | default | meaning |
//! |---|---|---|---|
//! | `angle_deg` | deg | 0 | inclination from the vertical in the y-z plane; + : anchor towards +y |
//! | `EA` | N | - | axial stiffness; or give `diameter` (m) and `E` (Pa, default 210e9) |
//! | `diameter` | m | - | solid circular cable of that diameter |
//! | `E` | Pa | 210e9 | Young's modulus used with `diameter` |
//! | `length` | m | from `anchor_depth` | cable length, attachment to anchor |
//! | `anchor_depth` | m | `water.depth` | depth of the anchor below the surface |
//! | `pretension` | N | computed | tension in the static equilibrium |
//! | `attach_deg` | deg | `angle_deg` | attachment point on the circumference, from the bottom towards +y (radial: the cable's line passes through the axis) |
//! | `count` | - | 1 | number of identical cables |
//!
//! Unknown keys are refused (a typo is an error, not a silently ignored value).

use serde::Deserialize;

use super::{Cable, Station};
use crate::params::{ParamError, TunnelParams, CABLES_JSON, CABLES_NONE, CABLES_PATTERN};
use crate::fmu::md::names;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CableSpec {
    #[serde(default)]
    angle_deg: Option<f64>,
    #[serde(default, rename = "EA")]
    ea: Option<f64>,
    #[serde(default)]
    diameter: Option<f64>,
    #[serde(default, rename = "E")]
    e: Option<f64>,
    #[serde(default)]
    length: Option<f64>,
    #[serde(default)]
    anchor_depth: Option<f64>,
    #[serde(default)]
    pretension: Option<f64>,
    #[serde(default)]
    attach_deg: Option<f64>,
    #[serde(default)]
    count: Option<u32>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StationSpec {
    x: f64,
    cables: Vec<CableSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PatternSpec {
    #[serde(default)]
    start: Option<f64>,
    spacing: f64,
    #[serde(default)]
    end: Option<f64>,
    groups: Vec<Vec<CableSpec>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LayoutSpec {
    #[serde(default)]
    stations: Vec<StationSpec>,
    #[serde(default)]
    pattern: Option<PatternSpec>,
}

/// Geometry needed to turn cable specs into cables.
struct Geo {
    r: f64,
    axis_depth: f64,
    water_depth: f64,
}

const JSON: &str = names::CABLES_LAYOUT_JSON;

fn cable_from_spec(s: &CableSpec, g: &Geo, where_: &str) -> Result<Cable, ParamError> {
    let err = |msg: String| ParamError::new(JSON, format!("{where_}: {msg}"));
    let angle_deg = s.angle_deg.unwrap_or(0.0);
    if !(angle_deg.is_finite() && angle_deg.abs() < 89.0) {
        return Err(err(format!(
            "angle_deg = {angle_deg} must be within (-89, 89)"
        )));
    }
    let angle = angle_deg.to_radians();
    let ea = match (s.ea, s.diameter) {
        (Some(ea), None) => ea,
        (None, Some(d)) => {
            if !(d.is_finite() && d > 0.0) {
                return Err(err(format!("diameter = {d} must be > 0")));
            }
            let e = s.e.unwrap_or(210e9);
            if !(e.is_finite() && e > 0.0) {
                return Err(err(format!("E = {e} must be > 0")));
            }
            e * std::f64::consts::PI * d * d / 4.0
        }
        (Some(_), Some(_)) => return Err(err("give either EA or diameter, not both".into())),
        (None, None) => return Err(err("needs EA (N) or diameter (m)".into())),
    };
    if !(ea.is_finite() && ea > 0.0) {
        return Err(err(format!("EA = {ea} must be > 0")));
    }
    let attach_deg = s.attach_deg.unwrap_or(angle_deg);
    if !attach_deg.is_finite() {
        return Err(err(format!("attach_deg = {attach_deg} must be finite")));
    }
    let attach = attach_deg.to_radians();
    let z_a = -g.r * attach.cos();
    let length = match (s.length, s.anchor_depth) {
        (Some(l), None) => l,
        (None, a) => {
            let anchor = a.unwrap_or(g.water_depth);
            let drop = anchor - g.axis_depth + z_a;
            if !(drop.is_finite() && drop > 0.0) {
                return Err(err(format!(
                    "anchor_depth = {anchor} m is not below the attachment point ({} m deep)",
                    g.axis_depth - z_a
                )));
            }
            drop / angle.cos()
        }
        (Some(_), Some(_)) => {
            return Err(err("give either length or anchor_depth, not both".into()))
        }
    };
    if !(length.is_finite() && length > 0.0) {
        return Err(err(format!("length = {length} must be > 0")));
    }
    if let Some(t) = s.pretension {
        if !(t.is_finite() && t >= 0.0) {
            return Err(err(format!("pretension = {t} must be >= 0")));
        }
    }
    let count = s.count.unwrap_or(1);
    if count == 0 {
        return Err(err("count = 0: leave the cable out instead".into()));
    }
    Ok(Cable::new(
        angle,
        ea,
        length,
        attach,
        g.r,
        count as f64,
        s.pretension,
    ))
}

/// A station at x (its stiffness set by [`merge`]).
fn new_station(x: f64, cables: Vec<Cable>) -> Station {
    Station {
        x,
        cables,
        k: [[0.0; 3]; 3],
    }
}

/// Parses a JSON layout (schema in the module doc) for a tunnel of length `l`.
pub fn parse_layout_json(json: &str, p: &TunnelParams) -> Result<Vec<Station>, ParamError> {
    let l = p.tunnel_length;
    let g = Geo {
        r: 0.5 * p.outer_diameter(),
        axis_depth: p.tunnel_axis_depth,
        water_depth: p.water_depth,
    };
    let spec = read_spec(json)?;
    let mut stations = Vec::new();
    for (i, st) in spec.stations.iter().enumerate() {
        stations.push(explicit_station(i, st, &g, l)?);
    }
    if let Some(pat) = &spec.pattern {
        pattern_stations(pat, &g, l, &mut stations)?;
    }
    Ok(merge(stations, l))
}

/// The layout object, or a bare array read as its `stations`.
fn read_spec(json: &str) -> Result<LayoutSpec, ParamError> {
    let value: serde_json::Value = serde_json::from_str(json)
        .map_err(|e| ParamError::new(JSON, format!("is not valid JSON: {e}")))?;
    if value.is_array() {
        let stations: Vec<StationSpec> = serde_json::from_value(value).map_err(|e| {
            ParamError::new(JSON, format!("does not match the station list schema: {e}"))
        })?;
        Ok(LayoutSpec {
            stations,
            pattern: None,
        })
    } else {
        serde_json::from_value(value)
            .map_err(|e| ParamError::new(JSON, format!("does not match the layout schema: {e}")))
    }
}

/// Station `i` of the explicit list.
fn explicit_station(i: usize, st: &StationSpec, g: &Geo, l: f64) -> Result<Station, ParamError> {
    if !(st.x.is_finite() && st.x > 0.0 && st.x < l) {
        return Err(ParamError::new(
            JSON,
            format!(
                "station {i}: x = {} must lie strictly inside (0, {l}) m",
                st.x
            ),
        ));
    }
    let mut cs = Vec::new();
    for (j, c) in st.cables.iter().enumerate() {
        cs.push(cable_from_spec(
            c,
            g,
            &format!("station {i} (x = {}), cable {j}", st.x),
        )?);
    }
    Ok(new_station(st.x, cs))
}

/// The start of a pattern and its number of intervals, checked.
fn pattern_range(pat: &PatternSpec, l: f64) -> Result<(f64, f64), ParamError> {
    if !(pat.spacing.is_finite() && pat.spacing > 0.0) {
        return Err(ParamError::new(
            JSON,
            format!("pattern.spacing = {} must be > 0", pat.spacing),
        ));
    }
    if pat.groups.is_empty() {
        return Err(ParamError::new(JSON, "pattern.groups is empty"));
    }
    let start = pat.start.unwrap_or(pat.spacing);
    let end = pat.end.unwrap_or(l - 0.5 * pat.spacing);
    if !(start.is_finite() && start > 0.0 && start < l) {
        return Err(ParamError::new(
            JSON,
            format!("pattern.start = {start} must lie inside (0, {l})"),
        ));
    }
    if !(end.is_finite() && end < l) {
        return Err(ParamError::new(
            JSON,
            format!("pattern.end = {end} must be < {l}"),
        ));
    }
    let n = ((end - start) / pat.spacing + 1e-9).floor();
    if n > 2.0e5 {
        return Err(ParamError::new(
            JSON,
            "pattern gives more than 200000 stations",
        ));
    }
    Ok((start, n))
}

/// Appends the stations of a pattern, cycling through its groups.
fn pattern_stations(
    pat: &PatternSpec,
    g: &Geo,
    l: f64,
    stations: &mut Vec<Station>,
) -> Result<(), ParamError> {
    let (start, n) = pattern_range(pat, l)?;
    let mut groups = Vec::new();
    for (gi, grp) in pat.groups.iter().enumerate() {
        let mut cs = Vec::new();
        for (j, c) in grp.iter().enumerate() {
            cs.push(cable_from_spec(
                c,
                g,
                &format!("pattern group {gi}, cable {j}"),
            )?);
        }
        groups.push(cs);
    }
    let n = if n < 0.0 { -1 } else { n as i64 };
    for i in 0..=n {
        let x = start + i as f64 * pat.spacing;
        stations.push(new_station(x, groups[i as usize % groups.len()].clone()));
    }
    Ok(())
}

/// The thesis pattern (Sections 1.2.4, 5.3, Table 5.4, docs/tunnel-model.md): stations
/// every `cables.spacing` from x = spacing, alternating an inclined group
/// (`cables.n_inclined` cables, half at +theta, half at -theta) and a vertical group
/// (`cables.n_vertical` cables); all attached radially; lengths as in Table 5.4,
/// `L_c = (water depth - axis depth - R_e)/cos theta` (measured from the tube bottom).
pub fn pattern_layout(p: &TunnelParams) -> Vec<Station> {
    let r = 0.5 * p.outer_diameter();
    let ea = p.cables_youngs_modulus * std::f64::consts::PI * p.cables_diameter.powi(2) / 4.0;
    let drop = p.water_depth - p.tunnel_axis_depth - r;
    let th = p.cables_inclination_deg.to_radians();
    let pre = if p.cables_pretension > 0.0 {
        Some(p.cables_pretension)
    } else {
        None
    };
    let inclined = {
        let half = (p.cables_n_inclined / 2) as f64;
        let l = drop / th.cos();
        let mut v = Vec::new();
        if half > 0.0 {
            v.push(Cable::new(th, ea, l, th, r, half, pre));
            v.push(Cable::new(-th, ea, l, -th, r, half, pre));
        }
        v
    };
    let vertical = if p.cables_n_vertical > 0 {
        vec![Cable::new(
            0.0,
            ea,
            drop,
            0.0,
            r,
            p.cables_n_vertical as f64,
            pre,
        )]
    } else {
        Vec::new()
    };
    let s = p.cables_spacing;
    let l = p.tunnel_length;
    let mut stations = Vec::new();
    let mut i = 1usize;
    loop {
        let x = i as f64 * s;
        if x >= l - 1e-9 * l {
            break;
        }
        let first_inclined = p.cables_first_group == 0;
        let is_inclined = (i % 2 == 1) == first_inclined;
        let cs = if is_inclined {
            inclined.clone()
        } else {
            vertical.clone()
        };
        if !cs.is_empty() {
            stations.push(new_station(x, cs));
        }
        i += 1;
    }
    merge(stations, l)
}

/// Sorts the stations by x and merges stations closer than 1e-9 L.
fn merge(mut stations: Vec<Station>, l: f64) -> Vec<Station> {
    stations.sort_by(|a, b| a.x.partial_cmp(&b.x).unwrap_or(std::cmp::Ordering::Equal));
    let mut out: Vec<Station> = Vec::new();
    for s in stations {
        if let Some(last) = out.last_mut() {
            if (s.x - last.x).abs() <= 1e-9 * l {
                last.cables.extend(s.cables);
                continue;
            }
        }
        out.push(s);
    }
    out.retain(|s| !s.cables.is_empty());
    for s in &mut out {
        s.update_stiffness();
    }
    out
}

/// The layout the parameters ask for.
pub fn build_layout(p: &TunnelParams) -> Result<Vec<Station>, ParamError> {
    match p.cables_layout {
        CABLES_NONE => Ok(Vec::new()),
        CABLES_PATTERN => Ok(pattern_layout(p)),
        CABLES_JSON => parse_layout_json(&p.cables_layout_json, p),
        other => Err(ParamError::new(
            names::CABLES_LAYOUT,
            format!("= {other} is unknown"),
        )),
    }
}
