//! Monitor stations: where they are (`monitors.x`) and the response there.

use crate::derived::Derived;
use crate::model::Tunnel;
use crate::outputs::MonitorOutputs;
use crate::params::ParamError;
use crate::fmu::md::names;

/// Parses `monitors.x` (see [`crate::TunnelParams::monitors_x`]).
pub fn parse_monitors(s: &str, l: f64) -> Result<Vec<f64>, ParamError> {
    let name = names::MONITORS_X;
    if s.trim().is_empty() {
        return Ok(vec![0.25 * l, 0.5 * l, 0.75 * l]);
    }
    let mut out = Vec::new();
    // tokens separated by commas, semicolons or blanks; a lone "L" belongs to the number before
    let mut items: Vec<String> = Vec::new();
    for tok in s
        .split([',', ';', ' ', '\t'])
        .map(str::trim)
        .filter(|t| !t.is_empty())
    {
        match (tok, items.last_mut()) {
            ("L" | "l", Some(last)) if !last.ends_with(['L', 'l']) => last.push('L'),
            _ => items.push(tok.to_string()),
        }
    }
    for item in items.iter().map(String::as_str) {
        let (num, frac) = match item.strip_suffix(['L', 'l']) {
            Some(n) => (n.trim(), true),
            None => (item, false),
        };
        let v: f64 = num.parse().map_err(|_| {
            ParamError::new(
                name,
                format!("'{item}' is not a number (m) or a fraction of L like '0.25L'"),
            )
        })?;
        let x = if frac { v * l } else { v };
        if !(x.is_finite() && (0.0..=l).contains(&x)) {
            return Err(ParamError::new(
                name,
                format!("'{item}' gives x = {x} m, outside [0, {l}] m"),
            ));
        }
        out.push(x);
    }
    if out.len() > 4096 {
        return Err(ParamError::new(name, "lists more than 4096 monitors"));
    }
    Ok(out)
}

impl Tunnel {
    /// Displacements, velocities, accelerations, moments and torque at the monitors.
    pub(super) fn update_monitors(&mut self, d: &Derived) {
        let lay = d.lay;
        let st = &self.state;
        let (ei, gj) = (d.section.ei, d.section.gj);
        let mut mons = std::mem::take(&mut self.out.monitors);
        mons.resize(d.monitors_x.len(), MonitorOutputs::default());
        for ((m, &x), slot) in mons.iter_mut().zip(&d.monitors_x).zip(&d.monitors_trig) {
            let mut acc = [[0.0f64; 5]; 3]; // u, v, a, curvature sum, slope sum
            for (f, af) in acc.iter_mut().enumerate() {
                let r = lay.range(f);
                let (u, v, a) = (&st.u[r.clone()], &st.v[r.clone()], &st.a[r]);
                for i in 0..lay.n[f] {
                    let (s, c, k) = (slot.s[i], slot.c[i], d.kn[i]);
                    af[0] += u[i] * s;
                    af[1] += v[i] * s;
                    af[2] += a[i] * s;
                    af[3] += u[i] * (k * k * s);
                    af[4] += u[i] * (k * c);
                }
            }
            *m = MonitorOutputs {
                x,
                w_y: acc[0][0],
                w_z: acc[1][0],
                phi: acc[2][0],
                v_y: acc[0][1],
                v_z: acc[1][1],
                v_phi: acc[2][1],
                a_y: acc[0][2],
                a_z: acc[1][2],
                a_phi: acc[2][2],
                m_y: ei * acc[0][3],
                m_z: ei * acc[1][3],
                torque: gj * acc[2][4],
            };
        }
        self.out.monitors = mons;
    }
}
