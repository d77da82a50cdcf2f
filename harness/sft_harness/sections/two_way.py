"""The ``two_way`` study's section (studies/two_way.toml): trains both ways.

An eastbound and a westbound train on the two eccentric tracks (+-4 m) meet at midspan,
at 3L/4 or not at all, against one train alone. In LC8 the tunnel's response without any
train (case ``lc8-notrain``) is subtracted to isolate what the trains do; in still water
the meeting is checked against the superposition of the lone train's run with its mirror
image.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from .base import Context, Section
from . import common as cm
from .beyond import F, calc, car_labels, car_value, channel_from, min_tension, worst_car
from ..thesis_claims import CLAIMS

#: Table 6.4, first and last car of the 8-car train (thesis units, m/s^2): ride quality, ride comfort
TABLE_6_4_TRAIN = {role: tuple(CLAIMS.value("train.table_6_4")[f"{role} train car"]) for role in ("first", "last")}

#: A case label: sea, cars per train, speed, timing ("still-c1-v100-meet-mid")
_TW = re.compile(r"^(?P<env>[a-z0-9]+)-c(?P<cars>\d+)-v(?P<speed>[\d.]+)-(?P<timing>meet-mid|meet-3q|apart|alone)$")
TIMINGS = {"meet-mid": "meeting at midspan", "meet-3q": "meeting at 3L/4", "apart": "one after the other",
           "alone": "one train alone"}
_TIMING_ORDER = ["alone", "meet-mid", "meet-3q", "apart"]
COMFORT_KEYS = ("W_quality_az_centre", "W_comfort_lateral_ay_centre", "n_mv")


@dataclasses.dataclass
class TwoWayCase:
    case: Any
    env: str
    cars: int
    speed: float
    timing: str
    delta: float = 0.0          # westbound entry - eastbound entry [s]
    metrics: dict[str, Any] = dataclasses.field(default_factory=dict)


# --------------------------------------------------------------------------------------
# The figures of every case
# --------------------------------------------------------------------------------------


def _notrain(ctx: Context):
    return next((c for c in ctx.ok if c.label.endswith("notrain")), None)


def _train_part(c, name: str, ref) -> tuple[np.ndarray, np.ndarray] | None:
    """The midspan channel from the start (still water) or less the no-train run (LC8)."""
    s = channel_from(c, name)
    if s is None:
        return None
    t, y = s
    if ref is not None:
        r = channel_from(ref, name)
        if r is not None and r[0][-1] >= t[-1] - 1e-9:
            return t, y - np.interp(t, r[0], r[1])
    return t, y - y[0]


def _measure(tw: TwoWayCase, ref) -> None:
    """The midspan motion due to the trains, and each train's worst car's comfort, into tw.metrics."""
    c = tw.case
    env_ref = ref if tw.env != "still" else None
    hv = _train_part(c, "midspan.w_z", env_ref)
    ph = _train_part(c, "midspan.phi", env_ref)
    sw = _train_part(c, "midspan.w_y", env_ref)
    tw.metrics["heave_down"] = float(-np.min(hv[1])) if hv is not None else None
    tw.metrics["twist"] = float(np.max(np.abs(ph[1]))) if ph is not None else None
    tw.metrics["sway"] = float(np.max(np.abs(sw[1]))) if sw is not None else None
    tw.metrics["subtracted"] = env_ref is not None and ref is not None
    names = sorted({lab.split(".")[0] for lab in car_labels(c)})
    for tr in names:
        for key in ("W_quality_az_centre", "W_comfort_vertical_az_centre", "W_comfort_lateral_ay_centre", "n_mv",
                    "msdv_iso", "body_az_max_abs_m_s2"):
            tw.metrics[f"{tr}:{key}"] = worst_car(c, key, tr)
    tw.metrics["trains"] = names
    tw.metrics["tension_min"] = min_tension(c)


def two_way_cases(ctx: Context) -> list[TwoWayCase]:
    """Every finished case whose label names a timing, with its figures (the no-train run
    is only the reference)."""
    ref = _notrain(ctx)
    out = []
    for c in ctx.ok:
        m = _TW.match(c.label)
        if not m:
            continue
        tw = TwoWayCase(c, m["env"], int(m["cars"]), float(m["speed"]), m["timing"])
        trs = c.config.trains
        if len(trs) > 1:
            tw.delta = float(trs[1].entry_time) - float(trs[0].entry_time)
        _measure(tw, ref)
        out.append(tw)
    return out


def _alone_of(cases: Sequence[TwoWayCase], tw: TwoWayCase) -> TwoWayCase | None:
    """The lone train of the same sea, train size and speed."""
    return next((x for x in cases if (x.env, x.cars, x.speed, x.timing) == (tw.env, tw.cars, tw.speed, "alone")),
                None)


def superposition(two: TwoWayCase, alone: TwoWayCase) -> dict[str, float] | None:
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


def comfort_changes(cases: list[TwoWayCase]) -> list[tuple[str, TwoWayCase, str, float, float]]:
    """(key, case, which train, absolute change, relative change) of the worst car's comfort
    figure against the same train alone: the eastbound train in every timing (it enters at
    the lone train's time), the westbound one where it enters at the same time (meet-mid:
    the same wave phase in LC8; otherwise the sea, not the other train, would differ)."""
    out = []
    for x in cases:
        if x.timing == "alone":
            continue
        a = _alone_of(cases, x)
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


def _largest_change(changes: list[tuple[str, TwoWayCase, str, float, float]], key: str, i: int):
    """The comfort change of `key` largest in absolute (i = 3) or relative (i = 4) terms, or None."""
    return max((x for x in changes if x[0] == key), key=lambda x: abs(x[i]), default=None)


def _meeting_ratios(cases: Sequence[TwoWayCase], key: str) -> list[tuple[TwoWayCase, float]]:
    """Meeting at midspan: (case, its figure / the lone train's) wherever the lone train has one."""
    out = []
    for x in cases:
        if x.timing != "meet-mid":
            continue
        a = _alone_of(cases, x)
        if a and a.metrics[key]:
            out.append((x, x.metrics[key] / a.metrics[key]))
    return out


def _torsion_note(cases: list[TwoWayCase], sups: dict[str, dict[str, float]]) -> str:
    """Where the superposition's twist residual is largest, and the first torsion frequency."""
    if not sups:
        return ""
    lab, s = max(sups.items(), key=lambda kv: kv[1]["twist_err_of_alone"])
    tw = next((x for x in cases if x.case.label == lab), None)
    f_t = calc(tw.case, "torsion.frequency[1]") if tw else None
    gamma = float(tw.case.config.track.wavelength or 100.0) if tw else 100.0
    if tw is None or f_t is None:
        return ""
    return (f" The largest residual ({100 * s['twist_err_of_alone']:.1f} % of the lone twist, {lab}) is where the"
            f" irregularity's wheel-force line V / gamma0 = {tw.speed / gamma:g} Hz lies near the first torsion mode"
            f" ({f_t:.3f} Hz): the two cars' unmirrored fluctuations excite it together.")


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------


def build(ctx: Context) -> Section:
    sec = Section(title="Trains both ways: meeting on the tunnel against one train alone")
    cases = two_way_cases(ctx)
    ref = _notrain(ctx)
    sec.intro = _intro(ref)
    if not cases:
        sec.answers.append("No two-way case has finished.")
        return sec
    ordered = sorted(cases, key=lambda x: (x.env != "still", x.cars, -x.speed, _TIMING_ORDER.index(x.timing)))
    sec.tables.append(_cases_table(ordered, cases))
    checked = _superpositions(ordered, cases)
    sups = {label: s for label, _, s in checked}
    if checked:
        sec.tables.append(_superposition_table(checked))
    _figures(sec, ctx.figdir, cases, ref)

    ratios_h, ratios_t = _meeting_ratios(cases, "heave_down"), _meeting_ratios(cases, "twist")
    changes = comfort_changes(cases)
    if ratios_h:
        sec.comparison.append(_deflection_row(ratios_h, ratios_t))
    if changes:
        sec.comparison.append(_comfort_row(changes))
    sec.comparison.extend(_lone_twist_rows(cases) + _eight_car_rows(cases))

    if ratios_h:
        sec.answers.append(_meeting_answer(ratios_h, ratios_t))
    if sups:
        sec.answers.append(_superposition_answer(cases, sups))
    if changes:
        sec.answers.append(_comfort_answer(changes))
    sec.findings = {x.case.label: {k: v for k, v in x.metrics.items() if not isinstance(v, list)} for x in cases}
    sec.findings["superposition"] = sups
    return sec


def _intro(ref) -> str:
    return (
        "Preset two-way: an eastbound train on track 1 (e = +4 m, from x = 0) and a westbound one on track 2"
        " (e = -4 m, from x = L) with one, four or eight cars each (8 + 8: two full trains, 64 of the tunnel's 128"
        " wheel contacts), in still water and in LC8 (H 4.5 m, T 12 s beam sea + 1.5 m/s), at 50 and 100"
        " m/s; the leading wheels meet at midspan (both enter at 25 s), at 3L/4 (the westbound train L/(2V) later),"
        " or the westbound train enters after the eastbound one has left. References: the eastbound train alone,"
        " the 8-car train alone (the same 32 wheels as 4 + 4, and each train of 8 + 8) and, for LC8, the tunnel without trains"
        + (" (`lc8-notrain`), whose midspan history is subtracted: the figures below are what the trains add."
           if ref is not None else " (not in this run: the LC8 figures are from the start, waves included).")
        + " Twist is + when the +y side (track 1) rises.")


def _sea_name(env: str) -> str:
    return "still water" if env == "still" else env.upper()


# ---------------- tables


def _ratio_to_alone(tw: TwoWayCase, a: TwoWayCase | None, key: str) -> float | None:
    if a is None or not a.metrics[key] or tw.metrics[key] is None:
        return None
    return tw.metrics[key] / a.metrics[key]


def _cases_table(ordered: Sequence[TwoWayCase], cases: Sequence[TwoWayCase]):
    rows = []
    for tw in ordered:
        a = _alone_of(cases, tw)
        m = tw.metrics
        e = next((t for t in m["trains"] if t != "west"), None)   # "east", or the lone train's "T1"
        rows.append([tw.case.label, _sea_name(tw.env), str(tw.cars), f"{tw.speed:g}", TIMINGS[tw.timing],
                     f"{tw.delta:g}",
                     cm.f(None if m["heave_down"] is None else m["heave_down"] * 1e3, ".3f"),
                     cm.f(_ratio_to_alone(tw, a, "heave_down"), ".2f"),
                     cm.f(None if m["twist"] is None else m["twist"] * 1e6, ".3f"),
                     cm.f(_ratio_to_alone(tw, a, "twist"), ".2f"),
                     cm.f(m.get(f"{e}:W_quality_az_centre"), ".4f"), cm.f(m.get("west:W_quality_az_centre"), ".4f"),
                     cm.f(m.get(f"{e}:W_comfort_lateral_ay_centre"), ".3f"),
                     cm.f(m.get("west:W_comfort_lateral_ay_centre"), ".3f"),
                     cm.f(m.get(f"{e}:n_mv"), ".4f"), cm.f(m.get("west:n_mv"), ".4f"),
                     cm.f(None if m["tension_min"] is None else m["tension_min"] * 1e-6, ".3f")])
    return ("Midspan heave and twist due to the trains, and the cars' comfort (worst car of each train)",
            ["case", "sea", "cars per train", "speed [m/s]", "timing", "westbound entry - eastbound [s]",
             "largest downward heave [mm]", "/ alone", "largest |twist| [µrad]", "/ alone",
             "W_z quality east (or alone)", "W_z quality west", "W_y comfort east", "W_y comfort west",
             "N_MV east", "N_MV west", "smallest cable tension [MN]"], rows)


def _superpositions(ordered: Sequence[TwoWayCase],
                    cases: Sequence[TwoWayCase]) -> list[tuple[str, TwoWayCase, dict[str, float]]]:
    """(label, case, superposition check) of every still-water run with two trains."""
    out = []
    for tw in ordered:
        if tw.env != "still" or tw.timing == "alone":
            continue
        a = _alone_of(cases, tw)
        s = superposition(tw, a) if a is not None else None
        if s is not None:
            out.append((tw.case.label, tw, s))
    return out


def _superposition_table(sups: list[tuple[str, TwoWayCase, dict[str, float]]]):
    rows = [[label, f"{s['heave_pred_down'] * 1e3:.3f}", cm.f(tw.metrics['heave_down'] * 1e3, '.3f'),
             f"{100 * s['heave_err']:.2f} %", f"{s['twist_pred'] * 1e6:.3f}", cm.f(tw.metrics['twist'] * 1e6, '.3f'),
             f"{100 * s['twist_err_of_alone']:.2f} %"] for label, tw, s in sups]
    return ("Still water: the two trains against the superposition of the lone train's run and its mirror image"
            " (x -> L - x, track 2: the same heave, the opposite twist, delta later)",
            ["case", "superposed heave [mm]", "simulated [mm]", "largest difference / largest heave",
             "superposed |twist| [µrad]", "simulated [µrad]", "largest difference / lone twist"], rows)


# ---------------- figures

_STYLES = {"alone": ("k", "-"), "meet-mid": ("C3", "-"), "meet-3q": ("C0", "--"), "apart": ("C2", "-.")}
_BAR_COLOURS = {"alone": "0.4", "meet-mid": "C3", "meet-3q": "C0", "apart": "C2"}


def _time_figure(path: Path, groups: list[tuple[str, list[TwoWayCase]]], ref) -> Path | None:
    """Midspan heave and twist due to the trains, one column per group, one line per timing."""
    groups = [(t, g) for t, g in groups if g]
    if not groups:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(2, len(groups), figsize=(4.6 * len(groups), 6.6), squeeze=False, sharex="col")
    for j, (title, members) in enumerate(groups):
        for tw in sorted(members, key=lambda x: list(_STYLES).index(x.timing)):
            env_ref = ref if tw.env != "still" else None
            for i, (q, scale) in enumerate((("midspan.w_z", 1e3), ("midspan.phi", 1e6))):
                s = _train_part(tw.case, q, env_ref)
                if s is None:
                    continue
                col, ls = _STYLES[tw.timing]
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


def _bar_value(cases: Sequence[TwoWayCase], combo: tuple, timing: str, key: str, relative: bool) -> float | None:
    """A figure of one (sea, cars, speed) and timing; with `relative`, its change from the lone train in %."""
    tw = next((x for x in cases if (x.env, x.cars, x.speed) == combo and x.timing == timing), None)
    v = None if tw is None else tw.metrics.get(key)
    if relative and v is not None:
        alone = next((x for x in cases if (x.env, x.cars, x.speed) == combo and x.timing == "alone"), None)
        a = None if alone is None else alone.metrics.get(key)
        v = (v / a - 1.0) * 100.0 if a else None
    return v


def _bars(path: Path, cases: list[TwoWayCase], keys: Sequence[tuple[str, str, float]], title: str,
          relative: bool = False) -> Path | None:
    """One panel per figure: a bar per timing for every (sea, cars, speed)."""
    combos = []
    for tw in cases:
        k = (tw.env, tw.cars, tw.speed)
        if k not in combos:
            combos.append(k)
    if not combos:
        return None
    plt = cm.plt()
    order = _TIMING_ORDER[1:] if relative else _TIMING_ORDER
    fig, axes = plt.subplots(len(keys), 1, figsize=(12.5, 3.0 * len(keys) + 1.0), squeeze=False)
    width = 0.2
    for ax, (key, label, scale) in zip(axes[:, 0], keys):
        for oi, timing in enumerate(order):
            vals = [_bar_value(cases, k, timing, key, relative) for k in combos]
            vals = [np.nan if v is None else v * scale for v in vals]
            ax.bar(np.arange(len(combos)) + (oi - (len(order) - 1) / 2) * width, vals, width, label=TIMINGS[timing],
                   color=_BAR_COLOURS[timing])
        ax.set_xticks(np.arange(len(combos)))
        ax.set_xticklabels([f"{_sea_name(e)}\n{c} car{'s' if c > 1 else ''}"
                            f" each way, {v:g} m/s" for e, c, v in combos], fontsize=7)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
        if relative:
            ax.axhline(0.0, color="k", lw=0.7)
    axes[0, 0].legend(fontsize=7, ncol=4, framealpha=0.9)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _time_groups(cases: Sequence[TwoWayCase]) -> list[tuple[str, list[TwoWayCase]]]:
    """The 100 m/s runs per sea and train size that have a second train (the 8-car train alone is left out)."""
    groups = []
    for env in ("still", "lc8"):
        for cars in sorted({x.cars for x in cases if x.timing != "alone" or x.cars != 8}):
            members = [x for x in cases if x.env == env and x.cars == cars and x.speed == 100.0]
            if any(x.timing != "alone" for x in members):
                groups.append((f"{'still water' if env == 'still' else 'LC8'}, {cars} car{'s' if cars > 1 else ''}"
                               " per train, 100 m/s", members))
    return groups


def _figures(sec: Section, fd: Path, cases: list[TwoWayCase], ref) -> None:
    sec.figure(_time_figure(fd / "two_way_time.png", _time_groups(cases), ref),
               "Midspan heave and twist due to the trains at 100 m/s: one train alone (black), two trains meeting at"
               " midspan (red), at 3L/4 (blue) and one after the other (green); in LC8 the run without trains is"
               " subtracted.")
    # a train size that runs alone only (as the 8-car train did before 8 + 8) has no bars to compare
    crossed = {(x.env, x.cars, x.speed) for x in cases if x.timing != "alone"}
    paired = [x for x in cases if (x.env, x.cars, x.speed) in crossed]
    sec.figure(_bars(fd / "two_way_tunnel.png", paired,
                     [("heave_down", "largest downward heave [mm]", 1e3), ("twist", "largest |twist| [µrad]", 1e6)],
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
    sec.figure(_bars(fd / "two_way_comfort.png", paired, comfort_keys,
                     "The eastbound train's worst car: comfort change against the same train alone", relative=True),
               "The eastbound train's worst car (it enters at the lone train's time, so it meets the same sea): the"
               " change of its Sperling ride quality (vertical), lateral comfort and N_MV against the same train alone,"
               " in per cent (the lateral index in still water is near zero, so its per cent are of a tiny number).")


# ---------------- comparison with the thesis


def _deflection_row(ratios_h, ratios_t) -> list[str]:
    return [
        "trains both ways: tunnel deflection",
        "'may cause higher deflections of the structure' (Section 8.2, recommendation; not simulated)",
        f"meeting at midspan: largest downward heave x {min(r for _, r in ratios_h):.2f} - "
        f"{max(r for _, r in ratios_h):.2f} of one train alone"
        + (f"; twist x {min(r for _, r in ratios_t):.2f} - {max(r for _, r in ratios_t):.2f}" if ratios_t else ""),
        "confirmed for heave, the opposite for twist",
        "the tunnel is linear in the train loads (the drag of its own motion is tiny), so the two trains'"
        " heave adds where they meet (x 2 for mirror-image trains at midspan) while their torques, e Fz on"
        " tracks 4 m either side of the axis, cancel: meeting trains twist the tunnel less than one train."
        " In absolute terms both stay small: a few mm against the waves' ± 0.04 m."]


def _comfort_row(changes) -> list[str]:
    wq = _largest_change(changes, "W_quality_az_centre", 3)
    wl = _largest_change(changes, "W_comfort_lateral_ay_centre", 3)
    wn = _largest_change(changes, "n_mv", 4)
    return [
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
        " hundredths on a scale whose 'very good' class ends at 2)."]


def _lone_twist_rows(cases: Sequence[TwoWayCase]) -> list[list[str]]:
    still_alone = [x for x in cases if x.env == "still" and x.timing == "alone" and x.cars == 1]
    if not still_alone:
        return []
    tw = still_alone[0].metrics["twist"]
    return [[
        "twist at midspan, one car alone in still water", "order 1e-5 rad (Section 6.2)",
        f"{cm.f(None if tw is None else tw * 1e6, '.2f')} µrad at {still_alone[0].speed:g} m/s", "same order",
        "this model's torsion uses the polar mass moment and the cables' torsional stiffness from their"
        " geometry (docs/tunnel-model.md, differences 2 and 3)."]]


def _eight_car_rows(cases: Sequence[TwoWayCase]) -> list[list[str]]:
    c8 = [x for x in cases if x.cars == 8 and x.timing == "alone" and x.env == "lc8" and x.speed == 100.0]
    if not c8:
        return []
    first = car_value(c8[0].case, "T1.car1", "W_quality_az_centre_thesis")
    last = car_value(c8[0].case, car_labels(c8[0].case)[-1], "W_quality_az_centre_thesis")
    return [[
        "the 8-car train in LC8 at 100 m/s: ride quality of the first / last car (thesis units, m/s²)",
        f"{TABLE_6_4_TRAIN['first'][0]} / {TABLE_6_4_TRAIN['last'][0]} (Table 6.4)",
        f"{cm.f(first, '.4f')} / {cm.f(last, '.4f')}",
        f"{cm.pct(first, TABLE_6_4_TRAIN['first'][0])} / {cm.pct(last, TABLE_6_4_TRAIN['last'][0])}",
        f"the train study's difference (the thesis' index in m/s², {F:.3f} times below Sperling's scale; carbody"
        " mass, rail datum: docs/train-car.md); the reference for the 4 + 4 trains, which carry the same 32"
        " wheels."]]


# ---------------- answers


def _meeting_answer(ratios_h, ratios_t) -> str:
    txt = []
    for x, r in ratios_h:
        rt = next((q for y, q in ratios_t if y is x), None)
        txt.append(f"{'still water' if x.env == 'still' else 'LC8'}, {x.cars} car(s), {x.speed:g} m/s: heave x"
                   f" {r:.2f}, twist x {cm.f(rt, '.2f')}")
    return (
        "Meeting at midspan against one train alone (largest downward midspan heave and largest twist due to the"
        " trains): " + "; ".join(txt) + ". The heave of the two trains adds and their torques cancel: trains on"
        " the two eccentric tracks (± 4 m) passing each other at the same section twist the tunnel in opposite"
        " senses, so the meeting is the case of largest heave and smallest twist; trains meeting elsewhere"
        " (3L/4) or passing one after the other leave the midspan twist of one train.")


def _superposition_answer(cases: list[TwoWayCase], sups: dict[str, dict[str, float]]) -> str:
    he = max(s["heave_err"] for s in sups.values())
    te = max(s["twist_err_of_alone"] for s in sups.values())
    return (
        f"Check (still water): every two-way run equals the superposition of the lone train's run and its mirror"
        f" image (the westbound train is the eastbound one reflected about midspan and onto the other track) to"
        f" {100 * he:.1f} % of the largest heave and {100 * te:.1f} % of the lone train's twist; what is left is"
        " the rail irregularity, which the westbound train meets mirrored (r(L - x) = -r(x)), so its wheel-force"
        " fluctuations do not mirror." + _torsion_note(cases, sups))


def _comfort_answer(changes) -> str:
    wq = _largest_change(changes, "W_quality_az_centre", 3)
    wl = _largest_change(changes, "W_comfort_lateral_ay_centre", 3)
    wn = _largest_change(changes, "n_mv", 4)
    return (
        "Comfort: meeting another train does not change the cars' comfort in any way that matters. Against the"
        " same train alone (the eastbound cars in every timing, the westbound ones when they enter with it: the"
        " same wave phase), the largest changes are"
        + (f" ride quality W_z {wq[3]:+.4f} ({100 * wq[4]:+.2f} %)" if wq else "")
        + (f", lateral comfort W_y {wl[3]:+.3f}" if wl else "")
        + (f", N_MV {100 * wn[4]:+.2f} %" if wn else "")
        + ". The thesis' expectation of discomfort increments from trains in both directions is not borne out:"
        " the extra rail motion is a few mm and slow, and on each track partly cancelled by the reduced twist.")
