//! Short-crested seas: the coherence of the cross-flow velocity u_y at the tube axis
//! between sections dx apart, estimated from generated seas, against the closed form of
//! the spreading function (evaluated here by quadrature, independently of the
//! generator); the directions' circular moments; the variance of eta; the long-crested
//! limits; and the refusals.
//!
//! Closed form (docs/tunnel-model.md, "Short-crested seas"): with directions beta from
//! +x, mean direction beta0 and spreading D, the component of frequency omega and
//! wavenumber k gives `u_y ~ sin(beta) cos(k cos(beta) x - omega t + eps)`, so
//!
//! ```text
//! gamma_u(dx, omega) = int D(beta - beta0) sin^2(beta) e^{i k dx cos(beta)} dbeta
//!                      / int D(beta - beta0) sin^2(beta) dbeta
//! ```
//!
//! (for eta drop the sin^2). The estimate is band-averaged over the components of a
//! frequency band of one record (their FFT bins are exact: the sea repeats after the
//! record) and pooled over seeds before normalising; the tolerance is four jackknife standard
//! errors (leaving out one seed at a time) plus 0.01 for the bias of the ratio.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;
use sft_tunnel::params::*;
use sft_tunnel::sea::{attenuation, jonswap, wavenumber, KinematicsLine, Sea};
use sft_tunnel::{Tunnel, TunnelParams};
use std::f64::consts::PI;

const TP: f64 = 10.0;
const HS: f64 = 4.5;
const RECORD: f64 = 2048.0;
const N_T: usize = 2048;
const N_X: usize = 5;
const DX: f64 = 40.0;
const SEEDS: i32 = 40;
/// Band of the estimate, as multiples of omega_p.
const BAND: (f64, f64) = (0.9, 1.1);

fn sea_params(spreading: i32, value: f64, direction_deg: f64, seed: i32) -> TunnelParams {
    let mut p = TunnelParams {
        waves_type: WAVES_JONSWAP,
        waves_height: HS,
        waves_period: TP,
        waves_direction_deg: direction_deg,
        waves_record_length: RECORD,
        waves_cutoff_factor: 3.0,
        waves_seed: seed,
        waves_spreading: spreading,
        ..Default::default()
    };
    if spreading == SPREADING_COS_2S {
        p.waves_spreading_s = value;
    } else {
        p.waves_spreading_sigma_deg = value;
    }
    p
}

/// The spreading function of the docs, normalised analytically (not the generator's).
fn density(spreading: i32, value: f64, theta: f64) -> f64 {
    if spreading == SPREADING_COS_2S {
        // C(s) = 2^{2s-1} Gamma(s+1)^2 / (pi Gamma(2s+1)), via ln Gamma by Stirling-free
        // recursion: value is an integer in these tests.
        let s = value.round() as u32;
        assert_eq!(s as f64, value, "the test's cos-2s exponents are integers");
        let ln_fact = |n: u32| (1..=n).map(|k| (k as f64).ln()).sum::<f64>();
        let ln_c = (2.0 * value - 1.0) * 2f64.ln() + 2.0 * ln_fact(s) - PI.ln() - ln_fact(2 * s);
        (ln_c + 2.0 * value * (0.5 * theta).cos().abs().ln()).exp()
    } else {
        let sigma = value.to_radians();
        (-6..=6)
            .map(|m| (-0.5 * ((theta + 2.0 * PI * m as f64) / sigma).powi(2)).exp())
            .sum::<f64>()
            / (sigma * (2.0 * PI).sqrt())
    }
}

/// Composite Simpson over beta in [beta0 - pi, beta0 + pi] of D(beta - beta0) f(beta).
fn integrate(
    spreading: i32,
    value: f64,
    beta0: f64,
    f: impl Fn(f64) -> Complex<f64>,
) -> Complex<f64> {
    let n = 40_000;
    let h = 2.0 * PI / n as f64;
    (0..=n)
        .map(|j| {
            let th = -PI + j as f64 * h;
            let w = if j == 0 || j == n {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            f(beta0 + th) * (w * h / 3.0 * density(spreading, value, th))
        })
        .sum()
}

/// Wavenumber and weight of each bin of the band: the 1-D spectrum of u_h,
/// S(omega) omega^2 C_h^2 at the axis depth (30 m, water 150 m).
fn band_weights() -> Vec<(f64, f64)> {
    let (wp, dw) = (2.0 * PI / TP, 2.0 * PI / RECORD);
    band_bins()
        .map(|i| {
            let w = i as f64 * dw;
            let k = wavenumber(w, 9.81, 150.0, true);
            let ch = attenuation(k, -30.0, 150.0, true).0;
            (k, jonswap(w, HS, wp, 3.3) * w * w * ch * ch)
        })
        .collect()
}

/// Closed-form coherence of u_y at separation dx, band-averaged with [`band_weights`].
fn closed_form(spreading: i32, value: f64, beta0: f64, dx: f64) -> Complex<f64> {
    let s2 = |b: f64| b.sin() * b.sin();
    let (mut num, mut den) = (Complex::new(0.0, 0.0), 0.0);
    for (k, weight) in band_weights() {
        let g = integrate(spreading, value, beta0, |b| {
            Complex::from_polar(s2(b), k * dx * b.cos())
        });
        num += g * weight;
        den += integrate(spreading, value, beta0, |b| Complex::new(s2(b), 0.0)).re * weight;
    }
    num / den
}

fn band_bins() -> std::ops::RangeInclusive<usize> {
    let (wp, dw) = (2.0 * PI / TP, 2.0 * PI / RECORD);
    ((BAND.0 * wp / dw).ceil() as usize)..=((BAND.1 * wp / dw).floor() as usize)
}

/// The FFT over one record of u_y at x_j = j DX, j = 0..N_X, of the generated sea.
fn uy_spectra(sea: &Sea) -> Vec<Vec<Complex<f64>>> {
    let mut line = KinematicsLine::new(N_X);
    let mut series = vec![vec![Complex::new(0.0, 0.0); N_T]; N_X];
    let dt = RECORD / N_T as f64;
    for n in 0..N_T {
        sea.wave_kinematics_line(n as f64 * dt, 0.0, DX, &mut line);
        for (s, u) in series.iter_mut().zip(&line.uy) {
            s[n].re = *u;
        }
    }
    let fft = FftPlanner::new().plan_fft_forward(N_T);
    for s in series.iter_mut() {
        fft.process(s);
    }
    series
}

/// Band sums of one record at separations j DX, j = 1..N_X: the cross-spectrum
/// `sum X_0 conj(X_j)` and the autospectra `sum |X_0|^2`, `sum |X_j|^2`.
/// (A component `cos(kx x - omega t + eps)` has `X ~ e^{-i (kx x + eps)}`, so
/// `X_0 conj(X_j) ~ e^{i kx j DX}`, the sign of the closed form.)
fn band_sums(x: &[Vec<Complex<f64>>]) -> Vec<(Complex<f64>, f64, f64)> {
    (1..N_X)
        .map(|j| {
            let (mut c, mut p0, mut pj) = (Complex::new(0.0, 0.0), 0.0, 0.0);
            for i in band_bins() {
                c += x[0][i] * x[j][i].conj();
                p0 += x[0][i].norm_sqr();
                pj += x[j][i].norm_sqr();
            }
            (c, p0, pj)
        })
        .collect()
}

/// Coherence of pooled sums, leaving out seed `skip` (None: every seed).
fn pooled(sums: &[(Complex<f64>, f64, f64)], skip: Option<usize>) -> Complex<f64> {
    let (mut c, mut p0, mut pj) = (Complex::new(0.0, 0.0), 0.0, 0.0);
    for (s, v) in sums.iter().enumerate() {
        if Some(s) != skip {
            c += v.0;
            p0 += v.1;
            pj += v.2;
        }
    }
    c / (p0 * pj).sqrt()
}

/// The coherence at separations j DX, j = 1..N_X, from the cross- and autospectra
/// pooled over the seeds (as coherence is estimated from averaged spectra), with the
/// jackknife standard errors (over the seeds) of its real and imaginary parts.
fn estimated(spreading: i32, value: f64, direction_deg: f64) -> Vec<(Complex<f64>, f64, f64)> {
    let per_seed: Vec<Vec<(Complex<f64>, f64, f64)>> = (1..=SEEDS)
        .map(|seed| {
            band_sums(&uy_spectra(&Sea::new(&sea_params(
                spreading,
                value,
                direction_deg,
                seed,
            ))))
        })
        .collect();
    let n = per_seed.len();
    (0..N_X - 1)
        .map(|j| {
            let sums: Vec<_> = per_seed.iter().map(|v| v[j]).collect();
            let all = pooled(&sums, None);
            let loo: Vec<Complex<f64>> = (0..n).map(|s| pooled(&sums, Some(s))).collect();
            let mean = loo.iter().sum::<Complex<f64>>() / n as f64;
            let jack = |f: &dyn Fn(Complex<f64>) -> f64| {
                ((n as f64 - 1.0) / n as f64
                    * loo.iter().map(|z| (f(*z) - f(mean)).powi(2)).sum::<f64>())
                .sqrt()
            };
            (all, jack(&|z| z.re), jack(&|z| z.im))
        })
        .collect()
}

fn check_coherence(spreading: i32, value: f64, direction_deg: f64) {
    let beta0 = direction_deg.to_radians();
    for (j, (est, se_re, se_im)) in estimated(spreading, value, direction_deg)
        .iter()
        .enumerate()
    {
        let dx = (j + 1) as f64 * DX;
        let cf = closed_form(spreading, value, beta0, dx);
        println!(
            "spreading {spreading} ({value}) at {direction_deg} deg, dx {dx} m: estimate \
             {:.4}{:+.4}i (se {se_re:.4}, {se_im:.4}), closed form {:.4}{:+.4}i",
            est.re, est.im, cf.re, cf.im
        );
        assert!(
            *se_re < 0.03 && *se_im < 0.03,
            "the estimate is too noisy to test anything"
        );
        assert!(
            (est.re - cf.re).abs() <= 4.0 * se_re + 0.01,
            "Re at dx {dx}"
        );
        assert!(
            (est.im - cf.im).abs() <= 4.0 * se_im + 0.01,
            "Im at dx {dx}"
        );
        if j == N_X - 2 {
            // discriminating: a long-crested sea (|gamma| = 1) is far outside the tolerance
            assert!(
                1.0 - cf.norm() > 8.0 * se_re.max(*se_im) + 0.02,
                "|gamma| {}",
                cf.norm()
            );
        }
    }
}

#[test]
fn cos_2s_beam_sea_coherence_is_the_closed_form() {
    check_coherence(SPREADING_COS_2S, 10.0, 90.0);
}

#[test]
fn wrapped_normal_oblique_coherence_is_the_closed_form() {
    check_coherence(SPREADING_WRAPPED_NORMAL, 20.0, 30.0);
}

#[test]
fn cos_2s_following_oblique_coherence_is_the_closed_form() {
    check_coherence(SPREADING_COS_2S, 4.0, 150.0);
}

/// Mean resultant length `E[cos(beta - beta0)]` of the spreading, closed form:
/// s/(s+1) for cos-2s, exp(-sigma^2/2) for the wrapped normal.
fn resultant_length(spreading: i32, value: f64) -> f64 {
    if spreading == SPREADING_COS_2S {
        value / (value + 1.0)
    } else {
        (-0.5 * value.to_radians().powi(2)).exp()
    }
}

#[test]
fn directions_have_the_spreading_moments_about_any_mean_direction() {
    for (spreading, value) in [
        (SPREADING_COS_2S, 10.0),
        (SPREADING_COS_2S, 2.0),
        (SPREADING_WRAPPED_NORMAL, 20.0),
        (SPREADING_WRAPPED_NORMAL, 60.0),
    ] {
        for direction_deg in [30.0, 90.0, 150.0, -120.0] {
            let sea = Sea::new(&sea_params(spreading, value, direction_deg, 3));
            let n = sea.components.len() as f64;
            let beta0 = f64::to_radians(direction_deg);
            // circular moments of the components' own directions, about beta0
            let (mut c1, mut s1, mut c2) = (0.0, 0.0, 0.0);
            for c in &sea.components {
                let beta = c.sin_dir.atan2(c.kx / c.k);
                c1 += (beta - beta0).cos() / n;
                s1 += (beta - beta0).sin() / n;
                c2 += (2.0 * (beta - beta0)).cos() / n;
            }
            let cf1 = integrate(spreading, value, beta0, |b| {
                Complex::new((b - beta0).cos(), 0.0)
            })
            .re;
            let cf2 = integrate(spreading, value, beta0, |b| {
                Complex::new((2.0 * (b - beta0)).cos(), 0.0)
            })
            .re;
            println!(
                "spreading {spreading} ({value}) at {direction_deg} deg, {n} components: \
                 E cos {c1:.5} (closed form {:.5}, quadrature {cf1:.5}), E sin {s1:.5}, E cos 2 {c2:.5} ({cf2:.5})",
                resultant_length(spreading, value)
            );
            assert!(
                (cf1 - resultant_length(spreading, value)).abs() < 1e-6,
                "the test's D"
            );
            assert!((c1 - cf1).abs() < 2e-3 && s1.abs() < 2e-3 && (c2 - cf2).abs() < 2e-3);
        }
    }
}

#[test]
fn long_crested_limits_recover_the_long_crested_coherence() {
    // spreading 0: band coherence of a single direction, e^{i k cos(beta0) dx} averaged
    // over the band; s -> infinity and sigma -> 0 tend to it (|gamma| = 1 in a beam sea).
    for (spreading, value, direction_deg) in [
        (SPREADING_COS_2S, 1.0e6, 90.0),
        (SPREADING_WRAPPED_NORMAL, 0.01, 30.0),
        (SPREADING_COS_2S, 1.0e6, 150.0),
    ] {
        let beta0 = f64::to_radians(direction_deg);
        let long = band_sums(&uy_spectra(&Sea::new(&sea_params(
            SPREADING_NONE,
            0.0,
            direction_deg,
            5,
        ))));
        let near = band_sums(&uy_spectra(&Sea::new(&sea_params(
            spreading,
            value,
            direction_deg,
            5,
        ))));
        for j in 0..N_X - 1 {
            let dx = (j + 1) as f64 * DX;
            let g_long = pooled(&long[j..=j], None);
            let g_near = pooled(&near[j..=j], None);
            // the closed form for D = delta(beta - beta0)
            let (mut num, mut den) = (Complex::new(0.0, 0.0), 0.0);
            for (k, weight) in band_weights() {
                num += Complex::from_polar(weight, k * dx * beta0.cos());
                den += weight;
            }
            let g_delta = num / den;
            println!(
                "{direction_deg} deg, dx {dx} m: long-crested {g_long:.6}, closed form {g_delta:.6}, \
                 spreading {spreading} ({value}) {g_near:.6}"
            );
            assert!((g_long - g_delta).norm() < 1e-9);
            // directions within sigma_theta (sqrt(2/s) = 1.4e-3 rad, 1.7e-4 rad) of beta0:
            // the phases k dx cos(beta) differ by below k dx sigma_theta <= 1e-2, and by
            // far less on the band average of ~40 components
            assert!((g_near - g_long).norm() < 2e-3);
            if direction_deg == 90.0 {
                assert!((g_long - 1.0).norm() < 1e-12 && (g_near.norm() - 1.0).abs() < 1e-4);
            }
        }
    }
}

fn record_variance(f: impl Fn(f64) -> f64, n: usize) -> f64 {
    let dt = RECORD / n as f64;
    let x: Vec<f64> = (0..n).map(|i| f(i as f64 * dt)).collect();
    let m = x.iter().sum::<f64>() / n as f64;
    x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / n as f64
}

#[test]
fn variance_is_the_spectrum_m0_whatever_the_spreading_and_the_same_at_every_section() {
    let n = 4096;
    let base = |spreading, value, dir| TunnelParams {
        waves_cutoff_factor: 5.0,
        ..sea_params(spreading, value, dir, 11)
    };
    let long = Sea::new(&base(SPREADING_NONE, 0.0, 90.0));
    let v_long = record_variance(|t| long.eta(0.0, t), n);
    let m0 = HS * HS / 16.0;
    println!(
        "long-crested: var eta {v_long:.6} m2, Hs^2/16 = {m0:.6} ({:+.2} %)",
        100.0 * (v_long / m0 - 1.0)
    );
    assert!((v_long / m0 - 1.0).abs() < 0.03);
    for (spreading, value, dir) in [
        (SPREADING_COS_2S, 2.0, 90.0),
        (SPREADING_COS_2S, 30.0, 30.0),
        (SPREADING_WRAPPED_NORMAL, 40.0, 150.0),
    ] {
        let sea = Sea::new(&base(spreading, value, dir));
        let mut uy_var = Vec::new();
        for x in [0.0, 333.0, 5000.0] {
            let v = record_variance(|t| sea.eta(x, t), n);
            let u = record_variance(|t| sea.wave_kinematics(x, t).uy, n);
            println!("spreading {spreading} ({value}) at {dir} deg, x {x} m: var eta {v:.9} m2, var u_y {u:.9} m2/s2");
            // single summation: the components' amplitudes are the 1-D spectrum's, the
            // frequencies distinct, so the variance is theirs at every x
            assert!((v / v_long - 1.0).abs() < 1e-9, "var eta {v} vs {v_long}");
            uy_var.push(u);
        }
        assert!(
            uy_var.iter().all(|u| (u / uy_var[0] - 1.0).abs() < 1e-9),
            "homogeneous: {uy_var:?}"
        );
    }
}

#[test]
fn short_crested_refusals_name_the_parameter() {
    let mut p = TunnelParams {
        waves_type: WAVES_REGULAR,
        waves_height: 2.0,
        waves_spreading: SPREADING_COS_2S,
        ..Default::default()
    };
    let e = p.validate().unwrap_err();
    println!("{}: {}", e.name, e.reason);
    assert_eq!(e.name, "waves.spreading");
    assert!(e.reason.contains("irregular"));
    p.waves_type = WAVES_JONSWAP;
    assert!(p.validate().is_ok());
    p.waves_spreading = 3;
    let e = p.validate().unwrap_err();
    assert_eq!(e.name, "waves.spreading");
    assert!(e.reason.contains("wrapped normal"), "{}", e.reason);
    p.waves_spreading = SPREADING_COS_2S;
    p.waves_spreading_s = 0.0;
    assert_eq!(p.validate().unwrap_err().name, "waves.spreading_s");
    p.waves_spreading_s = 10.0;
    p.waves_spreading_sigma_deg = -1.0;
    assert_eq!(p.validate().unwrap_err().name, "waves.spreading_sigma_deg");
    p.waves_spreading_sigma_deg = f64::NAN;
    assert_eq!(p.validate().unwrap_err().name, "waves.spreading_sigma_deg");
}

#[test]
fn short_crested_beam_sea_runs_and_loads_the_sections_differently() {
    let mut p = TunnelParams::load_case(6).unwrap();
    p.waves_type = WAVES_JONSWAP;
    p.waves_record_length = 1024.0;
    p.waves_ramp_duration = 0.0;
    p.waves_spreading = SPREADING_WRAPPED_NORMAL;
    p.waves_spreading_sigma_deg = 20.0;
    let mut t = Tunnel::new(p).unwrap();
    let sea = t.sea().unwrap().clone();
    assert!(!sea.beam && sea.short_crested);
    let lx = sea.shortest_wavelength_along_x();
    let q = t.calculated().quadrature_intervals as f64;
    println!("short-crested beam sea: shortest wavelength along x {lx:.1} m, {q} intervals");
    assert!(lx.is_finite() && q >= 8.0 * 1000.0 / lx);
    let (a, b) = (
        sea.wave_kinematics(250.0, 100.0),
        sea.wave_kinematics(750.0, 100.0),
    );
    assert!(
        (a.uy - b.uy).abs() > 1e-3,
        "sections 500 m apart move alike: {a:?} {b:?}"
    );
    for k in 0..100 {
        t.step(k as f64 * 0.01, 0.01, &[]).unwrap();
    }
    let m = &t.monitors()[1];
    assert!(m.w_y.is_finite() && m.a_y.abs() > 0.0);
}
