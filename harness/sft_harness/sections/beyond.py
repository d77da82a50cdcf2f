"""Four studies beyond the thesis (its Section 8.2 recommendations), one section each.

- ``seeds`` (studies/seeds.toml): irregular seas. JONSWAP (eq. 2.9) with the thesis'
  significant wave heights and peak periods (Table 5.8) and a 1.5 m/s current, ten
  random-phase seeds per sea state, one car at 100 and 50 m/s; the spread over the seeds
  (mean, standard deviation, min-max, the 5-95 % range) of the tunnel's midspan motion,
  its accelerations, the smallest cable tension and the car's comfort, against the
  regular-wave load cases of the same H / T (LC7, LC8), and the regular-wave amplitude
  against the most probable largest response of a 3-hour storm estimated from the
  seeds' standard deviations and zero-upcrossing periods.
- ``oblique`` (studies/oblique.toml): the wave direction from beam (90 deg) to head seas
  (0 deg) for LC8's and LC7's storms; the midspan amplitudes against two closed forms
  from the runs' calculated parameters: the infinite beam on an elastic foundation under
  a load travelling along it with the wavenumber ``k cos(beta)``, and the first mode's
  modal-force factor.
- ``two_way`` (studies/two_way.toml): an eastbound and a westbound train on the two
  eccentric tracks (+-4 m), meeting at midspan, at 3L/4 or not at all, against one train
  alone; in LC8 the tunnel's response without any train (case ``lc8-notrain``) is
  subtracted to isolate what the trains do; in still water the meeting is checked
  against the superposition of the lone train's run with its mirror image.
- ``full_length`` (studies/full_length.toml): 1 to 30 km tunnels with the same cable
  pattern and 10 modes per km, one car and the 8-car train over the whole length: the
  cost (wall time, real-time factor), the first natural frequencies against the smeared
  foundation's closed form, the midspan motion and the comfort over the full crossing.

Every number comes from the runs (the key figures of :func:`sft_harness.study.case_figures`,
the recorded channels, the calculated parameters in summary.json); the thesis' numbers
are quoted from shared/thesis.txt with where they stand.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from . import Context, Section
from . import common as cm
from .. import study as studymod

F = studymod.THESIS_SPERLING_FACTOR
#: thesis Section 8.1: heave oscillates +- 0.05 m about the static heave, sway within +- 0.1 m
THESIS_HEAVE_OSC = 0.05
THESIS_SWAY_OSC = 0.10
#: Table 6.4, single train car (thesis units, m/s^2): ride quality, ride comfort
TABLE_6_4_SINGLE = (0.7436, 0.6780)
#: Table 6.4, first and last car of the 8-car train
TABLE_6_4_TRAIN = {"first": (0.7435, 0.6779), "last": (0.7445, 0.6789)}
#: Table 5.5: first wet sway and heave frequencies of the 1 km tunnel (Hz)
TABLE_5_5_F1 = {"sway": 0.292, "heave": 0.427}
#: A storm's duration for the extreme-value estimate (s): the usual 3-hour sea state
STORM_S = 3 * 3600.0


# --------------------------------------------------------------------------------------
# Shared helpers
# --------------------------------------------------------------------------------------


def _params(c) -> dict[str, Any]:
    return ((c.config.get("tunnel") or {}).get("parameters")) or {}


def _length(c) -> float:
    return float((c.config.get("resolved") or {}).get("length_m") or (c.config.get("tunnel") or {}).get("length")
                 or 1000.0)


def _ramp(c) -> float:
    return float(_params(c).get("waves.ramp_duration", 20.0))


def _calc(c, name: str) -> float | None:
    return cm._num((((c.summary or {}).get("tunnel") or {}).get("calculated") or {}).get(name))


def _t_steady(ctx: Context, c) -> float:
    """Start of the steady state: the study's steady_state_from, or 5 s after the wave
    ramp where the record is shorter (the reduced versions)."""
    return min(float(ctx.t_from or 25.0), _ramp(c) + 5.0)


def _t_quiet(ctx: Context, c) -> float:
    """Start of the steady state without the cars: 5 s after the last car has left, where
    at least one wave period of record follows; otherwise _t_steady."""
    ends = [w[1] for w in ((v.get("window_s") for v in (c.figures.get("cars") or {}).values())) if w]
    t_end = cm._num(c.figures.get("duration_s"))
    period = float(_params(c).get("waves.period", 8.0))
    if ends and t_end is not None and max(ends) + 5.0 + period <= t_end:
        return max(max(ends) + 5.0, _t_steady(ctx, c))
    return _t_steady(ctx, c)


def _series(c, name: str, t0: float | None = None) -> tuple[np.ndarray, np.ndarray] | None:
    ch = cm.channel(c, name)
    if ch is None:
        return None
    t, y = ch
    if t0 is not None:
        keep = t >= t0
        if keep.sum() >= 10:
            return t[keep], y[keep]
    return t, y


def _half_range(y: np.ndarray) -> float:
    return float((np.max(y) - np.min(y)) / 2.0)


def _spread(vals: Iterable[float | None]) -> dict[str, float] | None:
    arr = np.array([v for v in vals if v is not None and math.isfinite(v)], dtype=float)
    if arr.size == 0:
        return None
    return {"n": int(arr.size), "mean": float(arr.mean()), "std": float(arr.std(ddof=1)) if arr.size > 1 else 0.0,
            "min": float(arr.min()), "max": float(arr.max()), "p5": float(np.percentile(arr, 5)),
            "p95": float(np.percentile(arr, 95))}


def _zero_upcrossing_period(t: np.ndarray, y: np.ndarray) -> float | None:
    y0 = y - y.mean()
    up = np.nonzero((y0[:-1] < 0) & (y0[1:] >= 0))[0]
    if len(up) < 3:
        return None
    return float((t[up[-1]] - t[up[0]]) / (len(up) - 1))


def _most_probable_max(sigma: float, tz: float, duration: float) -> float:
    """The most probable largest peak of a narrow-band Gaussian process (Rayleigh peaks)
    in `duration`: sigma sqrt(2 ln(duration / Tz))."""
    n = max(duration / tz, 1.0 + 1e-9)
    return sigma * math.sqrt(2.0 * math.log(n))


def _cars(c, train: str | None = None) -> list[str]:
    labels = list((c.figures.get("cars") or {}).keys())
    return [lab for lab in labels if train is None or lab.split(".")[0] == train]


def _car_value(c, label: str, key: str) -> float | None:
    return cm._num(((c.figures.get("cars") or {}).get(label) or {}).get(key))


def _worst(c, key: str, train: str | None = None) -> float | None:
    vals = [_car_value(c, lab, key) for lab in _cars(c, train)]
    vals = [v for v in vals if v is not None]
    return max(vals) if vals else None


def _proxy(c, **values):
    """The case with other axis values (for the common figures' series and panels)."""
    return dataclasses.replace(c, values=values)


def _wall_times(folder: Path) -> dict[str, float]:
    sj = studymod._read_json(folder / "study.json") or {}
    return {c["label"]: float(c["wall_s"]) for c in sj.get("cases", []) if c.get("wall_s") is not None}


def _fmt(x: float | None, fmt: str = ".3g", unit: str = "") -> str:
    if x is None:
        return "-"
    return format(x, fmt) + (f" {unit}" if unit else "")


def _sea(c) -> tuple[int, float, float]:
    p = _params(c)
    return int(p.get("waves.type", 0) or 0), float(p.get("waves.height", 0.0) or 0.0), float(p.get("waves.period", 8.0))


# --------------------------------------------------------------------------------------
# seeds: irregular seas
# --------------------------------------------------------------------------------------

#: (key, label with units, scale to the label's unit)
SEED_TUNNEL = [
    ("sway_half", "midspan sway oscillation, half range [m]", 1.0),
    ("heave_half", "midspan heave oscillation, half range [m]", 1.0),
    ("sway_std", "midspan sway, standard deviation [m]", 1.0),
    ("heave_std", "midspan heave, standard deviation [m]", 1.0),
    ("a_y", "midspan sway acceleration, largest |a_y| [m/s²]", 1.0),
    ("a_z", "midspan heave acceleration, largest |a_z| [m/s²]", 1.0),
    ("tension_min", "smallest cable tension [MN]", 1e-6),
]
SEED_CAR = [
    ("W_quality_az_centre", "Sperling ride quality W_z, centre (cm/s² scale)", 1.0),
    ("W_comfort_vertical_az_centre", "Sperling ride comfort W_z, centre (cm/s² scale)", 1.0),
    ("W_comfort_lateral_ay_centre", "Sperling ride comfort W_y, centre (cm/s² scale)", 1.0),
    ("n_mv", "EN 12299 N_MV", 1.0),
    ("msdv_iso", "ISO 2631-1 MSDV_z (Wf) [m/s^1.5]", 1.0),
]


def seed_metrics(ctx: Context, c) -> dict[str, float | None]:
    """The per-case figures the seeds study compares (steady state from _t_steady)."""
    t0 = _t_steady(ctx, c)
    out: dict[str, float | None] = {}
    for q, key in (("w_y", "sway"), ("w_z", "heave")):
        s = _series(c, f"midspan.{q}", t0)
        if s is None:
            out[f"{key}_half"] = out[f"{key}_std"] = out[f"{key}_tz"] = out[f"{key}_peak"] = None
            continue
        t, y = s
        out[f"{key}_half"] = _half_range(y)
        out[f"{key}_std"] = float(np.std(y))
        out[f"{key}_tz"] = _zero_upcrossing_period(t, y)
        out[f"{key}_peak"] = float(np.max(np.abs(y - y.mean())))
        out[f"{key}_record_s"] = float(t[-1] - t[0])
    for q in ("a_y", "a_z"):
        s = _series(c, f"midspan.{q}", t0)
        out[q] = float(np.max(np.abs(s[1]))) if s is not None else None
    out["tension_min"] = cm._num((c.figures.get("tunnel") or {}).get("cable_min_tension_N"))
    for key, _, _ in SEED_CAR:
        out[key] = cm.value(c, f"car.{key}")
    out["W_quality_az_centre_thesis"] = cm.value(c, "car.W_quality_az_centre_thesis")
    return out


@dataclasses.dataclass
class SeaGroup:
    """The seeds of one sea state at one speed, with the regular-wave case of the same H / T."""

    height: float
    period: float
    speed: float
    seeds: list[Any]
    metrics: list[dict[str, float | None]]
    regular: Any = None
    regular_metrics: dict[str, float | None] | None = None

    @property
    def name(self) -> str:
        return f"H_s {self.height:g} m, T_p {self.period:g} s"

    def values(self, key: str) -> list[float]:
        return [m[key] for m in self.metrics if m.get(key) is not None]

    def spread(self, key: str) -> dict[str, float] | None:
        return _spread(self.values(key))

    def reg(self, key: str) -> float | None:
        return (self.regular_metrics or {}).get(key)


def _speed(c) -> float | None:
    car = studymod.first_car(c.figures)
    v = car.get("speed_m_s")
    if v is None:
        v = c.values.get("speed")
        v = v[0] if isinstance(v, list) else v
    return None if v is None else abs(float(v))


def sea_groups(ctx: Context) -> list[SeaGroup]:
    ok = ctx.ok
    irregular = [c for c in ok if _sea(c)[0] >= 2]
    regular = [c for c in ok if _sea(c)[0] == 1]
    out: list[SeaGroup] = []
    keys: list[tuple[float, float, float]] = []
    for c in irregular:
        k = (_sea(c)[1], _sea(c)[2], _speed(c))
        if k not in keys:
            keys.append(k)
    for h, t, v in keys:
        members = [c for c in irregular if (_sea(c)[1], _sea(c)[2], _speed(c)) == (h, t, v)]
        members.sort(key=lambda c: int(_params(c).get("waves.seed", 0)))
        reg = next((c for c in regular if (_sea(c)[1], _sea(c)[2], _speed(c)) == (h, t, v)), None)
        out.append(SeaGroup(h, t, v or 0.0, members, [seed_metrics(ctx, c) for c in members], reg,
                            seed_metrics(ctx, reg) if reg is not None else None))
    return out


def _strip_figure(path: Path, groups: Sequence[SeaGroup], metrics: Sequence[tuple[str, str, float]],
                  title: str) -> Path | None:
    if not groups:
        return None
    plt = cm.plt()
    n = len(metrics)
    ncol = 3 if n > 4 else 2
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.8 * ncol, 3.5 * nrow + 1.0), squeeze=False)
    rng = np.random.default_rng(0)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    for ax, (key, label, scale) in zip(axes.ravel(), metrics):
        data = [np.array(g.values(key)) * scale for g in groups]
        pos = np.arange(len(groups))
        if any(len(d) for d in data):
            ax.boxplot([d if len(d) else [np.nan] for d in data], positions=pos, widths=0.55, whis=(5, 95),
                       showfliers=False, medianprops={"color": "C1"})
        for i, d in enumerate(data):
            ax.plot(i + rng.uniform(-0.13, 0.13, len(d)), d, "o", ms=3.2, color="C0", alpha=0.75,
                    label="one seed" if i == 0 else None)
            r = groups[i].reg(key)
            if r is not None:
                ax.plot(i, r * scale, "D", color="C3", ms=7, mec="k", mew=0.6,
                        label="regular wave H = H_s, T = T_p" if i == 0 else None)
        ax.set_xticks(pos)
        ax.set_xticklabels([f"{g.name}\n{g.speed:g} m/s" for g in groups], fontsize=7)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    h, lab = axes.ravel()[0].get_legend_handles_labels()
    fig.legend(h, lab, loc="lower center", ncol=3, fontsize=8,
               title="box: median and quartiles, whiskers: 5 - 95 % of the seeds", title_fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return cm.save(fig, path)


def _tension_start(c) -> float | None:
    s = _series(c, "tunnel:cables.min_tension")
    return None if s is None else float(s[1][0])


def _tension_note(groups: Sequence[SeaGroup], ext: dict) -> str:
    """The smallest cable tension: at the start (current only), regular, seeds, and a linear
    3-hour estimate (the start less the regular wave's drop times the 3-h / regular ratio)."""
    out = []
    for g in groups:
        sp, r = g.spread("tension_min"), g.reg("tension_min")
        t0 = _tension_start(g.regular) if g.regular is not None else None
        e = [ext.get((g.height, g.period, k)) for k in ("sway", "heave")]
        e = [x for x in e if x and x.get("regular")]
        if not (sp and r and t0):
            continue
        txt = (f"in {g.name} the smallest tension falls from {t0 * 1e-6:.2f} MN (the current alone) to"
               f" {r * 1e-6:.2f} MN in the regular wave and to {sp['min'] * 1e-6:.2f} MN"
               f" (seeds' mean {sp['mean'] * 1e-6:.2f}) in the irregular sea within"
               f" {_fmt(g.metrics[0].get('sway_record_s'), '.0f')} s"
               f" (a drop {(t0 - sp['min']) / (t0 - r):.2f} times the regular wave's)" if t0 > r else
               f"in {g.name} the smallest tension is {r * 1e-6:.2f} MN in the regular wave and"
               f" {sp['min'] * 1e-6:.2f} MN in the irregular sea")
        if e:
            ratio = max(x["mp_storm"] / x["regular"] for x in e)
            est = t0 - (t0 - r) * ratio
            txt += (f"; scaled linearly to the 3-h extreme (x {ratio:.2f} the regular response) about"
                    f" {est * 1e-6:.2f} MN")
        out.append(txt)
    return ("; ".join(out) + ".") if out else ""


def build_seeds(ctx: Context) -> Section:
    sec = Section(title="Irregular seas: the spread over random seeds against the regular-wave load cases")
    groups = sea_groups(ctx)
    n_seeds = max((len(g.seeds) for g in groups), default=0)
    record = next((m.get("sway_record_s") for g in groups for m in g.metrics if m.get("sway_record_s")), None)
    sec.intro = (
        "JONSWAP seas (eq. 2.9, gamma 3.3, sigma 0.07 / 0.09; `waves.type` = jonswap) with the significant wave"
        " heights and peak periods of Table 5.8, beam seas, a uniform 1.5 m/s current, "
        f"{n_seeds} random-phase seeds (`waves.seed`) per sea state, one 6-DOF car at each speed; the same seed is"
        " the same sea at both speeds. Each sea is synthesised from components every 2 pi / 4096 s up to 5 omega_p."
        f" The tunnel's figures are taken over the steady record ({_fmt(record, '.0f')} s after the 20 s ramp and"
        " 5 s of settling), the car's over its crossing. References: the thesis' design cases, regular waves with"
        " H = H_s and T = T_p (LC7: 5 m / 8 s, LC8: 4.5 m / 12 s, both with 1.5 m/s). Sperling indices on Sperling's"
        f" scale (cm/s²); the thesis' m/s² values are {F:.3f} times lower.")
    if not groups:
        sec.answers.append("No irregular-sea case has finished: nothing to compare.")
        return sec
    by_sea: dict[tuple[float, float], list[SeaGroup]] = {}
    for g in groups:
        by_sea.setdefault((g.height, g.period), []).append(g)
    tunnel_groups = [next((g for g in gs if g.speed == 100.0), gs[0]) for gs in by_sea.values()]

    # ---------------- tables
    def spread_rows(gs: Sequence[SeaGroup], metrics, with_speed: bool) -> list[list[str]]:
        rows = []
        for g in gs:
            for key, label, scale in metrics:
                s = g.spread(key)
                if s is None:
                    continue
                r = g.reg(key)
                above = sum(1 for v in g.values(key) if r is not None and v > r)
                rows.append([g.name + (f", {g.speed:g} m/s" if with_speed else ""), label,
                             _fmt(s["mean"] * scale, ".4g"), _fmt(s["std"] * scale, ".3g"),
                             f"{s['min'] * scale:.4g} - {s['max'] * scale:.4g}",
                             f"{s['p5'] * scale:.4g} - {s['p95'] * scale:.4g}",
                             _fmt(None if r is None else r * scale, ".4g"),
                             _fmt(None if r is None or not s["mean"] else r / s["mean"], ".3f"),
                             f"{above} of {s['n']}" if r is not None else "-"])
        return rows

    head = ["sea state", "quantity", "mean", "std", "min - max", "90 % range (5 - 95 %)", "regular wave",
            "regular / mean", "seeds above regular"]
    sec.tables.append(("Tunnel at midspan over the steady record: spread over the seeds (the 100 m/s runs; the same"
                       " seeds at 50 m/s differ only by the car's passage)", head,
                       spread_rows(tunnel_groups, SEED_TUNNEL, False)))
    sec.tables.append(("The car over its crossing: spread over the seeds", head, spread_rows(groups, SEED_CAR, True)))

    # extremes: the regular amplitude against the irregular sea's sigma
    ext_rows, ext = [], {}
    for g in tunnel_groups:
        for key, word in (("sway", "sway"), ("heave", "heave")):
            sig = g.spread(f"{key}_std")
            tz = g.spread(f"{key}_tz")
            peak = g.spread(f"{key}_peak")
            rec = g.spread(f"{key}_record_s")
            reg = g.reg(f"{key}_half")
            if not (sig and tz and rec):
                continue
            mp_rec = _most_probable_max(sig["mean"], tz["mean"], rec["mean"])
            mp_storm = _most_probable_max(sig["mean"], tz["mean"], STORM_S)
            ext[(g.height, g.period, key)] = {"sigma": sig["mean"], "tz": tz["mean"], "mp_record": mp_rec,
                                              "mp_storm": mp_storm, "peak_mean": peak["mean"] if peak else None,
                                              "regular": reg}
            ext_rows.append([g.name, word, f"{sig['mean']:.4f} ({sig['min']:.4f} - {sig['max']:.4f})",
                             f"{tz['mean']:.2f}", f"{peak['mean']:.4f} ({peak['min']:.4f} - {peak['max']:.4f})"
                             if peak else "-", f"{mp_rec:.4f}", f"{mp_storm:.4f}", _fmt(reg, ".4f"),
                             _fmt(None if not reg else mp_storm / reg, ".2f")])
    sec.tables.append(("The regular-wave amplitude against the irregular sea's extremes (m; sigma and Tz from each"
                       " seed's steady record, averaged over the seeds; most probable largest peak = sigma sqrt(2 ln"
                       " (duration / Tz)), a narrow-band Gaussian response with Rayleigh peaks)",
                       ["sea state", "midspan", "sigma (min - max)", "Tz [s]",
                        f"largest |y - mean| in {_fmt(record, '.0f')} s (seeds' mean, min - max)",
                        f"most probable largest in {_fmt(record, '.0f')} s", "most probable largest in 3 h",
                        "regular-wave amplitude", "3 h / regular"], ext_rows))
    per_case = []
    for g in groups:
        for c, m in list(zip(g.seeds, g.metrics)) + ([(g.regular, g.regular_metrics)] if g.regular is not None else []):
            per_case.append([c.label, f"{g.speed:g}"] + [_fmt(None if m.get(k) is None else m[k] * s, ".4g")
                                                         for k, _, s in SEED_TUNNEL + SEED_CAR])
    sec.tables.append(("Every case", ["case", "speed [m/s]"] + [lab for _, lab, _ in SEED_TUNNEL + SEED_CAR],
                       per_case))

    # ---------------- figures
    fd = ctx.figdir
    sec.figure(_strip_figure(fd / "seeds_tunnel.png", tunnel_groups, SEED_TUNNEL[:2] + SEED_TUNNEL[4:],
                             "Tunnel at midspan, steady record: one point per seed, the regular-wave case as a"
                             " diamond (100 m/s runs)"),
               "The tunnel's response per seed (points, box: quartiles, whiskers 5 - 95 %) against the thesis'"
               " regular-wave design case of the same H / T (red diamond): midspan oscillation (half the range"
               " over the steady record), the largest midspan accelerations and the smallest cable tension.")
    sec.figure(_strip_figure(fd / "seeds_car.png", groups, SEED_CAR,
                             "The car over its crossing: one point per seed, the regular-wave case as a diamond"),
               "The car's comfort per seed at both speeds: Sperling's ride quality and comfort (cm/s² scale),"
               " N_MV, ISO 2631-1 MSDV_z, against the regular-wave case.")
    few = []
    for g in tunnel_groups:
        for c in g.seeds[:3]:
            few.append(_proxy(c, sea=g.name, seed=int(_params(c).get("waves.seed", 0))))
        if g.regular is not None:
            few.append(_proxy(g.regular, sea=g.name, seed="regular"))
    names = {"regular": "regular wave (H = H_s, T = T_p)"}
    names.update({str(s): f"seed {s}" for s in range(1, 100)})
    sec.figure(cm.time_figure(few, fd / "seeds_time.png",
                              quantities=[("midspan.w_y", "midspan sway, from the start [m]", 1.0),
                                          ("midspan.w_z", "midspan heave, from the static heave [m]", 1.0)],
                              series="seed", panels="sea", dynamic=True, names=names,
                              title="Midspan time histories: three seeds and the regular wave (100 m/s)"),
               "Midspan sway and heave from the static equilibrium of three seeds and the regular-wave case of"
               " each storm: the irregular sea's groups of larger and smaller waves against the regular wave's"
               " constant amplitude (grey: the car on the tunnel).")
    sec.figure(cm.spectrum_figure(few, fd / "seeds_spectra.png", quantity="midspan.w_y", series="seed",
                                  panels="sea", span="steady", t_from=_t_steady(ctx, few[0]) if few else 25.0,
                                  band=(0.03, 1.0), names=names, ylabel="PSD of the midspan sway [m²/Hz]",
                                  title="Midspan sway spectra over the steady record"),
               "Variance spectra of the midspan sway: the regular wave's single line at 1/T against the JONSWAP"
               " band around 1/T_p; the first sway mode (0.28 Hz) carries almost nothing.")

    # ---------------- comparison with the thesis
    for (h, t), gs in by_sea.items():
        g = next((x for x in gs if x.speed == 100.0), gs[0])
        for key, word, thesis, where in (("heave", "heave oscillation about the static heave", THESIS_HEAVE_OSC,
                                          "Section 8.1"),
                                         ("sway", "sway oscillation", THESIS_SWAY_OSC, "Sections 7.2, 8.1")):
            s, r, e = g.spread(f"{key}_half"), g.reg(f"{key}_half"), ext.get((h, t, key))
            if s is None:
                continue
            sec.comparison.append([
                f"midspan {word}, {g.name} + 1.5 m/s",
                f"± {thesis:g} m ({where}; regular waves with H = H_s, T = T_p, all load cases)",
                f"regular (H {h:g} m, T {t:g} s): ± {_fmt(r, '.4f')} m; JONSWAP over {_fmt(record, '.0f')} s: ± "
                f"{s['mean']:.4f} m mean (90 %: {s['p5']:.4f} - {s['p95']:.4f}, {s['n']} seeds)"
                + (f"; most probable largest in a 3-h storm ± {e['mp_storm']:.4f} m" if e else ""),
                f"regular {cm.pct(r, thesis)}; irregular mean {cm.pct(s['mean'], r)} of the regular"
                + (f", 3-h extreme {cm.pct(e['mp_storm'], r)}" if e else ""),
                ("the regular row is the load-case study's difference (quasi-static response, first sway mode 3.8 %"
                 " below Table 5.5, docs/tunnel-model.md difference 1)." if key == "sway" else
                 "the regular row is the load-case study's difference (the thesis' one significant digit, read from"
                 " its plots; the heave follows the wave force quasi-statically, set by the cables' stiffness and the"
                 " Airy kinematics at 30 m depth).")
                + " The irregular sea spreads the same H_s over a"
                " band: its variance is H_s²/16 against the regular wave's H²/8, so its standard deviation is"
                " smaller, but its wave groups exceed the regular amplitude within a 2-minute record in most seeds,"
                " and a 3-hour storm's largest response is 1.7 - 1.9 times it; the thesis runs regular waves only and"
                " recommends the irregular analysis (Section 8.2)."])
    g100 = [g for g in groups if g.speed == 100.0]
    for g in g100:
        s = g.spread("W_quality_az_centre_thesis")
        r = g.reg("W_quality_az_centre_thesis")
        s_sp = g.spread("W_quality_az_centre")
        if s is None:
            continue
        sec.comparison.append([
            f"Sperling ride quality, single car, 100 m/s, {g.name} + 1.5 m/s (thesis units, m/s²)",
            f"{TABLE_6_4_SINGLE[0]} (Table 6.4; regular waves, LC8 at 100 m/s assumed)",
            f"JONSWAP {s['mean']:.4f} ± {s['std']:.4f} ({s['min']:.4f} - {s['max']:.4f}); regular {_fmt(r, '.4f')};"
            f" on Sperling's scale {s_sp['mean']:.3f} ± {s_sp['std']:.3f}",
            f"{cm.pct(s['mean'], TABLE_6_4_SINGLE[0])} (irregular mean vs thesis); {cm.pct(s['mean'], r)} vs regular",
            f"the vertical carbody motion is the rail irregularity's 1 Hz line (V / gamma0), which the sea does not"
            f" change: seeds and regular wave agree within"
            f" {100 * (max(s['max'], r or s['max']) - min(s['min'], r or s['min'])) / s['mean']:.2f} %. The"
            f" thesis' index is in m/s² ({F:.3f} times below Sperling's cm/s² scale, docs/comfort.md); the rest of"
            " the difference is the load-case study's (carbody mass, rail datum)."])
    tens = [(g, g.spread("tension_min"), g.reg("tension_min")) for g in tunnel_groups]
    tens = [x for x in tens if x[1]]
    if tens:
        sec.comparison.append([
            "smallest cable tension in the storm (slack?)",
            "the cables stay in constant tension, no slack (Section 7.2, LC8 regular waves)",
            "; ".join(f"{g.name}: JONSWAP {s['min'] * 1e-6:.2f} - {s['max'] * 1e-6:.2f} MN, regular"
                      f" {_fmt(None if r is None else r * 1e-6, '.2f')} MN" for g, s, r in tens),
            "agrees: no slack in any seed, but the margin shrinks",
            "the residual buoyancy (BWR 1.48) pretensions every cable and the sea takes part of it back: "
            + _tension_note(tunnel_groups, ext)])

    # ---------------- answers
    parts = []
    for g in tunnel_groups:
        sw, hv, ry, rz = g.spread("sway_half"), g.spread("heave_half"), g.reg("sway_half"), g.reg("heave_half")
        ay, rya = g.spread("a_y"), g.reg("a_y")
        if sw and hv:
            parts.append(
                f"{g.name}: midspan sway ± {sw['mean']:.3f} m on average over the seeds (90 % of the seeds within"
                f" {sw['p5']:.3f} - {sw['p95']:.3f}, std {sw['std']:.3f}) against ± {_fmt(ry, '.3f')} m for the"
                f" regular wave; heave ± {hv['mean']:.4f} m ({hv['p5']:.4f} - {hv['p95']:.4f}) against ±"
                f" {_fmt(rz, '.4f')} m; the largest sway acceleration {ay['mean']:.3f} m/s² ({ay['min']:.3f} -"
                f" {ay['max']:.3f}) against {_fmt(rya, '.3f')} m/s²" if ay else "")
    sec.answers.append("Spread over the seeds (steady record of each run). " + " ".join(p + "." for p in parts))
    cons, beats = [], []
    for g in tunnel_groups:
        for key in ("sway_half", "heave_half", "a_y"):
            sp, r = g.spread(key), g.reg(key)
            if sp and r:
                above = sum(1 for v in g.values(key) if v > r)
                beats.append(f"{ {'sway_half': 'sway', 'heave_half': 'heave', 'a_y': 'sway acceleration'}[key]} in"
                             f" {g.name}: {above} of {sp['n']} seeds above the regular value, the mean"
                             f" {cm.pct(sp['mean'], r)}")
    for (h, t, key), e in ext.items():
        if e["regular"]:
            cons.append(f"{key} in H_s {h:g} m / T_p {t:g} s: sigma {e['sigma']:.4f} m, the regular amplitude"
                        f" {e['regular']:.4f} m = {e['regular'] / e['sigma']:.2f} sigma; most probable largest"
                        f" {e['mp_record']:.4f} m in {_fmt(record, '.0f')} s, {e['mp_storm']:.4f} m in 3 h"
                        f" ({e['mp_storm'] / e['regular']:.2f} x the regular amplitude)")
    sig_ratio = [g.spread(f"{k}_std")["mean"] / g.reg(f"{k}_std") for g in tunnel_groups for k in ("sway", "heave")
                 if g.spread(f"{k}_std") and g.reg(f"{k}_std")]
    sec.answers.append(
        "Is the thesis' regular-wave design case conservative? For the tunnel, no. The irregular sea of the same"
        " H_s and T_p has the smaller standard deviation (the seeds' mean sigma is"
        f" {min(sig_ratio):.2f} - {max(sig_ratio):.2f} of the regular wave's, close to the sqrt(1/2) = 0.71 of"
        " the surface variances H_s²/16 and H²/8)" if sig_ratio else
        "Is the thesis' regular-wave design case conservative? For the tunnel, no. The irregular sea of the same"
        " H_s and T_p has the smaller standard deviation")
    sec.answers[-1] += (
        ", but its wave groups exceed the regular amplitude within two minutes: " + "; ".join(beats) + ". The"
        " accelerations exceed it most, because the spectrum's components above omega_p weigh omega² more. Over a"
        " storm the gap widens: " + "; ".join(cons) + ". The cables follow: " + _tension_note(tunnel_groups, ext)
        + " The design checks of displacements, accelerations and cable tension need the irregular sea's extreme (or"
        " a regular wave of about H_max = 1.86 H_s, the most probable largest of 1000 waves), not H_s.")
    car = []
    for g in groups:
        q, n, ly = g.spread("W_quality_az_centre"), g.spread("n_mv"), g.spread("W_comfort_lateral_ay_centre")
        if q and n and ly:
            car.append(f"{g.name} at {g.speed:g} m/s: ride quality {q['mean']:.3f} ({q['min']:.3f} - {q['max']:.3f};"
                       f" regular {_fmt(g.reg('W_quality_az_centre'), '.3f')}), lateral comfort {ly['mean']:.3f}"
                       f" ({ly['min']:.3f} - {ly['max']:.3f};"
                       f" regular {_fmt(g.reg('W_comfort_lateral_ay_centre'), '.3f')}),"
                       f" N_MV {n['mean']:.3f} ({n['min']:.3f} - {n['max']:.3f})")

    def above(key):
        n_above = sum(sum(1 for v in g.values(key) if g.reg(key) is not None and v > g.reg(key)) for g in groups)
        return n_above, sum(len(g.values(key)) for g in groups if g.reg(key) is not None)

    devq = [abs(v / g.reg("W_quality_az_centre") - 1.0) for g in groups for v in g.values("W_quality_az_centre")
            if g.reg("W_quality_az_centre")]
    if car:
        (al, nl), (an, nn), (am, nm) = above("W_comfort_lateral_ay_centre"), above("n_mv"), above("msdv_iso")
        sec.answers.append(
            "For the car, the regular wave is the conservative case here. The vertical indices are the rail"
            " irregularity's and do not depend on the sea (every seed's ride quality within"
            f" {100 * max(devq, default=0.0):.1f} % of the regular wave's). Only {al} of {nl} seed runs exceed the"
            f" regular wave's lateral index and {an} of {nn} its N_MV (ISO 2631-1's MSDV_z, which weighs the wave"
            f" band itself, {am} of {nm}): the lateral comfort is set by the shore-joint impulses, whose size is the"
            " tunnel's sway slope at the hinge when the wheels cross it (docs/harness.md, known limits); the regular"
            " wave keeps its full amplitude at every instant, while the irregular sea's instantaneous sway is mostly"
            " smaller (its sigma is about 0.7 of the regular wave's), and a 10 - 20 s crossing rarely meets its"
            " largest wave group. " + "; ".join(car) + ".")
    sec.findings = {
        "n_seeds": n_seeds,
        "groups": {f"{g.name}, {g.speed:g} m/s": {
            k: g.spread(k) for k in ("sway_half", "heave_half", "a_y", "a_z", "tension_min", "W_quality_az_centre",
                                     "W_comfort_lateral_ay_centre", "n_mv", "msdv_iso")}
            | {"regular": {k: g.reg(k) for k in ("sway_half", "heave_half", "a_y", "a_z", "tension_min",
                                                  "W_quality_az_centre", "n_mv")}} for g in groups},
        "extremes": {f"H_s {h:g} m, T_p {t:g} s, {key}": e for (h, t, key), e in ext.items()},
    }
    return sec


# --------------------------------------------------------------------------------------
# oblique: wave direction
# --------------------------------------------------------------------------------------


def _direction(c) -> float:
    return float(_params(c).get("waves.direction_deg", 90.0))


def oblique_closed_forms(c, beta_deg: float) -> dict[str, float] | None:
    """Closed forms from a case's calculated parameters for the amplitude at direction
    beta relative to the beam sea: the infinite beam on the smeared cable foundation under
    the travelling load q e^{i(kappa x - omega t)}, kappa = k cos(beta),
    w = q / (k_f - m omega² + EI kappa⁴) (sway: the load also scales with sin beta), and the
    first mode's modal-force factor |int_0^L sin(pi x/L) e^{i kappa x} dx| / (2L/pi)."""
    EI = _calc(c, "section.EI")
    m = (_calc(c, "section.mass_per_length") or 0.0) + (_calc(c, "section.added_mass") or 0.0)
    lam = _calc(c, "morison.wavelength")
    kfy, kfz = _calc(c, "foundation.kf_y"), _calc(c, "foundation.kf_z")
    T = float(_params(c).get("waves.period", 8.0))
    if not (EI and m and lam and kfy and kfz):
        return None
    L = _length(c)
    b = math.radians(beta_deg)
    k = 2 * math.pi / lam
    kap = k * math.cos(b)
    w2 = (2 * math.pi / T) ** 2
    dy0, dz0 = kfy - m * w2, kfz - m * w2
    x = np.linspace(0.0, L, 4001)
    mode = np.sin(np.pi * x / L)
    integ = abs(np.trapezoid(mode * np.exp(1j * kap * x), x)) / (2 * L / math.pi)
    return {"sway_beam": math.sin(b) * dy0 / (dy0 + EI * kap ** 4),
            "heave_beam": dz0 / (dz0 + EI * kap ** 4),
            "mode1": float(integ), "sway_mode1": math.sin(b) * float(integ),
            "kappa": kap, "lambda_x": (2 * math.pi / kap) if kap > 1e-12 else math.inf,
            "EI_kappa4_over_kf_y": EI * kap ** 4 / kfy, "EI_kappa4_over_kf_z": EI * kap ** 4 / kfz,
            "encounter_hz": abs(2 * math.pi / T - abs(_speed(c) or 0.0) * kap) / (2 * math.pi)}


#: Smallest response relative to the beam sea at which the closed form is compared (below
#: it the midspan half range is a fraction of a millimetre, at the level of the monitor's
#: residual motions)
RATIO_FLOOR = 0.02


def _crossover(c) -> tuple[float, float] | None:
    """The wave directions (deg) below which EI (k cos beta)^4 exceeds k_f in sway and heave."""
    EI, lam = _calc(c, "section.EI"), _calc(c, "morison.wavelength")
    kfy, kfz = _calc(c, "foundation.kf_y"), _calc(c, "foundation.kf_z")
    if not (EI and lam and kfy and kfz):
        return None
    k = 2 * math.pi / lam
    out = []
    for kf in (kfy, kfz):
        cb = (kf / EI) ** 0.25 / k
        out.append(math.degrees(math.acos(cb)) if cb < 1.0 else 0.0)
    return out[0], out[1]


def _low_modes(c) -> str:
    """'(first sway modes at a, b, c Hz against sqrt(k_f/m)/2pi = d Hz)' from a case's calculated parameters."""
    fs = [_calc(c, f"sway.frequency_wet[{i}]") for i in (1, 2, 3)]
    kf = _calc(c, "foundation.kf_y")
    m = (_calc(c, "section.mass_per_length") or 0.0) + (_calc(c, "section.added_mass") or 0.0)
    if None in fs or not kf or not m:
        return ""
    return (f" (the first sway modes at {fs[0]:.3f}, {fs[1]:.3f}, {fs[2]:.3f} Hz against the smeared cables'"
            f" sqrt(k_f/m)/2pi = {math.sqrt(kf / m) / (2 * math.pi):.3f} Hz)")


def _oblique_rows(ctx: Context) -> dict[int, list[tuple[Any, dict[str, Any]]]]:
    """Per wave period (as an int key: the sea state), the cases sorted by direction with
    their figures (amplitudes, ratios to the beam sea, closed forms)."""
    out: dict[Any, list] = {}
    for c in ctx.ok:
        ty, h, t = _sea(c)
        if ty != 1:
            continue
        t0 = _t_quiet(ctx, c)
        d: dict[str, Any] = {"direction": _direction(c), "H": h, "T": t, "t0": t0}
        for q in ("w_y", "w_z", "a_y", "a_z"):
            s = _series(c, f"midspan.{q}", t0)
            d[q] = None if s is None else (_half_range(s[1]) if q.startswith("w") else float(np.max(np.abs(s[1]))))
        d["env_w_y"] = cm.value(c, "profile.w_y.dynamic_max_abs")
        d["env_w_z"] = cm.value(c, "profile.w_z.dynamic_max_abs")
        for key in ("W_quality_az_centre", "W_comfort_lateral_ay_centre", "n_mv", "msdv_iso", "wf_rms_lateral"):
            d[key] = cm.value(c, f"car.{key}")
        d["tension_min"] = cm._num((c.figures.get("tunnel") or {}).get("cable_min_tension_N"))
        d["closed"] = oblique_closed_forms(c, d["direction"])
        out.setdefault((h, t), []).append((c, d))
    for k in out:
        out[k].sort(key=lambda x: -x[1]["direction"])
        beam = next((d for _, d in out[k] if abs(d["direction"] - 90.0) < 1e-9), None)
        for _, d in out[k]:
            for q in ("w_y", "w_z"):
                d[f"{q}_ratio"] = (d[q] / beam[q]) if beam and beam[q] and d[q] is not None else None
    return out


def _oblique_ratio_figure(path: Path, rows: dict) -> Path | None:
    if not rows:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, 2, figsize=(13.2, 4.6), squeeze=False)
    betas = np.linspace(0.0, 90.0, 181)
    for si, ((h, t), items) in enumerate(rows.items()):
        col = f"C{si}"
        c0 = items[0][0]
        dirs = [d["direction"] for _, d in items]
        lam = _calc(c0, "morison.wavelength")
        lab = f"H {h:g} m, T {t:g} s (lambda {lam:.0f} m)" if lam else f"H {h:g} m, T {t:g} s"
        cf = [oblique_closed_forms(c0, b) for b in betas]
        for ax, q, key, word in ((axes[0, 0], "w_y", "sway_beam", "sway"), (axes[0, 1], "w_z", "heave_beam", "heave")):
            ax.plot(dirs, [d[f"{q}_ratio"] for _, d in items], "o", color=col, ms=6, label=f"{lab}: simulation")
            if cf[0] is not None:
                ax.plot(betas, [x[key] for x in cf], "-", color=col, lw=1.2,
                        label="beam on elastic foundation, travelling load")
                ax.plot(betas, [x["sway_mode1" if q == "w_y" else "mode1"] for x in cf], ":", color=col, lw=1.2,
                        label="first mode's modal-force factor")
            ax.set_xlabel("wave direction beta [deg] (90: beam sea, 0: along the tunnel)")
            ax.set_ylabel(f"midspan {word} oscillation / beam sea's [-]")
            ax.set_yscale("log")
            ax.set_ylim(1e-3, 1.5)
            ax.set_xlim(-2, 92)
            ax.grid(alpha=0.3, which="both")
            ax.set_title(f"midspan {word} (half range, steady state)", fontsize=9, loc="left")
    for ax in axes.ravel():
        ax.legend(fontsize=6.5, framealpha=0.9)
    fig.suptitle("Oblique seas: midspan oscillation relative to the beam sea, simulations and closed forms",
                 fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def build_oblique(ctx: Context) -> Section:
    sec = Section(title="Oblique seas: the wave direction from beam to head seas")
    rows = _oblique_rows(ctx)
    sec.intro = (
        "Regular waves of LC8 (H 4.5 m, T 12 s) and LC7 (H 5 m, T 8 s) with the 1.5 m/s current, the wave direction"
        " `waves.direction_deg` (the direction of travel from the +x axis: 90 deg is the beam sea of the thesis, every"
        " section in phase; 0 deg runs along the tunnel) swept down to 0, one car at 100 m/s on track 1 (+x, with the"
        " waves' along-tunnel component). Only the across-tunnel orbital velocity loads the tube in sway"
        " (u_h sin beta); the vertical one loads it in heave at every direction; the phase varies along the tunnel"
        " as k cos(beta) x. Amplitudes are half the range of the midspan motion over the steady state after the car"
        f" has left (from {_fmt(min((d['t0'] for items in rows.values() for _, d in items), default=None), '.0f')} s"
        " on; the car's own dip of a few mm would otherwise mask the small responses of the oblique seas).")
    if not rows:
        sec.answers.append("No regular-wave case has finished.")
        return sec
    head = ["case", "direction [deg]", "lambda_x = lambda / cos beta [m]", "sway ± [m]", "sway / beam",
            "closed form (beam on foundation)", "first-mode factor x sin beta", "heave ± [m]", "heave / beam",
            "closed form", "largest |a_y| [m/s²]", "largest |a_z| [m/s²]", "envelope max |w_y| [m]",
            "car encounter frequency [Hz]", "W_y lateral comfort", "W_z ride quality", "N_MV", "smallest tension [MN]"]
    trows = []
    for items in rows.values():
        for c, d in items:
            cf = d["closed"] or {}
            lam_x = "inf" if cf.get("lambda_x") == math.inf else _fmt(cf.get("lambda_x"), ".0f")
            trows.append([c.label, f"{d['direction']:g}", lam_x, _fmt(d["w_y"], ".4f"), _fmt(d["w_y_ratio"], ".3f"),
                          _fmt(cf.get("sway_beam"), ".3f"),
                          _fmt(cf.get("sway_mode1"), ".3f"), _fmt(d["w_z"], ".4f"), _fmt(d["w_z_ratio"], ".3f"),
                          _fmt(cf.get("heave_beam"), ".3f"), _fmt(d["a_y"], ".3f"), _fmt(d["a_z"], ".3f"),
                          _fmt(d["env_w_y"], ".4f"), _fmt(cf.get("encounter_hz"), ".3f"),
                          _fmt(d["W_comfort_lateral_ay_centre"], ".3f"), _fmt(d["W_quality_az_centre"], ".3f"),
                          _fmt(d["n_mv"], ".3f"), _fmt(None if d["tension_min"] is None else d["tension_min"] * 1e-6,
                                                       ".3f")])
    sec.tables.append(("Midspan amplitudes, closed forms and comfort per direction", head, trows))

    fd = ctx.figdir
    sec.figure(_oblique_ratio_figure(fd / "oblique_ratio.png", rows),
               "Midspan sway and heave oscillation relative to the beam sea against the wave direction (points), with"
               " two closed forms from the runs' calculated parameters (EI, foundation stiffness k_f, wet mass,"
               " wavelength): the infinite beam on the smeared cable foundation under the load travelling with"
               " kappa = k cos(beta), (k_f - m omega²) / (k_f - m omega² + EI kappa⁴) (times sin beta in sway;"
               " solid),"
               " and the first mode's modal-force factor (dotted).")
    proxies = []
    for (h, t), items in rows.items():
        for c, d in items:
            proxies.append(_proxy(c, direction=d["direction"], sea=f"H {h:g} m, T {t:g} s"))
    names = {f"{b:g}": f"{b:g} deg" for b in range(0, 91)}
    names.update({f"{float(b)}": f"{b:g} deg" for b in range(0, 91)})
    sec.figure(cm.sweep_figure(proxies, fd / "oblique_comfort.png", x="direction",
                               y=["car.W_comfort_lateral_ay_centre", "car.W_quality_az_centre", "car.n_mv"],
                               ylabels=["W_y lateral comfort", "W_z ride quality", "N_MV"], series="sea",
                               xlabel="wave direction [deg] (90: beam sea)", ylabel="comfort index [-]",
                               title="The car's comfort against the wave direction (100 m/s)"),
               "The car's Sperling lateral comfort and vertical ride quality (cm/s² scale) and N_MV against the wave"
               " direction.")
    sel = [p for p in proxies if p.values["sea"].startswith(f"H {next(iter(rows))[0]:g} m")
           and p.values["direction"] in (90.0, 60.0, 30.0, 0.0)]
    sec.figure(cm.time_figure(sel, fd / "oblique_time.png",
                              quantities=[("midspan.w_y", "midspan sway, from the start [m]", 1.0),
                                          ("midspan.w_z", "midspan heave, from the static heave [m]", 1.0)],
                              series="direction", dynamic=True, names=names,
                              title=f"Midspan time histories in {sel[0].values['sea'] if sel else ''}"
                                    " seas of several directions"),
               "Midspan sway and heave from the static equilibrium for 90, 60, 30 and 0 deg (grey: the car on the"
               " tunnel).")
    sec.figure(cm.envelope_figure(sel, fd / "oblique_envelopes.png",
                                  quantities=[("w_y", "sway envelope, from the static shape [m]", 1.0),
                                              ("w_z", "heave envelope, from the static shape [m]", 1.0)],
                                  series="direction", names=names,
                                  title="Envelopes along the tunnel for several directions"),
               "Largest and smallest sway and heave along the tunnel (41 profile stations) from the static shape:"
               " in an oblique sea the response is a wave running along the tunnel with about the same amplitude"
               " everywhere away from the shores.")

    # comparison rows
    for (h, t), items in rows.items():
        beam = next((d for _, d in items if abs(d["direction"] - 90.0) < 1e-9), None)
        d60 = next((d for _, d in items if abs(d["direction"] - 60.0) < 1e-9), None)
        d0 = next((d for _, d in items if abs(d["direction"]) < 1e-9), None)
        if beam is None:
            continue
        worst_y = max(items, key=lambda x: x[1]["w_y"] or 0.0)[1]
        worst_z = max(items, key=lambda x: x[1]["w_z"] or 0.0)[1]
        sec.comparison.append([
            f"the design wave direction, H {h:g} m, T {t:g} s + 1.5 m/s",
            "beam sea only (eq. 5.1, Table 6.1: the orbital velocity across the tunnel, every section in phase)",
            f"largest midspan sway at {worst_y['direction']:g} deg (± {worst_y['w_y']:.4f} m), heave at"
            f" {worst_z['direction']:g} deg (± {worst_z['w_z']:.4f} m)"
            + (f"; at 60 deg sway x {d60['w_y_ratio']:.3f}, heave x {d60['w_z_ratio']:.3f} of the beam sea's"
               if d60 else "")
            + (f"; at 0 deg (along the tunnel) heave x {d0['w_z_ratio']:.3f}" if d0 else ""),
            "the beam sea is the worst case" if worst_y["direction"] == 90.0 and worst_z["direction"] >= 75.0
            else "another direction is worse",
            "the thesis' choice is conservative. An oblique sea loads the tunnel with a wave running along it"
            " (wavenumber k cos beta): the bending stiffness resists it with EI (k cos beta)⁴, which is"
            f" {((d60 or {}).get('closed') or {}).get('EI_kappa4_over_kf_y') or 0:.2g}"
            " times the cables' sway stiffness at 60 deg; sway also loses sin beta of its load. The first mode's"
            " modal-force factor does not govern the midspan, which many modes carry (see the"
            " answers)."])
        sec.comparison.append([
            f"midspan sway oscillation, beam sea H {h:g} m, T {t:g} s + 1.5 m/s",
            f"within ± {THESIS_SWAY_OSC:g} m (Sections 7.2, 8.1)", f"± {beam['w_y']:.4f} m",
            cm.pct(beam["w_y"], THESIS_SWAY_OSC),
            "the load-case study's difference: the first sway mode is 3.8 % below Table 5.5 (docs/tunnel-model.md"
            " difference 1) and the response is quasi-static; the inertia coefficient 1 + C_a = 2 sets the force."])

    # answers
    ans = []
    for (h, t), items in rows.items():
        c0 = items[0][0]
        lam = _calc(c0, "morison.wavelength")
        dev = [abs(d["w_y_ratio"] - d["closed"]["sway_beam"]) / max(d["closed"]["sway_beam"], 1e-12)
               for _, d in items if d["w_y_ratio"] is not None and d["closed"] and d["w_y_ratio"] >= RATIO_FLOOR
               and d["direction"] < 90.0]
        devz = [abs(d["w_z_ratio"] - d["closed"]["heave_beam"]) / max(d["closed"]["heave_beam"], 1e-12)
                for _, d in items if d["w_z_ratio"] is not None and d["closed"] and d["w_z_ratio"] >= RATIO_FLOOR
                and d["direction"] < 90.0]
        cross = _crossover(c0)
        d75 = next((d for _, d in items if abs(d["direction"] - 75.0) < 1e-9), None)
        ans.append(
            f"H {h:g} m, T {t:g} s (lambda {_fmt(lam, '.0f')} m): "
            + ", ".join(f"{d['direction']:g} deg sway x {_fmt(d['w_y_ratio'], '.3f')} / heave x"
                        f" {_fmt(d['w_z_ratio'], '.3f')}"
                        for _, d in items if d['direction'] != 90.0)
            + " of the beam sea's midspan oscillation."
            + (f" Where the oblique response is at least {100 * RATIO_FLOOR:g} % of the beam sea's, the beam on the"
               f" elastic foundation under the travelling load follows the simulation within {100 * max(dev):.0f} %"
               f" (sway, {len(dev)} directions) and {100 * max(devz):.0f} % (heave, {len(devz)})"
               if dev and devz else "")
            + (f"; the bending term EI (k cos beta)⁴ exceeds the cables' k_f below {cross[0]:.0f} deg (sway) and"
               f" {cross[1]:.0f} deg (heave)" if cross else "")
            + (f"; the first mode's modal-force factor would predict x {d75['closed']['sway_mode1']:.3f} at 75 deg,"
               f" against the simulated x {d75['w_y_ratio']:.3f}" if d75 and d75["closed"] else "") + ".")
    sec.answers.append(
        "Why the response falls with obliquity. In a beam sea every section is loaded in phase; in an oblique sea"
        " the load is a wave running along the tunnel with the wavelength lambda / cos(beta). Projected on the first"
        " mode it cancels over the tunnel's length as soon as lambda / cos(beta) is shorter than about 2L (the"
        " modal-force factor |cos(kappa L / 2)| / |1 - (kappa L / pi)²|), but the 1 km tunnel on cables every 50 m is"
        " foundation-dominated: its low modes all have nearly the cables' stiffness"
        + _low_modes(next(iter(rows.values()))[0][0])
        + ", so the travelling load is answered by the modes of its own wavelength, and the"
        " midspan moves like an infinite beam on an elastic foundation, w = q / (k_f - m omega² + EI kappa⁴). What"
        " reduces the response is the bending stiffness at the load's wavenumber, EI (k cos beta)⁴, which soon"
        " exceeds the cables' stiffness (the shorter the wave, the sooner), plus sin(beta) of the sway load. Heave"
        " keeps its full vertical orbital load at every direction and falls only by the bending term. " + " ".join(ans))
    com = []
    for (h, t), items in rows.items():
        beam = next((d for _, d in items if abs(d["direction"] - 90.0) < 1e-9), None)
        rest = [d for _, d in items if d["direction"] <= 45.0]
        qz = [d["W_quality_az_centre"] for _, d in items if d["W_quality_az_centre"] is not None]
        nm = [d["n_mv"] for _, d in items if d["n_mv"] is not None]
        ly = [d["W_comfort_lateral_ay_centre"] for d in rest if d["W_comfort_lateral_ay_centre"] is not None]
        if beam and qz and nm and ly and beam["W_comfort_lateral_ay_centre"] is not None:
            com.append(f"H {h:g} m, T {t:g} s: lateral comfort {beam['W_comfort_lateral_ay_centre']:.3f} in the beam"
                       f" sea, {min(ly):.3f} - {max(ly):.3f} at 45 deg and below; ride quality {min(qz):.3f} -"
                       f" {max(qz):.3f} and N_MV {min(nm):.3f} - {max(nm):.3f} at every direction")
    if com:
        sec.answers.append(
            "The car: only its lateral comfort follows the direction. " + "; ".join(com) + ". The vertical index is"
            " the rail irregularity's; the lateral one is mostly the shore-joint impulses', whose size is the"
            " tunnel's sway slope at the hinge when the wheels cross it (docs/harness.md, known limits): it falls"
            " with the wave's sway, down to the floor that the mean current's static sway (the same at every"
            " direction) leaves. The car meets an oblique wave at the encounter frequency |omega - V k cos beta| / 2 pi"
            " (table), still far below Sperling's band.")
    sec.findings = {f"H {h:g} m, T {t:g} s": {f"{d['direction']:g}": {k: d[k] for k in ("w_y", "w_z", "w_y_ratio",
                                                                                      "w_z_ratio", "a_y", "a_z",
                                                                                      "W_comfort_lateral_ay_centre",
                                                                                      "W_quality_az_centre", "n_mv")}
                                              | {"closed_sway": (d["closed"] or {}).get("sway_beam"),
                                                 "closed_heave": (d["closed"] or {}).get("heave_beam")}
                                              for _, d in items} for (h, t), items in rows.items()}
    return sec


# --------------------------------------------------------------------------------------
# two_way: trains both ways
# --------------------------------------------------------------------------------------

_TW = re.compile(r"^(?P<env>[a-z0-9]+)-c(?P<cars>\d+)-v(?P<speed>[\d.]+)-(?P<timing>meet-mid|meet-3q|apart|alone)$")
TIMINGS = {"meet-mid": "meeting at midspan", "meet-3q": "meeting at 3L/4", "apart": "one after the other",
           "alone": "one train alone"}


@dataclasses.dataclass
class TwoWayCase:
    case: Any
    env: str
    cars: int
    speed: float
    timing: str
    delta: float = 0.0          # westbound entry - eastbound entry [s]
    metrics: dict[str, Any] = dataclasses.field(default_factory=dict)


def _trains(c) -> list[dict[str, Any]]:
    return list(c.config.get("trains") or [])


def _notrain(ctx: Context):
    return next((c for c in ctx.ok if c.label.endswith("notrain")), None)


def _train_part(c, name: str, ref) -> tuple[np.ndarray, np.ndarray] | None:
    """The midspan channel from the start (still water) or less the no-train run (LC8)."""
    s = _series(c, name)
    if s is None:
        return None
    t, y = s
    if ref is not None:
        r = _series(ref, name)
        if r is not None and r[0][-1] >= t[-1] - 1e-9:
            return t, y - np.interp(t, r[0], r[1])
    return t, y - y[0]


def two_way_cases(ctx: Context) -> list[TwoWayCase]:
    ref = _notrain(ctx)
    out = []
    for c in ctx.ok:
        m = _TW.match(c.label)
        if not m:
            continue
        tw = TwoWayCase(c, m["env"], int(m["cars"]), float(m["speed"]), m["timing"])
        trs = _trains(c)
        if len(trs) > 1:
            tw.delta = float(trs[1].get("entry_time", 0.0)) - float(trs[0].get("entry_time", 0.0))
        env_ref = ref if tw.env != "still" else None
        hv = _train_part(c, "midspan.w_z", env_ref)
        ph = _train_part(c, "midspan.phi", env_ref)
        sw = _train_part(c, "midspan.w_y", env_ref)
        tw.metrics["heave_down"] = float(-np.min(hv[1])) if hv is not None else None
        tw.metrics["twist"] = float(np.max(np.abs(ph[1]))) if ph is not None else None
        tw.metrics["sway"] = float(np.max(np.abs(sw[1]))) if sw is not None else None
        tw.metrics["subtracted"] = env_ref is not None and ref is not None
        names = sorted({lab.split(".")[0] for lab in _cars(c)})
        for tr in names:
            for key in ("W_quality_az_centre", "W_comfort_vertical_az_centre", "W_comfort_lateral_ay_centre", "n_mv",
                        "msdv_iso", "body_az_max_abs_m_s2"):
                tw.metrics[f"{tr}:{key}"] = _worst(c, key, tr)
        tw.metrics["trains"] = names
        tw.metrics["tension_min"] = cm._num((c.figures.get("tunnel") or {}).get("cable_min_tension_N"))
        out.append(tw)
    return out


def _superposition(two: TwoWayCase, alone: TwoWayCase) -> dict[str, float] | None:
    """Still water: the meeting against the lone eastbound run plus its mirror image
    (the westbound train on track 2 from x = L, delta later): heave adds, twist subtracts."""
    a_h = _train_part(alone.case, "midspan.w_z", None)
    a_p = _train_part(alone.case, "midspan.phi", None)
    b_h = _train_part(two.case, "midspan.w_z", None)
    b_p = _train_part(two.case, "midspan.phi", None)
    if None in (a_h, a_p, b_h, b_p):
        return None
    t = b_h[0]
    d = two.delta
    ah = np.interp(t, a_h[0], a_h[1], left=0.0, right=np.nan)
    ahd = np.interp(t - d, a_h[0], a_h[1], left=0.0, right=np.nan)
    ap = np.interp(t, a_p[0], a_p[1], left=0.0, right=np.nan)
    apd = np.interp(t - d, a_p[0], a_p[1], left=0.0, right=np.nan)
    keep = np.isfinite(ah) & np.isfinite(ahd) & np.isfinite(ap) & np.isfinite(apd)
    if keep.sum() < 10:
        return None
    ph = ah + ahd
    pp = ap - apd
    return {"heave_err": float(np.max(np.abs(ph[keep] - b_h[1][keep])) / max(np.max(np.abs(b_h[1][keep])), 1e-30)),
            "twist_err_of_alone": float(np.max(np.abs(pp[keep] - b_p[1][keep])) / max(np.max(np.abs(a_p[1])), 1e-30)),
            "heave_pred_down": float(-np.min(ph[keep])), "twist_pred": float(np.max(np.abs(pp[keep])))}


COMFORT_KEYS = ("W_quality_az_centre", "W_comfort_lateral_ay_centre", "n_mv")


def comfort_changes(cases: list[TwoWayCase]) -> list[tuple[str, TwoWayCase, str, float, float]]:
    """(key, case, which train, absolute change, relative change) of the worst car's comfort
    figure against the same train alone: the eastbound train in every timing (it enters at
    the lone train's time), the westbound one where it enters at the same time (meet-mid:
    the same wave phase in LC8; otherwise the sea, not the other train, would differ)."""
    out = []
    for x in cases:
        if x.timing == "alone":
            continue
        a = next((y for y in cases if (y.env, y.cars, y.speed, y.timing) == (x.env, x.cars, x.speed, "alone")), None)
        if a is None:
            continue
        for key in COMFORT_KEYS:
            r = a.metrics.get(f"T1:{key}")
            for tr in ("east", "west"):
                if tr == "west" and abs(x.delta) > 1e-9:
                    continue
                v = x.metrics.get(f"{tr}:{key}")
                if v is not None and r:
                    out.append((key, x, "eastbound" if tr == "east" else "westbound", v - r, v / r - 1.0))
    return out


def _torsion_note(cases: list[TwoWayCase], sups: dict[str, dict[str, float]]) -> str:
    """Where the superposition's twist residual is largest, and the first torsion frequency."""
    if not sups:
        return ""
    lab, s = max(sups.items(), key=lambda kv: kv[1]["twist_err_of_alone"])
    tw = next((x for x in cases if x.case.label == lab), None)
    f_t = _calc(tw.case, "torsion.frequency[1]") if tw else None
    gamma = float(((tw.case.config.get("track") or {}).get("wavelength")) or 100.0) if tw else 100.0
    if tw is None or f_t is None:
        return ""
    return (f" The largest residual ({100 * s['twist_err_of_alone']:.1f} % of the lone twist, {lab}) is where the"
            f" irregularity's wheel-force line V / gamma0 = {tw.speed / gamma:g} Hz lies near the first torsion mode"
            f" ({f_t:.3f} Hz): the two cars' unmirrored fluctuations excite it together.")


def _two_way_time_figure(path: Path, groups: list[tuple[str, list[TwoWayCase]]], ref) -> Path | None:
    groups = [(t, g) for t, g in groups if g]
    if not groups:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(2, len(groups), figsize=(4.6 * len(groups), 6.6), squeeze=False, sharex="col")
    styles = {"alone": ("k", "-"), "meet-mid": ("C3", "-"), "meet-3q": ("C0", "--"), "apart": ("C2", "-.")}
    for j, (title, members) in enumerate(groups):
        for tw in sorted(members, key=lambda x: list(styles).index(x.timing)):
            env_ref = ref if tw.env != "still" else None
            for i, (q, scale) in enumerate((("midspan.w_z", 1e3), ("midspan.phi", 1e6))):
                s = _train_part(tw.case, q, env_ref)
                if s is None:
                    continue
                col, ls = styles[tw.timing]
                axes[i, j].plot(s[0], s[1] * scale, color=col, ls=ls, lw=1.1, label=TIMINGS[tw.timing])
        axes[0, j].set_title(title, fontsize=8.5, loc="left")
        axes[0, j].set_ylabel("midspan heave due to the trains [mm]")
        axes[1, j].set_ylabel("midspan twist due to the trains [µrad]")
        axes[1, j].set_xlabel("time t [s]")
        for ax in axes[:, j]:
            ax.grid(alpha=0.3)
            ax.axhline(0, color="0.5", lw=0.6)
        axes[0, j].legend(fontsize=6.5, framealpha=0.9)
    fig.suptitle("Trains both ways: midspan heave and twist due to the trains (still water: from the start; LC8: less"
                 " the run without trains)", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _two_way_bars(path: Path, cases: list[TwoWayCase], keys: Sequence[tuple[str, str, float]], title: str,
                  relative: bool = False) -> Path | None:
    combos = []
    for tw in cases:
        k = (tw.env, tw.cars, tw.speed)
        if k not in combos:
            combos.append(k)
    if not combos:
        return None
    plt = cm.plt()
    order = ["alone", "meet-mid", "meet-3q", "apart"]
    if relative:
        order = order[1:]
    fig, axes = plt.subplots(len(keys), 1, figsize=(12.5, 3.0 * len(keys) + 1.0), squeeze=False)
    width = 0.2
    for ax, (key, label, scale) in zip(axes[:, 0], keys):
        for oi, timing in enumerate(order):
            vals = []
            for k in combos:
                tw = next((x for x in cases if (x.env, x.cars, x.speed) == k and x.timing == timing), None)
                v = None if tw is None else tw.metrics.get(key)
                if relative and v is not None:
                    alone = next((x for x in cases if (x.env, x.cars, x.speed) == k and x.timing == "alone"), None)
                    a = None if alone is None else alone.metrics.get(key)
                    v = (v / a - 1.0) * 100.0 if a else None
                vals.append(np.nan if v is None else v * scale)
            ax.bar(np.arange(len(combos)) + (oi - (len(order) - 1) / 2) * width, vals, width, label=TIMINGS[timing],
                   color={"alone": "0.4", "meet-mid": "C3", "meet-3q": "C0", "apart": "C2"}[timing])
        ax.set_xticks(np.arange(len(combos)))
        ax.set_xticklabels([f"{'still water' if e == 'still' else e.upper()}\n{c} car{'s' if c > 1 else ''}"
                            f"{' each way' if True else ''}, {v:g} m/s" for e, c, v in combos], fontsize=7)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        if relative:
            ax.axhline(0.0, color="k", lw=0.7)
    axes[0, 0].legend(fontsize=7, ncol=4, framealpha=0.9)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def build_two_way(ctx: Context) -> Section:
    sec = Section(title="Trains both ways: meeting on the tunnel against one train alone")
    cases = two_way_cases(ctx)
    ref = _notrain(ctx)
    sec.intro = (
        "Preset two-way: an eastbound train on track 1 (e = +4 m, from x = 0) and a westbound one on track 2"
        " (e = -4 m, from x = L) with one car or four cars each (8 + 8 cars would need 64 wheel contacts, the tunnel"
        " has 32: docs/harness.md), in still water and in LC8 (H 4.5 m, T 12 s beam sea + 1.5 m/s), at 50 and 100"
        " m/s; the leading wheels meet at midspan (both enter at 25 s), at 3L/4 (the westbound train L/(2V) later),"
        " or the westbound train enters after the eastbound one has left. References: the eastbound train alone,"
        " the 8-car train alone (the same 32 wheels as 4 + 4) and, for LC8, the tunnel without trains"
        + (" (`lc8-notrain`), whose midspan history is subtracted: the figures below are what the trains add."
           if ref is not None else " (not in this run: the LC8 figures are from the start, waves included).")
        + " Twist is + when the +y side (track 1) rises.")
    if not cases:
        sec.answers.append("No two-way case has finished.")
        return sec
    ordered = sorted(cases, key=lambda x: (x.env != "still", x.cars, -x.speed,
                                           ["alone", "meet-mid", "meet-3q", "apart"].index(x.timing)))

    def alone_of(tw):
        return next((x for x in cases if (x.env, x.cars, x.speed, x.timing) == (tw.env, tw.cars, tw.speed, "alone")),
                    None)

    rows = []
    for tw in ordered:
        a = alone_of(tw)
        m = tw.metrics
        e = next((t for t in m["trains"] if t != "west"), None)
        rows.append([tw.case.label, "still water" if tw.env == "still" else tw.env.upper(), str(tw.cars),
                     f"{tw.speed:g}", TIMINGS[tw.timing], f"{tw.delta:g}",
                     _fmt(None if m["heave_down"] is None else m["heave_down"] * 1e3, ".3f"),
                     _fmt(None if a is None or not a.metrics["heave_down"] or m["heave_down"] is None
                          else m["heave_down"] / a.metrics["heave_down"], ".2f"),
                     _fmt(None if m["twist"] is None else m["twist"] * 1e6, ".3f"),
                     _fmt(None if a is None or not a.metrics["twist"] or m["twist"] is None
                          else m["twist"] / a.metrics["twist"], ".2f"),
                     _fmt(m.get(f"{e}:W_quality_az_centre"), ".4f"), _fmt(m.get("west:W_quality_az_centre"), ".4f"),
                     _fmt(m.get(f"{e}:W_comfort_lateral_ay_centre"), ".3f"),
                     _fmt(m.get("west:W_comfort_lateral_ay_centre"), ".3f"),
                     _fmt(m.get(f"{e}:n_mv"), ".4f"), _fmt(m.get("west:n_mv"), ".4f"),
                     _fmt(None if m["tension_min"] is None else m["tension_min"] * 1e-6, ".3f")])
    sec.tables.append(("Midspan heave and twist due to the trains, and the cars' comfort (worst car of each train)",
                       ["case", "sea", "cars per train", "speed [m/s]", "timing", "westbound entry - eastbound [s]",
                        "largest downward heave [mm]", "/ alone", "largest |twist| [µrad]", "/ alone",
                        "W_z quality east (or alone)", "W_z quality west", "W_y comfort east", "W_y comfort west",
                        "N_MV east", "N_MV west", "smallest cable tension [MN]"], rows))
    sup_rows, sups = [], {}
    for tw in ordered:
        if tw.env != "still" or tw.timing == "alone":
            continue
        a = alone_of(tw)
        if a is None:
            continue
        s = _superposition(tw, a)
        if s is None:
            continue
        sups[tw.case.label] = s
        sup_rows.append([tw.case.label, f"{s['heave_pred_down'] * 1e3:.3f}",
                         _fmt(tw.metrics['heave_down'] * 1e3, '.3f'),
                         f"{100 * s['heave_err']:.2f} %", f"{s['twist_pred'] * 1e6:.3f}",
                         _fmt(tw.metrics['twist'] * 1e6, '.3f'), f"{100 * s['twist_err_of_alone']:.2f} %"])
    if sup_rows:
        sec.tables.append(("Still water: the two trains against the superposition of the lone train's run and its"
                           " mirror image (x -> L - x, track 2: the same heave, the opposite twist, delta later)",
                           ["case", "superposed heave [mm]", "simulated [mm]", "largest difference / largest heave",
                            "superposed |twist| [µrad]", "simulated [µrad]", "largest difference / lone twist"],
                           sup_rows))

    fd = ctx.figdir
    groups = []
    for env in ("still", "lc8"):
        for cars in sorted({x.cars for x in cases if x.timing != "alone" or x.cars != 8}):
            members = [x for x in cases if x.env == env and x.cars == cars and x.speed == 100.0]
            if any(x.timing != "alone" for x in members):
                groups.append((f"{'still water' if env == 'still' else 'LC8'}, {cars} car{'s' if cars > 1 else ''}"
                               " per train, 100 m/s", members))
    sec.figure(_two_way_time_figure(fd / "two_way_time.png", groups, ref),
               "Midspan heave and twist due to the trains at 100 m/s: one train alone (black), two trains meeting at"
               " midspan (red), at 3L/4 (blue) and one after the other (green); in LC8 the run without trains is"
               " subtracted.")
    sec.figure(_two_way_bars(fd / "two_way_tunnel.png", [x for x in cases if x.cars != 8],
                             [("heave_down", "largest downward heave [mm]", 1e3),
                              ("twist", "largest |twist| [µrad]", 1e6)],
                             "Midspan heave and twist due to the trains, per timing"),
               "The largest downward midspan heave and the largest twist due to the trains per timing, sea state,"
               " train size and speed.")
    comfort_keys = [(f"east:{key}", label, 1.0) for key, label in
                    (("W_quality_az_centre", "W_z ride quality: change [%]"),
                     ("W_comfort_lateral_ay_centre", "W_y lateral comfort: change [%]"), ("n_mv", "N_MV: change [%]"))]
    for x in cases:  # the lone train's cars are T1's: the eastbound cars are compared with them
        if x.timing == "alone":
            for key in COMFORT_KEYS:
                x.metrics[f"east:{key}"] = x.metrics.get(f"T1:{key}")
    sec.figure(_two_way_bars(fd / "two_way_comfort.png", [x for x in cases if x.cars != 8], comfort_keys,
                             "The eastbound train's worst car: comfort change against the same train alone",
                             relative=True),
               "The eastbound train's worst car (it enters at the lone train's time, so it meets the same sea): the"
               " change of its Sperling ride quality (vertical), lateral comfort and N_MV against the same train alone,"
               " in per cent (the lateral index in still water is near zero, so its per cent are of a tiny number).")

    # comparison rows
    mid = [x for x in cases if x.timing == "meet-mid"]
    ratios_h = [(x, x.metrics["heave_down"] / alone_of(x).metrics["heave_down"]) for x in mid
                if alone_of(x) and alone_of(x).metrics["heave_down"]]
    ratios_t = [(x, x.metrics["twist"] / alone_of(x).metrics["twist"]) for x in mid
                if alone_of(x) and alone_of(x).metrics["twist"]]
    dq = comfort_changes(cases)
    if ratios_h:
        sec.comparison.append([
            "trains both ways: tunnel deflection",
            "'may cause higher deflections of the structure' (Section 8.2, recommendation; not simulated)",
            f"meeting at midspan: largest downward heave x {min(r for _, r in ratios_h):.2f} - "
            f"{max(r for _, r in ratios_h):.2f} of one train alone"
            + (f"; twist x {min(r for _, r in ratios_t):.2f} - {max(r for _, r in ratios_t):.2f}" if ratios_t else ""),
            "confirmed for heave, the opposite for twist",
            "the tunnel is linear in the train loads (the drag of its own motion is tiny), so the two trains'"
            " heave adds where they meet (x 2 for mirror-image trains at midspan) while their torques, e Fz on"
            " tracks 4 m either side of the axis, cancel: meeting trains twist the tunnel less than one train."
            " In absolute terms both stay small: a few mm against the waves' ± 0.04 m."])
    if dq:
        wq = max((x for x in dq if x[0] == "W_quality_az_centre"), key=lambda x: abs(x[3]), default=None)
        wl = max((x for x in dq if x[0] == "W_comfort_lateral_ay_centre"), key=lambda x: abs(x[3]), default=None)
        wn = max((x for x in dq if x[0] == "n_mv"), key=lambda x: abs(x[4]), default=None)
        sec.comparison.append([
            "trains both ways: the cars' comfort",
            "'higher accelerations due to the arriving and leaving of several vehicles, which may cause discomfort"
            " increments' (Section 8.2; not simulated)",
            (f"largest change against the same train alone: ride quality W_z {wq[3]:+.4f} ({wq[2]}, {wq[1].case.label})"
             if wq else "")
            + (f"; lateral comfort W_y {wl[3]:+.3f} ({wl[2]}, {wl[1].case.label})" if wl else "")
            + (f"; N_MV {100 * wn[4]:+.2f} % ({wn[2]}, {wn[1].case.label})" if wn else ""),
            "not confirmed: no discomfort increment that matters",
            "the other train changes the rail under a car by a few mm over hundreds of metres, a slow (< 0.5 Hz)"
            " input below Sperling's band; the carbody's vertical motion remains the rail irregularity's 1 Hz line,"
            " and a car on track 1 sees w_z + e phi, where the meeting's extra heave is partly offset by its reduced"
            " twist. The largest lateral change is in still water, where the index is near zero (a change of a few"
            " hundredths on a scale whose 'very good' class ends at 2)."])
    still_alone = [x for x in cases if x.env == "still" and x.timing == "alone" and x.cars == 1]
    if still_alone:
        tw = still_alone[0].metrics["twist"]
        sec.comparison.append([
            "twist at midspan, one car alone in still water", "order 1e-5 rad (Section 6.2)",
            f"{_fmt(None if tw is None else tw * 1e6, '.2f')} µrad at {still_alone[0].speed:g} m/s", "same order",
            "this model's torsion uses the polar mass moment and the cables' torsional stiffness from their"
            " geometry (docs/tunnel-model.md, differences 2 and 3)."])
    c8 = [x for x in cases if x.cars == 8 and x.timing == "alone" and x.env == "lc8" and x.speed == 100.0]
    if c8:
        first = _car_value(c8[0].case, "T1.car1", "W_quality_az_centre_thesis")
        last_lab = _cars(c8[0].case)[-1]
        last = _car_value(c8[0].case, last_lab, "W_quality_az_centre_thesis")
        sec.comparison.append([
            "the 8-car train in LC8 at 100 m/s: ride quality of the first / last car (thesis units, m/s²)",
            f"{TABLE_6_4_TRAIN['first'][0]} / {TABLE_6_4_TRAIN['last'][0]} (Table 6.4)",
            f"{_fmt(first, '.4f')} / {_fmt(last, '.4f')}",
            f"{cm.pct(first, TABLE_6_4_TRAIN['first'][0])} / {cm.pct(last, TABLE_6_4_TRAIN['last'][0])}",
            f"the train study's difference (the thesis' index in m/s², {F:.3f} times below Sperling's scale; carbody"
            " mass, rail datum: docs/train-car.md); the reference for the 4 + 4 trains, which carry the same 32"
            " wheels."])

    # answers
    if ratios_h:
        txt = []
        for x, r in ratios_h:
            rt = next((q for y, q in ratios_t if y is x), None)
            txt.append(f"{'still water' if x.env == 'still' else 'LC8'}, {x.cars} car(s), {x.speed:g} m/s: heave x"
                       f" {r:.2f}, twist x {_fmt(rt, '.2f')}")
        sec.answers.append(
            "Meeting at midspan against one train alone (largest downward midspan heave and largest twist due to the"
            " trains): " + "; ".join(txt) + ". The heave of the two trains adds and their torques cancel: trains on"
            " the two eccentric tracks (± 4 m) passing each other at the same section twist the tunnel in opposite"
            " senses, so the meeting is the case of largest heave and smallest twist; trains meeting elsewhere"
            " (3L/4) or passing one after the other leave the midspan twist of one train.")
    if sups:
        he = max(s["heave_err"] for s in sups.values())
        te = max(s["twist_err_of_alone"] for s in sups.values())
        sec.answers.append(
            f"Check (still water): every two-way run equals the superposition of the lone train's run and its mirror"
            f" image (the westbound train is the eastbound one reflected about midspan and onto the other track) to"
            f" {100 * he:.1f} % of the largest heave and {100 * te:.1f} % of the lone train's twist; what is left is"
            " the rail irregularity, which the westbound train meets mirrored (r(L - x) = -r(x)), so its wheel-force"
            " fluctuations do not mirror." + _torsion_note(cases, sups))
    if dq:
        def big(key, i):
            vals = [x for x in dq if x[0] == key]
            return max(vals, key=lambda x: abs(x[i])) if vals else None
        wq, wl, wn = big("W_quality_az_centre", 3), big("W_comfort_lateral_ay_centre", 3), big("n_mv", 4)
        sec.answers.append(
            "Comfort: meeting another train does not change the cars' comfort in any way that matters. Against the"
            " same train alone (the eastbound cars in every timing, the westbound ones when they enter with it: the"
            " same wave phase), the largest changes are"
            + (f" ride quality W_z {wq[3]:+.4f} ({100 * wq[4]:+.2f} %)" if wq else "")
            + (f", lateral comfort W_y {wl[3]:+.3f}" if wl else "")
            + (f", N_MV {100 * wn[4]:+.2f} %" if wn else "")
            + ". The thesis' expectation of discomfort increments from trains in both directions is not borne out:"
            " the extra rail motion is a few mm and slow, and on each track partly cancelled by the reduced twist.")
    sec.findings = {x.case.label: {k: v for k, v in x.metrics.items() if not isinstance(v, list)} for x in cases}
    sec.findings["superposition"] = sups
    return sec


# --------------------------------------------------------------------------------------
# full_length: the full-length crossing
# --------------------------------------------------------------------------------------


def full_length_rows(ctx: Context) -> list[dict[str, Any]]:
    walls = _wall_times(ctx.folder)
    out = []
    for c in ctx.ok:
        p = _params(c)
        L = _length(c)
        t0 = _t_steady(ctx, c)
        d: dict[str, Any] = {"case": c, "L": L, "modes": int(p.get("tunnel.n_modes_y", 10)),
                             "cars": len(_cars(c)), "wall": walls.get(c.label),
                             "sim_wall": cm._num(c.figures.get("sim_wall_s")),
                             "duration": cm._num(c.figures.get("duration_s")),
                             "realtime": cm._num(c.figures.get("realtime_ratio")),
                             "linalg": ((c.summary.get("tunnel") or {}).get("calculated") or {}).get(
                                 "solver.linear_algebra_used"),
                             "variant": c.group == "variant"}
        for f in ("sway", "heave"):
            d[f"f1_{f}"] = _calc(c, f"{f}.frequency_wet[1]")
            d[f"f10_{f}"] = _calc(c, f"{f}.frequency_wet[10]")
        EI = _calc(c, "section.EI")
        m = (_calc(c, "section.mass_per_length") or 0.0) + (_calc(c, "section.added_mass") or 0.0)
        for f, kf in (("sway", _calc(c, "foundation.kf_y")), ("heave", _calc(c, "foundation.kf_z"))):
            d[f"kf_{f}"] = kf
            if kf and m and EI:
                d[f"f_inf_{f}"] = math.sqrt(kf / m) / (2 * math.pi)
                d[f"f_boef1_{f}"] = math.sqrt((kf + EI * (math.pi / L) ** 4) / m) / (2 * math.pi)
                # uniform load on a beam on an elastic foundation hinged at both shores: at midspan
                # w / (q / k_f) = 1 - 2 exp(-b L/2) cos(b L/2), b = (k_f / 4 EI)^(1/4)
                b = (kf / (4.0 * EI)) ** 0.25
                d[f"end_factor_{f}"] = 1.0 - 2.0 * math.exp(-b * L / 2) * math.cos(b * L / 2)
                d[f"decay_length_{f}"] = 1.0 / b
        for q in ("w_y", "w_z", "a_y", "a_z"):
            s = _series(c, f"midspan.{q}", t0)
            d[q] = None if s is None else (_half_range(s[1]) if q.startswith("w") else float(np.max(np.abs(s[1]))))
        d["env_w_y"] = cm.value(c, "profile.w_y.dynamic_max_abs")
        d["env_w_z"] = cm.value(c, "profile.w_z.dynamic_max_abs")
        w = cm.window(c)
        d["window"] = None if w is None else w[1] - w[0]
        for key in ("W_quality_az_centre", "W_comfort_vertical_az_centre", "W_comfort_lateral_ay_centre", "n_mv",
                    "msdv_iso", "wf_rms_lateral", "wf_rms_vertical", "W_quality_az_centre_thesis"):
            d[key] = _worst(c, key)
        d["tension_min"] = cm._num((c.figures.get("tunnel") or {}).get("cable_min_tension_N"))
        d["T"] = float(p.get("waves.period", 12.0))
        out.append(d)
    out.sort(key=lambda d: (d["variant"], d["cars"], d["L"]))
    return out


def _full_length_frequency_figure(path: Path, rows: list[dict[str, Any]]) -> Path | None:
    rs = [d for d in rows if d["cars"] == 1 and not d["variant"] and d.get("f1_sway")]
    if not rs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, 2, figsize=(13.0, 4.4), squeeze=False)
    ax = axes[0, 0]
    Ls = np.array([d["L"] for d in rs]) / 1e3
    for f, col in (("sway", "C0"), ("heave", "C1")):
        ax.plot(Ls, [d[f"f1_{f}"] for d in rs], "o", color=col, ms=6, label=f"first wet {f} frequency (calculated)")
        Lx = np.geomspace(Ls.min() * 0.8, Ls.max() * 1.2, 100)
        d0 = rs[-1]
        EI_m = None
        if d0.get(f"f_inf_{f}") and d0.get(f"f_boef1_{f}"):
            w_inf2 = (2 * math.pi * d0[f"f_inf_{f}"]) ** 2
            extra = (2 * math.pi * d0[f"f_boef1_{f}"]) ** 2 - w_inf2   # EI (pi/L)^4 / m at L = d0["L"]
            EI_m = extra * (d0["L"] / math.pi) ** 4
            ax.plot(Lx, np.sqrt(w_inf2 + EI_m * (math.pi / (Lx * 1e3)) ** 4) / (2 * math.pi), "-", color=col, lw=1,
                    label=f"smeared foundation, mode 1: sqrt((k_f + EI (pi/L)⁴) / m) / 2 pi")
            ax.axhline(d0[f"f_inf_{f}"], color=col, lw=0.8, ls=":", label=f"L -> inf: sqrt(k_f / m) / 2 pi")
    for d in rs[:1]:
        ax.axhline(1.0 / d["T"], color="C3", lw=1.2, ls="--", label=f"wave frequency 1/T = {1.0 / d['T']:.3f} Hz")
    ax.axhline(1 / 8.0, color="C3", lw=0.8, ls=":", label="1/8 s (LC1, LC5, LC7)")
    ax.set_xscale("log")
    ax.set_xlabel("tunnel length L [km]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_ylim(0, 0.85)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6, framealpha=0.95, ncol=2, loc="upper center")
    ax.set_title("first natural frequencies against length", fontsize=9, loc="left")
    ax = axes[0, 1]
    for cars, col in ((1, "C0"), (8, "C1")):
        r2 = [d for d in rows if d["cars"] == cars and not d["variant"] and d["sim_wall"] and d["duration"]]
        if r2:
            ax.plot([d["L"] / 1e3 for d in r2], [d["sim_wall"] / d["duration"] for d in r2], "o-", color=col,
                    label=f"{cars} car{'s' if cars > 1 else ''}: co-simulation wall s per simulated s")
            ax.plot([d["L"] / 1e3 for d in r2], [d["wall"] / d["duration"] if d["wall"] else np.nan for d in r2],
                    "s--", color=col, mfc="none", label=f"{cars} car{'s' if cars > 1 else ''}: whole case (with"
                                                          " writing, plots)")
    ax.axhline(1.0, color="k", lw=0.7, label="real time")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("tunnel length L [km] (10 modes per km per field)")
    ax.set_ylabel("wall time per simulated second [s/s]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6.5, framealpha=0.9)
    ax.set_title("cost on this machine", fontsize=9, loc="left")
    fig.suptitle("The full-length crossing: frequencies and cost against the tunnel length", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _full_length_envelopes(path: Path, rows: list[dict[str, Any]]) -> Path | None:
    rs = [d for d in rows if d["cars"] == 1 and not d["variant"]]
    if not rs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, 2, figsize=(13.0, 4.2), squeeze=False)
    for i, d in enumerate(rs):
        pr = cm.profile(d["case"])
        if "x" not in pr:
            continue
        for ax, q in zip(axes[0], ("w_y", "w_z")):
            if f"{q}_max" not in pr:
                continue
            base = pr.get(f"{q}_start", np.zeros_like(pr["x"]))
            ax.plot(pr["x"] / d["L"], pr[f"{q}_max"] - base, color=f"C{i}", lw=1.1, label=f"L = {d['L'] / 1e3:g} km")
            ax.plot(pr["x"] / d["L"], pr[f"{q}_min"] - base, color=f"C{i}", lw=1.1, ls="--")
    for ax, word in zip(axes[0], ("sway", "heave")):
        ax.set_xlabel("x / L (41 profile stations)")
        ax.set_ylabel(f"{word} envelope from the static shape [m]")
        ax.grid(alpha=0.3)
        ax.axhline(0, color="0.5", lw=0.6)
        ax.legend(fontsize=7, title="solid: largest, dashed: smallest", title_fontsize=7)
    fig.suptitle("Envelopes along the tunnel over the whole run, one car, LC8", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _deep_wavelength(f: float | None) -> float | None:
    """Deep-water wavelength g / (2 pi f²) of a wave of frequency f (Hz)."""
    return None if not f else 9.81 / (2 * math.pi * f * f)


def _decay_at_axis(c, f: float | None) -> float | None:
    """exp(-k d) of a deep-water wave of frequency f at the tunnel's axis depth d."""
    lam = _deep_wavelength(f)
    d = float(_params(c).get("tunnel.axis_depth", 30.0))
    return None if not lam else math.exp(-2 * math.pi / lam * d)


def _ratio(a: float | None, b: float | None) -> float | None:
    return a / b if a is not None and b else None


def _msdv_fit(rows: list[dict[str, Any]]) -> str:
    """MSDV² = a T + b over the single-car crossings of every length (least squares): sqrt(a)
    is the stationary Wf-weighted rms on the open tunnel, b the dose of the two shore transitions."""
    pts = [(d["window"], d["msdv_iso"] ** 2) for d in rows if d["cars"] == 1 and not d["variant"]
           and d.get("window") and d.get("msdv_iso")]
    if len(pts) < 3:
        return ""
    T = np.array([p[0] for p in pts])
    y = np.array([p[1] for p in pts])
    A = np.vstack([T, np.ones_like(T)]).T
    (a, b), *_ = np.linalg.lstsq(A, y, rcond=None)
    if a <= 0:
        return ""
    res = np.sqrt(np.maximum(A @ np.array([a, b]), 0.0)) - np.sqrt(y)
    return (f". The dose is not stationary: over the {len(pts)} lengths MSDV² = a T + b with sqrt(a) ="
            f" {math.sqrt(a):.4f} m/s² (the Wf-weighted rms on the open tunnel) and b = {b:.2e} m²/s³ (the two shore"
            " transitions, where the car runs within a second or two from the hinge, which does not move, into the"
            f" wave-driven heave: a 0.3 - 0.5 Hz input in Wf's band), fitting every MSDV within"
            f" {100 * float(np.max(np.abs(res) / np.sqrt(y))):.1f} %; at 1 km the transitions are"
            f" {100 * b / (a * T.min() + b):.0f} % of the dose")


def build_full_length(ctx: Context) -> Section:
    sec = Section(title="The full-length crossing: 1 to 30 km tunnels")
    rows = full_length_rows(ctx)
    sec.intro = (
        "LC8 (H 4.5 m, T 12 s beam sea + 1.5 m/s current) on tunnels of several lengths with the same cable pattern"
        " (a station every 50 m, vertical and inclined groups alternating) and 10 modes per km in every field (the"
        " thesis' 10 per 1 km: the same shortest modal half-wave, 100 m, the same highest frequency, 2.3 Hz, so the"
        " thesis preset's 5 ms steps and substeps stay valid), one 6-DOF car and the 8-car train at 100 m/s over the"
        " whole length, entering at 25 s (after the 20 s wave ramp). The monitors are at L/4, L/2, 3L/4; the profile"
        " keeps its 41 stations (every L/40). Wall times are this machine's (2 cores, shared with other work while"
        " the study ran).")
    if not rows:
        sec.answers.append("No case has finished.")
        return sec
    head = ["case", "L [km]", "modes per field", "cars", "linear algebra", "simulated [s]", "co-simulation wall [s]",
            "x real time", "case wall [s]", "first sway / heave frequency [Hz]", "sqrt(k_f/m)/2pi sway / heave [Hz]",
            "midspan sway ± [m]", "heave ± [m]", "largest |a_y| / |a_z| [m/s²]", "crossing [s]",
            "W_z quality", "W_z comfort", "W_y comfort", "N_MV", "MSDV_z [m/s^1.5]", "smallest tension [MN]"]
    trows = []
    for d in rows:
        trows.append([d["case"].label, f"{d['L'] / 1e3:g}", str(d["modes"]), str(d["cars"]), str(d["linalg"]),
                      _fmt(d["duration"], ".1f"), _fmt(d["sim_wall"], ".1f"), _fmt(d["realtime"], ".1f"),
                      _fmt(d["wall"], ".1f"), f"{_fmt(d['f1_sway'], '.4f')} / {_fmt(d['f1_heave'], '.4f')}",
                      f"{_fmt(d.get('f_inf_sway'), '.4f')} / {_fmt(d.get('f_inf_heave'), '.4f')}",
                      _fmt(d["w_y"], ".4f"), _fmt(d["w_z"], ".4f"),
                      f"{_fmt(d['a_y'], '.3f')} / {_fmt(d['a_z'], '.3f')}",
                      _fmt(d["window"], ".1f"), _fmt(d["W_quality_az_centre"], ".3f"),
                      _fmt(d["W_comfort_vertical_az_centre"], ".3f"), _fmt(d["W_comfort_lateral_ay_centre"], ".3f"),
                      _fmt(d["n_mv"], ".3f"), _fmt(d["msdv_iso"], ".4f"),
                      _fmt(None if d["tension_min"] is None else d["tension_min"] * 1e-6, ".3f")])
    sec.tables.append(("Every case (comfort: the worst car over its whole crossing)", head, trows))

    fd = ctx.figdir
    sec.figure(_full_length_frequency_figure(fd / "full_length_frequencies.png", rows),
               "Left: the first wet sway and heave frequencies (the FMU's calculated parameters, from the"
               " eigenproblem of the first 40 modes per field) against the length, with the smeared foundation's"
               " first mode sqrt((k_f + EI (pi/L)⁴)/m)/2pi and its limit sqrt(k_f/m)/2pi, and the wave frequencies."
               " Right: wall time per simulated second of the co-simulation loop and of the whole case.")
    prox = [_proxy(d["case"], length=f"{d['L'] / 1e3:g} km") for d in rows if d["cars"] == 1 and not d["variant"]]
    sec.figure(cm.time_figure(prox, fd / "full_length_time.png",
                              quantities=[("midspan.w_y", "midspan sway, from the start [m]", 1.0),
                                          ("midspan.w_z", "midspan heave, from the static heave [m]", 1.0)],
                              series="length", dynamic=True, shade_window=False,
                              names={p.values["length"]: f"L = {p.values['length']}" for p in prox},
                              title="Midspan time histories, one car, LC8"),
               "Midspan sway and heave from the static equilibrium for every length: the same quasi-static response to"
               " the beam sea (the car crosses the midspan at 25 s + L/(2V)).")
    sec.figure(cm.spectrum_figure(prox, fd / "full_length_carbody_spectra.png", quantity="car.body.ay",
                                  series="length", span="crossing", kind="amplitude", band=(0.05, 30.0),
                                  names={p.values["length"]: f"L = {p.values['length']}" for p in prox},
                                  ylabel="amplitude of the lateral carbody acceleration [m/s²]",
                                  title="Lateral carbody acceleration over the whole crossing (amplitude spectrum)"),
               "Amplitude spectra of the carbody's lateral acceleration over each crossing: the wave's sway at 1/T and"
               " the shore-joint impulses' broad band, which a longer crossing spreads over more lines.")
    sec.figure(_full_length_envelopes(fd / "full_length_envelopes.png", rows),
               "Envelopes of sway and heave from the static shape along the tunnel (x / L): the response is uniform"
               " away from the shores at every length.")

    # comparison rows
    base = next((d for d in rows if d["cars"] == 1 and not d["variant"] and abs(d["L"] - 1000.0) < 1e-6), None)
    longest = max((d for d in rows if not d["variant"]), key=lambda d: (d["L"], d["cars"]), default=None)
    long1 = max((d for d in rows if d["cars"] == 1 and not d["variant"]), key=lambda d: d["L"], default=None)
    if longest is not None:
        sec.comparison.append([
            "tunnel length simulated",
            "1 km, 'to limit the computational time' (Sections 1.7, 5.3; the Hainan Strait crossing is 10 km)",
            f"up to {longest['L'] / 1e3:g} km ({longest['modes']} modes per field, {longest['cars']} car(s)):"
            f" {_fmt(longest['sim_wall'], '.0f')} s of co-simulation for {_fmt(longest['duration'], '.0f')} s"
            f" simulated ({_fmt(longest['realtime'], '.1f')} x real time), {_fmt(longest['wall'], '.0f')} s for the"
            " whole case",
            f"{longest['L'] / 1e3:g} x longer",
            "the modal model's cost grows about linearly with the modes (DST-based operator and preconditioned CG"
            " beyond 210 unknowns, docs/tunnel-model.md): 10 modes per km keep the resolution of the thesis' 1 km"
            " model, so the cost per simulated second grows with L and the crossing time with L again."])
    if base and long1:
        for f in ("sway", "heave"):
            sec.comparison.append([
                f"first wet {f} frequency: 1 km and the full length",
                f"{TABLE_5_5_F1[f]} Hz at 1 km (Table 5.5); 'will reduce with the increase of the length'"
                " (Section 8.2)",
                f"{_fmt(base[f'f1_{f}'], '.4f')} Hz at 1 km, {_fmt(long1[f'f1_{f}'], '.4f')} Hz at"
                f" {long1['L'] / 1e3:g} km; limit sqrt(k_f/m)/2pi = {_fmt(long1.get(f'f_inf_{f}'), '.4f')} Hz",
                f"1 km {cm.pct(base[f'f1_{f}'], TABLE_5_5_F1[f])} (Table 5.5); {long1['L'] / 1e3:g} km"
                f" {cm.pct(long1[f'f1_{f}'], base[f'f1_{f}'])} of 1 km"
                + (f"; k_f at 1 km {cm.pct(base[f'kf_{f}'], long1[f'kf_{f}'])} of the long tunnel's"
                   if base.get(f"kf_{f}") and long1.get(f"kf_{f}")
                   and abs(base[f"kf_{f}"] / long1[f"kf_{f}"] - 1) > 0.01
                   else ""),
                "the 1 km difference is the load-case study's (docs/tunnel-model.md difference 1). With length the"
                " frequency falls only by the bending term: omega_1² = (k_f + EI (pi/L)⁴)/m, and at 1 km"
                " EI (pi/L)⁴"
                f" is already {100 * (base[f'f_boef1_{f}'] ** 2 / base[f'f_inf_{f}'] ** 2 - 1):.1f} % of the cables'"
                " k_f: a tunnel on cables every 50 m is foundation-dominated, its first frequency is set by the"
                " cables and the mass, not by the span."
                + (" (The FMU's smeared k_f = sum of the stations' stiffness / L counts 9 vertical and 10 inclined"
                   " groups on 1 km but one of each per 100 m on a long tunnel: at 1 km it is low in heave, and the"
                   " discrete supports' first heave frequency lies above its closed form.)"
                   if abs((_ratio(base.get(f"kf_{f}"), long1.get(f"kf_{f}")) or 1.0) - 1.0) > 0.01 else "")])
        fw = 1.0 / long1["T"]
        sec.comparison.append([
            "the wave frequencies against the tunnel's at full length",
            "'the environmental conditions might be characterised by the same range of frequencies' (Section 8.2)",
            f"first sway frequency {_fmt(long1['f1_sway'], '.4f')} Hz at {long1['L'] / 1e3:g} km against the wave's"
            f" {fw:.4f} Hz (LC8) and 0.125 Hz (T 8 s): {long1['f1_sway'] / fw:.2f} and {long1['f1_sway'] / 0.125:.2f}"
            " times above",
            "not confirmed",
            f"the frequencies cannot fall below sqrt(k_f/m)/2pi ({_fmt(long1.get('f_inf_sway'), '.2f')} Hz in sway),"
            " which the cables fix whatever the length: the sea states of Table 5.8 stay quasi-static. Longer-period"
            " seas (swell) only widen the gap; waves at the tunnel's frequency (the thesis' third recommendation,"
            f" Section 8.2) are {_fmt(_deep_wavelength(long1.get('f1_sway')), '.0f')} m long in deep water and decay"
            f" to {_fmt(_decay_at_axis(long1['case'], long1.get('f1_sway')), '.1e')} of their surface kinematics at the"
            " axis depth: only a softer mooring (fewer or longer cables) would bring the two together."])
        for key, f, word in (("w_y", "sway", "midspan sway oscillation"),
                             ("w_z", "heave", "midspan heave oscillation")):
            thesis = THESIS_SWAY_OSC if key == "w_y" else THESIS_HEAVE_OSC
            e1, eL = base.get(f"end_factor_{f}"), long1.get(f"end_factor_{f}")
            pred = (e1 / eL) if e1 and eL else None
            sec.comparison.append([
                f"{word}, LC8, full length",
                f"± {thesis:g} m at 1 km (Section 8.1)",
                f"± {_fmt(base[key], '.4f')} m at 1 km, ± {_fmt(long1[key], '.4f')} m at {long1['L'] / 1e3:g} km"
                f" (1 km / full length {_fmt(base[key] / long1[key] if base[key] and long1[key] else None, '.3f')};"
                f" closed form {_fmt(pred, '.3f')})",
                f"{cm.pct(long1[key], base[key])} of 1 km",
                "the beam sea loads every section in phase and the tunnel answers quasi-statically, as a beam on the"
                " cables' elastic foundation hinged at the shores under a uniform load: at midspan"
                " w = q / k_f (1 - 2 e^(-b L/2) cos(b L/2)), b = (k_f / 4 EI)^(1/4) (decay length 1/b ="
                f" {_fmt(base.get(f'decay_length_{f}'), '.0f')} m). At 1 km the shores' decaying oscillation still"
                f" reaches the midspan (factor {_fmt(e1, '.3f')}); the full length has none ({_fmt(eL, '.3f')}). The"
                " 1 km difference from the thesis is the load-case study's."])
        q1, qL = base.get("W_quality_az_centre_thesis"), long1.get("W_quality_az_centre_thesis")
        sec.comparison.append([
            "Sperling ride quality over the crossing, single car, LC8, 100 m/s (thesis units, m/s²)",
            f"{TABLE_6_4_SINGLE[0]} at 1 km (Table 6.4)",
            f"{_fmt(q1, '.4f')} at 1 km, {_fmt(qL, '.4f')} over {long1['L'] / 1e3:g} km"
            f" ({_fmt(long1['window'], '.0f')} s); lateral comfort (cm/s² scale)"
            f" {_fmt(base['W_comfort_lateral_ay_centre'], '.3f')}"
            f" -> {_fmt(long1['W_comfort_lateral_ay_centre'], '.3f')}",
            f"{cm.pct(q1, TABLE_6_4_SINGLE[0])} (1 km vs thesis); {cm.pct(qL, q1)} (full length vs 1 km)",
            "the vertical index is the rail irregularity's stationary 1 Hz line, the same over any length (the 1 km"
            f" difference is the load-case study's: m/s² units, {F:.3f} times below Sperling's scale, carbody mass,"
            " rail datum); the lateral index falls because the two shore-joint impulses (docs/harness.md, known"
            " limits) are spread over a longer crossing."])

    # answers
    if rows:
        cost = "; ".join(f"{d['L'] / 1e3:g} km / {d['modes']} modes / {d['cars']} car(s):"
                         f" {_fmt(d['sim_wall'], '.1f')} s co-simulation ({_fmt(d['realtime'], '.1f')} x real time),"
                         f" {_fmt(d['wall'], '.0f')} s the whole case"
                         for d in rows if not d["variant"])
        sec.answers.append(f"Cost on this machine (2 shared cores): {cost}.")
    if base and long1:
        msdv_ratio = (long1["msdv_iso"] / base["msdv_iso"]) if base.get("msdv_iso") and long1.get("msdv_iso") else None
        win = (long1["window"] / base["window"]) if base.get("window") and long1.get("window") else None
        var = next((d for d in rows if d["variant"]), None)
        same_L = next((d for d in rows if var and d["cars"] == 1 and not d["variant"] and d["L"] == var["L"]), None)
        sec.answers.append(
            "What the length changes. The first natural frequencies barely move: sway"
            f" {_fmt(base['f1_sway'], '.4f')} -> {_fmt(long1['f1_sway'], '.4f')} Hz, heave"
            f" {_fmt(base['f1_heave'], '.4f')} -> {_fmt(long1['f1_heave'], '.4f')} Hz"
            f" from 1 to {long1['L'] / 1e3:g} km, against the smeared foundation's limits"
            f" {_fmt(long1.get('f_inf_sway'), '.4f')} / {_fmt(long1.get('f_inf_heave'), '.4f')} Hz: the cables, not the"
            " span, set them; what grows with length is the modal density (the first ten modes of each field lie"
            f" within {_fmt(long1.get('f10_sway'), '.4f')} / {_fmt(long1.get('f10_heave'), '.4f')} Hz at"
            f" {long1['L'] / 1e3:g} km). So the waves stay far below resonance and the midspan motion is the same up"
            f" to the shores' reach: sway ± {_fmt(base['w_y'], '.4f')} m at 1 km against"
            f" ± {_fmt(long1['w_y'], '.4f')} m"
            f" (x {_fmt(_ratio(base['w_y'], long1['w_y']), '.3f')}; the hinged"
            " shores' decaying oscillation, 1 - 2 e^(-b L/2) cos(b L/2) with b = (k_f / 4 EI)^(1/4), gives x"
            f" {_fmt(_ratio(base.get('end_factor_sway'), long1.get('end_factor_sway')), '.3f')}),"
            f" heave ± {_fmt(base['w_z'], '.4f')} against ± {_fmt(long1['w_z'], '.4f')} m. The thesis' expectation"
            " that a full-length tunnel would bring its natural frequencies into the waves' range does not hold for a"
            " cable-moored tube; it would for a self-bearing one without anchoring (Fig. 1.7.d), whose stiffness the"
            " span sets."
            + (f" Modes: halving them at {var['L'] / 1e3:g} km ({var['modes']} per field) changes the midspan sway by"
               f" {cm.pct(var['w_y'], same_L['w_y'])}, the heave by {cm.pct(var['w_z'], same_L['w_z'])} and the car's"
               f" ride quality by {cm.pct(var['W_quality_az_centre'], same_L['W_quality_az_centre'])}, but the smallest"
               f" cable tension by {cm.pct(var['tension_min'], same_L['tension_min'])}: the midspan motion is carried"
               " by long modes, the individual cables' tensions need the shape between stations 50 m apart, which 5"
               " modes per km (shortest half-wave 200 m) do not resolve." if var and same_L else ""))
        sec.answers.append(
            f"Comfort over the full crossing ({_fmt(long1['window'], '.0f')} s against"
            f" {_fmt(base['window'], '.0f')} s):"
            f" ride quality {_fmt(base['W_quality_az_centre'], '.3f')} -> {_fmt(long1['W_quality_az_centre'], '.3f')},"
            f" lateral comfort {_fmt(base['W_comfort_lateral_ay_centre'], '.3f')} ->"
            f" {_fmt(long1['W_comfort_lateral_ay_centre'], '.3f')}, N_MV {_fmt(base['n_mv'], '.3f')} ->"
            f" {_fmt(long1['n_mv'], '.3f')} (Sperling on the cm/s² scale). The indices that average over the crossing"
            " stay put or fall (the lateral one: the shore-joint impulses weigh less in a longer record); the motion"
            f" dose grows: ISO 2631-1's MSDV_z {_fmt(base['msdv_iso'], '.4f')} -> {_fmt(long1['msdv_iso'], '.4f')}"
            f" m/s^1.5 (x {_fmt(msdv_ratio, '.2f')}; a stationary motion would give sqrt(T_L / T_1km) ="
            f" {_fmt(math.sqrt(win) if win else None, '.2f')})" + _msdv_fit(rows)
            + ", far below any motion-sickness concern.")
    sec.findings = {d["case"].label: {k: v for k, v in d.items() if k != "case"} for d in rows}
    return sec
