"""The critical-speed study's section: thesis Section 6.2 (second half), Figs. 6.2-6.6,
eqs. 6.2 and 6.3.

One car as a moving load (four wheel loads P0) crosses the tunnel in still water at
speeds from 50 to 600 m/s (studies/critical_speed.toml): the thesis tunnel on discrete
supports (BOES) and on the smeared foundation (BOEF), two more station spacings, two
more lengths, and two variants (30 modes; no structural damping). What it shows: the
largest dynamic midspan heave against the speed (Fig. 6.3) and the speed where it peaks
(this project's critical speed), beside the closed forms computed from each run's
calculated parameters:

- eq. 6.2, per mode n of the hinged beam on an elastic foundation,
  ``V_cr,n = sqrt(k_n^4 EI/m + k_f/m) / k_n`` with ``k_n = n pi / L`` (Fig. 6.2), and its
  lowest value over n;
- eq. 6.3 (Graff, the infinite beam on an elastic foundation),
  ``V_cr = (4 k_f EI / m^2)^(1/4)``, which is the minimum of eq. 6.2 over a continuous
  wavenumber (at ``k = (k_f/EI)^(1/4)``): eq. 6.2's lowest mode can only lie above it;

each with the structural mass per length (the thesis' m and rho A) and with the added
mass of the surrounding water included (what the model's heave modes carry). Also the
quasi-static midspan deflection under the car (the hinged modal beam on the smeared
foundation with the run's mode count, and the infinite beam) for the dynamic
amplification, BOES against BOEF per spacing (Fig. 6.4), the lengths (Fig. 6.5), and
where and when the largest displacement along the tunnel occurs (Fig. 6.6: the thesis
finds it near the right support after the vehicle has left).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .base import Context, Section
from . import common as cm
from ..result_types import Midspan
from ..thesis_claims import CLAIMS

#: The thesis' numbers of Section 6.2 (thesis_claims.toml).
THESIS = {"v_cr": CLAIMS.value("critical_speed.v_cr"), "graff_above": CLAIMS.value("critical_speed.graff_above"),
          "design_speeds": tuple(CLAIMS.value("critical_speed.design_speeds")),
          "sato_Kv_max": CLAIMS.value("critical_speed.sato_Kv_max"),
          "spacing_fig65": CLAIMS.value("critical_speed.spacing_fig65")}
#: The model's defaults where a case's configuration does not set them (SftTunnel.xml start values).
DEFAULTS = {"support": "BOES", "n_modes_z": 10, "damping_ratio": 0.02, "spacing": 50.0}
MAIN = ("BOES", 1000.0, 50.0, 10, 0.02)


# --------------------------------------------------------------------------------------
# Closed forms
# --------------------------------------------------------------------------------------


def vcr_mode(n: int | np.ndarray, L: float, EI: float, m: float, kf: float) -> float | np.ndarray:
    """Eq. 6.2: the speed at which the load's passage frequency n pi V / L meets the n-th
    natural frequency of the hinged beam on the foundation k_f."""
    k = np.asarray(n, dtype=float) * math.pi / L
    return np.sqrt(k ** 4 * EI / m + kf / m) / k


def vcr_modes(L: float, EI: float, m: float, kf: float, n_max: int) -> np.ndarray:
    """Eq. 6.2 for n = 1 .. n_max."""
    return vcr_mode(np.arange(1, n_max + 1), L, EI, m, kf)


def vcr_lowest_mode(L: float, EI: float, m: float, kf: float, n_max: int | None = None) -> tuple[int, float]:
    """The mode with the lowest eq. 6.2 speed and that speed (over n = 1 .. n_max; by
    default far enough past the continuous minimum at k = (k_f/EI)^(1/4))."""
    if n_max is None:
        n_max = max(4, int(math.ceil(3 * critical_wavenumber(kf, EI) * L / math.pi)))
    v = vcr_modes(L, EI, m, kf, n_max)
    i = int(np.argmin(v))
    return i + 1, float(v[i])


def critical_wavenumber(kf: float, EI: float) -> float:
    """The wavenumber where eq. 6.2 is lowest over a continuous k: (k_f/EI)^(1/4)."""
    return (kf / EI) ** 0.25


def vcr_graff(kf: float, EI: float, m: float) -> float:
    """Eq. 6.3 (Graff): the critical speed of the infinite beam on an elastic foundation,
    (4 k_f EI / m^2)^(1/4), m the mass per length (rho A)."""
    return (4.0 * kf * EI / m ** 2) ** 0.25


def static_infinite(offsets: Sequence[float], P: float, kf: float, EI: float) -> float:
    """Deflection of the infinite beam on the foundation k_f at a point under loads P at
    the given distances from it: sum P beta/(2 k_f) e^(-beta|x|) (cos beta x + sin beta|x|),
    beta = (k_f / 4 EI)^(1/4)."""
    b = (kf / (4.0 * EI)) ** 0.25
    u = b * np.abs(np.asarray(offsets, dtype=float))
    return float(np.sum(P * b / (2.0 * kf) * np.exp(-u) * (np.cos(u) + np.sin(u))))


def static_modal(x: float, loads_x: Sequence[float], P: float, L: float, EI: float, kf: float,
                 n_modes: int) -> float:
    """Deflection at x of the hinged beam of length L on the foundation k_f under loads P
    at loads_x, with n_modes sine modes (the model's smeared foundation, statically):
    sum_n (2/L) sin(k_n x) sum_j P sin(k_n x_j) / (EI k_n^4 + k_f)."""
    k = np.arange(1, n_modes + 1) * math.pi / L
    xs = np.asarray(loads_x, dtype=float)
    xs = xs[(xs > 0) & (xs < L)]
    if xs.size == 0:
        return 0.0
    f = P * np.sin(np.outer(k, xs)).sum(axis=1)
    return float(np.sum(2.0 / L * np.sin(k * x) * f / (EI * k ** 4 + kf)))


def quasi_static_max(x: float, offsets: Sequence[float], P: float, L: float, EI: float, kf: float,
                     n_modes: int, n_positions: int = 2001) -> float:
    """The largest static_modal deflection at x over the car's positions along the tunnel
    (the leading wheel from 0 to L + the car's length; offsets: the wheels behind it)."""
    off = np.asarray(offsets, dtype=float)
    best = 0.0
    for s in np.linspace(0.0, L + float(off.max(initial=0.0)), n_positions):
        best = max(best, abs(static_modal(x, s - off, P, L, EI, kf, n_modes)))
    return best


def _sampled(xs: Sequence[float], ys: Sequence[float]) -> tuple[np.ndarray, np.ndarray] | None:
    """The finite samples of a curve sorted by x, as arrays (None when there are none)."""
    pts = sorted((float(x), float(y)) for x, y in zip(xs, ys) if x is not None and y is not None
                 and math.isfinite(float(y)))
    if not pts:
        return None
    return np.array([p[0] for p in pts]), np.array([p[1] for p in pts])


def peak(xs: Sequence[float], ys: Sequence[float]) -> tuple[float, float, int] | None:
    """The peak of a sampled curve: (x, y) of the parabola through the largest sample and
    its two neighbours, its vertex kept within half a sample step of that sample (the
    sample itself at an end of the range), and the sample's index."""
    curve = _sampled(xs, ys)
    if curve is None:
        return None
    x, y = curve
    i = int(np.argmax(y))
    if i == 0 or i == len(x) - 1:
        return float(x[i]), float(y[i]), i
    a, b, c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    if a >= 0:
        return float(x[i]), float(y[i]), i
    # the vertex lies nearer the largest sample than its neighbours (exact for even samples)
    xv = float(np.clip(-b / (2 * a), (x[i - 1] + x[i]) / 2, (x[i] + x[i + 1]) / 2))
    return xv, float(np.polyval([a, b, c], xv)), i


def plateau(xs: Sequence[float], ys: Sequence[float], frac: float = 0.98) -> tuple[float, float] | None:
    """The range of x around the largest sample where the curve (linear between the
    samples) stays at or above frac times that sample: how sharply the peak is defined."""
    curve = _sampled(xs, ys)
    if curve is None:
        return None
    x, y = curve
    i = int(np.argmax(y))
    level = frac * y[i]
    lo, hi = i, i
    while lo > 0 and y[lo - 1] >= level:
        lo -= 1
    while hi < len(x) - 1 and y[hi + 1] >= level:
        hi += 1
    x_lo = x[lo] if lo == 0 else x[lo - 1] + (level - y[lo - 1]) / (y[lo] - y[lo - 1]) * (x[lo] - x[lo - 1])
    x_hi = x[hi] if hi == len(x) - 1 else x[hi] + (y[hi] - level) / (y[hi] - y[hi + 1]) * (x[hi + 1] - x[hi])
    return float(x_lo), float(x_hi)


# --------------------------------------------------------------------------------------
# What a case is
# --------------------------------------------------------------------------------------


# The vehicle and tunnel facts every moving-vehicle section reads (sections.common).
speed, length = cm.car_speed, cm.tunnel_length


def calc(c, name: str) -> float | None:
    """A tunnel calculated parameter of a case (summary.json)."""
    return cm.tunnel_calculated(c, name)


def support(c) -> str:
    v = str(c.tunnel_param("tunnel.support_model", 0))
    return "BOEF" if v in ("1", "smeared") else "BOES"


def spacing(c) -> float:
    """The station spacing (cables.spacing; the thesis' 'cable spacing' is twice it: a set
    of each kind every 2 h)."""
    v = calc(c, "cables.station_spacing")
    return float(v if v is not None else c.tunnel_param("cables.spacing", DEFAULTS["spacing"]))


def n_modes(c) -> int:
    return int(c.tunnel_param("tunnel.n_modes_z", DEFAULTS["n_modes_z"]))


def damping(c) -> float:
    return float(c.tunnel_param("tunnel.damping_ratio", DEFAULTS["damping_ratio"]))


def family(c) -> tuple[str, float, float, int, float]:
    """(support, L, station spacing, heave modes, damping ratio): one speed sweep."""
    return (support(c), length(c), round(spacing(c), 6), n_modes(c), round(damping(c), 6))


def family_name(f: tuple) -> str:
    sup, L, h, n, z = f
    parts = [sup, f"L = {L:g} m", f"h = {h:g} m"]
    if n != round(10 * L / 1000.0):
        parts.append(f"{n} modes")
    if z != DEFAULTS["damping_ratio"]:
        parts.append(f"damping {z * 100:g} %")
    return ", ".join(parts)


def wheel_load(c) -> float | None:
    return cm.first_car_calculated(c, "static_wheel_load")


def wheel_offsets(c) -> list[float]:
    """Distances of the wheels behind the leading one at the start (from the record)."""
    xs = []
    for k in range(1, 5):
        ch = cm.channel(c, f"car.wheel[{k}].x")
        if ch is not None:
            xs.append(float(ch[1][0]))
    return [xs[0] - x for x in xs] if xs else [0.0]


def masses(c) -> dict[str, float | None]:
    m, ma = calc(c, "section.mass_per_length"), calc(c, "section.added_mass")
    return {"structural": m, "wet": None if m is None or ma is None else m + ma}


@dataclasses.dataclass
class CriticalSpeeds:
    """Eqs. 6.2 and 6.3 with one mass per length m: the lowest mode's speed and its mode
    number, and Graff's speed of the infinite beam."""

    m: float
    eq62_n: int
    eq62_min: float
    eq63: float


@dataclasses.dataclass
class ClosedForms:
    """A case's closed forms from its calculated parameters: the foundation (EI, k_f, Sato's
    K_v), the critical speeds with the tube's mass with and without the water it carries
    along (None where a parameter is missing), the quasi-static midspan heave."""

    EI: float | None
    kf: float | None
    Kv: float | None
    wet: CriticalSpeeds | None = None            # m + added mass (the model's heave modes)
    structural: CriticalSpeeds | None = None     # the structural m (the thesis')
    quasi_static_modal: float | None = None
    quasi_static_infinite: float | None = None

    def speeds(self, mass: str) -> CriticalSpeeds | None:
        """The critical speeds with the "wet" or the "structural" mass."""
        return self.wet if mass == "wet" else self.structural


def closed_forms(c) -> ClosedForms:
    """Eqs. 6.2 and 6.3 and the quasi-static deflection from a case's calculated parameters."""
    EI, kf = calc(c, "section.EI"), calc(c, "foundation.kf_z")
    out = ClosedForms(EI=EI, kf=kf, Kv=calc(c, "foundation.sato_Kv_z"))
    L = length(c)
    for key, m in masses(c).items():
        if None in (EI, kf, m):
            continue
        n, v = vcr_lowest_mode(L, EI, m, kf)
        setattr(out, key, CriticalSpeeds(m=m, eq62_n=n, eq62_min=v, eq63=vcr_graff(kf, EI, m)))
    P = wheel_load(c)
    if None not in (EI, kf, P):
        off = wheel_offsets(c)
        out.quasi_static_modal = quasi_static_max(L / 2, off, P, L, EI, kf, n_modes(c))
        out.quasi_static_infinite = static_infinite(np.array(off) - (max(off) / 2), P, kf, EI)
    return out


def _monitor_near(c, x: float) -> int | None:
    xs = cm.monitors_x(c)
    if not xs:
        return None
    k = min(xs, key=lambda i: abs(float(xs[i]) - x))
    return int(k) if abs(float(xs[k]) - x) < 0.02 * length(c) else None


def _crossing(c, first: bool) -> float | None:
    """When the leading wheel enters (first) or the last wheel leaves the tunnel, from the
    recorded wheel positions."""
    L, out = length(c), None
    for k in range(1, 5):
        ch = cm.channel(c, f"car.wheel[{k}].x")
        if ch is None:
            continue
        t, x = ch
        fwd = x[-1] > x[0]
        past = np.nonzero(((x > 0.0) if fwd else (x < L)) if first else ((x >= L) if fwd else (x <= 0.0)))[0]
        if past.size == 0:
            return None
        tk = float(t[past[0]])
        out = tk if out is None else (min(out, tk) if first else max(out, tk))
    return out


def exit_time(c) -> float | None:
    """When the last wheel leaves the tunnel."""
    return _crossing(c, first=False)


def entry_time(c) -> float | None:
    """When the leading wheel enters the tunnel."""
    return _crossing(c, first=True)


def derived(c) -> dict[str, Any]:
    """Per case: entry and exit times, the largest midspan heave after the exit, and at the
    monitor near the right support (0.9 L) the largest dynamic heave, when, and whether
    after the exit."""
    cache = c.__dict__.setdefault("_critical_speed", {})
    if cache:
        return cache
    te = exit_time(c)
    cache.update(t_exit=te, t_entry=entry_time(c), mid_after_exit=None, right={})
    ch = cm.channel(c, "midspan.w_z")
    if ch is not None and te is not None:
        t, y = ch
        after = t > te
        cache["mid_after_exit"] = float(np.max(np.abs(y[after] - y[0]))) if after.any() else None
    k = _monitor_near(c, 0.9 * length(c))
    chr_ = cm.channel(c, f"tunnel:monitor[{k}].w_z") if k is not None else None
    if chr_ is not None:
        t, y = chr_
        d = np.abs(y - y[0])
        i = int(np.argmax(d))
        xs = cm.monitors_x(c)
        cache["right"] = {"monitor": k, "x": float(xs.get(str(k), math.nan)), "max": float(d[i]), "t": float(t[i]),
                          "after_exit": None if te is None else bool(t[i] > te), "t_end": float(t[-1])}
    return cache


def view(c, sel: str | None = None, **values):
    """A copy of a case for the sweep figures: other axis values, and the derived figures
    as key figures (midspan.w_z_after_exit.dynamic_max_abs; midspan.w_z_right.dynamic_max_abs,
    the 0.9 L monitor); with `sel` (a key-figure path) its value also as midspan.sel.value."""
    d = derived(c)
    mid = c.figures.midspan or Midspan()
    extra = {**mid.extra, "w_z_after_exit": {"dynamic_max_abs": d.get("mid_after_exit")},
             "w_z_right": {"dynamic_max_abs": d["right"].get("max")}}
    fig = dataclasses.replace(c.figures, midspan=dataclasses.replace(mid, extra=extra))
    if sel is not None:
        extra["sel"] = {"value": cm.value(dataclasses.replace(c, figures=fig), sel)}
    return dataclasses.replace(c, values={**c.values, **values}, figures=fig)


# --------------------------------------------------------------------------------------
# Speed sweeps and their peaks
# --------------------------------------------------------------------------------------

MID = "midspan.w_z.dynamic_max_abs"
ENV = "profile.w_z.dynamic_max_abs"


@dataclasses.dataclass
class Sweep:
    """One family of cases (support, length, spacing, modes, damping) over the speeds."""

    key: tuple
    cases: list                                  # sorted by speed
    closed: ClosedForms
    peak_mid: tuple[float, float, int] | None    # (speed, heave, index of the largest sample)
    peak_env: tuple[float, float, int] | None
    band: tuple[float, float] | None             # speeds within 2 % of the largest midspan sample

    @property
    def name(self) -> str:
        return family_name(self.key)

    @property
    def resolved(self) -> bool:
        """A peak inside the sampled range, with samples on both sides."""
        return self.peak_mid is not None and 0 < self.peak_mid[2] < len(self.cases) - 1

    @property
    def peak_case(self):
        return self.cases[self.peak_mid[2]] if self.peak_mid else None

    def at(self, v: float):
        return next((c for c in self.cases if speed(c) == v), None)

    def value_at(self, v: float, key: str = MID) -> float | None:
        c = self.at(v)
        return None if c is None else cm.value(c, key)


def _peak_with_index(vs: list[float], ys: list[float | None]) -> tuple[float, float, int] | None:
    p = peak(vs, ys)
    if p is None:
        return None
    i = int(np.nanargmax([np.nan if y is None else y for y in ys]))
    return p[0], p[1], i


def sweeps(cases: Sequence) -> dict[tuple, Sweep]:
    """The finished cases grouped into speed sweeps, each with its peak and closed forms."""
    fams: dict[tuple, list] = {}
    for c in cases:
        if c.ok and speed(c) and cm.value(c, MID) is not None:
            fams.setdefault(family(c), []).append(c)
    out = {}
    for key, members in fams.items():
        members = sorted(members, key=speed)
        vs = [speed(c) for c in members]
        ym = [cm.value(c, MID) for c in members]
        out[key] = Sweep(key, members, closed_forms(members[0]), _peak_with_index(vs, ym),
                         _peak_with_index(vs, [cm.value(c, ENV) for c in members]),
                         plateau(vs, ym) if len(members) > 2 else None)
    return out


def _main(sw: dict[tuple, Sweep]) -> Sweep | None:
    if MAIN in sw:
        return sw[MAIN]
    boes = [s for k, s in sw.items() if k[0] == "BOES"]
    return max(boes or list(sw.values()), key=lambda s: len(s.cases), default=None)


def spacing_sweeps(sw: dict[tuple, Sweep], main: Sweep) -> list[Sweep]:
    """BOES and BOEF at every spacing, otherwise as the main sweep; by spacing, BOES first."""
    out = [s for k, s in sw.items() if k[1] == main.key[1] and k[3:] == main.key[3:]]
    return sorted(out, key=lambda s: (s.key[2], s.key[0] != "BOES"))


def length_sweeps(sw: dict[tuple, Sweep], main: Sweep) -> list[Sweep]:
    """The main sweep's support, spacing and damping at every length, modes scaled with it."""
    out = [s for k, s in sw.items() if k[0] == main.key[0] and k[2] == main.key[2] and k[4] == main.key[4]
           and k[3] == round(main.key[3] * k[1] / main.key[1])]
    return sorted(out, key=lambda s: s.key[1])


def variants(sw: dict[tuple, Sweep], main: Sweep) -> dict[str, Sweep]:
    """The main sweep with more modes ("modes") or without damping ("undamped")."""
    out = {}
    for k, s in sw.items():
        if k[:3] != main.key[:3] or k == main.key:
            continue
        if k[3] != main.key[3] and k[4] == main.key[4]:
            out["modes"] = s
        elif k[4] == 0.0 and k[3] == main.key[3]:
            out["undamped"] = s
    return out


def _pair(sps: list[Sweep], h: float) -> tuple[Sweep | None, Sweep | None]:
    return (next((s for s in sps if s.key[2] == h and s.key[0] == "BOES"), None),
            next((s for s in sps if s.key[2] == h and s.key[0] == "BOEF"), None))


def _gap(a: Sweep, b: Sweep) -> tuple[float, float] | None:
    """(smallest, largest) relative difference b/a - 1 of two sweeps' midspan curves at
    their common speeds."""
    g = [b.value_at(speed(c)) / cm.value(c, MID) - 1 for c in a.cases if b.value_at(speed(c))]
    return (min(g), max(g)) if g else None


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def _vline(ax, x, label, **kw):
    if x is not None and math.isfinite(x):
        ax.axvline(x, label=label, lw=1.0, **kw)


def fig_eq62(main: Sweep, path: Path) -> Path | None:
    """Fig. 6.2: eq. 6.2 per mode with both masses, eq. 6.3, the design speeds, the
    simulated peak."""
    cf = main.closed
    if cf.structural is None or cf.wet is None:
        return None
    L = length(main.cases[0])
    n_max = max(20, 2 * cf.structural.eq62_n)
    n = np.arange(1, n_max + 1)
    plt = cm.plt()
    fig, ax = plt.subplots(figsize=(7.6, 4.6))
    for i, (key, mk, lab) in enumerate((("structural", "o", "structural m (the thesis' m)"),
                                        ("wet", "s", "m + added mass (the model's heave modes)"))):
        d = cf.speeds(key)
        ax.plot(n, vcr_modes(L, cf.EI, d.m, cf.kf, n_max), marker=mk, ms=4, lw=1.0, color=f"C{i}",
                label=f"eq. 6.2, {lab}: lowest {d.eq62_min:.0f} m/s (n = {d.eq62_n})")
        ax.axhline(d.eq63, ls=":", lw=1.2, color=f"C{i}", label=f"eq. 6.3 (Graff), same m: {d.eq63:.0f} m/s")
    for v in THESIS["design_speeds"]:
        ax.axhline(v, color="0.3", lw=1.0, ls="-.")
        ax.text(n_max, v, f"design speed {v:g} m/s ", va="bottom", ha="right", fontsize=7)
    if main.peak_mid:
        ax.axhline(main.peak_mid[0], color="C3", lw=1.2, label=f"simulated peak: {main.peak_mid[0]:.0f} m/s")
    ax.axhline(THESIS["v_cr"], color="0.6", lw=1.2, ls="--", label="thesis' simulated ~300 m/s (Fig. 6.3)")
    ax.set_xlabel("mode number n (sin(n π x / L))")
    ax.set_ylabel("critical speed V_cr,n [m/s]")
    ax.set_ylim(0, None)
    ax.set_xticks(n[::2] if n_max > 12 else n)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, framealpha=0.9, loc="upper left")
    ax.set_title(f"Eq. 6.2 per mode (thesis Fig. 6.2): L = {L:g} m, EI = {cf.EI:.3g} N m²,"
                 f" k_f = {cf.kf:.3g} N/m²",
                 fontsize=9)
    fig.tight_layout()
    return cm.save(fig, path)


def _marks(sweep_of, thesis: bool = True, quasi_static: bool = True):
    """marks() for sweep_figure: the panel sweep's eq. 6.2 lowest mode and eq. 6.3 (both
    masses), the thesis' 300 m/s, the quasi-static deflection."""
    def marks(ax, members):
        sw = sweep_of(members)
        if sw is None:
            return
        wet, st = sw.closed.wet, sw.closed.structural
        if sw.resolved:
            _vline(ax, sw.peak_mid[0], f"simulated critical speed ({sw.key[0]}): {sw.peak_mid[0]:.0f} m/s", color="C3",
                   ls="-", alpha=0.6)
        _vline(ax, wet and wet.eq62_min, f"eq. 6.2 lowest mode (n = {wet and wet.eq62_n}), m + m_a", color="C2",
               ls="--")
        _vline(ax, wet and wet.eq63, "eq. 6.3, m + m_a", color="C4", ls=":")
        _vline(ax, st and st.eq63, "eq. 6.3, structural m", color="C5", ls=":")
        if thesis:
            _vline(ax, THESIS["v_cr"], "thesis ~300 m/s", color="0.6", ls="-.")
        qs = sw.closed.quasi_static_modal
        if quasi_static and qs:
            ax.axhline(qs * 1e3, color="0.4", lw=0.8, ls="--", label="quasi-static under the car (smeared, modal)")
    return marks


def _sweep_fig(views: list, path: Path, *, series: str, panels: str | None, title: str, sweep_of,
               y: str = MID, names: dict[str, str] | None = None, **kw) -> Path | None:
    return cm.sweep_figure(views, path, x="speed", y=y, series=series, panels=panels,
                           xlabel="train speed V [m/s]", ylabel="largest dynamic heave [mm]", title=title,
                           scale=1e3, names=names, marks=_marks(sweep_of, **kw))


def fig_main(main: Sweep, path: Path) -> Path | None:
    """Fig. 6.3: the main sweep's midspan, envelope, after-exit and 0.9 L maxima."""
    qs = (("midspan", MID), ("anywhere along the tunnel (41-point envelope)", ENV),
          ("midspan, after the last wheel has left", "midspan.w_z_after_exit.dynamic_max_abs"),
          ("0.9 L monitor", "midspan.w_z_right.dynamic_max_abs"))
    views = [view(c, sel=p, quantity=n) for n, p in qs for c in main.cases]
    names = {n: n for n, _ in qs}
    return _sweep_fig(views, path, series="quantity", panels=None, y="midspan.sel.value", names=names,
                      sweep_of=lambda m: main,
                      title=f"Largest dynamic heave against the speed, moving load, {main.name}")


def fig_spacing(sps: list[Sweep], path: Path) -> Path | None:
    """The simulated critical speed against the cable spacing, beside eqs. 6.2 and 6.3."""
    pts = [s for s in sps if s.resolved]
    if len({s.key[2] for s in pts}) < 2:
        return None
    plt = cm.plt()
    fig, ax = plt.subplots(figsize=(7.2, 4.5))
    for i, sup in enumerate(("BOES", "BOEF")):
        ss = [s for s in pts if s.key[0] == sup]
        if ss:
            hs = np.array([2 * s.key[2] for s in ss])
            v = np.array([s.peak_mid[0] for s in ss])
            lo = np.array([v_ - (s.band or (v_, v_))[0] for s, v_ in zip(ss, v)])
            hi = np.array([(s.band or (v_, v_))[1] - v_ for s, v_ in zip(ss, v)])
            ax.errorbar(hs * (1 + 0.02 * (i - 0.5)), v, yerr=[lo, hi], marker="o", capsize=3, color=f"C{i}",
                        label=f"simulated peak, {sup} (bar: within 2 % of the peak)")
    ref = [s for s in pts if s.key[0] == "BOES"] or pts
    hs = [2 * s.key[2] for s in ref]
    for key, col, lab in (("wet", "C2", "m + m_a"), ("structural", "C5", "structural m")):
        if all(s.closed.speeds(key) is not None for s in ref):
            ax.plot(hs, [s.closed.speeds(key).eq63 for s in ref], ls=":", color=col, marker="^", label=f"eq. 6.3, {lab}")
            ax.plot(hs, [s.closed.speeds(key).eq62_min for s in ref], ls="--", color=col, marker="v",
                    label=f"eq. 6.2 lowest mode, {lab}")
    ax.plot([THESIS["spacing_fig65"]], [THESIS["v_cr"]], marker="*", ms=12, color="0.5", ls="none",
            label="thesis: ~300 m/s at s = 100 m (Figs. 6.3, 6.5)")
    ax.set_xscale("log")
    from matplotlib.ticker import NullFormatter
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xticks(sorted(set(hs)))
    ax.set_xticklabels([f"{h:g}" for h in sorted(set(hs))])
    ax.set_xlabel("cable spacing s [m] (between two sets of the same kind; a station every s/2)")
    ax.set_ylabel("critical speed [m/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, framealpha=0.9)
    ax.set_title("Critical speed against the cable spacing (thesis Fig. 6.4, eq. 6.3), L = 1 km", fontsize=9)
    fig.tight_layout()
    return cm.save(fig, path)


def fig_time(cases: list, path: Path, title: str) -> Path | None:
    """Dynamic heave at midspan and at the 0.9 L monitor of a few cases, one column each,
    the time the car is on the tunnel shaded (leading wheel in, last wheel out)."""
    cases = [c for c in cases if c is not None and c.ok]
    if not cases:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(2, len(cases), figsize=(6.0 * len(cases), 6.2), squeeze=False, sharex="col")
    for j, c in enumerate(cases):
        d = derived(c)
        k = d["right"].get("monitor")
        for i, (name, lab) in enumerate((("midspan.w_z", "midspan"), (f"tunnel:monitor[{k}].w_z" if k else None,
                                                                         "0.9 L"))):
            ax = axes[i, j]
            ch = cm.channel(c, name) if name else None
            if ch is None:
                ax.set_visible(False)
                continue
            t, y = ch
            ax.plot(t, (y - y[0]) * 1e3, lw=1.0, color="C0")
            if d.get("t_entry") is not None and d.get("t_exit") is not None:
                ax.axvspan(d["t_entry"], d["t_exit"], color="0.92", zorder=0)
                ax.axvline(d["t_exit"], color="C3", lw=0.8, ls="--", label=f"last wheel leaves ({d['t_exit']:.2f} s)")
            ia = int(np.argmax(np.abs(y - y[0])))
            ax.plot(t[ia], (y[ia] - y[0]) * 1e3, "o", color="C3", ms=5,
                    label=f"largest: {abs(y[ia] - y[0]) * 1e3:.2f} mm at {t[ia]:.2f} s")
            ax.set_ylabel(f"dynamic heave at {lab} [mm]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7, framealpha=0.9)
            if i == 0:
                ax.set_title(f"{family_name(family(c))}, V = {speed(c):g} m/s", fontsize=8, loc="left")
            else:
                ax.set_xlabel("time t [s] (grey: the car on the tunnel)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------


def _f(x, fmt=".3g"):
    return cm.f(x, fmt)


def _mm(x, fmt=".3f"):
    return cm.scaled(x, 1e3, fmt)


INTRO = ("One car as a moving load (four wheel loads P0 = 160 kN, Table 5.10) crosses the tunnel in still"
         " water; the key figure is the largest dynamic midspan heave (from the static equilibrium) over"
         " the run, against the speed (the thesis' Fig. 6.3). This project's critical speed is the speed of"
         " the largest response: the vertex of the parabola through the largest sample and its"
         " neighbours, with the range of speeds within 2 % of the largest sample (the peaks are broad)."
         " The closed forms use each run's calculated parameters (section.EI, section.mass_per_length,"
         " section.added_mass, foundation.kf_z), with the structural mass m (the thesis' m and ρA) and"
         " with the added mass m_a of the water included. Station spacing h = cables.spacing; the thesis'"
         " 'cable spacing' s is the distance between two sets of the same kind, s = 2 h (Section 5.3:"
         " sets every 100 m, a support every 50 m).")


def _figures_main(sec: Section, main: Sweep, fd: Path) -> None:
    sec.figure(fig_eq62(main, fd / "eq62_modes.png"),
               "Eq. 6.2 per mode n of the 1 km tunnel (thesis Fig. 6.2), with the structural mass (the thesis' m)"
               " and with the added mass included; dotted: eq. 6.3, the same expression's minimum over a"
               " continuous wavenumber; dash-dotted: the design speeds 50 and 100 m/s; red: the simulated peak.")
    sec.figure(fig_main(main, fd / "midspan_vs_speed.png"),
               "Largest dynamic heave (from the static equilibrium) at midspan against the speed (thesis Fig. 6.3),"
               " with the largest anywhere along the tunnel (the profile envelope), at midspan after the last"
               " wheel has left, and at the 0.9 L monitor; vertical lines: eqs. 6.2 and 6.3 from the run's"
               " parameters and the thesis' ~300 m/s; horizontal: the quasi-static deflection under the car"
               " (10-mode hinged beam on the smeared foundation).")


def _figures_spacing(sec: Section, sps: list[Sweep], fd: Path) -> None:
    """Fig. 6.4: BOES and BOEF per spacing, and the critical speed against the spacing."""
    labels = {h: f"s = {2 * h:g} m (stations every {h:g} m)" for h in {s.key[2] for s in sps}}
    views = [view(c, model=s.key[0], spacing=labels[s.key[2]]) for s in sps for c in s.cases]

    def sweep_of(members):  # a panel's closed forms are those of its spacing
        hs = {family(c)[2] for c in members}
        return next((s for s in sps if s.key[2] in hs), None) if len(hs) == 1 else None
    names = {"BOES": "BOES (discrete cable stations)", "BOEF": "BOEF (smeared foundation)",
             **{v: v for v in labels.values()}}
    sec.figure(_sweep_fig(views, fd / "boes_boef_vs_speed.png", series="model", panels="spacing",
                          sweep_of=sweep_of, names=names,
                          title="BOES and BOEF: largest dynamic midspan heave against the speed per cable"
                                " spacing (thesis Fig. 6.4)"),
               "Largest dynamic midspan heave against the speed on discrete supports (BOES) and on the smeared"
               " foundation (BOEF), one panel per cable spacing s (thesis Fig. 6.4); lines: eqs. 6.2 and 6.3 of"
               " the panel's foundation stiffness, the quasi-static deflection on it.")
    sec.figure(fig_spacing(sps, fd / "critical_speed_vs_spacing.png"),
               "The simulated critical speed against the cable spacing, BOES and BOEF (bars: the speeds within"
               " 2 % of the largest sample), beside eq. 6.3 and the lowest mode of eq. 6.2 with both masses.")


def _figures_lengths(sec: Section, lns: list[Sweep], main: Sweep, fd: Path) -> None:
    """Fig. 6.5: the lengths at the main sweep's spacing."""
    labels = {s.key[1]: f"L = {s.key[1]:g} m ({s.key[3]} modes per field)" for s in lns}
    views = [view(c, length=labels[s.key[1]]) for s in lns for c in s.cases]
    sec.figure(_sweep_fig(views, fd / "lengths_vs_speed.png", series="length", panels=None,
                          names={v: v for v in labels.values()}, sweep_of=lambda m: main, quasi_static=False,
                          title=f"Largest dynamic midspan heave against the speed per length, s ="
                                f" {2 * main.key[2]:g} m (thesis Fig. 6.5)"),
               "Largest dynamic midspan heave against the speed for three tunnel lengths at the same cable"
               f" spacing (s = {2 * main.key[2]:g} m), modes scaled with the length (the same shortest"
               " wavelength, 200 m); lines: eqs. 6.2 and 6.3 of the 1 km tunnel.")


def _figures_variants(sec: Section, var: dict[str, Sweep], main: Sweep, fd: Path) -> None:
    names = {"main": f"{main.key[3]} modes, {main.key[4] * 100:g} % damping (this project's default)",
             "modes": "30 modes per field, 1 ms substeps", "undamped": "no structural damping (the thesis)"}
    views = [view(c, variant=k) for k, s in [("main", main), *var.items()] for c in s.cases]
    sec.figure(_sweep_fig(views, fd / "variants_vs_speed.png", series="variant", panels=None, names=names,
                          sweep_of=lambda m: main, quasi_static=False,
                          title=f"Mode count and structural damping, {main.name}"),
               "The main sweep with the thesis' 10 modes and this model's 2 % modal damping, against 30 modes"
               " per field (1 ms substeps) and against no structural damping (the thesis').")


def _figures_critical(sec: Section, main: Sweep, sps: list[Sweep], var: dict[str, Sweep], fd: Path) -> None:
    """Fig. 6.6 and the time histories at the critical speed."""
    boef = _pair(sps, main.key[2])[1]
    crit = [s.peak_case for s in (main, boef, var.get("undamped")) if s is not None and s.resolved]
    ref = main.at(100.0)
    env = [dataclasses.replace(c, values={"which": f"{family_name(family(c))}, {speed(c):g} m/s"})
           for c in [*crit, *([ref] if ref is not None else [])]]
    sec.figure(cm.envelope_figure(env, fd / "envelope_critical.png", series="which",
                                  names={c.values["which"]: c.values["which"] for c in env},
                                  quantities=[("w_z", "dynamic heave [mm]", 1e3),
                                              ("M_z", "dynamic bending moment M_z [MN m]", 1e-6)],
                                  title="Envelopes along the tunnel at the critical speed (thesis Fig. 6.6)"),
               "The largest and smallest dynamic heave and vertical bending moment at the 41 profile stations over"
               " the run (thesis Fig. 6.6), at the sampled speed nearest each sweep's critical speed, and at the"
               " design speed 100 m/s for scale.")
    # a supercritical speed for contrast: the first sampled 30 % above the critical speed
    sup = next((c for c in main.cases if speed(c) >= 1.3 * main.peak_mid[0]), None) if main.resolved else None
    undamped = [var["undamped"].peak_case] if "undamped" in var and var["undamped"].resolved else []
    sec.figure(fig_time([*crit[:1], *undamped, sup], fd / "time_critical.png",
                        "Dynamic heave at midspan and near the right support"),
               "Dynamic heave at midspan and at the 0.9 L monitor at the critical speed (with 2 % damping and"
               " without) and at a supercritical speed; grey: the car on the tunnel (leading wheel in, last wheel"
               " out); dot: the largest value of the record.")


def build(ctx: Context) -> Section:
    sec = Section(title="Critical speed (thesis Section 6.2, Figs. 6.2-6.6, eqs. 6.2, 6.3)")
    sec.intro = INTRO
    sw = sweeps(ctx.cases)
    main = _main(sw)
    if main is None:
        sec.answers.append("No finished case: nothing to report.")
        return sec
    fd = ctx.figdir
    sps = spacing_sweeps(sw, main)
    lns = length_sweeps(sw, main)
    var = variants(sw, main)
    _figures_main(sec, main, fd)
    if len(sps) > 1:
        _figures_spacing(sec, sps, fd)
    if len(lns) > 1:
        _figures_lengths(sec, lns, main, fd)
    if var:
        _figures_variants(sec, var, main, fd)
    _figures_critical(sec, main, sps, var, fd)
    sec.tables.append(_sweep_table(sw, main))
    sec.tables.append(_speed_table(main))
    if "undamped" in var:
        sec.tables.append(_speed_table(var["undamped"]))
    sec.comparison = comparison(main, sps, lns, var)
    sec.answers = answers(main, sps, lns, var)
    sec.findings = findings(sw, main)
    return sec


def _sweep_table(sw: dict[tuple, Sweep], main: Sweep):
    header = ["sweep", "K_v (eq. 4.7)", "k_f [N/m²]", "speeds [m/s]", "critical speed (midspan) [m/s]",
              "within 2 % [m/s]", "peak midspan heave [mm]", "quasi-static [mm]", "peak / quasi-static",
              "critical speed (envelope) [m/s]", "eq. 6.2 lowest, m + m_a [m/s] (n)", "eq. 6.3, m + m_a [m/s]",
              "eq. 6.2 lowest / eq. 6.3, structural m [m/s]"]
    rows = []
    for s in sorted(sw.values(), key=lambda s: (s is not main, s.key)):
        cf, wet, st = s.closed, s.closed.wet, s.closed.structural
        qs = cf.quasi_static_modal
        pk = s.peak_mid if s.resolved else None
        rows.append([s.name, _f(cf.Kv, ".3g"), _f(cf.kf, ".4g"),
                     f"{len(s.cases)} ({speed(s.cases[0]):g}-{speed(s.cases[-1]):g})",
                     _f(pk[0], ".0f") if pk else "not resolved",
                     f"{s.band[0]:.0f}-{s.band[1]:.0f}" if s.band and pk else "-",
                     _mm(s.peak_mid[1] if s.peak_mid else None), _mm(qs),
                     _f(s.peak_mid[1] / qs if s.peak_mid and qs else None, ".2f"),
                     _f(s.peak_env[0] if s.peak_env else None, ".0f"),
                     f"{_f(wet and wet.eq62_min, '.0f')} ({wet.eq62_n if wet else '-'})", _f(wet and wet.eq63, ".0f"),
                     f"{_f(st and st.eq62_min, '.0f')} / {_f(st and st.eq63, '.0f')}"])
    return ("Critical speed per sweep", header, rows)


def _speed_table(s: Sweep):
    header = ["V [m/s]", "midspan max [mm]", "at t [s]", "last wheel leaves [s]", "midspan after the exit [mm]",
              "envelope max [mm]", "at x [m]", "0.9 L max [mm]", "at t [s]", "0.9 L max after the exit"]
    rows = []
    for c in s.cases:
        d = derived(c)
        r = d["right"]
        rows.append([f"{speed(c):g}", _mm(cm.value(c, MID)), _f(cm.value(c, "midspan.w_z.t_dynamic_max"), ".2f"),
                     _f(d.get("t_exit"), ".2f"), _mm(d.get("mid_after_exit")), _mm(cm.value(c, ENV)),
                     _f(cm.value(c, "profile.w_z.x_dynamic_max"), ".0f"), _mm(r.get("max")), _f(r.get("t"), ".2f"),
                     {True: "yes", False: "no", None: "-"}[r.get("after_exit")]])
    return (f"Per speed, {s.name}", header, rows)


def _after_exit_from(s: Sweep) -> float | None:
    """The lowest sampled speed from which on the 0.9 L maximum always occurs after the exit."""
    flags = [(speed(c), derived(c)["right"].get("after_exit")) for c in s.cases]
    v = None
    for sp, fl in reversed(flags):
        if not fl:
            break
        v = sp
    return v


def _row_critical_speed(main: Sweep, vu: float | None) -> list[str] | None:
    """The simulated critical speed (the thesis' Fig. 6.3), or why it is not resolved."""
    v = main.peak_mid[0] if main.resolved else None
    speeds = [speed(c) for c in main.cases]
    if v is None:
        if not main.peak_mid:
            return None
        return ["critical speed: the speed of the largest midspan heave", "~300 m/s (Fig. 6.3, Section 6.2)",
                f"not resolved: the largest sample is at the end of the range ({main.peak_mid[0]:g} m/s)", "-",
                "sample more speeds."]
    return [f"critical speed: the speed of the largest midspan heave ({main.name}, moving load, still"
            " water)", "~300 m/s (Fig. 6.3, Section 6.2)",
            f"{v:.0f} m/s, largest {main.peak_mid[1] * 1e3:.3f} mm; within 2 % of it from"
            f" {main.band[0]:.0f} to {main.band[1]:.0f} m/s ({len(speeds)} speeds from {min(speeds):g} to"
            f" {max(speeds):g} m/s)" + (f"; without structural damping {vu:.0f} m/s" if vu else ""),
            cm.pct(v, THESIS["v_cr"]) + (f" (undamped {cm.pct(vu, THESIS['v_cr'])})" if vu else ""),
            "agrees within the thesis' 'around 300 m/s' and the breadth of the peak. Both are a modal hinged"
            " beam with 10 heave modes on the same cables; this model's 2 % modal damping (the thesis has"
            " none, docs/tunnel-model.md item 7) moves the peak" +
            (f" from {vu:.0f} m/s (undamped) down to {v:.0f} m/s: see the damping row" if vu else "") + "."]


def _row_eq62(main: Sweep, v: float | None, wet: CriticalSpeeds, st: CriticalSpeeds) -> list[str]:
    """Eq. 6.2's lowest mode with both masses against the simulated critical speed."""
    return ["lowest critical speed of eq. 6.2 over the modes (Fig. 6.2)",
            "'in line with' the simulated ~300 m/s (Section 6.2)",
            f"{wet.eq62_min:.0f} m/s (mode n = {wet.eq62_n}) with m + m_a = {wet.m:.4g} kg/m;"
            f" {st.eq62_min:.0f} m/s (n = {st.eq62_n}) with the structural m = {st.m:.4g} kg/m",
            f"{cm.pct(wet.eq62_min, THESIS['v_cr'])} (m + m_a), {cm.pct(st.eq62_min, THESIS['v_cr'])}"
            " (structural m) from 300 m/s" + (f"; the simulated peak is {cm.pct(v, wet.eq62_min)} from"
                                              " eq. 6.2 with m + m_a" if v else ""),
            "in line only with the added mass included: eq. 6.2 equates the load's passage frequency"
            " n π V / L with the natural frequencies, and the heave modes carry m + m_a (Section 2.4.4; the"
            " model's wet frequencies, Table 5.5). With the structural mass alone (the thesis' m as"
            f" printed) the lowest speed is {cm.pct(st.eq62_min, wet.eq62_min)} higher, far from"
            " any simulated peak: the thesis' Fig. 6.2 is in line with its 300 m/s only with the wet mass,"
            " as its wet natural frequencies (Table 5.5, eq. 4.9) carry it."]


def _row_design_speeds(main: Sweep, wet: CriticalSpeeds) -> list[str]:
    at100 = main.value_at(100.0)
    qs = main.closed.quasi_static_modal
    return ["design speeds against the critical speeds of eq. 6.2 (Fig. 6.2)",
            "V_cr,n always above the design speed: no resonance expected (Section 6.2)",
            f"lowest V_cr,n {wet.eq62_min:.0f} m/s = {wet.eq62_min / 100.0:.1f} x 100 m/s"
            f" ({wet.eq62_min / 50.0:.1f} x 50 m/s)" +
            (f"; simulated midspan heave at 100 m/s {at100 * 1e3:.3f} mm = {at100 / qs:.2f} x the"
             f" quasi-static {qs * 1e3:.3f} mm" + (f", {at100 / main.peak_mid[1] * 100:.0f} % of the peak"
                                                    if main.peak_mid else "") if at100 and qs else ""),
            "-",
            "agrees: both design speeds lie far below every modal critical speed; the response at"
            " 100 m/s is close to the quasi-static deflection under the car (the ratio: the free vibration"
            " the passage adds, and BOES against the smeared closed form), far below the resonant peak."]


def _row_eq63(main: Sweep, v: float, wet: CriticalSpeeds, st: CriticalSpeeds) -> list[str]:
    rw, rs = wet.eq63 / v - 1, st.eq63 / v - 1
    lam = 2 * math.pi / critical_wavenumber(main.closed.kf, main.closed.EI)
    return ["eq. 6.3 (Graff, infinite beam) against the simulated critical speed",
            "'predicts a velocity which is 30 % higher than the corresponding simulation' (Section 6.2)",
            f"{wet.eq63:.0f} m/s with m + m_a ({rw * 100:+.0f} % from the simulated {v:.0f} m/s);"
            f" {st.eq63:.0f} m/s with the structural m ({rs * 100:+.0f} %)",
            f"{rw * 100 - 30:+.0f} points (m + m_a), {rs * 100 - 30:+.0f} points (structural m)",
            "eq. 6.3 is eq. 6.2 minimised over a continuous wavenumber (k = (k_f/EI)^(1/4), a wavelength"
            f" of {lam:.0f} m): with the same m it lies at or just below eq. 6.2's lowest mode, so the"
            " thesis cannot have eq. 6.2 'in line' with its simulation and eq. 6.3 '30 % higher' with one"
            " mass: a thesis inconsistency. Its '30 % higher' fits eq. 6.3 with the structural mass (ρA"
            " of the section, as eq. 6.3 defines it), which leaves out the water the tube carries; with"
            " m + m_a eq. 6.3 meets this model's finite-beam peak, so the finite beam's critical speed is"
            " not below the infinite beam's, as Dimitrovová and Rodrigues state and the thesis disputes."]


def _boes_boef_pairs(sps: list[Sweep]) -> list[tuple[float, Sweep, Sweep, tuple[float, float]]]:
    """(station spacing, BOES sweep, BOEF sweep, _gap of BOEF to BOES) per spacing run on both."""
    pairs = [(h, *_pair(sps, h)) for h in sorted({s.key[2] for s in sps})]
    return [(h, a, b, _gap(a, b)) for h, a, b in pairs if a is not None and b is not None and _gap(a, b)]


def _vcr_cell(s: Sweep) -> str:
    return f"{s.peak_mid[0]:.0f}" if s.resolved else "-"


def _within_band(x: Sweep, y: Sweep) -> bool:
    """y's critical speed lies inside x's 2 % band."""
    return bool(x.band and x.resolved and y.resolved and x.band[0] <= y.peak_mid[0] <= x.band[1])


def _row_boes_boef(main: Sweep, pairs) -> list[str]:
    """BOES against BOEF per spacing (Fig. 6.4): how far the curves and the critical speeds
    differ, and where K_v passes Sato's bound."""
    txt = "; ".join(f"s = {2 * h:g} m: critical speed BOES {_vcr_cell(a)} / BOEF {_vcr_cell(b)} m/s, BOEF"
                    f" {g[0] * 100:+.0f} to {g[1] * 100:+.0f} % of BOES (K_v {_f(a.closed.Kv, '.3f')})"
                    for h, a, b, g in pairs)
    worst = max(pairs, key=lambda p: max(abs(p[3][0]), abs(p[3][1])))
    kv_over = [p for p in pairs if (p[1].closed.Kv or 0) > THESIS["sato_Kv_max"]]
    # the smeared foundation's share of the stations' stiffness: n stations, one every h, over L
    n_st = calc(main.cases[0], "cables.n_stations_calc")
    share = n_st * main.key[2] / main.key[1] if n_st else None
    both = [2 * h for h, a, b, _ in pairs if _within_band(a, b) and _within_band(b, a)]
    one = [2 * h for h, a, b, _ in pairs if (_within_band(a, b) or _within_band(b, a)) and 2 * h not in both]
    dv = [abs(a.peak_mid[0] - b.peak_mid[0]) for _, a, b, _ in pairs if a.resolved and b.resolved]
    return ["BOES against BOEF (Fig. 6.4)",
            "the lines 'find almost perfect overlap'; K_v below Sato's 0.05 for every spacing (Section 6.2)",
            txt, f"largest gap {max(abs(worst[3][0]), abs(worst[3][1])) * 100:.0f} % (s = {2 * worst[0]:g} m)"
            + (f"; critical speeds up to {max(dv):.0f} m/s apart" if dv else ""),
            "the same curves up to a near-constant factor: the BOEF's k_f = Σ K_s / L spreads the"
            + (f" {n_st:.0f} stations over L, {share * 100:.0f} % of the stiffness the BOES has in the"
               f" interior (a station every {main.key[2]:g} m), so its quasi-static deflection, ∝"
               " k_f^(-3/4), is a few per cent larger" if share else " stations over L")
            + ". The peaks are broad and flat, so the speed of the largest sample moves between the"
            " models by more than the curves do"
            + (f": each model's critical speed lies within the other's 2 % band at s ="
               f" {', '.join(f'{x:g}' for x in both)} m" if both else "")
            + (f"{'; ' if both else ': '}one within the other's at s = {', '.join(f'{x:g}' for x in one)} m"
               " (a curve with two humps of nearly equal height)" if one else "")
            + (f". At s = {', '.join(f'{2 * p[0]:g}' for p in kv_over)} m K_v exceeds Sato's 0.05"
               " (K_v = k_v h³ / 24 EI grows with the cube of the spacing), which the thesis says none of"
               " its spacings does" + ("; the curves separate most there, as Sato's bound predicts"
                                       if worst in kv_over else "") if kv_over else "") + "."]


def _row_spacing(boes: list[Sweep]) -> list[str]:
    """The critical speed against the spacing (BOES, more than one spacing) beside eq. 6.3's scaling."""
    a, b = boes[0], boes[-1]
    sim, g = b.peak_mid[0] / a.peak_mid[0], b.closed.wet.eq63 / a.closed.wet.eq63
    mono = all(x.peak_mid[0] > y.peak_mid[0] for x, y in zip(boes, boes[1:]))
    return ["critical speed against the cable spacing (Fig. 6.4, eq. 6.3)",
            "decreases as the spacing grows, following eq. 6.3 (Section 6.2)",
            ", ".join(f"s = {2 * s.key[2]:g} m: {s.peak_mid[0]:.0f} m/s"
                      f" (eq. 6.3 {s.closed.wet.eq63:.0f})" for s in boes)
            + f"; {2 * b.key[2]:g} m against {2 * a.key[2]:g} m: simulated x{sim:.3f},"
            f" eq. 6.3 x{g:.3f}", f"{cm.pct(sim, g)} on the ratio",
            ("agrees" if mono else "differs") + ": " + ("the critical speed falls monotonically with the"
            " spacing, " if mono else "the critical speed does not fall monotonically, ") +
            "as eq. 6.3's k_f^(1/4) says (k_f ∝ 1/s); the finite beam follows the infinite beam's scaling"
            " within the breadth of its peaks (the table's 2 % bands)."]


def _row_lengths(lns: list[Sweep]) -> list[str]:
    vs = [s.peak_mid[0] for s in lns]
    pk_grows = all(x.peak_mid[1] < y.peak_mid[1] for x, y in zip(lns, lns[1:]))
    return ["critical speed against the tunnel length at the same spacing (Fig. 6.5)",
            "always at ~300 m/s for every length, spacing 100 m (Section 6.2)",
            ", ".join(f"L = {s.key[1]:g} m: {s.peak_mid[0]:.0f} m/s (within 2 % from {s.band[0]:.0f} to"
                      f" {s.band[1]:.0f}; peak {s.peak_mid[1] * 1e3:.2f} mm)" for s in lns),
            f"spread {(max(vs) - min(vs)) / np.mean(vs) * 100:.1f} % of the mean",
            "agrees: the critical speed is a property of the section and the foundation (eq. 6.3 has no L)."
            + (" The length sets how long the load drives the resonance: the peak grows with L while its"
               " speed stays." if pk_grows else "") + " The shortest tunnel's lowest modes sample the"
            " wavenumber axis coarsely (π/L), which widens and shifts its peak a little."]


def _row_modes(main: Sweep, s: Sweep, g: tuple[float, float]) -> list[str]:
    """The main sweep against the one with 30 modes per field."""
    return ["sensitivity: 30 modes per field (1 ms substeps) instead of 10",
            "10 modes per field (Table 5.5)",
            f"critical speed {s.peak_mid[0]:.0f} against {main.peak_mid[0]:.0f} m/s; peak"
            f" {s.peak_mid[1] * 1e3:.3f} against {main.peak_mid[1] * 1e3:.3f} mm; curves"
            f" {g[0] * 100:+.1f} to {g[1] * 100:+.1f} %",
            f"{cm.pct(s.peak_mid[0], main.peak_mid[0])} (speed), {cm.pct(s.peak_mid[1], main.peak_mid[1])}"
            " (peak)",
            "converged: the thesis' 10 modes resolve the critical wavelength"
            f" ({2 * math.pi / critical_wavenumber(main.closed.kf, main.closed.EI):.0f} m; the"
            " 10th mode's is 200 m), so 30 modes change the curve by no more than shown."]


def _row_undamped(main: Sweep, s: Sweep, g: tuple[float, float]) -> list[str]:
    """The main sweep against the one without structural damping."""
    late = [speed(c) for c in s.cases if _when(cm.value(c, "midspan.w_z.t_dynamic_max"),
                                               derived(c)["t_exit"], 0.0) == "after"]
    return ["sensitivity: no structural damping (the thesis' model)",
            "no structural damping (the thesis gives none: docs/tunnel-model.md item 7)",
            f"critical speed {s.peak_mid[0]:.0f} against {main.peak_mid[0]:.0f} m/s with 2 %; peak"
            f" {s.peak_mid[1] * 1e3:.3f} against {main.peak_mid[1] * 1e3:.3f} mm; curves"
            f" {g[0] * 100:+.0f} to {g[1] * 100:+.0f} %",
            f"{cm.pct(s.peak_mid[0], main.peak_mid[0])} (speed), {cm.pct(s.peak_mid[1], main.peak_mid[1])}"
            " (peak)",
            "without damping the free vibration the load leaves behind does not decay, and from"
            + (f" {min(late):g} m/s" if late else " the peak") + " on the midspan maximum occurs"
            " after the car has left: the maximum over the record then grows most above the resonance"
            " and the peak moves up, bracketing the thesis' 300 m/s between the two. Undamped, that"
            " maximum can still grow with the record's length (the free modes' contributions keep"
            " adding up at times the record decides; here 6 s after the exit); the 2 % of this model"
            " makes it definite."]


def comparison(main: Sweep, sps: list[Sweep], lns: list[Sweep], var: dict[str, Sweep]) -> list[list[str]]:
    wet, st = main.closed.wet, main.closed.structural
    v = main.peak_mid[0] if main.resolved else None
    und = var.get("undamped")
    vu = und.peak_mid[0] if und is not None and und.resolved else None
    rows = [_row_critical_speed(main, vu)]
    if wet and st:
        rows += [_row_eq62(main, v, wet, st), _row_design_speeds(main, wet)]
    if wet and st and v:
        rows.append(_row_eq63(main, v, wet, st))
    pairs = _boes_boef_pairs(sps)
    if pairs:
        rows.append(_row_boes_boef(main, pairs))
    boes = [s for s in sps if s.key[0] == "BOES" and s.resolved and s.closed.wet is not None]
    if len(boes) > 1:
        rows.append(_row_spacing(boes))
    if len(lns) > 1 and all(s.resolved for s in lns):
        rows.append(_row_lengths(lns))
    if v is not None:
        rows.append(_where_row(main, und))
    for k, s in var.items():
        if not (s.resolved and main.resolved):
            continue
        g = _gap(main, s)
        if k == "modes":
            rows.append(_row_modes(main, s, g))
        else:
            rows.append(_row_undamped(main, s, g))
    return [r for r in rows if r is not None]


def _when(t: float | None, t_exit: float | None, tol: float = 0.05) -> str:
    """'before', 'as' or 'after' the exit (within tol seconds: 'as')."""
    if t is None or t_exit is None:
        return "-"
    return "as" if abs(t - t_exit) <= tol else ("after" if t > t_exit else "before")


def _where_row(main: Sweep, und: Sweep | None) -> list[str]:
    def one(s: Sweep) -> tuple[str, bool, str, float | None]:
        """(text, maximum in the right quarter, when against the exit, after-exit-from speed)."""
        pc = s.peak_case
        d = derived(pc)
        r = d["right"]
        xr = cm.value(pc, "profile.w_z.x_dynamic_max")
        L = length(pc)
        lead = None if r.get("t") is None or d.get("t_entry") is None else speed(pc) * (r["t"] - d["t_entry"])
        v_from = _after_exit_from(s)
        txt = (f"{s.name}, {speed(pc):g} m/s: envelope maximum {_mm(cm.value(pc, ENV))} mm at x = {xr:.0f} m"
               f" ({xr / L:.2f} L; midspan {_mm(cm.value(pc, MID))} mm); at 0.9 L {_mm(r.get('max'))} mm at"
               f" t = {_f(r.get('t'), '.2f')} s, " + _when(r.get("t"), d.get("t_exit")) +
               f" the last wheel leaves ({_f(d.get('t_exit'), '.2f')} s)"
               + (f", the leading wheel at x = {lead:.0f} m" if lead is not None and not r.get("after_exit") else "")
               + (f"; after the exit at every speed from {v_from:g} m/s" if v_from else ""))
        return txt, xr > 0.75 * L, _when(r.get("t"), d.get("t_exit")), v_from

    parts = [one(main)] + ([one(und)] if und is not None and und.resolved else [])
    near = all(p[1] for p in parts)
    verdict = ("agrees" if near and parts[0][2] == "after" else "agrees on where" if near else "differs")
    word = {"after": "after the car has left", "as": "as the car leaves", "before": "just before the car leaves",
            "-": "-"}
    expl = (f"{verdict}: at the critical speed the load runs with the bending wave it excites and piles it up"
            " against the right hinge, where the largest deflection of the whole run occurs ("
            + word[parts[0][2]] + " with 2 % damping" + (", " + word[parts[1][2]] + " without damping"
                                                          if len(parts) > 1 else "")
            + "); the wave reflected there travels back along the empty tunnel, consistent with the midspan's"
            " largest values above the critical speed coming after the exit. The thesis' 'after the vehicle"
            " leaves' holds here from "
            + " and ".join(f"{p[3]:g} m/s ({'2 %' if i == 0 else 'no'} damping)" for i, p in enumerate(parts) if p[3])
            + " on (the per-speed tables; the critical speeds: "
            + " and ".join(f"{s_.peak_mid[0]:.0f} m/s" for s_ in [main, *([und] if len(parts) > 1 else [])]) + ").")
    return ["where and when the largest displacement occurs at the critical speed (Fig. 6.6)",
            "close to the right support, developing after the vehicle leaves the structure (Section 6.2)",
            "; ".join(p[0] for p in parts), "-", expl]


def answers(main: Sweep, sps: list[Sweep], lns: list[Sweep], var: dict[str, Sweep]) -> list[str]:
    out = []
    wet, st = main.closed.wet, main.closed.structural
    qs = main.closed.quasi_static_modal
    if main.resolved:
        v = main.peak_mid[0]
        out.append(f"**What is the critical speed?** The largest dynamic midspan heave under a moving load"
                   f" ({main.name}) peaks at {v:.0f} m/s with {main.peak_mid[1] * 1e3:.2f} mm"
                   + (f", {main.peak_mid[1] / qs:.1f} times the quasi-static {qs * 1e3:.2f} mm under the car"
                      if qs else "")
                   + f"; the peak is broad (within 2 % from {main.band[0]:.0f} to {main.band[1]:.0f} m/s; thesis:"
                   " ~300 m/s)" + (f", and without structural damping it lies at {var['undamped'].peak_mid[0]:.0f} m/s"
                                   if "undamped" in var and var["undamped"].resolved else "") + "."
                   + (f" Eq. 6.2's lowest mode gives {wet.eq62_min:.0f} m/s and eq. 6.3 {wet.eq63:.0f} m/s with"
                      f" the added mass, {st.eq62_min:.0f} and {st.eq63:.0f} m/s with the structural mass alone:"
                      " the closed forms locate the peak only when the water the tube carries along is counted."
                      if wet and st else ""))
        at100 = main.value_at(100.0)
        out.append(f"**Are the design speeds safe?** Yes: 50 and 100 m/s are {v / 100:.1f} to {v / 50:.1f} times"
                   " below the critical speed" + (f"; at 100 m/s the midspan heave is {at100 * 1e3:.2f} mm,"
                                                  f" {at100 / main.peak_mid[1] * 100:.0f} % of the resonant peak"
                                                  if at100 else "") + ", as the thesis concludes from Fig. 6.2.")
    boes = [s for s in sps if s.key[0] == "BOES" and s.resolved]
    if len(boes) > 1:
        out.append("**Does the cable spacing matter, and the support model?** " + ", ".join(
            f"s = {2 * s.key[2]:g} m: {s.peak_mid[0]:.0f} m/s" for s in boes)
            + " on BOES: the critical speed falls as the spacing grows (the foundation softens), close to eq. 6.3's"
              " k_f^(1/4). BOES and BOEF give the same curves up to a few per cent (the smeared stiffness over the"
              " whole length is a little below the stations' own), and both critical speeds per spacing.")
    if len(lns) > 1 and all(s.resolved for s in lns):
        out.append("**Does the length matter?** " + ", ".join(f"L = {s.key[1]:g} m: {s.peak_mid[0]:.0f} m/s"
                                                              for s in lns)
                   + ": the critical speed is a property of the cross-section and the foundation, not of the span;"
                     " the longer tunnel drives the resonance longer and reaches a larger peak.")
    if main.resolved:
        pc = main.peak_case
        r = derived(pc)["right"]
        out.append(f"**Where is the largest displacement?** Near the right support: at {speed(pc):g} m/s the envelope"
                   f" peaks at x = {cm.value(pc, 'profile.w_z.x_dynamic_max'):.0f} m with {_mm(cm.value(pc, ENV))} mm,"
                   f" about {cm.value(pc, ENV) / cm.value(pc, MID):.1f} times the midspan value, "
                   + {"after": "after", "as": "as", "before": "just before",
                      "-": "when"}[_when(r.get("t"), derived(pc)["t_exit"])]
                   + " the car leaves; a design check of the"
                   " critical speed must look at the whole envelope, not the midspan.")
    return out


def findings(sw: dict[tuple, Sweep], main: Sweep) -> dict[str, Any]:
    wet, st = main.closed.wet, main.closed.structural
    out: dict[str, Any] = {"critical_speed_m_s": main.peak_mid[0] if main.resolved else None,
                           "critical_band_m_s": list(main.band) if main.band else None,
                           "peak_midspan_heave_m": main.peak_mid[1] if main.peak_mid else None,
                           "eq62_lowest_m_s": wet and wet.eq62_min, "eq62_lowest_structural_m_s": st and st.eq62_min,
                           "eq63_m_s": wet and wet.eq63, "eq63_structural_m_s": st and st.eq63,
                           "critical_speed_per_sweep_m_s": {s.name: s.peak_mid[0] for s in sw.values() if s.resolved}}
    if main.resolved:
        out["x_envelope_max_m"] = cm.value(main.peak_case, "profile.w_z.x_dynamic_max")
    return out
