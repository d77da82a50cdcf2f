"""The whole-train study's section: thesis Section 6.8, Table 6.4, Figs. 6.17-6.19.

The 8-car train against one car in LC8 (the thesis' storm case) at 50 and 100 m/s
(studies/train.toml): the carbody centre acceleration spectra of the single car and of
the train's first and last cars (Fig. 6.17), their Sperling indices beside Table 6.4
(and every car of the train, for a trend along it), the dynamic displacement envelopes
along the tunnel (Fig. 6.18) and the bending-moment envelopes (Fig. 6.19), with the
thesis' two statements on them quantified.

Moment names: ``M_y = -EI w_y''`` is the moment of the sway deflection (bending in the
horizontal plane: the thesis' "sway direction", Fig. 6.19a), ``M_z = -EI w_z''`` the
moment of the heave deflection (vertical plane: "heave direction", Fig. 6.19b); the
index names the displacement, not the moment vector (docs/tunnel-model.md, Outputs).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .base import Context, Section
from . import common as cm
from .. import study_summary as studymod
from ..thesis_claims import CLAIMS

F = studymod.THESIS_SPERLING_FACTOR
#: Table 6.4 (thesis units, m/s^2): ride quality, ride comfort.
TABLE_6_4 = {role: tuple(CLAIMS.value("train.table_6_4")[f"{role} train car"]) for role in ("single", "first", "last")}
#: The central part of the crossing for the thesis' moment statement (fraction of L).
CENTRAL = (0.25, 0.75)
_ROLE = {"single": "single train car", "first": "first car of the train", "last": "last car of the train"}


# --------------------------------------------------------------------------------------
# What a case is
# --------------------------------------------------------------------------------------

# The vehicle and tunnel facts every moving-vehicle section reads (sections.common).
n_cars, speed, length = cm.n_cars, cm.car_speed, cm.tunnel_length


def pairs(cases) -> list[tuple[float, Any, Any]]:
    """(speed, single-car case, train case) per speed, both finished."""
    ok = [c for c in cases if c.ok]
    out = []
    for v in sorted({speed(c) for c in ok if speed(c)}):
        single = next((c for c in ok if speed(c) == v and n_cars(c) == 1), None)
        train = next((c for c in ok if speed(c) == v and n_cars(c) > 1), None)
        if single is not None and train is not None:
            out.append((v, single, train))
    return out


def car_key(c, i: int, key: str) -> float | None:
    """A comfort figure of car i (1-based) of a case."""
    return cm.value(c, f"car[{i}].{key}")


def car_calc(c, name: str) -> float | None:
    """A calculated parameter of the case's first car (summary.json)."""
    return cm.first_car_calculated(c, name)


def roles(single, train) -> dict[str, tuple[Any, int]]:
    """The three cars Table 6.4 compares: role -> (case, car number in it)."""
    return {"single": (single, 1), "first": (train, 1), "last": (train, n_cars(train))}


# --------------------------------------------------------------------------------------
# Envelopes
# --------------------------------------------------------------------------------------


def envelope(c, q: str) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(x, dynamic max, dynamic min) of a profile quantity: the running extremes less the
    static shape the run starts in."""
    p = cm.profile(c)
    if f"{q}_max" not in p:
        return None
    base = p.get(f"{q}_start", np.zeros_like(p["x"]))
    return p["x"], p[f"{q}_max"] - base, p[f"{q}_min"] - base


def _central_side(s: np.ndarray, t: np.ndarray, side: str) -> dict[str, Any]:
    """One side (largest or smallest) of the envelopes in the central part: the
    magnitudes of the single car (s) and the train (t) compared station by station."""
    ms, mt = np.abs(s), np.abs(t)
    ok = ms > 0
    rel = (mt[ok] - ms[ok]) / ms[ok]
    return {f"{side}_central_train_higher": int(np.sum(mt > ms)),
            f"{side}_central_rel_mean": float(np.mean(rel)) if rel.size else None,
            f"{side}_central_rel_max": float(np.max(rel)) if rel.size else None,
            f"{side}_central_rel_min": float(np.min(rel)) if rel.size else None,
            f"{side}_central_abs_max": float(np.max(mt - ms)) if mt.size else None,
            f"{side}_central_abs_mean": float(np.mean(mt - ms)) if mt.size else None,
            f"{side}_central_single": float(np.max(ms)) if ms.size else None,
            f"{side}_central_train": float(np.max(mt)) if mt.size else None}


def envelope_comparison(single, train, q: str) -> dict[str, Any] | None:
    """How far the train's envelope is from the single car's: the largest difference of
    either side over the largest dynamic value of the single car, and in the central part
    of the tunnel the magnitudes of both sides (train against single)."""
    a, b = envelope(single, q), envelope(train, q)
    if a is None or b is None or len(a[0]) != len(b[0]):
        return None
    x, smax, smin = a
    _, tmax, tmin = b
    top = float(max(np.max(np.abs(smax)), np.max(np.abs(smin))))
    if top == 0:
        return None
    dmax, dmin = tmax - smax, tmin - smin
    i = int(np.argmax(np.maximum(np.abs(dmax), np.abs(dmin))))
    L = float(x[-1])
    # the tolerance keeps the profile stations at 0.25 L and 0.75 L in the band despite rounding
    mid = (x >= CENTRAL[0] * L - 1e-9) & (x <= CENTRAL[1] * L + 1e-9)
    out = {"top_single": top, "top_train": float(max(np.max(np.abs(tmax)), np.max(np.abs(tmin)))),
           "max_diff_abs": float(max(abs(dmax[i]), abs(dmin[i]))),
           "max_diff_rel": float(max(abs(dmax[i]), abs(dmin[i]))) / top, "x_max_diff": float(x[i]),
           "n_central": int(mid.sum())}
    for side, s, t in (("max", smax, tmax), ("min", smin, tmin)):
        out.update(_central_side(s[mid], t[mid], side))
    return out


def envelope_comparisons(prs) -> dict[tuple[float, str], dict[str, Any]]:
    """envelope_comparison of every speed and quantity that has both envelopes."""
    env = {}
    for v, single, train in prs:
        for q in _ENV_QS:
            e = envelope_comparison(single, train, q)
            if e is not None:
                env[(v, q)] = e
    return env


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def _speed_title(ax, v: float) -> None:
    ax.set_title(f"LC8, V = {v:g} m/s", fontsize=9, loc="left")


def _central_band(ax, single) -> None:
    """Grey: the central part of the thesis' moment statement; the zero line."""
    L = length(single)
    ax.axvspan(CENTRAL[0] * L, CENTRAL[1] * L, color="0.94", zorder=0)
    ax.axhline(0, color="0.5", lw=0.6)


def _spectra_panel(ax, v: float, single, train) -> bool:
    """One speed of Fig. 6.17; whether any spectrum was drawn."""
    top = 0.0
    for k, (role, (c, i)) in enumerate(roles(single, train).items()):
        sel = "car" if i == 1 else f"car[{i}]"
        ch = cm.channel(c, f"{sel}.body.az")
        w = cm.window(c, sel)
        if ch is None or not w:
            continue
        f, p = cm.spectrum(ch[0], ch[1], w[0], w[1], "psd")
        keep = (f >= 0.1) & (f <= 10.0)
        if not np.any(p[keep] > 0):
            continue
        ax.loglog(f[keep], p[keep], color=("k", "C0", "C3")[k], lw=(2.0, 1.1, 1.1)[k], ls=("-", "--", ":")[k],
                  label=f"{_ROLE[role]} (window {w[0]:.2f} - {w[1]:.2f} s)")
        top = max(top, float(p[keep].max()))
    if top:
        ax.set_ylim(top * 1e-8, top * 4)
    # the irregularity's line: Table 6.2's wavelength gamma0 = 100 m passed at V
    ax.axvline(v / 100.0, color="0.6", lw=0.7, ls="-.")
    ax.set_xlabel("frequency f [Hz]  (dash-dot: V / gamma0 of Table 6.2's 100 m irregularity)")
    ax.set_ylabel("PSD of carbody centre az [(m/s²)²/Hz]")
    _speed_title(ax, v)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, framealpha=0.9)
    return top > 0


def fig_spectra(prs, path: Path) -> Path | None:
    """Fig. 6.17: PSD of the carbody centre acceleration over each car's own crossing:
    the single car, the train's first and last cars; one panel per speed."""
    if not prs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, len(prs), figsize=(6.6 * len(prs), 4.6), squeeze=False)
    drawn = [_spectra_panel(ax, v, single, train) for ax, (v, single, train) in zip(axes[0], prs)]
    if not any(drawn):
        plt.close(fig)
        return None
    fig.suptitle("Carbody centre acceleration spectra: single car and the 8-car train's first and last cars"
                 " (Fig. 6.17)", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


#: The indices of fig_cars: (key figure, name, index of the figure in TABLE_6_4's pairs).
_CAR_INDICES = (("W_quality_az_centre", "ride quality", 0),
                ("W_comfort_vertical_az_centre", "ride comfort (vertical)", 1))


def _cars_panel(ax, v: float, single, train) -> None:
    n = n_cars(train)
    idx = np.arange(1, n + 1)
    for k, (key, name, j) in enumerate(_CAR_INDICES):
        ts, tf, tl = (TABLE_6_4[role][j] for role in ("single", "first", "last"))
        vals = np.array([car_key(train, i, key) or np.nan for i in idx])
        ax.plot(idx, vals, marker="o", ms=4, color=f"C{k}", label=f"{name}, train cars")
        s = cm.value(single, f"car.{key}")
        if s is not None:
            ax.axhline(s, color=f"C{k}", lw=1.0, ls="--", label=f"{name}, single car")
        # Table 6.4 has no car number for the single car: its star stands left of car 1
        ax.plot([0.6, 1, n], [ts * F, tf * F, tl * F], ls="none", marker="*", ms=10, color=f"C{k}", mec="k",
                label=f"{name}, Table 6.4 x {F:.3f} (single at 0.6, first, last)")
    ax.set_xlabel("car of the train (1: first)")
    ax.set_ylabel("Sperling index, Sperling's scale (cm/s²)")
    _speed_title(ax, v)
    ax.set_xlim(0.3, n + 0.7)
    ax.grid(alpha=0.3)
    sec = ax.secondary_yaxis("right", functions=(lambda y: y / F, lambda y: y * F))
    sec.set_ylabel("thesis' units (m/s²)")
    ax.legend(fontsize=6.5, framealpha=0.9)


def fig_cars(prs, path: Path) -> Path | None:
    """Sperling ride quality and vertical ride comfort of every car of the train, the
    single car as a line, Table 6.4 as stars (on Sperling's scale, thesis units on the
    right axis)."""
    if not prs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, len(prs), figsize=(6.6 * len(prs), 4.4), squeeze=False)
    for ax, (v, single, train) in zip(axes[0], prs):
        _cars_panel(ax, v, single, train)
    fig.suptitle("Sperling indices of the single car and of every car of the 8-car train (Table 6.4)", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


#: Envelope quantities: q -> (name, axis label, scale to the label's unit).
_ENV = {"w_y": ("sway", "dynamic sway [m]", 1.0), "w_z": ("heave", "dynamic heave [m]", 1.0),
        "M_y": ("sway-plane moment M_y", "M_y = -EI w_y'' [MN m]", 1e-6),
        "M_z": ("heave-plane moment M_z", "M_z = -EI w_z'' [MN m]", 1e-6)}
_ENV_QS = ("w_y", "w_z", "M_y", "M_z")


def _envelope_panel(ax, single, train, q: str) -> None:
    _, ylabel, scale = _ENV[q]
    for c, colour, lab, lw in ((single, "C3", "single car", 2.2), (train, "C0", "8-car train", 1.0)):
        e = envelope(c, q)
        if e is None:
            continue
        ax.plot(e[0], e[1] * scale, color=colour, lw=lw, label=f"{lab}: largest")
        ax.plot(e[0], e[2] * scale, color=colour, lw=lw, ls="--", label=f"{lab}: smallest")
    _central_band(ax, single)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def fig_envelopes(prs, path: Path, qs: tuple[str, ...], title: str) -> Path | None:
    """Envelopes along the tunnel: one row per quantity, one column per speed; single car
    red, train blue (the thesis' colours), largest solid and smallest dashed."""
    if not prs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(len(qs), len(prs), figsize=(6.6 * len(prs), 3.4 * len(qs) + 0.8), squeeze=False)
    for col, (v, single, train) in enumerate(prs):
        for row, q in enumerate(qs):
            ax = axes[row, col]
            _envelope_panel(ax, single, train, q)
            if row == 0:
                _speed_title(ax, v)
            if row == len(qs) - 1:
                ax.set_xlabel("x along the tunnel [m]  (grey: the central part, 0.25 L - 0.75 L)")
            ax.legend(fontsize=6.5, ncol=2, framealpha=0.9)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _difference_panel(ax, single, train, q: str) -> bool:
    """Train minus single car of one envelope; whether both envelopes exist."""
    a, b = envelope(single, q), envelope(train, q)
    if a is None or b is None:
        return False
    top = max(np.max(np.abs(a[1])), np.max(np.abs(a[2])))
    ax.plot(a[0], (b[1] - a[1]) / top * 100, color="C0", lw=1.1, label="largest (train - single)")
    ax.plot(a[0], (b[2] - a[2]) / top * 100, color="C1", lw=1.1, ls="--", label="smallest (train - single)")
    _central_band(ax, single)
    ax.set_ylabel(f"{_ENV[q][0]}\n[% of single's max]", fontsize=8)
    ax.grid(alpha=0.3)
    return True


def fig_envelope_differences(prs, path: Path) -> Path | None:
    """Train minus single car of every envelope, in % of the single car's largest dynamic value."""
    if not prs:
        return None
    qs = _ENV_QS
    plt = cm.plt()
    fig, axes = plt.subplots(len(qs), len(prs), figsize=(6.6 * len(prs), 2.7 * len(qs) + 0.8), squeeze=False,
                             sharex=True)
    for col, (v, single, train) in enumerate(prs):
        for row, q in enumerate(qs):
            ax = axes[row, col]
            if not _difference_panel(ax, single, train, q):
                continue
            if row == 0:
                _speed_title(ax, v)
                ax.legend(fontsize=6.5, framealpha=0.9)
            if row == len(qs) - 1:
                ax.set_xlabel("x along the tunnel [m]")
    fig.suptitle("Envelopes of the 8-car train minus the single car's, in % of the single car's largest dynamic value",
                 fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _figures(sec: Section, prs, fd: Path) -> None:
    sec.figure(fig_spectra(prs, fd / "carbody_spectra.png"),
               "PSD (Hann periodogram) of the carbody centre acceleration over each car's own crossing window: the"
               " single car, the train's first and last cars (the thesis' Fig. 6.17), LC8.")
    sec.figure(fig_cars(prs, fd / "sperling_cars.png"),
               "Sperling ride quality and vertical ride comfort (centre, line sum over the crossing) of every car of"
               " the train, the single car dashed, Table 6.4 converted to Sperling's scale as stars (left axis;"
               " right axis: the thesis' units).")
    sec.figure(fig_envelopes(prs, fd / "envelopes_displacement.png", ("w_y", "w_z"),
                             "Dynamic displacement envelopes along the tunnel, single car (red) and 8-car train (blue)"
                             " (Fig. 6.18)"),
               "Envelopes of the dynamic sway and heave (largest and smallest value at each of the 41 profile stations"
               " over the run, less the static shape): single car red, 8-car train blue, as in the thesis' Fig. 6.18.")
    sec.figure(fig_envelopes(prs, fd / "envelopes_moment.png", ("M_y", "M_z"),
                             "Dynamic bending-moment envelopes, single car (red) and 8-car train (blue) (Fig. 6.19)"),
               "Envelopes of the dynamic bending moments: M_y of the sway deflection (Fig. 6.19a), M_z of the heave"
               " deflection (Fig. 6.19b); grey band: the central part (0.25 L - 0.75 L) of the thesis' statement.")
    sec.figure(fig_envelope_differences(prs, fd / "envelope_differences.png"),
               "The train's envelopes minus the single car's, in % of the single car's largest dynamic value of that"
               " quantity.")


# --------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------


def _pct(ours: float | None, theirs: float | None, fmt: str = "+.1f") -> str:
    """common.pct with a choice of format (the car-to-car differences need hundredths)."""
    if ours is None or not theirs:
        return "-"
    return f"{(ours - theirs) / abs(theirs) * 100:{fmt}} %"


_rel = cm.percent


def table64_speed(prs) -> tuple[float | None, dict[float, float]]:
    """The speed whose single-car ride quality (thesis units) is nearest Table 6.4's, and
    the relative difference at every speed."""
    diffs = {}
    for v, single, _ in prs:
        q = cm.value(single, "car.W_quality_az_centre_thesis")
        if q is not None:
            diffs[v] = (q - TABLE_6_4["single"][0]) / TABLE_6_4["single"][0]
    if not diffs:
        return None, diffs
    return min(diffs, key=lambda v: abs(diffs[v])), diffs


def _sperling(c, i: int) -> dict[str, float | None]:
    """Ride quality (q) and vertical ride comfort (cmf) of car i, on Sperling's scale and
    in the thesis' units (qt, ct)."""
    return {"q": car_key(c, i, "W_quality_az_centre"), "cmf": car_key(c, i, "W_comfort_vertical_az_centre"),
            "qt": car_key(c, i, "W_quality_az_centre_thesis"),
            "ct": car_key(c, i, "W_comfort_vertical_az_centre_thesis")}


def table64(prs):
    rows = []
    for v, single, train in prs:
        for role, (c, i) in roles(single, train).items():
            s = _sperling(c, i)
            tq, tc = TABLE_6_4[role]
            rows.append([f"{v:g}", _ROLE[role] + (f" (car {i})" if role != "single" else ""),
                         f"{cm.f(s['q'], '.4f')} / {cm.f(s['cmf'], '.4f')}",
                         f"{cm.f(s['qt'], '.4f')} / {cm.f(s['ct'], '.4f')}",
                         f"{tq} / {tc}", f"{_pct(s['qt'], tq)} / {_pct(s['ct'], tc)}"])
    return ("Table 6.4 beside this project (LC8, centre of the carbody, line sum over the crossing)",
            ["V [m/s]", "car", "ride quality / comfort, Sperling's scale",
             "ride quality / comfort, thesis' units (m/s²)", "Table 6.4 (thesis' units)",
             "difference (thesis' units)"], rows)


#: The figures compared along the train: (key figure, name).
_TREND_KEYS = (("W_quality_az_centre", "ride quality"), ("W_comfort_vertical_az_centre", "ride comfort z"),
               ("W_comfort_lateral_ay_centre", "ride comfort y"), ("n_mv", "EN 12299 N_MV"),
               ("body_az_max_abs_m_s2", "az max [m/s²]"))


def _trend(train, single, key: str) -> dict[str, Any] | None:
    """A figure of every car of the train: the values, the single car's, the least-squares
    slope per car and the spread over the cars relative to the single car."""
    n = n_cars(train)
    vals = [car_key(train, i, key) for i in range(1, n + 1)]
    s = cm.value(single, f"car.{key}")
    good = [x for x in vals if x is not None]
    if not good:
        return None
    slope = float(np.polyfit(np.arange(1, n + 1)[[x is not None for x in vals]], good, 1)[0]) if len(good) > 1 else None
    return {"values": vals, "single": s, "slope": slope, "spread": (max(good) - min(good)) / (s or np.mean(good))}


def car_trends(prs) -> dict[tuple[float, str], dict[str, Any]]:
    """_trend of every speed and figure of _TREND_KEYS that the train's cars have."""
    trends = {}
    for v, single, train in prs:
        for key, _ in _TREND_KEYS:
            t = _trend(train, single, key)
            if t is not None:
                trends[(v, key)] = t
    return trends


def trend_table(prs, trends):
    rows = []
    for v, _, _ in prs:
        for key, name in _TREND_KEYS:
            t = trends.get((v, key))
            if t is None:
                continue
            rows.append([f"{v:g}", name, cm.f(t["single"], ".4f"), *[cm.f(x, ".4f") for x in t["values"]],
                         _rel(t["spread"], ".2f"), "-" if t["slope"] is None else f"{t['slope']:+.2g}"])
    n_max = max(n_cars(t) for _, _, t in prs)
    return ("Every car of the train (LC8, over each car's crossing); the single car beside it",
            ["V [m/s]", "figure", "single car", *[f"car {i}" for i in range(1, n_max + 1)],
             "spread over the cars / single", "trend per car (least squares)"], rows)


def _central_cell(e: dict[str, Any], side: str, sc: float, unit: str) -> str:
    return (f"{e[f'{side}_central_train_higher']}/{e['n_central']};"
            f" {e[f'{side}_central_single'] * sc:.4g} / {e[f'{side}_central_train'] * sc:.4g} {unit};"
            f" {e[f'{side}_central_abs_mean'] * sc:+.3g} {unit}"
            f" ({e[f'{side}_central_abs_mean'] / e['top_single'] * 100:+.2f} % of the single's largest)")


def envelope_table(env):
    rows = []
    for (v, q), e in env.items():
        sc = _ENV[q][2]
        unit = "m" if q.startswith("w") else "MN m"
        rows.append([f"{v:g}", _ENV[q][0], f"{e['top_single'] * sc:.4g} {unit}", f"{e['top_train'] * sc:.4g} {unit}",
                     f"{_rel(e['max_diff_rel'], '.2f')} (x = {e['x_max_diff']:g} m)",
                     *[_central_cell(e, side, sc, unit) for side in ("max", "min")]])
    return ("Envelopes: single car against the 8-car train",
            ["V [m/s]", "quantity", "largest dynamic |value|, single", "the same, train",
             "largest |train - single| / largest single",
             "central part (0.25-0.75 L), largest side: stations where |train| > |single|; largest |value|"
             " single / train; mean |train| - |single|",
             "central part, smallest side: the same"], rows)


# --------------------------------------------------------------------------------------
# The comparison with the thesis
# --------------------------------------------------------------------------------------


def _row_table64_speed(best: float, diffs: dict[float, float], f_bounce: float | None) -> list[str]:
    speed_note = ("; ".join(f"{v:g} m/s: {_rel(d, '+.1f')}" for v, d in sorted(diffs.items())))
    return ["speed of Table 6.4", "not stated (Section 6.8; LC8 is the storm case of Figs. 6.12, 6.15)",
            f"{best:g} m/s: the single car's ride quality in the thesis' units against Table 6.4 is off by"
            f" {speed_note}",
            "-",
            "only one speed gives indices of Table 6.4's size: with Table 6.2's 100 m wavelength the rail"
            " excites the car at V/gamma0 = 1 Hz at 100 m/s (near its bounce, "
            f"{cm.f(f_bounce, '.3g')} Hz here) and at 0.5 Hz at"
            " 50 m/s, where the carbody accelerations and the index are far lower. The load_cases report's"
            " assumption of 100 m/s agrees. Section 6.7 would change gamma0 to 50 m at 50 m/s, but Section"
            " 6.8 says nothing of that, and Table 6.4's values are those of Table 6.2's rail at 100 m/s."]


def _row_sperling(v: float, role: str, c, i: int, f_bounce: float | None) -> list[str]:
    s = _sperling(c, i)
    tq, tc = TABLE_6_4[role]
    return [f"Sperling ride quality / ride comfort, {_ROLE[role]}, LC8",
            f"{tq} / {tc} (Table 6.4, thesis' units m/s²)",
            f"{cm.f(s['qt'], '.4f')} / {cm.f(s['ct'], '.4f')} in the thesis' units at {v:g} m/s (Sperling's scale:"
            f" {cm.f(s['q'], '.3f')} / {cm.f(s['cmf'], '.3f')})",
            f"{_pct(s['qt'], tq)} / {_pct(s['ct'], tc)}",
            f"units: the thesis fed m/s² into Sperling's formula, whose scale is for cm/s²; its values are"
            f" {F:.3f} times lower (docs/comfort.md). The rest: the car (Table 5.10's 34 t carbody,"
            f" bounce {cm.f(f_bounce, '.3g')} Hz; Table 5.11 needs 52 t, docs/train-car.md), the rail"
            " datum (the static shape"
            " here) and the tunnel (docs/tunnel-model.md); the index is dominated by the 1 Hz"
            " irregularity line, which the tunnel barely changes (the load_cases study's rigid-track"
            " reference)."]


def _row_last_vs_single(v: float, single, train) -> list[str]:
    s, first, last = _sperling(single, 1), _sperling(train, 1), _sperling(train, n_cars(train))
    return [f"last car against the single car, ride quality / comfort, LC8, {v:g} m/s",
            f"{_pct(TABLE_6_4['last'][0], TABLE_6_4['single'][0], '+.2f')} /"
            f" {_pct(TABLE_6_4['last'][1], TABLE_6_4['single'][1], '+.2f')} (Table 6.4: {TABLE_6_4['last'][0]:.4f} vs"
            f" {TABLE_6_4['single'][0]:.4f}, {TABLE_6_4['last'][1]:.4f} vs {TABLE_6_4['single'][1]:.4f}; Section 8.1"
            " 'negligible')",
            f"{_pct(last['q'], s['q'], '+.2f')} / {_pct(last['cmf'], s['cmf'], '+.2f')}"
            f" (first car: {_pct(first['q'], s['q'], '+.2f')})",
            "same size (tenths of a percent)",
            "the cars feel the same 1 Hz irregularity; what differs is the tunnel's motion under them, which"
            " the train's weight changes by millimetres against the irregularity's 7 mm. A ratio is the same"
            " in either unit."]


def _row_trend(v: float, train, tq: dict[str, Any], tl: dict[str, Any] | None) -> list[str]:
    n = n_cars(train)
    vals = [x for x in tq["values"] if x is not None]
    # "rising": the slope is positive and the last car is above the first by more than half the spread
    rising = tq["slope"] is not None and tq["slope"] > 0 and vals[-1] - vals[0] > 0.5 * (max(vals) - min(vals))
    lat = [x for x in (tl["values"] if tl else []) if x is not None]
    return [f"comfort along the train (all {n} cars), LC8, {v:g} m/s",
            "the aim of Section 6.8: 'to understand if different level of comfort/discomfort is experienced"
            " by the passengers inside the different train cars'; Table 6.4 gives the first and last only"
            " (last - first +0.13 %)",
            f"ride quality {min(vals):.4f} - {max(vals):.4f} (spread {_rel(tq['spread'], '.2f')} of the single"
            f" car's; trend {tq['slope']:+.2g} per car, last - first {_pct(vals[-1], vals[0], '+.2f')})"
            + (f"; lateral comfort {min(lat):.3f} - {max(lat):.3f} (trend {tl['slope']:+.2g} per car)"
               if lat and tl.get("slope") is not None else ""),
            ("a small rise towards the rear" if rising else "no clear trend") + ", tenths of a percent"
            " (vertical)",
            "every car meets the same irregularity line (V / gamma0); what differs is the tunnel's slow motion under"
            " each car in its own window (the wave phase, and the rail the cars ahead have pressed down by a"
            " few mm), a fraction of a percent of the index"
            + (", growing towards the rear" if rising else "") + ". The lateral index is set by the"
            " one-step lateral impulses where the wheels cross the shore joints (docs/harness.md, known"
            " limits): the sway slope at the hinge that each car meets changes with the wave phase at its"
            " crossing, so the lateral differences between the cars are the joints', not the passengers'"
            " sway."]


def _row_displacement_envelopes(v: float, ew: dict[str, Any], eh: dict[str, Any]) -> list[str]:
    return [f"displacement envelopes single car vs 8-car train, LC8, {v:g} m/s (Fig. 6.18)",
            "'the envelope of the two simulations are perfectly overlapped ... the driving force for the"
            " steady-state response of the structure is the wave' (Section 6.8)",
            f"largest |train - single| / largest single: sway {_rel(ew['max_diff_rel'], '.2f')}"
            f" ({ew['max_diff_abs'] * 1e3:.2g} mm), heave {_rel(eh['max_diff_rel'], '.1f')}"
            f" ({eh['max_diff_abs'] * 1e3:.2g} mm at x = {eh['x_max_diff']:g} m, against the single car's"
            f" largest dynamic heave {eh['top_single'] * 1e3:.3g} mm)",
            "sway: agrees; heave: overlapped but for a few mm where the train passes",
            "the sway is driven by the waves and the current; the cars load it only through their small"
            " lateral forces, so the envelopes coincide. The heave envelope is the waves' oscillation plus"
            " the cars' deflection under their weight: a few mm for the 8-car train (its still-water"
            " deflection is in the vehicle_models study), under 1 mm for one car, which shows on the smallest"
            " (downward)"
            " side where the train passes during a wave trough; on the scale of the waves' +-5 cm the lines"
            " overlap, as the thesis says."]


def _row_central_moment(v: float, ez: dict[str, Any], ey: dict[str, Any] | None, W: float | None) -> list[str]:
    both = ez["min_central_train_higher"] + ez["max_central_train_higher"]
    return [f"heave-plane moment envelope M_z in the central part (0.25-0.75 L), LC8, {v:g} m/s (Fig. 6.19b)",
            "'in the central part of the crossing the model with the whole train has higher moment'"
            " (Section 6.8)",
            f"largest |M_z| in the central part, single / train: sagging side"
            f" {ez['min_central_single'] * 1e-6:.3g} / {ez['min_central_train'] * 1e-6:.3g} MN m, hogging side"
            f" {ez['max_central_single'] * 1e-6:.3g} / {ez['max_central_train'] * 1e-6:.3g} MN m; the train's"
            f" is higher at {ez['min_central_train_higher']} and {ez['max_central_train_higher']} of the"
            f" {ez['n_central']} central stations, by {ez['min_central_abs_mean'] * 1e-6:+.3g} and"
            f" {ez['max_central_abs_mean'] * 1e-6:+.3g} MN m on average"
            f" ({ez['min_central_abs_mean'] / ez['top_single'] * 100:+.1f} and"
            f" {ez['max_central_abs_mean'] / ez['top_single'] * 100:+.1f} % of the single car's largest"
            f" dynamic M_z, {ez['top_single'] * 1e-6:.3g} MN m near the shores)"
            + (f"; the sway-plane M_y envelopes differ by at most {_rel(ey['max_diff_rel'], '.2f')}" if ey else ""),
            # both sides higher at all but (at most) two of the central stations
            "agrees" if both >= 2 * ez["n_central"] - 2 else "agrees in part",
            "in the central part the waves' moment is small (the envelope's curvature there is small, as the"
            " thesis notes from Fig. 6.18b), and the train's weight (8 cars x 4 wheels x"
            f" {cm.f(None if W is None else W / 1e3, '.4g')} kN over 200 m)"
            " bends the tube under it by a few mm over the foundation length (about 100 m): a moment of tens"
            " of MN m that adds to the waves' wherever the train passes, on both sides of the envelope"
            " (sagging under the train, hogging ahead of and behind it). The thesis reads this as the train's"
            " larger inertial load; here it is mostly the weight's quasi-static bending (the vehicle_models"
            " study: the models with and without inertia give the same deflection)."]


def comparison(prs, best, diffs, trends, env) -> list[list[str]]:
    rows = []
    s0 = prs[0][1]
    f_bounce = car_calc(s0, "natural_frequency[1]")
    if best is not None:
        rows.append(_row_table64_speed(best, diffs, f_bounce))
    # Table 6.4 holds one speed: the rows against it only at the speed that matches it
    for v, single, train in prs:
        if best is not None and v != best:
            continue
        for role, (c, i) in roles(single, train).items():
            rows.append(_row_sperling(v, role, c, i, f_bounce))
        rows.append(_row_last_vs_single(v, single, train))
    for v, _, train in prs:
        tq = trends.get((v, "W_quality_az_centre"))
        if tq:
            rows.append(_row_trend(v, train, tq, trends.get((v, "W_comfort_lateral_ay_centre"))))
    for v, _, _ in prs:
        ew, eh = env.get((v, "w_y")), env.get((v, "w_z"))
        if ew and eh:
            rows.append(_row_displacement_envelopes(v, ew, eh))
    W = car_calc(s0, "static_wheel_load")
    for v, _, _ in prs:
        ez = env.get((v, "M_z"))
        if ez:
            rows.append(_row_central_moment(v, ez, env.get((v, "M_y")), W))
    return rows


# --------------------------------------------------------------------------------------
# Answers, findings and the section
# --------------------------------------------------------------------------------------


def _answer_comfort(prs, best: float, trends) -> str:
    s, t = next((s, t) for v, s, t in prs if v == best)
    q_s, q_l = cm.value(s, "car.W_quality_az_centre"), car_key(t, n_cars(t), "W_quality_az_centre")
    tq = trends.get((best, "W_quality_az_centre"), {})
    return (f"Do the passengers of the different cars feel a different comfort? No. At {best:g} m/s in LC8 the ride"
            f" quality of the eight cars spans {_rel(tq.get('spread'), '.2f')} of the single car's"
            f" ({cm.f(q_s, '.3f')} on Sperling's scale, {cm.f(q_s / F if q_s else None, '.4f')} in the thesis' units),"
            f" the last car {_pct(q_l, q_s, '+.2f')} from it; Table 6.4's last car is"
            f" {_pct(TABLE_6_4['last'][0], TABLE_6_4['single'][0], '+.2f')} from its single car. The irregularity, the"
            " same for every car, dominates the ride; the tunnel's motion under each car changes the index by tenths"
            " of a percent.")


def _answer_response(v: float, ew, eh, ez) -> str:
    return (f"Does the whole train change the tunnel's response ({v:g} m/s)? Globally no: the sway envelopes differ by"
            f" {_rel(ew['max_diff_rel'], '.2f')} of their largest value and the heave envelopes by"
            f" {eh['max_diff_abs'] * 1e3:.2g} mm ({_rel(eh['max_diff_rel'], '.1f')}), the train's own deflection"
            " against the waves' centimetres. Locally the bending moment grows: in the central part, where the"
            f" waves' moment is small, the train's sagging M_z envelope is {ez['min_central_abs_mean'] * 1e-6:.3g}"
            f" MN m above the single car's on average (higher at {ez['min_central_train_higher']} of"
            f" {ez['n_central']} stations, by up to {ez['min_central_abs_max'] * 1e-6:.3g} MN m), the thesis'"
            f" observation; the largest difference anywhere is {_rel(ez['max_diff_rel'], '.1f')} of the single car's"
            " largest dynamic M_z.")


def answers(prs, best, trends, env) -> list[str]:
    out = []
    if best is not None:
        out.append(_answer_comfort(prs, best, trends))
    for v, _, _ in prs:
        ew, eh, ez = env.get((v, "w_y")), env.get((v, "w_z")), env.get((v, "M_z"))
        if ew and eh and ez:
            out.append(_answer_response(v, ew, eh, ez))
    return out


def _entry(d: dict[str, Any] | None, key: str) -> Any:
    """One entry of a trend or envelope comparison (None where the speed has none)."""
    return d[key] if d else None


def findings(prs, best, trends, env) -> dict[str, Any]:
    return {"table64_speed": best,
            "single_ride_quality": {f"{v:g}": cm.value(s, "car.W_quality_az_centre") for v, s, _ in prs},
            "car_spread_ride_quality": {f"{v:g}": _entry(trends.get((v, "W_quality_az_centre")), "spread")
                                        for v, _, _ in prs},
            "envelope_max_diff": {f"{v:g}-{q}": e["max_diff_rel"] for (v, q), e in env.items()},
            "Mz_central_sagging_increase_mean_Nm": {f"{v:g}": _entry(env.get((v, "M_z")), "min_central_abs_mean")
                                                    for v, _, _ in prs}}


INTRO = (
    "The thesis car (6-DOF, Table 5.10, on Table 6.2's irregularity) alone and as the 8-car train (25 m per car,"
    " 200 m) crosses the tunnel in LC8 (regular beam sea H 4.5 m, T 12 s, current 1.5 m/s) at 50 and 100 m/s."
    " The waves ramp up over 20 s, the leading wheel enters at 25 s, and both runs of a speed end at the same time"
    " (2 s after the train's last wheel has left), so their envelopes along the tunnel (running extremes since"
    " the start, less the static shape) cover the same wave history. Comfort is evaluated over each car's own"
    " crossing (its leading wheel from shore to shore). Sperling indices on Sperling's scale (cm/s²), the"
    f" thesis' m/s² values ({F:.3f} lower) beside them. Moments: M_y = -EI w_y'' bends the tube in the"
    " horizontal plane (the thesis' 'sway direction', Fig. 6.19a), M_z = -EI w_z'' in the vertical plane"
    " ('heave direction', Fig. 6.19b).")


def build(ctx: Context) -> Section:
    sec = Section(title="Influence of the whole train (thesis Section 6.8, Table 6.4, Figs. 6.17-6.19)")
    prs = pairs(ctx.cases)
    if not prs:
        sec.intro = "No finished pair of single-car and train cases: run the study first."
        return sec
    sec.intro = INTRO
    _figures(sec, prs, ctx.figdir)
    best, diffs = table64_speed(prs)
    trends = car_trends(prs)
    env = envelope_comparisons(prs)
    sec.tables += [table64(prs), trend_table(prs, trends), envelope_table(env)]
    sec.comparison = comparison(prs, best, diffs, trends, env)
    sec.answers = answers(prs, best, trends, env)
    sec.findings = findings(prs, best, trends, env)
    return sec
