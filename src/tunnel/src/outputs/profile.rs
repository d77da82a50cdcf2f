//! The profile along the tunnel: displacements and bending moments on an even grid
//! (DST synthesis), the ends (hinged) zero, with running extremes.

use std::f64::consts::PI;

use super::{OutputScratch, ProfileOutputs};
use crate::derived::Derived;
use crate::model::{State, Tunnel};

/// The five fields at the interior grid points into `sc.prof`: w_y, w_z, phi and the
/// curvature sums whose `EI` multiple is the moment.
fn synthesise(d: &Derived, st: &State, sc: &mut OutputScratch) {
    let lay = d.lay;
    let (l, ei) = (d.l, d.section.ei);
    let [p0, p1, p2, p3, p4] = &mut sc.prof;
    let [c0, c1] = &mut sc.pc;
    for (f, c) in [(0, &mut *c0), (1, &mut *c1)] {
        for (i, ci) in c[..lay.n[f]].iter_mut().enumerate() {
            let k = (i + 1) as f64 * PI / l;
            *ci = ei * k * k * st.u[lay.off[f] + i];
        }
    }
    d.profile.synth5(
        [
            &st.u[lay.range(0)],
            &st.u[lay.range(1)],
            &st.u[lay.range(2)],
            &c0[..lay.n[0]],
            &c1[..lay.n[1]],
        ],
        [p0, p1, p2, p3, p4],
        &mut sc.pg,
    );
}

/// Copies the interior values into the profile (ends zero), sized afresh on `reset`.
fn store(pr: &mut ProfileOutputs, d: &Derived, sc: &OutputScratch, reset: bool) {
    let np = d.profile.points();
    let npts = np + 2;
    if reset || pr.x.len() != npts {
        *pr = ProfileOutputs {
            x: d.profile_x.clone(),
            ..Default::default()
        };
        for v in [
            &mut pr.w_y,
            &mut pr.w_z,
            &mut pr.phi,
            &mut pr.m_y,
            &mut pr.m_z,
        ] {
            *v = vec![0.0; npts];
        }
    }
    let dst = [
        &mut pr.w_y,
        &mut pr.w_z,
        &mut pr.phi,
        &mut pr.m_y,
        &mut pr.m_z,
    ];
    for (s, dv) in sc.prof.iter().zip(dst) {
        dv[0] = 0.0;
        dv[npts - 1] = 0.0;
        dv[1..npts - 1].copy_from_slice(&s[..np]);
    }
}

/// The running extremes: restarted on `reset` (or a new size), else widened.
fn extremes(pr: &mut ProfileOutputs, reset: bool) {
    let fields = [
        (&pr.w_y, &mut pr.w_y_min, &mut pr.w_y_max),
        (&pr.w_z, &mut pr.w_z_min, &mut pr.w_z_max),
        (&pr.phi, &mut pr.phi_min, &mut pr.phi_max),
        (&pr.m_y, &mut pr.m_y_min, &mut pr.m_y_max),
        (&pr.m_z, &mut pr.m_z_min, &mut pr.m_z_max),
    ];
    let restart = reset || fields[0].1.len() != fields[0].0.len();
    for (v, lo, hi) in fields {
        if restart {
            lo.clone_from(v);
            hi.clone_from(v);
        } else {
            for ((x, l), h) in v.iter().zip(lo.iter_mut()).zip(hi.iter_mut()) {
                *l = l.min(*x);
                *h = h.max(*x);
            }
        }
    }
}

impl Tunnel {
    pub(super) fn update_profile(&mut self, d: &Derived, reset: bool) {
        synthesise(d, &self.state, &mut self.sc.out);
        let pr = &mut self.out.profile;
        store(pr, d, &self.sc.out, reset);
        extremes(pr, reset);
    }
}
