"""Comfort, motion-sickness and serviceability metrics of a train crossing the SFT.

Everything here is a pure function of numpy arrays (accelerations in m/s^2, sampled
evenly at ``fs`` Hz) returning plain floats or small dataclasses.  The procedures are
those the thesis ("Dynamic Fluid-Structure-Vehicle-Interaction Analysis for Submerged
Floating Tunnels: a Comfort Assessment", master's thesis) and the standards it draws on
define; ``docs/comfort.md`` states each of them, with its units, constants, test values
and the choices made where the thesis is silent.

Contents
--------
Sperling (thesis eqs. 3.1-3.4, Tables 3.1, 3.2)
    :func:`b_ride_quality`, :func:`b_ride_comfort`, :func:`sperling_weighting`,
    :func:`amplitude_spectrum`, :func:`one_sided_psd`, :func:`sperling_line_sum`,
    :func:`sperling_psd`, :func:`sperling_class`
Frequency weightings (ISO 2631-1 / ISO 8041 form, EN 12299)
    :data:`WEIGHTINGS`, :func:`weighting_response`, :func:`weighting_gain`,
    :func:`weighting_sos`, :func:`apply_weighting`, :func:`weighted_rms`
Motion sickness
    :func:`msdv_thesis` (eqs. 7.1-7.3, Table 7.2), :func:`illness_rating_feeling`,
    :func:`msdv_iso` (ISO 2631-1, Wf)
EN 12299
    :func:`en12299_mean_comfort`, :func:`en12299_class`
Serviceability
    :func:`check_table_1_1_deflection`, :func:`check_table_1_1_acceleration`,
    :func:`check_lwin`, :func:`lwin_checks`
Record evaluation
    :func:`evaluate_record` -> :class:`ComfortReport`

Invalid input (fs below 200 Hz, a window too short for the metric, NaN/inf samples,
unknown option names) raises :class:`ValueError` whose message starts with the name of
the offending argument and says why.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any, Iterator, Mapping, Sequence

import numpy as np
from scipy import signal

__all__ = [
    "FS_MIN",
    "SPERLING_BAND",
    "THESIS_UNIT_FACTOR",
    "K_COMFORT_VERTICAL",
    "K_COMFORT_LATERAL",
    "RIDE_QUALITY_SCALE",
    "RIDE_COMFORT_SCALE",
    "ILLNESS_RATING_SCALE",
    "EN12299_SCALE",
    "WEIGHTINGS",
    "WeightingParams",
    "b_ride_quality",
    "b_ride_comfort",
    "sperling_weighting",
    "amplitude_spectrum",
    "one_sided_psd",
    "sperling_line_sum",
    "sperling_psd",
    "sperling_class",
    "weighting_response",
    "weighting_gain",
    "weighting_sos",
    "apply_weighting",
    "weighted_rms",
    "ThesisMsdv",
    "IsoMsdv",
    "msdv_thesis",
    "illness_rating_feeling",
    "msdv_iso",
    "En12299Result",
    "en12299_mean_comfort",
    "en12299_class",
    "LimitCheck",
    "check_table_1_1_deflection",
    "check_table_1_1_acceleration",
    "check_lwin",
    "lwin_checks",
    "SperlingIndex",
    "ComfortReport",
    "evaluate_record",
]

# --------------------------------------------------------------------------------------
# Constants
# --------------------------------------------------------------------------------------

#: Lowest accepted sampling rate [Hz]: the Sperling band reaches 80 Hz, and the digital
#: weighting filters are verified against the analog ones up to 20 Hz at 200 Hz.
FS_MIN = 200.0

#: Sperling band [Hz]: whole-body vibration, thesis Section 3.3 (0.5 Hz < f < 80 Hz).
#: Lines with ``0.5 <= f <= 80`` are used; below 0.5 Hz is motion sickness (MSDV).
SPERLING_BAND = (0.5, 80.0)

#: Ratio between Sperling indices computed in cm/s^2 and in m/s^2: 100**0.3.
THESIS_UNIT_FACTOR = 100.0 ** 0.3

K_COMFORT_VERTICAL = 0.588  #: k of eq. 3.4, carbody vertical vibration
K_COMFORT_LATERAL = 0.737  #: k of eq. 3.4, carbody horizontal (lateral) vibration

#: Table 3.1 (ride quality): anchor value and verbal class.
RIDE_QUALITY_SCALE: tuple[tuple[float, str], ...] = (
    (1.0, "very good"),
    (2.0, "good"),
    (3.0, "satisfactory"),
    (4.0, "acceptable for running"),
    (4.5, "not acceptable for running"),
    (5.0, "dangerous"),
)

#: Table 3.2 (ride comfort).  The thesis prints 3.5 twice; Sperling's scale (and the
#: order of the table) has 3.25 for "very irregular", used here.
RIDE_COMFORT_SCALE: tuple[tuple[float, str], ...] = (
    (1.0, "just noticeable"),
    (2.0, "clearly noticeable"),
    (2.5, "more pronounced but not unpleasant"),
    (3.0, "strong, irregular, but still tolerable"),
    (3.25, "very irregular"),
    (3.5, "extremely irregular, unpleasant, annoying; prolonged exposure intolerable"),
    (4.0, "extremely unpleasant; prolonged exposure harmful"),
)

#: Table 7.2 (illness rating rank, Aykent et al. 2014).
ILLNESS_RATING_SCALE: tuple[tuple[int, str], ...] = (
    (0, "I felt all right"),
    (1, "I felt slightly unwell"),
    (2, "I felt quite ill"),
    (3, "I felt absolutely dreadful"),
)

#: EN 12299 mean comfort scale: (upper bound, exclusive) -> class.
EN12299_SCALE: tuple[tuple[float, str], ...] = (
    (1.5, "very comfortable"),
    (2.5, "comfortable"),
    (3.5, "medium"),
    (4.5, "uncomfortable"),
    (math.inf, "very uncomfortable"),
)

_SPERLING_INDICES = ("quality", "comfort_vertical", "comfort_lateral")
_SPERLING_UNITS = ("sperling", "thesis")
_REL_TOL = 1e-9

# --------------------------------------------------------------------------------------
# Input validation
# --------------------------------------------------------------------------------------


def _as_signal(a: Any, name: str, min_len: int = 2) -> np.ndarray:
    """Return ``a`` as a finite 1-D float array or raise ValueError naming ``name``."""
    try:
        arr = np.asarray(a, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: not a numeric array ({exc})") from None
    if arr.ndim != 1:
        raise ValueError(f"{name}: expected a 1-D array, got shape {arr.shape}")
    if arr.size < min_len:
        raise ValueError(f"{name}: {arr.size} sample(s), at least {min_len} needed")
    finite = np.isfinite(arr)
    if not finite.all():
        bad = np.flatnonzero(~finite)
        raise ValueError(
            f"{name}: {bad.size} non-finite sample(s) (NaN or inf), first at index {bad[0]}"
        )
    return arr


def _check_fs(fs: Any, name: str = "fs") -> float:
    """Return ``fs`` as float, or raise if it is not finite or below :data:`FS_MIN`."""
    try:
        value = float(fs)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: not a number ({fs!r})") from None
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name}: must be a positive finite sampling rate in Hz, got {fs!r}")
    if value < FS_MIN * (1.0 - _REL_TOL):
        raise ValueError(
            f"{name}: {value:g} Hz is below the minimum of {FS_MIN:g} Hz (the Sperling band"
            " reaches 80 Hz and the weighting filters are verified to 20 Hz at 200 Hz)"
        )
    return value


def _check_band(band: Sequence[float], fs: float) -> tuple[float, float]:
    try:
        lo, hi = (float(band[0]), float(band[1]))
    except (TypeError, ValueError, IndexError):
        raise ValueError(f"band: expected (f_low, f_high) in Hz, got {band!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or not 0.0 < lo < hi:
        raise ValueError(f"band: need 0 < f_low < f_high, got {band!r}")
    if hi > fs / 2.0 * (1.0 + _REL_TOL):
        raise ValueError(f"band: upper limit {hi:g} Hz is above the Nyquist frequency {fs / 2:g} Hz")
    return lo, hi


def _check_choice(value: str, choices: Sequence[str], name: str) -> str:
    if value not in choices:
        raise ValueError(f"{name}: {value!r} is not one of {', '.join(map(repr, choices))}")
    return value


def _check_settle(settle: float, n: int, fs: float, min_duration: float, what: str) -> int:
    """Index where evaluation starts after ``settle`` seconds of filter pre-roll."""
    settle = float(settle)
    if not math.isfinite(settle) or settle < 0.0:
        raise ValueError(f"settle: must be a finite number of seconds >= 0, got {settle!r}")
    i0 = int(round(settle * fs))
    duration = (n - i0) / fs
    if duration < min_duration * (1.0 - 1e-6):
        raise ValueError(
            f"settle: leaves {max(duration, 0.0):.4g} s to evaluate, {what} needs at least"
            f" {min_duration:g} s"
        )
    return i0


# --------------------------------------------------------------------------------------
# Sperling weighting functions
# --------------------------------------------------------------------------------------


def b_ride_quality(f: Any) -> np.ndarray:
    """Sperling ride-quality weighting B(f) of thesis eq. 3.3 (dimensionless).

    ``B = 1.14 sqrt( ((1-0.056 f^2)^2 + (0.645 f)^2) * 3.55 f^2 /
    ( ((1-0.252 f^2)^2 + (1.547 f - 0.00444 f^3)^2) * (1 + 3.55 f^2) ) )``,
    with ``f`` in Hz, grouped exactly as in docs/comfort.md.
    """
    f = np.asarray(f, dtype=float)
    f2 = f * f
    num = ((1.0 - 0.056 * f2) ** 2 + (0.645 * f) ** 2) * 3.55 * f2
    den = ((1.0 - 0.252 * f2) ** 2 + (1.547 * f - 0.00444 * f2 * f) ** 2) * (1.0 + 3.55 * f2)
    return 1.14 * np.sqrt(num / den)


def b_ride_comfort(f: Any, k: float = K_COMFORT_VERTICAL) -> np.ndarray:
    """Sperling ride-comfort weighting B(f) of thesis eq. 3.4 (dimensionless).

    ``B = k sqrt( (1.911 f^2 + (0.25 f^2)^2) / ((1-0.277 f^2)^2 + (1.563 f - 0.0368 f^3)^2) )``
    with ``f`` in Hz, ``k = 0.588`` (vertical, default) or ``0.737`` (lateral).
    """
    f = np.asarray(f, dtype=float)
    f2 = f * f
    num = 1.911 * f2 + (0.25 * f2) ** 2
    den = (1.0 - 0.277 * f2) ** 2 + (1.563 * f - 0.0368 * f2 * f) ** 2
    return float(k) * np.sqrt(num / den)


def sperling_weighting(f: Any, index: str = "quality") -> np.ndarray:
    """B(f) for ``index`` in ``"quality"`` (eq. 3.3), ``"comfort_vertical"`` (eq. 3.4,
    k = 0.588) or ``"comfort_lateral"`` (eq. 3.4, k = 0.737); ``f`` in Hz."""
    _check_choice(index, _SPERLING_INDICES, "index")
    if index == "quality":
        return b_ride_quality(f)
    if index == "comfort_vertical":
        return b_ride_comfort(f, K_COMFORT_VERTICAL)
    return b_ride_comfort(f, K_COMFORT_LATERAL)


# --------------------------------------------------------------------------------------
# Spectra
# --------------------------------------------------------------------------------------


def amplitude_spectrum(a: Any, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """Single-sided peak-amplitude spectrum of the whole record, rectangular window.

    Returns ``(f, A)``: ``f_k = k fs / N`` [Hz] and ``A_k = 2 |X_k| / N`` for
    ``0 < k < N/2`` (DC and, for even N, the Nyquist line are ``|X_k| / N``, not doubled),
    ``X = FFT(a)``.  ``A`` has the units of ``a`` (m/s^2 in, peak m/s^2 out).  A sine of
    amplitude A0 at a line frequency (whole number of periods) gives ``A_k = A0`` exactly.
    """
    a = _as_signal(a, "a")
    fs = _check_fs(fs)
    n = a.size
    amp = np.abs(np.fft.rfft(a)) / n
    amp[1 : (n + 1) // 2] *= 2.0
    return np.fft.rfftfreq(n, d=1.0 / fs), amp


def one_sided_psd(a: Any, fs: float, nperseg: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One-sided power spectral density ``G(f)`` [(units of a)^2/Hz, e.g. (m/s^2)^2/Hz].

    ``nperseg=None`` (default): periodogram of the whole record with a rectangular window,
    ``G_k = 2 |X_k|^2 / (N fs)`` for ``0 < k < N/2`` (DC/Nyquist not doubled), so that
    ``G_k df = A_k^2 / 2`` and ``sum G df`` is the mean square (Parseval).  Otherwise
    Welch's method (Hann window, 50 % overlap, segment mean removed) with segments of
    ``nperseg`` samples, via :func:`scipy.signal.welch`.
    """
    a = _as_signal(a, "a")
    fs = _check_fs(fs)
    n = a.size
    if nperseg is None:
        psd = np.abs(np.fft.rfft(a)) ** 2 / (n * fs)
        psd[1 : (n + 1) // 2] *= 2.0
        return np.fft.rfftfreq(n, d=1.0 / fs), psd
    nperseg = int(nperseg)
    if not 2 <= nperseg <= n:
        raise ValueError(f"nperseg: must be between 2 and the record length {n}, got {nperseg}")
    f, psd = signal.welch(
        a, fs=fs, window="hann", nperseg=nperseg, noverlap=nperseg // 2,
        detrend="constant", return_onesided=True, scaling="density",
    )
    return f, psd


def _band_mask(f: np.ndarray, lo: float, hi: float) -> np.ndarray:
    tol = 1e-9 * max(hi, 1.0)
    return (f >= lo - tol) & (f <= hi + tol)


def _unit_scale(units: str) -> float:
    _check_choice(units, _SPERLING_UNITS, "units")
    return 100.0 if units == "sperling" else 1.0


def _check_resolution(n: int, fs: float, lo: float, name: str) -> None:
    """The record (or segment) must contain a line at or below the band's lower limit."""
    duration = n / fs
    if duration < (1.0 / lo) * (1.0 - 1e-9):
        raise ValueError(
            f"{name}: {duration:.4g} s is too short for the Sperling band: its first"
            f" spectral line, 1/T = {1.0 / duration:.4g} Hz, is above the lower limit"
            f" {lo:g} Hz (need T >= {1.0 / lo:g} s)"
        )


def sperling_line_sum(
    a: Any,
    fs: float,
    index: str = "quality",
    *,
    units: str = "sperling",
    band: Sequence[float] = SPERLING_BAND,
) -> float:
    """Sperling index by the line-sum method of the thesis (eqs. 3.1, 3.2).

    ``Wz = (sum_i (a_i B(f_i))^3)^(1/10)`` over the lines ``band[0] <= f_i <= band[1]``
    (default 0.5..80 Hz) of :func:`amplitude_spectrum` (rectangular window, peak
    amplitudes).  ``a`` is in m/s^2.  ``units="sperling"`` (default) converts to cm/s^2,
    Sperling's unit, on which Tables 3.1/3.2 apply; ``units="thesis"`` feeds m/s^2
    directly as the thesis appears to, giving indices lower by exactly 100**0.3 = 3.981.
    Exact for pure tones; for broadband signals the result falls as the record gets
    longer (more, smaller lines) -- see :func:`sperling_psd`.
    """
    scale = _unit_scale(units)
    a = _as_signal(a, "a")
    fs = _check_fs(fs)
    lo, hi = _check_band(band, fs)
    _check_resolution(a.size, fs, lo, "a")
    f, amp = amplitude_spectrum(a, fs)
    sel = _band_mask(f, lo, hi)
    terms = (scale * amp[sel] * sperling_weighting(f[sel], index)) ** 3
    return float(np.sum(terms) ** 0.1)


def sperling_psd(
    a: Any,
    fs: float,
    index: str = "quality",
    *,
    units: str = "sperling",
    band: Sequence[float] = SPERLING_BAND,
    nperseg: int | None = None,
) -> float:
    """Sperling index by the PSD (rms) method (Deng et al., Vehicle System Dynamics 2020).

    ``Wz = (2 * 10^4 * integral_band G(f) B(f)^2 df)^0.15`` with ``G`` the one-sided PSD
    of ``a`` [(m/s^2)^2/Hz] from :func:`one_sided_psd` and the integral a rectangle sum
    over the PSD lines in ``band``.  The 10^4 converts (m/s^2)^2 to (cm/s^2)^2; with
    ``units="thesis"`` it is left out (indices lower by 100**0.3).  For a tone of peak
    amplitude A the integral is ``A^2 B^2 / 2``, so the result equals the line sum
    ``(100 A B)^0.3``; for noise it is independent of the record length.
    """
    scale = _unit_scale(units)
    a = _as_signal(a, "a")
    fs = _check_fs(fs)
    lo, hi = _check_band(band, fs)
    if nperseg is None:
        _check_resolution(a.size, fs, lo, "a")
    else:
        _check_resolution(min(int(nperseg), a.size), fs, lo, "nperseg")
    f, psd = one_sided_psd(a, fs, nperseg)
    df = f[1] - f[0]
    sel = _band_mask(f, lo, hi)
    integral = float(np.sum(psd[sel] * sperling_weighting(f[sel], index) ** 2) * df)
    return float((2.0 * scale * scale * integral) ** 0.15)


def sperling_class(wz: float, kind: str = "quality") -> str:
    """Verbal class of a Sperling index (Tables 3.1 and 3.2), for indices in cm/s^2.

    ``kind`` is ``"quality"`` (Table 3.1) or ``"comfort"`` (Table 3.2; the index names
    ``"comfort_vertical"``/``"comfort_lateral"`` are accepted).  The tables give anchor
    points; an index gets the class of the first anchor it does not exceed
    (``Wz <= 1`` -> "very good"/"just noticeable", ``1 < Wz <= 2`` -> "good"/"clearly
    noticeable", ...), and the last class above the last anchor.
    """
    wz = float(wz)
    if not math.isfinite(wz) or wz < 0.0:
        raise ValueError(f"wz: must be a finite index >= 0, got {wz!r}")
    if kind.startswith("comfort"):
        _check_choice(kind, ("comfort", "comfort_vertical", "comfort_lateral"), "kind")
        scale = RIDE_COMFORT_SCALE
    else:
        _check_choice(kind, ("quality",), "kind")
        scale = RIDE_QUALITY_SCALE
    for anchor, label in scale:
        if wz <= anchor + 1e-12:
            return label
    return scale[-1][1]


# --------------------------------------------------------------------------------------
# ISO 2631-1 / ISO 8041 frequency weightings
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WeightingParams:
    """Parameters of ``H(s) = K Hh Hl Ht Hs`` (the table of docs/comfort.md); frequencies in Hz.

    ``f5 = None`` means no step stage (Hs = 1); ``f3 = inf`` means Ht has no zero.
    Hs is the upward step with gain 1 at high frequency (``(f5/f6)^2`` at DC).
    """

    name: str
    description: str
    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float | None
    q5: float | None
    f6: float | None
    q6: float | None
    k: float
    q1: float = 1.0 / math.sqrt(2.0)
    q2: float = 1.0 / math.sqrt(2.0)


WEIGHTINGS: dict[str, WeightingParams] = {
    "Wb": WeightingParams("Wb", "vertical, EN 12299 (K = 0.4 with the step normalised to 1 at DC)",
                          0.4, 100.0, 16.0, 16.0, 0.63, 2.5, 0.8, 4.0, 0.8, 1.024),
    "Wd": WeightingParams("Wd", "horizontal, ISO 2631-1 / EN 12299",
                          0.4, 100.0, 2.0, 2.0, 0.63, None, None, None, None, 1.0),
    "Wk": WeightingParams("Wk", "vertical, ISO 2631-1",
                          0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0),
    "Wf": WeightingParams("Wf", "motion sickness, ISO 2631-1",
                          0.08, 0.63, math.inf, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1.0),
}


def _weighting_params(name: str) -> WeightingParams:
    _check_choice(name, tuple(WEIGHTINGS), "name")
    return WEIGHTINGS[name]


def _analog_sections(p: WeightingParams) -> list[tuple[np.ndarray, np.ndarray, float, float]]:
    """Analog biquads ``(num(s), den(s), f_num, f_den)``, polynomials [s^2, s, 1]."""
    w = lambda fx: 2.0 * math.pi * fx  # noqa: E731
    w1, w2, w4 = w(p.f1), w(p.f2), w(p.f4)
    sections = [
        (np.array([1.0, 0.0, 0.0]), np.array([1.0, w1 / p.q1, w1 * w1]), p.f1, p.f1),
        (np.array([0.0, 0.0, w2 * w2]), np.array([1.0, w2 / p.q2, w2 * w2]), p.f2, p.f2),
    ]
    if math.isinf(p.f3):
        ht_num, f_num = np.array([0.0, 0.0, 1.0]), p.f4
    else:
        ht_num, f_num = np.array([0.0, 1.0 / w(p.f3), 1.0]), p.f3
    sections.append((ht_num, np.array([1.0 / (w4 * w4), 1.0 / (p.q4 * w4), 1.0]), f_num, p.f4))
    if p.f5 is not None:
        w5, w6 = w(p.f5), w(p.f6)
        sections.append((np.array([1.0, w5 / p.q5, w5 * w5]),
                         np.array([1.0, w6 / p.q6, w6 * w6]), p.f5, p.f6))
    first_num = sections[0][0] * p.k
    sections[0] = (first_num,) + sections[0][1:]
    return sections


def weighting_response(name: str, f: Any) -> np.ndarray:
    """Complex analog frequency response ``H(j 2 pi f)`` of weighting ``name``
    (``"Wb"``, ``"Wd"``, ``"Wk"``, ``"Wf"``), ``f`` in Hz; dimensionless."""
    p = _weighting_params(name)
    s = 2j * math.pi * np.asarray(f, dtype=float)
    h = np.ones_like(s)
    for num, den, _, _ in _analog_sections(p):
        h = h * np.polyval(num, s) / np.polyval(den, s)
    return h


def weighting_gain(name: str, f: Any) -> np.ndarray:
    """Analog gain ``|H(j 2 pi f)|`` of weighting ``name``, ``f`` in Hz."""
    return np.abs(weighting_response(name, f))


def _bilinear_quadratic(p: np.ndarray, c: float) -> np.ndarray:
    """Coefficients in z^-1 of ``(1 + z^-1)^2 p(s)`` with ``s = c (1 - z^-1)/(1 + z^-1)``."""
    p2, p1, p0 = p
    return (p2 * c * c * np.array([1.0, -2.0, 1.0])
            + p1 * c * np.array([1.0, 0.0, -1.0])
            + p0 * np.array([1.0, 2.0, 1.0]))


def _prewarp_constant(f0: float, fs: float) -> float:
    """Bilinear constant ``c = w_p / tan(w_p / (2 fs))`` matching the analog response at
    ``f_p = min(f0, fs/4)`` (corners near or above Nyquist cannot be pre-warped)."""
    fp = min(f0, fs / 4.0)
    wp = 2.0 * math.pi * fp
    return wp / math.tan(wp / (2.0 * fs))


#: Where the matched transform puts the zeros that stand for the analog zeros at
#: infinity: ``z = -(5 - 2 sqrt 6)`` makes each one cancel, to second order in
#: ``w T``, the ``w T / (2 sin(w T / 2))`` gain excess of a matched excess pole.
_EXCESS_ZERO = -(5.0 - 2.0 * math.sqrt(6.0))

_FILTER_METHODS = ("matched", "bilinear")


def _pad3(c: np.ndarray) -> np.ndarray:
    return np.concatenate([c, np.zeros(3 - c.size)])


def _matched_stage(num: np.ndarray, den: np.ndarray, fs: float, f_ref: float) -> np.ndarray:
    """One biquad by the matched pole-zero transform ``z = exp(s T)``; the gain is set
    equal to the analog stage's at ``f_ref`` (0 = DC)."""
    zeros = np.roots(np.trim_zeros(num, "f"))
    poles = np.roots(den)
    t = 1.0 / fs
    zd = np.concatenate([np.exp(zeros * t), np.full(poles.size - zeros.size, _EXCESS_ZERO)])
    b = _pad3(np.real(np.poly(zd)))
    a = _pad3(np.real(np.poly(np.exp(poles * t))))
    s = 2j * math.pi * f_ref
    z_inv = np.exp(-s * t)
    h_analog = np.polyval(num, s) / np.polyval(den, s)
    h_digital = np.polyval(b[::-1], z_inv) / np.polyval(a[::-1], z_inv)
    b = b * abs(h_analog) / abs(h_digital)
    return np.concatenate([b / a[0], a / a[0]])


def weighting_sos(name: str, fs: float, method: str = "matched") -> np.ndarray:
    """Digital weighting filter as second-order sections (scipy ``sos`` layout).

    Each analog biquad of :func:`weighting_response` (Hh, Hl, Ht, Hs) is discretised
    on its own:

    ``method="bilinear"``: bilinear transform with pre-warping; the numerator and
    denominator of each stage are mapped with ``s = c (1 - z^-1)/(1 + z^-1)``,
    ``c = w0 / tan(w0 / 2 fs)``, ``w0`` the polynomial's own corner (``f1``, ``f2``,
    ``f3``/``f4``, ``f5``, ``f6``; corners above fs/4 are pre-warped at fs/4).  The
    frequency warping ``tan`` cannot be undone on the slopes: at fs = 200 Hz the gain at
    20 Hz is off by 0.7 % (Wb), 1.8 % (Wk), 3.3 % (Wd) and 13 % (Wf, where |Wf| ~ 1e-5).

    ``method="matched"`` (default): matched pole-zero transform ``z = exp(s T)`` of the
    poles and finite zeros; each analog zero at infinity becomes a zero at
    ``z = -(5 - 2 sqrt 6) = -0.101`` (cancels the matched poles' gain excess to second
    order); stage gains equal the analog ones at DC (Hh: at ``min(10 f1, fs/10)``); the
    ~0.8-1.6 sample lead this leaves is removed by whole-sample delays.  At fs = 200 Hz
    the gain follows the analog one within 0.5 % up to 20 Hz, the phase within ~10 deg.
    """
    p = _weighting_params(name)
    fs = _check_fs(fs)
    _check_choice(method, _FILTER_METHODS, "method")
    rows = []
    for i, (num, den, f_num, f_den) in enumerate(_analog_sections(p)):
        if method == "bilinear":
            b = _bilinear_quadratic(num, _prewarp_constant(f_num, fs))
            a = _bilinear_quadratic(den, _prewarp_constant(f_den, fs))
            rows.append(np.concatenate([b / a[0], a / a[0]]))
        else:
            f_ref = min(10.0 * p.f1, fs / 10.0) if i == 0 else 0.0
            rows.append(_matched_stage(num, den, fs, f_ref))
    sos = np.array(rows)
    if method == "matched":
        f_chk = fs / 100.0
        _, h = signal.sosfreqz(sos, worN=[f_chk], fs=fs)
        h_analog = complex(weighting_response(name, f_chk))
        lead = float(np.angle(h[0] / h_analog)) / (2.0 * math.pi * f_chk / fs)
        n_delay = int(round(lead))
        if n_delay > 0:
            sos = np.vstack([sos] + [np.array([[0.0, 1.0, 0.0, 1.0, 0.0, 0.0]])] * n_delay)
    return sos


def apply_weighting(a: Any, fs: float, name: str, method: str = "matched") -> np.ndarray:
    """Frequency-weighted acceleration (same units as ``a``, m/s^2), time domain.

    Filters ``a`` with :func:`weighting_sos` (``method`` as there); the filter starts in
    the steady state of the first sample (``scipy.signal.sosfilt_zi * a[0]``), so a
    constant offset produces no start-up step.  The record should still start some
    seconds before the part that is evaluated (use the ``settle`` arguments): Wf settles
    in ~15 s, Wb/Wd/Wk in ~3 s.
    """
    a = _as_signal(a, "a")
    fs = _check_fs(fs)
    sos = weighting_sos(name, fs, method)
    zi = signal.sosfilt_zi(sos) * a[0]
    out, _ = signal.sosfilt(sos, a, zi=zi)
    return out


def weighted_rms(a: Any, fs: float, name: str, *, settle: float = 0.0,
                 method: str = "matched") -> float:
    """rms [m/s^2] of the ``name``-weighted acceleration (:func:`apply_weighting`), the
    first ``settle`` seconds filtered but not averaged."""
    aw = apply_weighting(a, fs, name, method)
    i0 = _check_settle(settle, aw.size, float(fs), 1.0 / float(fs), "an rms")
    return float(np.sqrt(np.mean(aw[i0:] ** 2)))


# --------------------------------------------------------------------------------------
# Dict-like dataclass base
# --------------------------------------------------------------------------------------


def _jsonable(value: Any) -> Any:
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: _jsonable(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return [_jsonable(v) for v in value.tolist()]
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    return value


class _DictLike:
    """Mapping-style access to a dataclass' fields plus JSON export."""

    def to_dict(self) -> dict[str, Any]:
        """Plain dict of built-in types (floats, ints, bools, str, lists, dicts)."""
        return _jsonable(self)

    def to_json(self, **kwargs: Any) -> str:
        return json.dumps(self.to_dict(), **kwargs)

    def keys(self) -> list[str]:
        return [f.name for f in fields(self)]  # type: ignore[arg-type]

    def __getitem__(self, key: str) -> Any:
        if key not in self.keys():
            raise KeyError(key)
        return getattr(self, key)

    def __iter__(self) -> Iterator[str]:
        return iter(self.keys())

    def __len__(self) -> int:
        return len(self.keys())

    def __contains__(self, key: object) -> bool:
        return key in self.keys()


# --------------------------------------------------------------------------------------
# Motion sickness
# --------------------------------------------------------------------------------------


@dataclass
class ThesisMsdv(_DictLike):
    """Thesis eqs. 7.1-7.3: MSDV [m/s^1.5 as written], VI and IR [as written]."""

    msdv: float
    vi: float
    ir: float
    ir_feeling: str
    k_z: float
    w_d: float
    duration_s: float
    note: str = ("constant weight k_z*w_d: a frequency weighting reduced to one number is"
                 " right at one frequency only; see msdv_iso for ISO 2631-1's Wf")


@dataclass
class IsoMsdv(_DictLike):
    """ISO 2631-1 motion sickness: MSDV [m/s^1.5] of the Wf-weighted acceleration,
    VI = MSDV/3 [percent], Wf-weighted rms [m/s^2]."""

    msdv: float
    vi_percent: float
    wf_rms: float
    duration_s: float


def illness_rating_feeling(ir: float) -> str:
    """Table 7.2 feeling of an illness rating: the nearest rank 0..3 (clipped)."""
    ir = float(ir)
    if not math.isfinite(ir) or ir < 0.0:
        raise ValueError(f"ir: must be a finite rating >= 0, got {ir!r}")
    rank = min(int(math.floor(ir + 0.5)), 3)
    return ILLNESS_RATING_SCALE[rank][1]


def msdv_thesis(a_z: Any, fs: float, *, k_z: float = 1.0, w_d: float = 0.067) -> ThesisMsdv:
    """Thesis MSDV (eqs. 7.1, 7.2) with VI and IR (eq. 7.3), implemented as written.

    ``MSDV_z = ( integral (k_z w_d a_z(t))^2 dt )^0.5`` with ``a_z`` in m/s^2 over the
    whole array (rectangle rule, ``sum(x^2)/fs``), ``k_z = 1``, ``w_d = 0.067``;
    ``VI = MSDV_z / 3``, ``IR = MSDV_z / 50`` and the Table 7.2 feeling of IR.
    The constant weight is a one-frequency stand-in for a frequency weighting.
    """
    a_z = _as_signal(a_z, "a_z")
    fs = _check_fs(fs)
    msdv = math.sqrt(float(np.sum((k_z * w_d * a_z) ** 2)) / fs)
    ir = msdv / 50.0
    return ThesisMsdv(msdv=msdv, vi=msdv / 3.0, ir=ir, ir_feeling=illness_rating_feeling(ir),
                      k_z=float(k_z), w_d=float(w_d), duration_s=a_z.size / fs)


def msdv_iso(a_z: Any, fs: float, *, settle: float = 0.0, method: str = "matched") -> IsoMsdv:
    """ISO 2631-1 (1997) motion sickness dose value of a vertical acceleration.

    ``MSDV_z = ( integral a_w(t)^2 dt )^0.5`` [m/s^1.5], ``a_w`` the Wf-weighted ``a_z``
    (m/s^2, :func:`apply_weighting`), integrated by the rectangle rule after the first
    ``settle`` seconds (filtered, not integrated: the filter's pre-roll);
    ``VI = MSDV_z / 3`` [percent who may vomit, mixed adult population].
    """
    aw = apply_weighting(a_z, fs, "Wf", method)
    fs = float(fs)
    i0 = _check_settle(settle, aw.size, fs, 1.0 / fs, "an MSDV")
    seg = aw[i0:]
    msdv = math.sqrt(float(np.sum(seg ** 2)) / fs)
    return IsoMsdv(msdv=msdv, vi_percent=msdv / 3.0,
                   wf_rms=float(np.sqrt(np.mean(seg ** 2))), duration_s=seg.size / fs)


# --------------------------------------------------------------------------------------
# EN 12299
# --------------------------------------------------------------------------------------


@dataclass
class En12299Result(_DictLike):
    """EN 12299 mean comfort (standard method) and continuous comfort.

    ``n_mv`` dimensionless; ``a_*p95`` and ``cc_*`` in m/s^2 (Wd for x, y; Wb for z);
    ``cc_time_s`` the end time [s] of each 5 s moving-rms window.
    """

    n_mv: float
    scale: str
    a_xp95: float
    a_yp95: float
    a_zp95: float
    n_blocks: int
    block_s: float
    duration_s: float
    short_record: bool
    longitudinal_zero: bool
    notes: list[str]
    cc_time_s: np.ndarray
    cc_x: np.ndarray
    cc_y: np.ndarray
    cc_z: np.ndarray


def en12299_class(n_mv: float) -> str:
    """EN 12299 verbal scale of N_MV: < 1.5 very comfortable, 1.5-2.5 comfortable,
    2.5-3.5 medium, 3.5-4.5 uncomfortable, >= 4.5 very uncomfortable."""
    n_mv = float(n_mv)
    if not math.isfinite(n_mv) or n_mv < 0.0:
        raise ValueError(f"n_mv: must be a finite value >= 0, got {n_mv!r}")
    for upper, label in EN12299_SCALE:
        if n_mv < upper:
            return label
    return EN12299_SCALE[-1][1]  # pragma: no cover


def _moving_rms(x: np.ndarray, nwin: int, step: int) -> tuple[np.ndarray, np.ndarray]:
    """rms over the ``nwin`` samples ending at sample indices ``nwin, nwin+step, ...``."""
    cs = np.concatenate([[0.0], np.cumsum(x * x)])
    ends = np.arange(nwin, x.size + 1, step)
    ms = (cs[ends] - cs[ends - nwin]) / nwin
    return ends, np.sqrt(np.maximum(ms, 0.0))


def en12299_mean_comfort(
    ay: Any,
    az: Any,
    fs: float,
    *,
    ax: Any = None,
    settle: float = 0.0,
    block: float = 5.0,
    cc_step: float = 0.2,
    t_start: float = 0.0,
    method: str = "matched",
) -> En12299Result:
    """EN 12299 mean comfort ``N_MV`` and continuous comfort ``Cc(t)``.

    ``ax``, ``ay``, ``az`` carbody accelerations [m/s^2] (``ax=None``: longitudinal taken
    as zero, as at constant speed; the result says so).  x, y are Wd-weighted, z
    Wb-weighted (:func:`apply_weighting`, from the first sample; the first ``settle``
    seconds are pre-roll, not evaluated).  The evaluated part is cut into consecutive
    ``block`` = 5 s blocks (an incomplete last block is dropped); ``a_jP95`` is the 95th
    percentile (numpy linear interpolation) of the block rms values and
    ``N_MV = 6 sqrt(a_XP95^2 + a_YP95^2 + a_ZP95^2)``.  The standard asks for 5-minute
    records (60 blocks): a shorter one is flagged ``short_record`` (not an error).
    ``Cc`` is the 5 s moving rms, reported every ``cc_step`` s; ``cc_time_s`` is the
    window end time, ``t_start`` + seconds since the first evaluated sample.
    """
    fs = _check_fs(fs)
    ay = _as_signal(ay, "ay")
    az = _as_signal(az, "az")
    if az.size != ay.size:
        raise ValueError(f"az: {az.size} samples, ay has {ay.size}")
    longitudinal_zero = ax is None
    if ax is None:
        ax_arr = np.zeros_like(ay)
    else:
        ax_arr = _as_signal(ax, "ax")
        if ax_arr.size != ay.size:
            raise ValueError(f"ax: {ax_arr.size} samples, ay has {ay.size}")
        longitudinal_zero = not np.any(ax_arr)
    block = float(block)
    if not math.isfinite(block) or block <= 0.0:
        raise ValueError(f"block: must be a positive duration in s, got {block!r}")
    cc_step = float(cc_step)
    if not math.isfinite(cc_step) or cc_step <= 0.0:
        raise ValueError(f"cc_step: must be a positive duration in s, got {cc_step!r}")
    i0 = _check_settle(settle, ay.size, fs, block, f"EN 12299 (one {block:g} s block)")

    weighted = {
        "x": np.zeros(ay.size - i0) if ax is None
        else apply_weighting(ax_arr, fs, "Wd", method)[i0:],
        "y": apply_weighting(ay, fs, "Wd", method)[i0:],
        "z": apply_weighting(az, fs, "Wb", method)[i0:],
    }
    n = ay.size - i0
    nb = int(round(block * fs))
    n_blocks = n // nb
    p95 = {}
    for axis, aw in weighted.items():
        rms = np.sqrt(np.mean(aw[: n_blocks * nb].reshape(n_blocks, nb) ** 2, axis=1))
        p95[axis] = float(np.percentile(rms, 95.0))
    n_mv = 6.0 * math.sqrt(p95["x"] ** 2 + p95["y"] ** 2 + p95["z"] ** 2)

    step = max(1, int(round(cc_step * fs)))
    ends, cc_x = _moving_rms(weighted["x"], nb, step)
    _, cc_y = _moving_rms(weighted["y"], nb, step)
    _, cc_z = _moving_rms(weighted["z"], nb, step)

    duration = n / fs
    short = duration < 300.0 * (1.0 - 1e-9)
    notes = []
    if longitudinal_zero:
        notes.append("longitudinal acceleration taken as zero (constant speed): a_XP95 = 0")
    if short:
        notes.append(
            f"record of {duration:.4g} s is shorter than the 5-minute block of EN 12299:"
            f" N_MV from {n_blocks} block(s) of {block:g} s instead of 60; with so few"
            " blocks the 95th percentile is close to the largest block rms"
        )
    return En12299Result(
        n_mv=n_mv, scale=en12299_class(n_mv), a_xp95=p95["x"], a_yp95=p95["y"],
        a_zp95=p95["z"], n_blocks=int(n_blocks), block_s=block, duration_s=duration,
        short_record=short, longitudinal_zero=bool(longitudinal_zero), notes=notes,
        cc_time_s=float(t_start) + ends / fs, cc_x=cc_x, cc_y=cc_y, cc_z=cc_z,
    )


# --------------------------------------------------------------------------------------
# Serviceability limits
# --------------------------------------------------------------------------------------


@dataclass
class LimitCheck(_DictLike):
    """One serviceability check: ``value`` (largest magnitude) against ``limit``."""

    name: str
    value: float
    limit: float
    units: str
    passed: bool
    source: str


def _magnitude(value: Any, name: str) -> float:
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    if arr.size == 0:
        raise ValueError(f"{name}: empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: contains NaN or inf")
    return float(np.max(np.abs(arr)))


def _limit_check(name: str, value: Any, limit: float, units: str, source: str) -> LimitCheck:
    v = _magnitude(value, "value")
    return LimitCheck(name=name, value=v, limit=float(limit), units=units,
                      passed=bool(v <= limit), source=source)


_HORIZONTAL = ("horizontal", "sway", "lateral", "y")
_VERTICAL = ("vertical", "heave", "z")


def _direction(direction: str) -> str:
    d = str(direction).lower()
    if d in _HORIZONTAL:
        return "horizontal"
    if d in _VERTICAL:
        return "vertical"
    raise ValueError(
        f"direction: {direction!r} is not horizontal ({', '.join(_HORIZONTAL)}) or vertical"
        f" ({', '.join(_VERTICAL)})"
    )


def check_table_1_1_deflection(deflection: Any, interaxis: float, direction: str) -> LimitCheck:
    """Table 1.1 (Statens vegvesen, Bjornafjorden) total deflection of the tunnel [m].

    Limit ``L/200`` horizontal (sway), ``L/350`` vertical (heave), ``L`` the cable
    interaxis [m] of the cables that carry that direction (thesis: 100 m between the
    inclined groups for sway -> 0.5 m; 50 m between vertical supports for heave ->
    0.143 m).  ``deflection``: a value or a time history; its largest magnitude is checked.
    """
    d = _direction(direction)
    interaxis = float(interaxis)
    if not math.isfinite(interaxis) or interaxis <= 0.0:
        raise ValueError(f"interaxis: must be a positive length in m, got {interaxis!r}")
    ratio = 200.0 if d == "horizontal" else 350.0
    return _limit_check(f"{d} deflection (L/{ratio:g}, L = {interaxis:g} m)", deflection,
                        interaxis / ratio, "m", "thesis Table 1.1")


def check_table_1_1_acceleration(acceleration: Any, direction: str) -> LimitCheck:
    """Table 1.1 acceleration of the structure [m/s^2]: 0.3 horizontal, 0.5 vertical.

    These are limits on the tunnel's own motion (Section 1.2.4), not on the carbody.
    """
    d = _direction(direction)
    limit = 0.3 if d == "horizontal" else 0.5
    return _limit_check(f"{d} acceleration", acceleration, limit, "m/s^2", "thesis Table 1.1")


#: Table 7.1 (Lwin): quantity -> (limit, units, loading condition).
_LWIN_LIMITS: dict[str, tuple[float | None, str, str]] = {
    "vehicular_vertical_deflection": (None, "m", "vehicular load, L/800 (L the span)"),
    "heave": (0.3, "m", "wave"),
    "sway": (0.3, "m", "wave"),
    "roll": (0.5, "deg", "wave"),
    "heave_acceleration": (0.5, "m/s^2", "wave"),
    "sway_acceleration": (0.5, "m/s^2", "wave"),
    "roll_acceleration": (0.05, "rad/s^2", "wave"),
}


def check_lwin(quantity: str, value: Any, *, span: float | None = None) -> LimitCheck:
    """One check of thesis Table 7.1 (Lwin, floating bridges, 1-year storm).

    ``quantity``: ``"vehicular_vertical_deflection"`` (limit ``span/800`` m, ``span``
    required), ``"heave"``/``"sway"`` (+-0.3 m), ``"roll"`` (+-0.5 deg),
    ``"heave_acceleration"``/``"sway_acceleration"`` (0.5 m/s^2), ``"roll_acceleration"``
    (0.05 rad/s^2).  ``value`` in those units, scalar or time history (largest magnitude).
    """
    _check_choice(quantity, tuple(_LWIN_LIMITS), "quantity")
    limit, units, condition = _LWIN_LIMITS[quantity]
    if limit is None:
        if span is None:
            raise ValueError("span: required for vehicular_vertical_deflection (limit span/800)")
        span = float(span)
        if not math.isfinite(span) or span <= 0.0:
            raise ValueError(f"span: must be a positive length in m, got {span!r}")
        limit = span / 800.0
    return _limit_check(f"{quantity} ({condition})", value, limit, units, "thesis Table 7.1 (Lwin)")


def lwin_checks(*, span: float | None = None, **values: Any) -> dict[str, LimitCheck]:
    """Table 7.1 checks for every quantity given as a keyword (see :func:`check_lwin`)."""
    return {q: check_lwin(q, v, span=span) for q, v in values.items()}


# --------------------------------------------------------------------------------------
# Record evaluation
# --------------------------------------------------------------------------------------


@dataclass
class SperlingIndex(_DictLike):
    """A Sperling index of one channel by both methods, on Sperling's scale (cm/s^2) and
    in the thesis' m/s^2 (= cm value / 100**0.3); ``class_*`` from Tables 3.1/3.2."""

    channel: str
    index: str
    line_sum: float
    psd: float
    line_sum_thesis: float
    psd_thesis: float
    class_line_sum: str
    class_psd: str


@dataclass
class ComfortReport(_DictLike):
    """All comfort indices of one record window (``to_dict()``/``to_json()`` for output).

    Times in s, accelerations in m/s^2, MSDV in m/s^1.5, Sperling indices dimensionless.
    ``sperling[channel][index]``; ``msdv_iso`` is vertical at the centre, ``wf_rms_*`` the
    Wf-weighted rms at the centre.
    """

    fs: float
    window_start_s: float
    window_end_s: float
    duration_s: float
    n_samples: int
    preroll_s: float
    band_hz: tuple[float, float]
    filter_method: str
    sperling: dict[str, dict[str, SperlingIndex]]
    msdv_thesis: ThesisMsdv
    msdv_iso: IsoMsdv
    wf_rms_vertical: float
    wf_rms_lateral: float
    en12299: En12299Result
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


#: Pre-roll [s] below which weighted values are warned to include the filter's start-up.
PREROLL_WF = 15.0
PREROLL_WB_WD = 3.0


def _sperling_index(a: np.ndarray, fs: float, channel: str, index: str,
                    band: tuple[float, float], nperseg: int | None) -> SperlingIndex:
    line = sperling_line_sum(a, fs, index, band=band)
    psd = sperling_psd(a, fs, index, band=band, nperseg=nperseg)
    kind = "quality" if index == "quality" else "comfort"
    return SperlingIndex(
        channel=channel, index=index, line_sum=line, psd=psd,
        line_sum_thesis=line / THESIS_UNIT_FACTOR, psd_thesis=psd / THESIS_UNIT_FACTOR,
        class_line_sum=sperling_class(line, kind), class_psd=sperling_class(psd, kind),
    )


def evaluate_record(
    t: Any,
    az_centre: Any,
    az_front: Any,
    az_rear: Any,
    ay_centre: Any,
    window: Sequence[float] | None = None,
    *,
    ax_centre: Any = None,
    band: Sequence[float] = SPERLING_BAND,
    nperseg: int | None = None,
    filter_method: str = "matched",
) -> ComfortReport:
    """Evaluate a carbody record: every comfort and motion-sickness index of this module.

    ``t`` [s] evenly spaced (fs = 1/dt >= 200 Hz); ``az_centre``, ``az_front``, ``az_rear``
    vertical accelerations at the centre and above the bogie pivots, ``ay_centre`` lateral
    at the centre, ``ax_centre`` longitudinal (None: zero), all m/s^2.  ``window =
    (start, end)`` [s] selects the samples ``start <= t < end`` (default: the whole
    record); it must last at least 5 s (one EN 12299 block).

    Sperling indices and the thesis MSDV use the window's samples only.  The weighted
    metrics (ISO MSDV, Wf rms, EN 12299) filter from the record start, so the samples
    before the window serve as the filters' pre-roll, and are evaluated on the window;
    ``filter_method`` is :func:`weighting_sos`'s ``method``.  ``nperseg`` selects Welch
    for the PSD method (default: periodogram of the window).
    """
    t = _as_signal(t, "t")
    dt = np.diff(t)
    if np.any(dt <= 0.0):
        raise ValueError("t: times must be strictly increasing")
    dt_mean = (t[-1] - t[0]) / (t.size - 1)
    if np.max(np.abs(dt - dt_mean)) > 1e-4 * dt_mean:
        raise ValueError("t: samples are not evenly spaced (step varies by more than 1e-4 dt)")
    fs = _check_fs(1.0 / dt_mean, "t")

    channels = {"az_centre": az_centre, "az_front": az_front, "az_rear": az_rear,
                "ay_centre": ay_centre}
    arrays = {}
    for name, value in channels.items():
        arr = _as_signal(value, name)
        if arr.size != t.size:
            raise ValueError(f"{name}: {arr.size} samples, t has {t.size}")
        arrays[name] = arr
    ax_arr = None
    if ax_centre is not None:
        ax_arr = _as_signal(ax_centre, "ax_centre")
        if ax_arr.size != t.size:
            raise ValueError(f"ax_centre: {ax_arr.size} samples, t has {t.size}")

    if window is None:
        i0, i1 = 0, t.size
    else:
        try:
            w0, w1 = float(window[0]), float(window[1])
        except (TypeError, ValueError, IndexError):
            raise ValueError(f"window: expected (start, end) in s, got {window!r}") from None
        if not (math.isfinite(w0) and math.isfinite(w1)) or w1 <= w0:
            raise ValueError(f"window: need finite start < end, got {window!r}")
        if w0 < t[0] - 0.5 * dt_mean or w1 > t[-1] + 1.5 * dt_mean:
            raise ValueError(f"window: ({w0:g}, {w1:g}) s is outside the record"
                             f" [{t[0]:g}, {t[-1] + dt_mean:g}) s")
        i0 = max(0, int(math.ceil((w0 - t[0]) * fs - 1e-6)))
        i1 = min(t.size, int(math.ceil((w1 - t[0]) * fs - 1e-6)))
    n = i1 - i0
    if n / fs < 5.0 * (1.0 - 1e-6):
        raise ValueError(f"window: {n / fs:.4g} s is too short, at least 5 s (one EN 12299"
                         " block) is needed")
    lo, hi = _check_band(band, fs)
    band_t = (lo, hi)
    _check_choice(filter_method, _FILTER_METHODS, "filter_method")
    preroll = i0 / fs
    settle = i0 / fs

    sperling: dict[str, dict[str, SperlingIndex]] = {}
    for name in ("az_centre", "az_front", "az_rear"):
        seg = arrays[name][i0:i1]
        sperling[name] = {idx: _sperling_index(seg, fs, name, idx, band_t, nperseg)
                          for idx in ("quality", "comfort_vertical")}
    sperling["ay_centre"] = {"comfort_lateral": _sperling_index(
        arrays["ay_centre"][i0:i1], fs, "ay_centre", "comfort_lateral", band_t, nperseg)}

    thesis = msdv_thesis(arrays["az_centre"][i0:i1], fs)
    iso = msdv_iso(arrays["az_centre"][:i1], fs, settle=settle, method=filter_method)
    wf_lat = weighted_rms(arrays["ay_centre"][:i1], fs, "Wf", settle=settle,
                          method=filter_method)
    en = en12299_mean_comfort(
        arrays["ay_centre"][:i1], arrays["az_centre"][:i1], fs,
        ax=None if ax_arr is None else ax_arr[:i1], settle=settle, t_start=float(t[i0]),
        method=filter_method,
    )

    warnings = []
    if preroll < PREROLL_WF:
        warnings.append(f"only {preroll:.3g} s of record before the window: Wf-weighted values"
                        f" (ISO MSDV, Wf rms) may include the filter's start-up (allow"
                        f" >= {PREROLL_WF:g} s)")
    if preroll < PREROLL_WB_WD:
        warnings.append(f"only {preroll:.3g} s of record before the window: EN 12299 values"
                        f" (Wb, Wd) may include the filter's start-up (allow"
                        f" >= {PREROLL_WB_WD:g} s)")
    notes = [
        "Sperling indices on Sperling's scale (input m/s^2 converted to cm/s^2); *_thesis"
        " fields are the same computed in m/s^2 as the thesis appears to (lower by"
        f" 100^0.3 = {THESIS_UNIT_FACTOR:.4f}); verbal classes apply to the cm/s^2 values",
        f"Sperling band {lo:g}..{hi:g} Hz (lines with f_low <= f <= f_high); PSD method by"
        + (" whole-window periodogram" if nperseg is None else f" Welch, nperseg={nperseg}"),
        "lateral Sperling: ride comfort only (eq. 3.4, k = 0.737); eq. 3.3 is the thesis'"
        " vertical ride-quality weighting",
        "thesis MSDV uses a constant weight (k_z w_d = 0.067), right at one frequency only;"
        " the ISO 2631-1 MSDV uses the Wf filter",
    ] + list(en.notes)
    return ComfortReport(
        fs=fs, window_start_s=float(t[i0]), window_end_s=float(t[i0]) + n / fs,
        duration_s=n / fs, n_samples=int(n), preroll_s=preroll, band_hz=band_t,
        filter_method=filter_method,
        sperling=sperling, msdv_thesis=thesis, msdv_iso=iso, wf_rms_vertical=iso.wf_rms,
        wf_rms_lateral=wf_lat, en12299=en, warnings=warnings, notes=notes,
    )
