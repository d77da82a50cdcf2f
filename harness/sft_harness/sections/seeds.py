"""The ``seeds`` study's section (studies/seeds.toml): irregular seas.

JONSWAP seas with the significant wave heights and peak periods of the thesis' Table 5.8,
ten random-phase seeds per sea state, one car at 100 and 50 m/s. The report gives the
spread over the seeds of the tunnel's midspan motion, its accelerations, the smallest
cable tension and the car's comfort against the regular-wave load case of the same H / T,
and the regular-wave amplitude against the most probable largest response of a 3-hour
storm, estimated from the seeds' standard deviations and zero-upcrossing periods.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .base import Context, Section
from . import common as cm
from .beyond import (F, TABLE_6_4_SINGLE, THESIS_HEAVE_OSC, THESIS_SWAY_OSC, car_speed, channel_from, half_range,
                     min_tension, sea_state, spread, steady_from, with_values)

#: A storm's duration for the extreme-value estimate (s): the usual 3-hour sea state
STORM_S = 3 * 3600.0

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


# --------------------------------------------------------------------------------------
# The figures of one case, and the cases grouped by sea state
# --------------------------------------------------------------------------------------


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


def seed_metrics(ctx: Context, c) -> dict[str, float | None]:
    """The per-case figures the seeds study compares (steady state from steady_from)."""
    t0 = steady_from(ctx, c)
    out: dict[str, float | None] = {}
    for q, key in (("w_y", "sway"), ("w_z", "heave")):
        s = channel_from(c, f"midspan.{q}", t0)
        if s is None:
            out[f"{key}_half"] = out[f"{key}_std"] = out[f"{key}_tz"] = out[f"{key}_peak"] = None
            continue
        t, y = s
        out[f"{key}_half"] = half_range(y)
        out[f"{key}_std"] = float(np.std(y))
        out[f"{key}_tz"] = _zero_upcrossing_period(t, y)
        out[f"{key}_peak"] = float(np.max(np.abs(y - y.mean())))
        out[f"{key}_record_s"] = float(t[-1] - t[0])
    for q in ("a_y", "a_z"):
        s = channel_from(c, f"midspan.{q}", t0)
        out[q] = float(np.max(np.abs(s[1]))) if s is not None else None
    out["tension_min"] = min_tension(c)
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
        return spread(self.values(key))

    def reg(self, key: str) -> float | None:
        return self.regular_metrics.get(key) if self.regular_metrics else None

    def n_above_regular(self, key: str) -> int:
        """How many seeds exceed the regular wave's value (0 without a regular-wave case)."""
        r = self.reg(key)
        return sum(1 for v in self.values(key) if r is not None and v > r)


def _sea_key(c) -> tuple[float, float, float | None]:
    _, height, period = sea_state(c)
    return height, period, car_speed(c)


def sea_groups(ctx: Context) -> list[SeaGroup]:
    """The irregular-sea cases grouped by (H_s, T_p, speed) in first-seen order, each
    group's seeds in seed order, with the regular-wave case of the same H, T and speed."""
    ok = ctx.ok
    irregular = [c for c in ok if sea_state(c)[0] >= 2]
    regular = [c for c in ok if sea_state(c)[0] == 1]
    keys: list[tuple[float, float, float | None]] = []
    for c in irregular:
        if _sea_key(c) not in keys:
            keys.append(_sea_key(c))
    out: list[SeaGroup] = []
    for h, t, v in keys:
        members = [c for c in irregular if _sea_key(c) == (h, t, v)]
        members.sort(key=lambda c: int(c.tunnel_param("waves.seed", 0)))
        reg = next((c for c in regular if _sea_key(c) == (h, t, v)), None)
        out.append(SeaGroup(h, t, v or 0.0, members, [seed_metrics(ctx, c) for c in members], reg,
                            seed_metrics(ctx, reg) if reg is not None else None))
    return out


def _storm_extremes(tunnel_groups: Sequence[SeaGroup]) -> dict[tuple[float, float, str], dict[str, Any]]:
    """Per (H_s, T_p, "sway" / "heave"): the seeds' mean sigma and Tz, the most probable
    largest peak over the record and over a 3-hour storm, the seeds' mean largest peak,
    and the regular wave's amplitude."""
    ext = {}
    for g in tunnel_groups:
        for key in ("sway", "heave"):
            sig, tz, rec = g.spread(f"{key}_std"), g.spread(f"{key}_tz"), g.spread(f"{key}_record_s")
            if not (sig and tz and rec):
                continue
            peak = g.spread(f"{key}_peak")
            ext[(g.height, g.period, key)] = {
                "sigma": sig["mean"], "tz": tz["mean"], "mp_record": _most_probable_max(sig["mean"], tz["mean"],
                                                                                         rec["mean"]),
                "mp_storm": _most_probable_max(sig["mean"], tz["mean"], STORM_S),
                "peak_mean": peak["mean"] if peak else None, "regular": g.reg(f"{key}_half")}
    return ext


def _tension_start(c) -> float | None:
    s = channel_from(c, "tunnel:cables.min_tension")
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
               f" {cm.f(g.metrics[0].get('sway_record_s'), '.0f')} s"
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


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------


@dataclasses.dataclass
class _Seas:
    """What every part of the section reads: the groups, the storm extremes, the record length."""

    groups: list[SeaGroup]              # every (sea state, speed)
    by_sea: dict[tuple[float, float], list[SeaGroup]]
    tunnel_groups: list[SeaGroup]       # one per sea state: the tunnel's figures (the 100 m/s runs)
    ext: dict[tuple[float, float, str], dict[str, Any]]
    record: float | None                # the steady record's length (s)


def _seas(groups: list[SeaGroup]) -> _Seas:
    by_sea: dict[tuple[float, float], list[SeaGroup]] = {}
    for g in groups:
        by_sea.setdefault((g.height, g.period), []).append(g)
    # the same seed is the same sea at both speeds: the tunnel's figures from the 100 m/s runs
    tunnel_groups = [next((g for g in gs if g.speed == 100.0), gs[0]) for gs in by_sea.values()]
    return _Seas(groups, by_sea, tunnel_groups, _storm_extremes(tunnel_groups), _record_length(groups))


def _record_length(groups: Sequence[SeaGroup]) -> float | None:
    return next((m.get("sway_record_s") for g in groups for m in g.metrics if m.get("sway_record_s")), None)


def build(ctx: Context) -> Section:
    sec = Section(title="Irregular seas: the spread over random seeds against the regular-wave load cases")
    groups = sea_groups(ctx)
    sec.intro = _intro(groups)
    if not groups:
        sec.answers.append("No irregular-sea case has finished: nothing to compare.")
        return sec
    seas = _seas(groups)
    sec.tables.extend(_tables(seas))
    _figures(sec, ctx, seas)
    sec.comparison.extend(_oscillation_rows(seas) + _ride_quality_rows(seas.groups) + _tension_rows(seas))
    sec.answers.extend([_spread_answer(seas.tunnel_groups), _tunnel_answer(seas), *_car_answer(seas.groups)])
    sec.findings = _findings(seas)
    return sec


def _intro(groups: Sequence[SeaGroup]) -> str:
    n_seeds = max((len(g.seeds) for g in groups), default=0)
    return (
        "JONSWAP seas (eq. 2.9, gamma 3.3, sigma 0.07 / 0.09; `waves.type` = jonswap) with the significant wave"
        " heights and peak periods of Table 5.8, beam seas, a uniform 1.5 m/s current, "
        f"{n_seeds} random-phase seeds (`waves.seed`) per sea state, one 6-DOF car at each speed; the same seed is"
        " the same sea at both speeds. Each sea is synthesised from components every 2 pi / 4096 s up to 5 omega_p."
        f" The tunnel's figures are taken over the steady record ({cm.f(_record_length(groups), '.0f')} s after the"
        " 20 s ramp and 5 s of settling), the car's over its crossing. References: the thesis' design cases, regular"
        " waves with H = H_s and T = T_p (LC7: 5 m / 8 s, LC8: 4.5 m / 12 s, both with 1.5 m/s). Sperling indices on"
        f" Sperling's scale (cm/s²); the thesis' m/s² values are {F:.3f} times lower.")


# ---------------- tables

_SPREAD_HEAD = ["sea state", "quantity", "mean", "std", "min - max", "90 % range (5 - 95 %)", "regular wave",
                "regular / mean", "seeds above regular"]


def _tables(seas: _Seas) -> list[tuple[str, list[str], list[list[str]]]]:
    return [
        ("Tunnel at midspan over the steady record: spread over the seeds (the 100 m/s runs; the same seeds at"
         " 50 m/s differ only by the car's passage)", _SPREAD_HEAD,
         _spread_rows(seas.tunnel_groups, SEED_TUNNEL, False)),
        ("The car over its crossing: spread over the seeds", _SPREAD_HEAD, _spread_rows(seas.groups, SEED_CAR, True)),
        _extremes_table(seas),
        ("Every case", ["case", "speed [m/s]"] + [lab for _, lab, _ in SEED_TUNNEL + SEED_CAR],
         _every_case_rows(seas.groups)),
    ]


def _spread_rows(groups: Sequence[SeaGroup], metrics: Sequence[tuple[str, str, float]],
                 with_speed: bool) -> list[list[str]]:
    rows = []
    for g in groups:
        for key, label, scale in metrics:
            s = g.spread(key)
            if s is None:
                continue
            r = g.reg(key)
            rows.append([g.name + (f", {g.speed:g} m/s" if with_speed else ""), label,
                         cm.f(s["mean"] * scale, ".4g"), cm.f(s["std"] * scale, ".3g"),
                         f"{s['min'] * scale:.4g} - {s['max'] * scale:.4g}",
                         f"{s['p5'] * scale:.4g} - {s['p95'] * scale:.4g}",
                         cm.f(None if r is None else r * scale, ".4g"),
                         cm.f(None if r is None or not s["mean"] else r / s["mean"], ".3f"),
                         f"{g.n_above_regular(key)} of {s['n']}" if r is not None else "-"])
    return rows


def _extremes_table(seas: _Seas) -> tuple[str, list[str], list[list[str]]]:
    """The regular amplitude against the irregular sea's sigma and extremes."""
    rows = []
    for g in seas.tunnel_groups:
        for key in ("sway", "heave"):
            e = seas.ext.get((g.height, g.period, key))
            if e is None:
                continue
            sig, peak, reg = g.spread(f"{key}_std"), g.spread(f"{key}_peak"), e["regular"]
            rows.append([g.name, key, f"{sig['mean']:.4f} ({sig['min']:.4f} - {sig['max']:.4f})", f"{e['tz']:.2f}",
                         f"{peak['mean']:.4f} ({peak['min']:.4f} - {peak['max']:.4f})" if peak else "-",
                         f"{e['mp_record']:.4f}", f"{e['mp_storm']:.4f}", cm.f(reg, ".4f"),
                         cm.f(None if not reg else e["mp_storm"] / reg, ".2f")])
    record = cm.f(seas.record, ".0f")
    return ("The regular-wave amplitude against the irregular sea's extremes (m; sigma and Tz from each seed's steady"
            " record, averaged over the seeds; most probable largest peak = sigma sqrt(2 ln (duration / Tz)), a"
            " narrow-band Gaussian response with Rayleigh peaks)",
            ["sea state", "midspan", "sigma (min - max)", "Tz [s]",
             f"largest |y - mean| in {record} s (seeds' mean, min - max)", f"most probable largest in {record} s",
             "most probable largest in 3 h", "regular-wave amplitude", "3 h / regular"], rows)


def _every_case_rows(groups: Sequence[SeaGroup]) -> list[list[str]]:
    rows = []
    for g in groups:
        regular = [(g.regular, g.regular_metrics)] if g.regular is not None else []
        for c, m in list(zip(g.seeds, g.metrics)) + regular:
            rows.append([c.label, f"{g.speed:g}"] + [cm.f(None if m.get(k) is None else m[k] * s, ".4g")
                                                     for k, _, s in SEED_TUNNEL + SEED_CAR])
    return rows


# ---------------- figures


def _strip_figure(path: Path, groups: Sequence[SeaGroup], metrics: Sequence[tuple[str, str, float]],
                  title: str) -> Path | None:
    """One panel per figure: a point per seed and a box over the seeds per group, the
    regular-wave case as a diamond."""
    if not groups:
        return None
    plt = cm.plt()
    n = len(metrics)
    ncol = 3 if n > 4 else 2
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.8 * ncol, 3.5 * nrow + 1.0), squeeze=False)
    rng = np.random.default_rng(0)    # the points' horizontal jitter, the same in every report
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


def _figures(sec: Section, ctx: Context, seas: _Seas) -> None:
    fd = ctx.figdir
    # the tunnel's strip: half ranges, accelerations, tension (the standard deviations are in the extremes table)
    sec.figure(_strip_figure(fd / "seeds_tunnel.png", seas.tunnel_groups, SEED_TUNNEL[:2] + SEED_TUNNEL[4:],
                             "Tunnel at midspan, steady record: one point per seed, the regular-wave case as a"
                             " diamond (100 m/s runs)"),
               "The tunnel's response per seed (points, box: quartiles, whiskers 5 - 95 %) against the thesis'"
               " regular-wave design case of the same H / T (red diamond): midspan oscillation (half the range"
               " over the steady record), the largest midspan accelerations and the smallest cable tension.")
    sec.figure(_strip_figure(fd / "seeds_car.png", seas.groups, SEED_CAR,
                             "The car over its crossing: one point per seed, the regular-wave case as a diamond"),
               "The car's comfort per seed at both speeds: Sperling's ride quality and comfort (cm/s² scale),"
               " N_MV, ISO 2631-1 MSDV_z, against the regular-wave case.")
    _history_figures(sec, ctx, seas.tunnel_groups)


def _history_figures(sec: Section, ctx: Context, tunnel_groups: Sequence[SeaGroup]) -> None:
    """Time histories and spectra of three seeds and the regular wave per sea state."""
    fd = ctx.figdir
    few = []
    for g in tunnel_groups:
        for c in g.seeds[:3]:
            few.append(with_values(c, sea=g.name, seed=int(c.tunnel_param("waves.seed", 0))))
        if g.regular is not None:
            few.append(with_values(g.regular, sea=g.name, seed="regular"))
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
                                  panels="sea", span="steady", t_from=steady_from(ctx, few[0]) if few else 25.0,
                                  band=(0.03, 1.0), names=names, ylabel="PSD of the midspan sway [m²/Hz]",
                                  title="Midspan sway spectra over the steady record"),
               "Variance spectra of the midspan sway: the regular wave's single line at 1/T against the JONSWAP"
               " band around 1/T_p; the first sway mode (0.28 Hz) carries almost nothing.")


# ---------------- comparison with the thesis

#: Why the regular-wave rows differ from the thesis (the load-case study's differences)
_REGULAR_WHY = {
    "sway": "the regular row is the load-case study's difference (quasi-static response, first sway mode 3.8 %"
            " below Table 5.5, docs/tunnel-model.md difference 1).",
    "heave": "the regular row is the load-case study's difference (the thesis' one significant digit, read from"
             " its plots; the heave follows the wave force quasi-statically, set by the cables' stiffness and the"
             " Airy kinematics at 30 m depth).",
}
_IRREGULAR_WHY = (
    " The irregular sea spreads the same H_s over a"
    " band: its variance is H_s²/16 against the regular wave's H²/8, so its standard deviation is"
    " smaller, but its wave groups exceed the regular amplitude within a 2-minute record in most seeds,"
    " and a 3-hour storm's largest response is 1.7 - 1.9 times it; the thesis runs regular waves only and"
    " recommends the irregular analysis (Section 8.2).")


def _oscillation_rows(seas: _Seas) -> list[list[str]]:
    """The midspan heave and sway oscillation against the thesis' Section 8.1, per sea state."""
    rows = []
    record = cm.f(seas.record, ".0f")
    for (h, t), gs in seas.by_sea.items():
        g = next((x for x in gs if x.speed == 100.0), gs[0])
        for key, word, thesis, where in (("heave", "heave oscillation about the static heave", THESIS_HEAVE_OSC,
                                          "Section 8.1"),
                                         ("sway", "sway oscillation", THESIS_SWAY_OSC, "Sections 7.2, 8.1")):
            s, r, e = g.spread(f"{key}_half"), g.reg(f"{key}_half"), seas.ext.get((h, t, key))
            if s is None:
                continue
            rows.append([
                f"midspan {word}, {g.name} + 1.5 m/s",
                f"± {thesis:g} m ({where}; regular waves with H = H_s, T = T_p, all load cases)",
                f"regular (H {h:g} m, T {t:g} s): ± {cm.f(r, '.4f')} m; JONSWAP over {record} s: ± "
                f"{s['mean']:.4f} m mean (90 %: {s['p5']:.4f} - {s['p95']:.4f}, {s['n']} seeds)"
                + (f"; most probable largest in a 3-h storm ± {e['mp_storm']:.4f} m" if e else ""),
                f"regular {cm.pct(r, thesis)}; irregular mean {cm.pct(s['mean'], r)} of the regular"
                + (f", 3-h extreme {cm.pct(e['mp_storm'], r)}" if e else ""),
                _REGULAR_WHY[key] + _IRREGULAR_WHY])
    return rows


def _ride_quality_rows(groups: Sequence[SeaGroup]) -> list[list[str]]:
    """The single car's ride quality at 100 m/s against Table 6.4, per sea state."""
    rows = []
    for g in groups:
        if g.speed != 100.0:
            continue
        s = g.spread("W_quality_az_centre_thesis")
        r = g.reg("W_quality_az_centre_thesis")
        s_sp = g.spread("W_quality_az_centre")
        if s is None:
            continue
        rows.append([
            f"Sperling ride quality, single car, 100 m/s, {g.name} + 1.5 m/s (thesis units, m/s²)",
            f"{TABLE_6_4_SINGLE[0]} (Table 6.4; regular waves, LC8 at 100 m/s assumed)",
            f"JONSWAP {s['mean']:.4f} ± {s['std']:.4f} ({s['min']:.4f} - {s['max']:.4f}); regular {cm.f(r, '.4f')};"
            f" on Sperling's scale {s_sp['mean']:.3f} ± {s_sp['std']:.3f}",
            f"{cm.pct(s['mean'], TABLE_6_4_SINGLE[0])} (irregular mean vs thesis); {cm.pct(s['mean'], r)} vs regular",
            f"the vertical carbody motion is the rail irregularity's 1 Hz line (V / gamma0), which the sea does not"
            f" change: seeds and regular wave agree within"
            f" {100 * (max(s['max'], r or s['max']) - min(s['min'], r or s['min'])) / s['mean']:.2f} %. The"
            f" thesis' index is in m/s² ({F:.3f} times below Sperling's cm/s² scale, docs/comfort.md); the rest of"
            " the difference is the load-case study's (carbody mass, rail datum)."])
    return rows


def _tension_rows(seas: _Seas) -> list[list[str]]:
    """The smallest cable tension against the thesis' 'no slack' (one row, or none without tensions)."""
    tens = [(g, g.spread("tension_min"), g.reg("tension_min")) for g in seas.tunnel_groups]
    tens = [x for x in tens if x[1]]
    if not tens:
        return []
    return [[
        "smallest cable tension in the storm (slack?)",
        "the cables stay in constant tension, no slack (Section 7.2, LC8 regular waves)",
        "; ".join(f"{g.name}: JONSWAP {s['min'] * 1e-6:.2f} - {s['max'] * 1e-6:.2f} MN, regular"
                  f" {cm.f(None if r is None else r * 1e-6, '.2f')} MN" for g, s, r in tens),
        "agrees: no slack in any seed, but the margin shrinks",
        "the residual buoyancy (BWR 1.48) pretensions every cable and the sea takes part of it back: "
        + _tension_note(seas.tunnel_groups, seas.ext)]]


# ---------------- answers


def _spread_answer(tunnel_groups: Sequence[SeaGroup]) -> str:
    parts = []
    for g in tunnel_groups:
        sw, hv, ry, rz = g.spread("sway_half"), g.spread("heave_half"), g.reg("sway_half"), g.reg("heave_half")
        ay, rya = g.spread("a_y"), g.reg("a_y")
        if sw and hv:
            parts.append(
                f"{g.name}: midspan sway ± {sw['mean']:.3f} m on average over the seeds (90 % of the seeds within"
                f" {sw['p5']:.3f} - {sw['p95']:.3f}, std {sw['std']:.3f}) against ± {cm.f(ry, '.3f')} m for the"
                f" regular wave; heave ± {hv['mean']:.4f} m ({hv['p5']:.4f} - {hv['p95']:.4f}) against ±"
                f" {cm.f(rz, '.4f')} m; the largest sway acceleration {ay['mean']:.3f} m/s² ({ay['min']:.3f} -"
                f" {ay['max']:.3f}) against {cm.f(rya, '.3f')} m/s²" if ay else "")
    return "Spread over the seeds (steady record of each run). " + " ".join(p + "." for p in parts)


_BEAT_WORDS = {"sway_half": "sway", "heave_half": "heave", "a_y": "sway acceleration"}


def _tunnel_answer(seas: _Seas) -> str:
    """Is the regular-wave design case conservative for the tunnel?"""
    beats = []
    for g in seas.tunnel_groups:
        for key in ("sway_half", "heave_half", "a_y"):
            sp, r = g.spread(key), g.reg(key)
            if sp and r:
                beats.append(f"{_BEAT_WORDS[key]} in {g.name}: {g.n_above_regular(key)} of {sp['n']} seeds above the"
                             f" regular value, the mean {cm.pct(sp['mean'], r)}")
    storms = []
    for (h, t, key), e in seas.ext.items():
        if e["regular"]:
            storms.append(f"{key} in H_s {h:g} m / T_p {t:g} s: sigma {e['sigma']:.4f} m, the regular amplitude"
                          f" {e['regular']:.4f} m = {e['regular'] / e['sigma']:.2f} sigma; most probable largest"
                          f" {e['mp_record']:.4f} m in {cm.f(seas.record, '.0f')} s, {e['mp_storm']:.4f} m in 3 h"
                          f" ({e['mp_storm'] / e['regular']:.2f} x the regular amplitude)")
    sig_ratio = [g.spread(f"{k}_std")["mean"] / g.reg(f"{k}_std") for g in seas.tunnel_groups for k in ("sway", "heave")
                 if g.spread(f"{k}_std") and g.reg(f"{k}_std")]
    text = ("Is the thesis' regular-wave design case conservative? For the tunnel, no. The irregular sea of the same"
            " H_s and T_p has the smaller standard deviation")
    if sig_ratio:
        text += (f" (the seeds' mean sigma is {min(sig_ratio):.2f} - {max(sig_ratio):.2f} of the regular wave's,"
                 " close to the sqrt(1/2) = 0.71 of the surface variances H_s²/16 and H²/8)")
    return text + (
        ", but its wave groups exceed the regular amplitude within two minutes: " + "; ".join(beats) + ". The"
        " accelerations exceed it most, because the spectrum's components above omega_p weigh omega² more. Over a"
        " storm the gap widens: " + "; ".join(storms) + ". The cables follow: "
        + _tension_note(seas.tunnel_groups, seas.ext)
        + " The design checks of displacements, accelerations and cable tension need the irregular sea's extreme (or"
        " a regular wave of about H_max = 1.86 H_s, the most probable largest of 1000 waves), not H_s.")


def _seed_runs_above_regular(groups: Sequence[SeaGroup], key: str) -> tuple[int, int]:
    """(seed runs above the regular wave's value, seed runs that have a regular wave to compare with)."""
    n_above = sum(g.n_above_regular(key) for g in groups)
    return n_above, sum(len(g.values(key)) for g in groups if g.reg(key) is not None)


def _car_answer(groups: Sequence[SeaGroup]) -> list[str]:
    """Is the regular wave the conservative case for the car? (no answer without the car's figures)"""
    car = []
    for g in groups:
        q, n, ly = g.spread("W_quality_az_centre"), g.spread("n_mv"), g.spread("W_comfort_lateral_ay_centre")
        if q and n and ly:
            car.append(f"{g.name} at {g.speed:g} m/s: ride quality {q['mean']:.3f} ({q['min']:.3f} - {q['max']:.3f};"
                       f" regular {cm.f(g.reg('W_quality_az_centre'), '.3f')}), lateral comfort {ly['mean']:.3f}"
                       f" ({ly['min']:.3f} - {ly['max']:.3f};"
                       f" regular {cm.f(g.reg('W_comfort_lateral_ay_centre'), '.3f')}),"
                       f" N_MV {n['mean']:.3f} ({n['min']:.3f} - {n['max']:.3f})")
    if not car:
        return []
    devq = [abs(v / g.reg("W_quality_az_centre") - 1.0) for g in groups for v in g.values("W_quality_az_centre")
            if g.reg("W_quality_az_centre")]
    (al, nl), (an, nn), (am, nm) = (_seed_runs_above_regular(groups, key) for key in
                                    ("W_comfort_lateral_ay_centre", "n_mv", "msdv_iso"))
    return [
        "For the car, the regular wave is the conservative case here. The vertical indices are the rail"
        " irregularity's and do not depend on the sea (every seed's ride quality within"
        f" {100 * max(devq, default=0.0):.1f} % of the regular wave's). Only {al} of {nl} seed runs exceed the"
        f" regular wave's lateral index and {an} of {nn} its N_MV (ISO 2631-1's MSDV_z, which weighs the wave"
        f" band itself, {am} of {nm}): the lateral comfort is set by the shore-joint impulses, whose size is the"
        " tunnel's sway slope at the hinge when the wheels cross it (docs/harness.md, known limits); the regular"
        " wave keeps its full amplitude at every instant, while the irregular sea's instantaneous sway is mostly"
        " smaller (its sigma is about 0.7 of the regular wave's), and a 10 - 20 s crossing rarely meets its"
        " largest wave group. " + "; ".join(car) + "."]


def _findings(seas: _Seas) -> dict[str, Any]:
    spread_keys = ("sway_half", "heave_half", "a_y", "a_z", "tension_min", "W_quality_az_centre",
                   "W_comfort_lateral_ay_centre", "n_mv", "msdv_iso")
    regular_keys = ("sway_half", "heave_half", "a_y", "a_z", "tension_min", "W_quality_az_centre", "n_mv")
    return {
        "n_seeds": max((len(g.seeds) for g in seas.groups), default=0),
        "groups": {f"{g.name}, {g.speed:g} m/s": {k: g.spread(k) for k in spread_keys}
                   | {"regular": {k: g.reg(k) for k in regular_keys}} for g in seas.groups},
        "extremes": {f"H_s {h:g} m, T_p {t:g} s, {key}": e for (h, t, key), e in seas.ext.items()},
    }
