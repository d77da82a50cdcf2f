//! The modal basis: how the unknowns `[y | z | phi]` are laid out, and the sines and
//! cosines of `n pi x / L` at a point (by rotation, the same arithmetic everywhere so that
//! every evaluation of a field at a point gives the same bits).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Mode counts and offsets of the three fields (sway y, heave z, torsion phi) in the
/// stacked modal vector.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Layout {
    pub(crate) n: [usize; 3],
    pub(crate) off: [usize; 3],
    pub(crate) ntot: usize,
    pub(crate) nmax: usize,
}

impl Layout {
    pub(crate) fn new(ny: usize, nz: usize, np: usize) -> Layout {
        Layout {
            n: [ny, nz, np],
            off: [0, ny, ny + nz],
            ntot: ny + nz + np,
            nmax: ny.max(nz).max(np),
        }
    }

    /// Indices of field `f` (0 y, 1 z, 2 phi) in the modal vector.
    pub(crate) fn range(&self, f: usize) -> std::ops::Range<usize> {
        self.off[f]..self.off[f] + self.n[f]
    }

    /// Field values (w_y, w_z, phi) at x of the modal vector `u` (tunnel length `l`).
    pub(crate) fn eval_at(&self, u: &[f64], x: f64, l: f64) -> [f64; 3] {
        let mut r = [0.0; 3];
        let mut sc = SinCos::new(x, l);
        for n in 0..self.nmax {
            let (s, _) = sc.next();
            for (f, rf) in r.iter_mut().enumerate() {
                if n < self.n[f] {
                    *rf += u[self.off[f] + n] * s;
                }
            }
        }
        r
    }
}

/// Sines and cosines of n pi x/L, n = 1.., by rotation.
pub(crate) struct SinCos {
    s1: f64,
    c1: f64,
    s: f64,
    c: f64,
}

impl SinCos {
    pub(crate) fn new(x: f64, l: f64) -> SinCos {
        let (s1, c1) = (PI * x / l).sin_cos();
        SinCos {
            s1,
            c1,
            s: s1,
            c: c1,
        }
    }

    /// Current (sin, cos) and advance to the next n.
    #[inline(always)]
    pub(crate) fn next(&mut self) -> (f64, f64) {
        let r = (self.s, self.c);
        let ns = self.s * self.c1 + self.c * self.s1;
        self.c = self.c * self.c1 - self.s * self.s1;
        self.s = ns;
        r
    }
}

/// Trig of one point (a contact at its last evaluated position, a monitor):
/// `s[n-1] = sin(n pi x/L)`, `c` cos; `active` when x lies on the tunnel.
#[derive(Clone, Default)]
pub(crate) struct TrigSlot {
    pub(crate) x: f64,
    pub(crate) active: bool,
    pub(crate) s: Vec<f64>,
    pub(crate) c: Vec<f64>,
}

impl TrigSlot {
    /// The slot of point x (modes 1..=nmax).
    pub(crate) fn at(x: f64, l: f64, nmax: usize) -> TrigSlot {
        let mut s = TrigSlot::default();
        s.fill(x, l, nmax);
        s
    }

    /// Moves the slot to x (keeps its buffers).
    pub(crate) fn fill(&mut self, x: f64, l: f64, nmax: usize) {
        self.x = x;
        self.active = (0.0..=l).contains(&x);
        if self.active {
            self.s.resize(nmax, 0.0);
            self.c.resize(nmax, 0.0);
            let mut sc = SinCos::new(x, l);
            for (s, c) in self.s[..nmax].iter_mut().zip(&mut self.c[..nmax]) {
                (*s, *c) = sc.next();
            }
        }
    }
}
