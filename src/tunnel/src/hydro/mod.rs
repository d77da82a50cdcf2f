//! Forces of the water on the tube, projected on the sine modes. Today the Morison
//! equation ([`morison`]: inertia on the fluid acceleration, drag on the relative
//! velocity, quadrature along x); a potential-flow (diffraction) model would sit beside it
//! and take the same [`At`] and modal velocity.
//!
//! The sea itself (waves, current, kinematics) is [`crate::sea`].

pub(crate) mod morison;

pub(crate) use morison::{Morison, MorisonScratch};

use crate::sea::Sea;

/// When the forces are evaluated: time `t`, `tau = t - t_start` (the waves' ramp-in), and
/// whether the waves act (false: the static current only).
#[derive(Clone, Copy, Debug)]
pub(crate) struct At {
    pub(crate) t: f64,
    pub(crate) tau: f64,
    pub(crate) waves: bool,
}

/// The ramp factor of the waves at `at` (0 without waves or when they are left out).
pub(crate) fn wave_ramp(sea: &Sea, at: At) -> f64 {
    if at.waves && sea.has_waves() {
        sea.ramp_factor(at.tau)
    } else {
        0.0
    }
}
