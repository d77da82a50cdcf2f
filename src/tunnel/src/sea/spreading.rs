//! Directional spreading of a short-crested sea: the spreading function D(theta) about
//! the mean direction and the directions of the wave components drawn from it.
//!
//! Single summation: every frequency component gets one direction of its own, so the
//! sea is homogeneous along the tunnel (the variance of eta and of the kinematics is the
//! same at every x) and the coherence between two sections is the one of the spreading
//! function, with no phase-locked pairs at equal frequencies (Jefferys 1987; Miles and
//! Funke 1989). The directions are equal-energy quantiles of D, one stratum per
//! component, the strata dealt to the frequencies by a random permutation (stratified
//! sampling): each direction is distributed as D, and the set of directions follows D
//! closely whatever the number of components.

use std::f64::consts::PI;

use super::SplitMix64;

/// Spreading function about the mean direction (theta measured from it, radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spreading {
    /// Every component travels in the mean direction.
    LongCrested,
    /// `D(theta) = C(s) cos^{2s}(theta / 2)`, theta in (-pi, pi] (Longuet-Higgins et al.
    /// 1963), `C(s) = 2^{2s-1} Gamma(s+1)^2 / (pi Gamma(2s+1))`.
    Cos2s { s: f64 },
    /// Wrapped normal of standard deviation sigma (radians):
    /// `D(theta) = sum_m exp(-(theta + 2 pi m)^2 / (2 sigma^2)) / (sigma sqrt(2 pi))`.
    WrappedNormal { sigma: f64 },
}

/// Intervals of the tabulated cumulative distribution.
const TABLE_INTERVALS: usize = 8192;

impl Spreading {
    /// Unnormalised density at theta (from the mean direction), theta in [-pi, pi].
    fn shape(&self, theta: f64) -> f64 {
        match *self {
            Spreading::LongCrested => 0.0,
            Spreading::Cos2s { s } => {
                let c = (0.5 * theta).cos().max(0.0);
                if c == 0.0 {
                    0.0
                } else {
                    (2.0 * s * c.ln()).exp()
                }
            }
            Spreading::WrappedNormal { sigma } => (-4..=4)
                .map(|m| {
                    let t = (theta + 2.0 * PI * m as f64) / sigma;
                    (-0.5 * t * t).exp()
                })
                .sum(),
        }
    }

    /// Half-width of the interval about the mean direction that holds all but a
    /// negligible part (below e^-70) of the spreading: at most pi.
    fn half_width(&self) -> f64 {
        let w = match *self {
            Spreading::LongCrested => 0.0,
            // cos^{2s}(theta/2) < exp(-s theta^2 / 4): below e^-70 beyond theta = sqrt(280/s)
            Spreading::Cos2s { s } => (280.0 / s).sqrt(),
            Spreading::WrappedNormal { sigma } => 12.0 * sigma,
        };
        w.min(PI)
    }

    /// Directions (from the mean direction, radians) of `n` components, one per
    /// component in order of frequency, from the generator `rng`.
    pub fn directions(&self, n: usize, rng: &mut SplitMix64) -> Vec<f64> {
        if *self == Spreading::LongCrested {
            return vec![0.0; n];
        }
        let q = Quantiles::new(self);
        // Fisher-Yates: the equal-energy strata in random order over the frequencies.
        let mut strata: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            strata.swap(i, j);
        }
        strata
            .iter()
            .map(|&m| q.at((m as f64 + rng.next_f64()) / n as f64))
            .collect()
    }
}

/// The inverse cumulative distribution of a spreading, tabulated.
struct Quantiles {
    theta: Vec<f64>,
    cdf: Vec<f64>,
}

impl Quantiles {
    fn new(sp: &Spreading) -> Quantiles {
        let w = sp.half_width();
        let h = 2.0 * w / TABLE_INTERVALS as f64;
        let theta: Vec<f64> = (0..=TABLE_INTERVALS).map(|i| -w + i as f64 * h).collect();
        let f: Vec<f64> = theta.iter().map(|&t| sp.shape(t)).collect();
        let mut cdf = vec![0.0; theta.len()];
        for i in 1..theta.len() {
            cdf[i] = cdf[i - 1] + 0.5 * h * (f[i - 1] + f[i]);
        }
        let total = cdf[TABLE_INTERVALS];
        cdf.iter_mut().for_each(|c| *c /= total);
        Quantiles { theta, cdf }
    }

    /// theta with F(theta) = u, u in [0, 1): linear between the tabulated points.
    fn at(&self, u: f64) -> f64 {
        let i = self
            .cdf
            .partition_point(|&c| c <= u)
            .clamp(1, self.cdf.len() - 1);
        let (c0, c1) = (self.cdf[i - 1], self.cdf[i]);
        let f = if c1 > c0 { (u - c0) / (c1 - c0) } else { 0.5 };
        self.theta[i - 1] + f * (self.theta[i] - self.theta[i - 1])
    }
}
