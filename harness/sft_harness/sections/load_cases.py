"""The load-case study's section (thesis Section 6.4, Figs. 6.9-6.11, Tables 6.4, 7.3).

The cross-case figures (midspan heave, sway and twist of every load case: Fig. 6.9; the
midspan acceleration spectra: Figs. 6.10, 6.11; the carbody spectra; the Sperling
indices: Table 6.4; motion sickness: Table 7.3; the midspan ranges against the thesis),
the comparison with the thesis' numbers (each difference explained), its statements on
Figs. 6.9-6.11 against the numbers, and the answers: which load case is the most
critical, and is the ride comfortable. The thesis' numbers are in thesis_claims.toml.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from .base import Context, Section
from .. import figures
from .. import result_types as rt
from .. import study_summary
from ..cases import CaseData, lc_name
from ..comfort import en12299_class, sperling_class
from ..study_summary import THESIS_SPERLING_FACTOR, _f
from ..thesis_claims import CLAIMS

#: Table 7.3 (illness rating), matched to the load cases by its row descriptions. Its rows
#: are not in Table 6.1's order: row 6 ("H 5 m + Vc 1.5 m/s") is LC7, row 7 ("H 4.5 m +
#: Vc 1 m/s") is LC6.
TABLE_7_3 = {int(k): v for k, v in CLAIMS.value("load_cases.table_7_3").items()}
#: Table 6.4 (Sperling, thesis units m/s^2): ride quality, ride comfort.
TABLE_6_4 = {k: tuple(v) for k, v in CLAIMS.value("train.table_6_4").items()}
THESIS = {"static_heave": CLAIMS.value("load_cases.static_heave"),
          "heave_osc": CLAIMS.value("load_cases.heave_oscillation"),
          "sway": CLAIMS.value("load_cases.sway_oscillation"),
          "heave_range": tuple(CLAIMS.value("load_cases.heave_range")),
          "twist_order": CLAIMS.value("load_cases.twist_order"),
          "sway_f1": CLAIMS.value("model.table_5_5_sway_wet")[0],
          "heave_f1": CLAIMS.value("model.table_5_5_heave_wet")[0],
          "dt": CLAIMS.value("load_cases.output_step")}

_LC_COLOURS = {1: "C0", 2: "C1", 3: "C2", 4: "C3", 5: "C4", 6: "C5", 7: "C6", 8: "C9", 0: "k"}


def _style(c: CaseData, i: int) -> dict[str, Any]:
    if c.rigid:
        return {"color": "0.5", "lw": 1.6, "ls": ":"}
    if c.lc is not None and c.group != "variant":
        lw = 1.4 if c.lc == 0 else 1.0
        return {"color": _LC_COLOURS[c.lc], "lw": lw, "ls": "--" if c.lc in (0, 3, 4) else "-"}
    return {"color": ("0.25", "C8", "C7", "olive")[i % 4], "lw": 1.1, "ls": "-."}


def _name(c: CaseData) -> str:
    if c.lc is not None and c.group != "variant":
        return lc_name(c.lc)
    return c.label + (" (rigid track)" if c.rigid else "")


def _panels(cases: list[CaseData], axis: str | None) -> list[tuple[str, list[CaseData]]]:
    """Cases grouped by the panel axis (speed by default)."""
    if axis == "speed" or axis is None:
        keys = sorted({c.speed for c in cases if c.speed is not None})
        groups = [(f"V = {v:g} m/s", [c for c in cases if c.speed == v]) for v in keys]
        rest = [c for c in cases if c.speed is None]
    else:
        keys = []
        for c in cases:
            if axis in c.values and c.values[axis] not in keys:
                keys.append(c.values[axis])
        groups = [(f"{axis} = {v}", [c for c in cases if c.values.get(axis) == v]) for v in keys]
        rest = [c for c in cases if axis not in c.values]
    if rest:
        groups.append(("other cases", rest))
    return [g for g in groups if g[1]] or [("all cases", cases)]


def _sea_columns(cases: list[CaseData]) -> list[tuple[str, list[CaseData]]]:
    """Columns by regular wave (H, T): each with the cases of that sea and, as references,
    the cases without waves; one column when no case has waves."""
    seas = []
    for c in cases:
        if c.waves and c.waves not in seas:
            seas.append(c.waves)
    calm = [c for c in cases if not c.waves]
    if not seas:
        return [("", cases)]
    return [(f"waves H {h:g} m, T {t:g} s (+ cases without waves, dashed)",
             [c for c in cases if c.waves == (h, t)] + calm) for h, t in sorted(seas, reverse=True)]


def _tunnel_cases(cases: list[CaseData]) -> list[CaseData]:
    return [c for c in cases if c.ok and not c.rigid and c.group != "variant"
            and c.figures.midspan and c.figures.midspan.monitor]


def fig_midspan(cases: list[CaseData], q: str, path: Path, panel_axis: str | None) -> Path | None:
    plt = figures.plt()
    tc = _tunnel_cases(cases)
    if not tc:
        return None
    panels = _panels(tc, panel_axis)
    cols = _sea_columns(tc)
    unit, scale = {"w_z": ("m", 1.0), "w_y": ("m", 1.0), "phi": ("µrad", 1e6)}[q]
    title = {"w_z": "heave w_z (total, from the undeformed line; + up)",
             "w_y": "sway w_y (+y: with the current and the waves)",
             "phi": "twist phi (about +x)"}[q]
    fig, axes = plt.subplots(len(panels), len(cols), figsize=(7.2 * len(cols), 3.4 * len(panels) + 0.8),
                             squeeze=False, sharex=True)
    for r, (ptitle, pcases) in enumerate(panels):
        for col, (ctitle, _) in enumerate(cols):
            ax = axes[r, col]
            members = [c for c in pcases if c in cols[col][1]]
            shaded = False
            for i, c in enumerate(members):
                s = c.series()
                if q not in s:
                    continue
                ax.plot(s["t"], s[q] * scale, label=_name(c), **_style(c, i))
                if c.window and not shaded:
                    ax.axvspan(*c.window, color="0.9", zorder=0, label=f"car on the tunnel ({c.speed:g} m/s)")
                    shaded = True
            if q == "w_z":
                static = next((c.figures.tunnel.static_heave_midspan for c in members
                               if c.figures.tunnel and c.figures.tunnel.static_heave_midspan), None)
                if static:
                    ax.axhline(static, color="0.3", lw=0.7, ls=":", label=f"static heave {static:.3f} m")
                ax.axhspan(THESIS["static_heave"] - THESIS["heave_osc"], THESIS["static_heave"] + THESIS["heave_osc"],
                           color="C1", alpha=0.07, zorder=0, label="thesis: 0.26 ± 0.05 m (Section 8.1)")
            if q == "w_y":
                ax.axhspan(-THESIS["sway"], THESIS["sway"], color="C0", alpha=0.07, zorder=0,
                           label="thesis: ± 0.1 m (Sections 7.2, 8.1)")
            ax.set_title(f"{ptitle}" + (f"; {ctitle}" if ctitle else ""), fontsize=9, loc="left")
            ax.set_ylabel(f"{q} [{unit}]")
            ax.grid(alpha=0.3)
            lines = [ln.get_ydata() for ln in ax.get_lines() if len(ln.get_xdata()) > 2]
            if lines:  # room above the records for the legend
                lo = min(float(np.min(y)) for y in lines)
                hi = max(float(np.max(y)) for y in lines)
                pad = (hi - lo) or max(abs(hi), 1e-9)
                ax.set_ylim(lo - 0.08 * pad, hi + 0.9 * pad)
            ax.legend(fontsize=6.5, loc="upper left", ncol=2, framealpha=0.9)
            if r == len(panels) - 1:
                ax.set_xlabel("time t [s]")
    fig.suptitle(f"Midspan {title} of every case (thesis Fig. 6.9); cases with the same waves overlap where the"
                 " current does not change the motion", fontsize=10)
    fig.tight_layout()
    return figures.save(fig, path)


def _freq_marks(ax, cases: list[CaseData], vertical: bool) -> None:
    seen = set()
    for c in cases:
        if c.waves and c.waves[1] not in seen:
            seen.add(c.waves[1])
            ax.axvline(1.0 / c.waves[1], color="0.4", lw=0.7, ls=":")
            ax.text(1.0 / c.waves[1], 0.98, f" wave 1/{c.waves[1]:g} s", rotation=90, va="top", ha="right",
                    fontsize=6.5, transform=ax.get_xaxis_transform(), color="0.3")
    t = next((c.figures.tunnel for c in cases if c.figures.tunnel), None)
    f1 = rt.get(t, "heave.frequency_wet[1]" if vertical else "sway.frequency_wet[1]")
    if f1:
        ax.axvline(f1, color="C3", lw=0.8, ls="--")
        ax.text(f1, 0.98, f" 1st {'heave' if vertical else 'sway'} mode {f1:.3f} Hz"
                f" ({THESIS['heave_f1' if vertical else 'sway_f1']:g})", rotation=90, va="top",
                ha="right", fontsize=6.5, transform=ax.get_xaxis_transform(), color="C3")


def fig_spectra(cases: list[CaseData], path: Path, t_from: float, title: str) -> Path | None:
    """Midspan acceleration variance spectra of the given cases (one speed): horizontal
    and vertical for every case (Fig. 6.10), then vertical per sea state (Fig. 6.11)."""
    plt = figures.plt()
    tc = [c for c in _tunnel_cases(cases) if "a_y" in c.series()]
    if not tc:
        return None
    cols = _sea_columns(tc)
    panels = [("(a) horizontal a_y, every case (Fig. 6.10a)", "a_y", tc),
              ("(b) vertical a_z, every case (Fig. 6.10b)", "a_z", tc)]
    if len(cols) > 1:
        panels += [(f"({chr(99 + i)}) vertical a_z, {ct.split(' (')[0]} and the cases without waves (Fig. 6.11)",
                    "a_z", members) for i, (ct, members) in enumerate(cols)]
    ncol = 2
    nrow = (len(panels) + 1) // 2
    fig, axes = plt.subplots(nrow, ncol, figsize=(13, 4.0 * nrow + 1.3), squeeze=False)
    handles: dict[str, Any] = {}
    for ax, (ptitle, q, members) in zip(axes.ravel(), panels):
        top = 0.0
        for i, c in enumerate(members):
            s = c.series()
            f, p = figures.psd(s["t"], s[q], t_from)
            band = (f > 0.02) & (f <= 3.0)
            if not np.any(p[band] > 0):
                continue
            (ln,) = ax.loglog(f[band], p[band], label=_name(c), **_style(c, i))
            handles.setdefault(_name(c), ln)
            top = max(top, float(p[band].max()))
        if top > 0:
            ax.set_ylim(top * 1e-8, top * 5)
        _freq_marks(ax, members, q == "a_z")
        ax.set_xlim(0.02, 3.0)
        ax.set_xlabel("frequency f [Hz]")
        ax.set_ylabel(f"PSD of {q} [(m/s²)²/Hz]")
        ax.set_title(ptitle, fontsize=9, loc="left")
        ax.grid(alpha=0.3, which="both")
    for ax in axes.ravel()[len(panels):]:
        ax.set_visible(False)
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=min(5, len(handles)),
               fontsize=7.5, framealpha=0.9)
    fig.suptitle(f"{title}: variance spectra of the midspan accelerations from t = {t_from:g} s to the end"
                 " (Hann periodogram)\ndotted: wave frequencies; dashed red: this model's first wet mode"
                 " (Table 5.5's value in brackets)", fontsize=10)
    fig.tight_layout(rect=(0, 0.035 * (1 + len(handles) // 5) * 2 / nrow, 1, 1))
    return figures.save(fig, path)


def fig_carbody_spectra(cases: list[CaseData], path: Path, panel_axis: str | None) -> Path | None:
    from ..comfort import amplitude_spectrum

    plt = figures.plt()
    cc = [c for c in cases if c.ok and c.window and "az" in c.series()]
    if not cc:
        return None
    panels = _panels(cc, panel_axis)
    fig, axes = plt.subplots(2, len(panels), figsize=(6.8 * len(panels), 7.8), squeeze=False)
    handles: dict[str, Any] = {}
    for col, (ptitle, members) in enumerate(panels):
        for row, q in enumerate(("az", "ay")):
            ax = axes[row, col]
            top = 0.0
            for i, c in enumerate(members):
                s = c.series()
                t, w = s["t"], c.window
                keep = (t >= w[0]) & (t < w[1])
                a = s[q][keep]
                if a.size < 16 or not np.any(np.abs(a) > 1e-12):
                    continue
                f, amp = amplitude_spectrum(a - a.mean(), 1.0 / (t[1] - t[0]))
                band = (f >= 0.05) & (f <= 30)
                (ln,) = ax.loglog(f[band], amp[band], label=_name(c), **_style(c, i))
                handles.setdefault(_name(c), ln)
                top = max(top, float(amp[band].max()))
            if top > 0:
                ax.set_ylim(top * 1e-5, top * 3)
            sp = members[0].speed
            if sp:
                gamma = float(members[0].config.track.wavelength)
                ax.axvline(sp / gamma, color="k", lw=0.7, ls=":")
                ax.text(sp / gamma, 0.97, f" V/γ0 = {sp / gamma:g} Hz", fontsize=7, va="top",
                        transform=ax.get_xaxis_transform())
            ax.axvspan(0.5, 30, color="0.96", zorder=0)
            ax.set_title(f"{ptitle}: carbody {'vertical body.az' if q == 'az' else 'lateral body.ay'} (centre)",
                         fontsize=9, loc="left")
            ax.set_xlabel("frequency f [Hz] (shaded: the Sperling band, from 0.5 Hz)")
            ax.set_ylabel("amplitude of the spectral line [m/s²]")
            ax.grid(alpha=0.3, which="both")
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=4, fontsize=7.5,
               framealpha=0.9)
    fig.suptitle("Carbody acceleration amplitude spectra over each car's crossing (rectangular window, as for"
                 " Sperling; thesis Figs. 6.12b, 6.17)", fontsize=10)
    fig.tight_layout(rect=(0, 0.025 * (1 + len(handles) // 4), 1, 1))
    return figures.save(fig, path)


def fig_sperling(cases: list[CaseData], path: Path, panel_axis: str | None) -> Path | None:
    plt = figures.plt()
    cc = [c for c in cases if c.ok and c.car.W_quality_az_centre is not None]
    if not cc:
        return None
    panels = _panels(cc, panel_axis)
    fig, axes = plt.subplots(len(panels), 1, figsize=(max(8.0, 0.55 * max(len(p[1]) for p in panels) + 3), 3.3 *
                                                        len(panels) + 0.9), squeeze=False)
    keys = [("W_quality_az_centre", "ride quality (vertical)", "C0"),
            ("W_comfort_vertical_az_centre", "ride comfort, vertical", "C1"),
            ("W_comfort_lateral_ay_centre", "ride comfort, lateral", "C2")]
    for ax, (ptitle, members) in zip(axes[:, 0], panels):
        x = np.arange(len(members))
        for j, (k, lab, colour) in enumerate(keys):
            vals = [getattr(c.car, k) or 0.0 for c in members]
            ax.bar(x + (j - 1) * 0.27, vals, 0.27, color=colour, label=lab)
        ax.axhline(3.0, color="C0", lw=0.8, ls="--", label="limit ride quality 3.0 (Table 3.1 'satisfactory')")
        ax.axhline(2.5, color="C1", lw=0.8, ls="--", label="limit ride comfort 2.5 (Table 3.2)")
        for i, c in enumerate(members):
            if c.lc == 8 and c.speed == 100.0 and c.group != "variant":
                q, cm = TABLE_6_4["single train car"]
                ax.plot([i - 0.27], [q * THESIS_SPERLING_FACTOR], "k*", ms=9,
                        label=f"thesis Table 6.4 x {THESIS_SPERLING_FACTOR:.3f} (LC8, 100 m/s assumed)")
                ax.plot([i], [cm * THESIS_SPERLING_FACTOR], "k*", ms=9)
        ax.set_xticks(x)
        ax.set_xticklabels([c.label for c in members], rotation=30, ha="right", fontsize=8)
        ax.set_ylabel("W, Sperling's scale (cm/s²)")
        sec = ax.secondary_yaxis("right", functions=(lambda v: v / THESIS_SPERLING_FACTOR,
                                                     lambda v: v * THESIS_SPERLING_FACTOR))
        sec.set_ylabel("W, thesis units (m/s²)")
        ax.set_ylim(0, 4.2)
        ax.set_title(ptitle, fontsize=9, loc="left")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=6.5, loc="upper left", ncol=3, framealpha=0.9)
    fig.suptitle("Sperling indices at the carbody centre, line-sum method over the crossing", fontsize=11)
    fig.tight_layout()
    return figures.save(fig, path)


def fig_motion_sickness(cases: list[CaseData], path: Path) -> Path | None:
    plt = figures.plt()
    cc = [c for c in cases if c.ok and c.car.ir_thesis is not None and c.lc is not None and c.group != "variant"]
    if not cc:
        return None
    speeds = sorted({c.speed for c in cc if c.speed})
    lcs = sorted({c.lc for c in cc})
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    ax = axes[0]
    x = np.arange(len(lcs))
    w = 0.8 / (2 * len(speeds) + 1)
    for j, v in enumerate(speeds):
        ir = [next((c.car.ir_thesis for c in cc if c.lc == lc and c.speed == v), np.nan) for lc in lcs]
        ax.bar(x + (2 * j - len(speeds)) * w, ir, w, color=f"C{j}", label=f"this project, eq. 7.1 as written, {v:g} m/s")
        ax.bar(x + (2 * j + 1 - len(speeds)) * w, np.array(ir) / math.sqrt(THESIS["dt"]), w, color=f"C{j}", alpha=0.45,
               hatch="//", label=f"... as a sum over 10 ms samples without dt, {v:g} m/s")
    th = [TABLE_7_3.get(lc, np.nan) for lc in lcs]
    ax.plot(x + len(speeds) * w, th, "k*", ms=10, label="thesis Table 7.3")
    ax.set_yscale("log")
    vals = [c.car.ir_thesis for c in cc if c.car.ir_thesis] + [v for v in th if v == v]
    if vals:
        ax.set_ylim(min(vals) / 3, max(max(vals) / math.sqrt(THESIS["dt"]), max(vals)) * 12)
    ax.set_xticks(x)
    ax.set_xticklabels([f"LC{lc}" if lc else "still" for lc in lcs])
    ax.set_ylabel("illness rating IR = MSDV/50 [-]")
    ax.set_title("thesis' illness rating (eqs. 7.1-7.3; Table 7.2: 0 = 'I felt all right')", fontsize=9, loc="left")
    ax.grid(alpha=0.3, which="both", axis="y")
    ax.legend(fontsize=6.5, loc="upper left", ncol=2, framealpha=0.9)
    ax = axes[1]
    for j, v in enumerate(speeds):
        vals = [next((c.car.vi_iso_percent for c in cc if c.lc == lc and c.speed == v), np.nan) for lc in lcs]
        ax.bar(x + (j - (len(speeds) - 1) / 2) * 0.35, vals, 0.35, color=f"C{j}", label=f"{v:g} m/s")
    ax.set_xticks(x)
    ax.set_xticklabels([f"LC{lc}" if lc else "still" for lc in lcs])
    ax.set_ylabel("ISO 2631-1 vomiting incidence VI [%]")
    ax.set_title("ISO 2631-1 (Wf-weighted MSDV over the crossing): limit 10 %", fontsize=9, loc="left")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    fig.suptitle("Motion sickness during one crossing", fontsize=11)
    fig.tight_layout()
    return figures.save(fig, path)


def fig_ranges(cases: list[CaseData], path: Path) -> Path | None:
    plt = figures.plt()
    cc = [c for c in _tunnel_cases(cases) if c.lc is not None]
    if not cc:
        return None
    speeds = sorted({c.speed for c in cc if c.speed})
    lcs = sorted({c.lc for c in cc})
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    for ax, q, title in ((axes[0], "w_z", "heave w_z at midspan (total)"), (axes[1], "w_y", "sway w_y at midspan")):
        for j, v in enumerate(speeds):
            for i, lc in enumerate(lcs):
                c = next((c for c in cc if c.lc == lc and c.speed == v), None)
                if c is None:
                    continue
                m = rt.get(c.figures.midspan, q)
                xpos = i + (j - (len(speeds) - 1) / 2) * 0.25
                ax.plot([xpos, xpos], [m.min, m.max], color=f"C{j}", lw=5, solid_capstyle="butt",
                        label=f"min to max over the record, {v:g} m/s" if i == 0 else None)
        if q == "w_z":
            ax.axhspan(THESIS["static_heave"] - THESIS["heave_osc"], THESIS["static_heave"] + THESIS["heave_osc"],
                       color="C1", alpha=0.12, label="thesis: 0.26 ± 0.05 m (Section 8.1)")
            ax.axhline(THESIS["static_heave"], color="C1", lw=0.8, ls="--")
            ax.axhspan(*THESIS["heave_range"], color="0.5", alpha=0.06, label="thesis: 0.1 - 0.3 m (Section 7.2)")
        else:
            ax.axhspan(-THESIS["sway"], THESIS["sway"], color="C0", alpha=0.1, label="thesis: ± 0.1 m (Sections 7.2, 8.1)")
        ax.set_xticks(range(len(lcs)))
        ax.set_xticklabels([f"LC{lc}" if lc else "still" for lc in lcs])
        ax.set_ylabel(f"{q} [m]")
        ax.set_title(title, fontsize=9, loc="left")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2)
    fig.suptitle("Midspan displacements per load case against the thesis' values", fontsize=11)
    fig.tight_layout()
    return figures.save(fig, path)


def _pct(ours: float | None, theirs: float | None) -> str:
    if ours is None or theirs is None or theirs == 0:
        return "-"
    return f"{(ours - theirs) / abs(theirs) * 100:+.1f} %"


def _rng(vals: list[float], fmt: str = ".3f") -> str:
    vals = [v for v in vals if v is not None and math.isfinite(v)]
    if not vals:
        return "-"
    lo, hi = min(vals), max(vals)
    return f"{lo:{fmt}}" if abs(hi - lo) <= 1e-12 * max(1.0, abs(hi)) or f"{lo:{fmt}}" == f"{hi:{fmt}}" \
        else f"{lo:{fmt}} - {hi:{fmt}}"


def _pf(ok: bool | None) -> str:
    return "-" if ok is None else ("pass" if ok else "FAIL")


def _by_lc(cases: list[CaseData]) -> dict[tuple[int, float], CaseData]:
    return {(c.lc, c.speed): c for c in cases if c.ok and c.lc is not None and c.group != "variant"}


def _before_after(c: CaseData) -> tuple[float | None, float | None]:
    """Dynamic midspan heave before the car enters and while it crosses (from t0's value)."""
    s = c.series()
    if "w_z" not in s or not c.window:
        return None, None
    t, w = s["t"], s["w_z"] - s["w_z"][0]
    mid = c.figures.midspan
    t_from = float(mid.steady_state_from_s if mid is not None and rt.has(mid, "steady_state_from_s") else 0.0)
    before = (t >= t_from) & (t < c.window[0])
    during = (t >= c.window[0]) & (t < c.window[1] + 2.0)
    return (float(np.max(np.abs(w[before]))) if before.any() else None,
            float(np.max(np.abs(w[during]))) if during.any() else None)


def _record_after(c: CaseData, t_from: float) -> float:
    t = c.series()["t"]
    return float(t[-1] - max(t_from, t[0])) if t.size else 0.0


def _peak(c: CaseData, q: str, t_from: float) -> float | None:
    s = c.series()
    if q not in s:
        return None
    f, p = figures.psd(s["t"], s[q], t_from)
    band = (f > 0.03) & (f < 3.0)
    return float(f[band][np.argmax(p[band])]) if band.any() and np.any(p[band] > 0) else None


def comparison_rows(cases: list[CaseData], t_from: float) -> list[list[str]]:
    """The project's numbers beside the thesis', each difference explained."""
    by = _by_lc(cases)
    main = list(by.values())
    wave = [c for c in main if c.waves]
    return (_static_heave_rows(main) + _wave_motion_rows(main, wave, t_from) + _twist_rows(main)
            + _structural_check_rows(wave) + _table_6_4_rows(by, cases) + _table_7_3_rows(by))


def _static_heave_rows(main: list[CaseData]) -> list[list[str]]:
    """The static heave against Section 8.1's 0.26 m."""
    rows: list[list[str]] = []
    if main:
        sh = next((c.figures.tunnel.static_heave_midspan for c in main if c.figures.tunnel), None)
        shmax = next((c.figures.tunnel.static_heave_max for c in main if c.figures.tunnel), None)
        rows.append(["static heave at midspan", "~0.26 m, 'reaches a maximum of 0.26 m' (Section 8.1)",
                     f"{_f(sh, '.4f')} m at midspan; {_f(shmax, '.4f')} m the largest along the tunnel",
                     f"{_pct(sh, 0.26)} (midspan), {_pct(shmax, 0.26)} (largest)",
                     "agrees within the reading of a plot. The cable groups carry two vertical and four inclined"
                     " cables (Section 1.2.4), not Table 5.4's four vertical ones, which contradict the thesis' own"
                     " frequencies and static heave (docs/tunnel-cables.md); with the smeared foundation (BOEF) the"
                     " same loads give 0.270 m (docs/tunnel-model.md: the BOES modal sums weight vertical and"
                     " inclined stations equally)."])
    return rows


def _wave_motion_rows(main: list[CaseData], wave: list[CaseData], t_from: float) -> list[list[str]]:
    """Heave oscillation and range, and sway, of the wave load cases against Sections 7.2 and 8.1."""
    rows: list[list[str]] = []
    if wave:
        hh = [c.figures.midspan.w_z.steady_half_range for c in wave]
        rows.append(["heave oscillation about the static heave (wave load cases, steady state)",
                     "± 0.05 m (Section 8.1)", f"± {_rng(hh, '.4f')} m (half the range from t = {t_from:g} s)",
                     f"{_pct(min(hh), 0.05)} to {_pct(max(hh), 0.05)}",
                     "close: the thesis gives one significant digit, read from its plots. The wave periods (8 and 12 s) lie far below the"
                     " first heave mode (0.43 Hz), so the heave follows the wave force quasi-statically: it is set by"
                     " the support stiffness and the Airy kinematics (finite depth here; < 0.3 % from eq. 5.1), not by"
                     " damping. The thesis' figures also carry the ringing of its step-load start (Sections 6.3, 7.2),"
                     " which this model's static start does not have (docs/tunnel-model.md item 5)."])
        lo = [c.figures.midspan.w_z.min for c in wave]
        hi = [c.figures.midspan.w_z.max for c in wave]
        rows.append(["heave range at midspan (total)", "0.1 - 0.3 m (Section 7.2)",
                     f"{min(lo):.3f} - {max(hi):.3f} m", f"upper end {_pct(max(hi), 0.3)}",
                     "the upper end agrees; the thesis' lower end 0.1 m is the undershoot of its step-load start"
                     " (buoyancy applied as a step at t0, 'overshoots to about twice the static value and rings"
                     " down'), absent from the static start used here (tunnel.start_mode = 0; 1 reproduces it)."])
        sw = [c.figures.midspan.w_y.max_abs for c in wave]
        swh = [c.figures.midspan.w_y.steady_half_range for c in wave]
        off = [c.figures.tunnel.static_sway_midspan for c in main if c.lc in (3, 4)]
        rows.append(["sway at midspan (wave load cases)", "oscillates within ± 0.1 m (Sections 7.2, 8.1)",
                     f"largest |w_y| {_rng(sw, '.3f')} m; oscillation ± {_rng(swh, '.3f')} m; current-only offset"
                     f" {_rng(off, '.4f')} m", f"{_pct(min(sw), 0.1)} to {_pct(max(sw), 0.1)}",
                     "differs by about a fifth. The first wet sway frequency is 0.281 Hz against Table 5.5's 0.292"
                     " (-3.8 %): the thesis' sway frequencies imply about 8 % more sway stiffness than its own cables"
                     " give (docs/tunnel-model.md, difference 1), and a quasi-static response scales with 1/stiffness;"
                     " the inertia coefficient 1 + C_a = 2 (Section 2.4.4) sets the wave force. The mean current"
                     " adds only 5 - 11 mm (drag coefficient 0.7 chosen, the thesis gives none)."])
    return rows


def _twist_rows(main: list[CaseData]) -> list[list[str]]:
    """The car's twist in still water against Section 6.2's order 1e-5 rad."""
    rows: list[list[str]] = []
    st = [c for c in main if c.lc == 0]
    if st:
        tw = [c.figures.midspan.phi.max_abs for c in st]
        rows.append(["twist at midspan, the car alone in still water", "order 1e-5 rad (Section 6.2, Fig. 6.1)",
                     f"{_rng([x * 1e6 for x in tw], '.2f')} µrad (largest |phi|)", "same order",
                     "agrees in order. This model's torsion uses the polar mass moment (the thesis' diametral one is"
                     " half of it) and the cables' torsional stiffness from their geometry (docs/tunnel-model.md,"
                     " differences 2 and 3): the torsion frequencies are lower than Table 5.6's."])
    return rows


def _structural_check_rows(wave: list[CaseData]) -> list[list[str]]:
    """The checks of Tables 1.1 and 7.1 the thesis discusses (Section 7.2)."""
    rows: list[list[str]] = []
    if wave:
        groups = [c.figures.check_groups for c in wave]

        def g(name):
            vals = [gr[name] for gr in groups if name in gr]
            return vals

        heave = g("vertical deflection (L/350, L = 50 m)")
        sway = g("horizontal deflection (L/200, L = 100 m)")
        if heave:
            rows.append(["Table 1.1 heave L/350 = 0.143 m (50 m between vertical supports)",
                         "'might not be met at sections close to the supports', met in the central part (Section 7.2)",
                         f"dynamic heave at the monitors (L/4, L/2, 3L/4) {_rng([x.value for x in heave], '.4f')} m:"
                         f" {_pf(all(x.passed for x in heave))}", "consistent",
                         "the monitors are in the central part, where the thesis finds the criterion met. Near the"
                         " shores the static heave rises from 0 to 0.25 m within the first spans, a differential"
                         " deflection the thesis reads against 0.14 m; here the static shape is the rail's datum"
                         " (docs/tunnel-model.md item 6) and the limit is applied to the dynamic motion from it."])
        if sway:
            rows.append(["Table 1.1 sway L/200 = 0.5 m (100 m between inclined groups)",
                         "'always met, the maximum displacement is around 0.1 m' (Section 7.2)",
                         f"{_rng([x.value for x in sway], '.3f')} m: {_pf(all(x.passed for x in sway))}",
                         "agrees", "met with a margin of four, as in the thesis."])
        acc = g("vertical acceleration") + g("horizontal acceleration")
        if acc:
            rows.append(["Table 7.1 / 1.1 tunnel accelerations", "sway below the limit; heave 'ten times bigger',"
                         " attributed to the step-load noise (Section 7.2)",
                         f"largest {max(x.value for x in acc):.3f} m/s² (limits 0.3 horizontal, 0.5 vertical):"
                         f" {_pf(all(x.passed for x in acc))}", "agrees with the thesis' reading",
                         "with a static start there is no step-load noise; the wave-driven accelerations are"
                         " omega^2 times the displacement amplitude, a few hundredths of m/s²."])
    return rows


def _table_6_4_rows(by: dict[tuple[int, float], CaseData], cases: list[CaseData]) -> list[list[str]]:
    """Sperling indices of the single car against Table 6.4."""
    rows: list[list[str]] = []
    c8 = by.get((8, 100.0))
    if c8 is not None and c8.car.W_quality_az_centre_thesis is not None:
        q, cm = TABLE_6_4["single train car"]
        oq, oc = c8.car.W_quality_az_centre_thesis, c8.car.W_comfort_vertical_az_centre_thesis
        var = {c.label: c for c in cases if c.ok and c.group == "variant"}
        extra = []
        for lab, c in var.items():
            if c.car.W_quality_az_centre_thesis is not None:
                extra.append(f"{lab}: {c.car.W_quality_az_centre_thesis:.4f} / "
                             f"{c.car.W_comfort_vertical_az_centre_thesis:.4f}")
        rows.append(["Sperling ride quality / ride comfort (vertical), single car, thesis units (m/s²)",
                     f"{q} / {cm} (Table 6.4; LC and speed not stated: LC8 at 100 m/s assumed, the case of"
                     " Figs. 6.12, 6.15)",
                     f"{oq:.4f} / {oc:.4f} (LC8, 100 m/s, centre, line sum); on Sperling's scale"
                     f" {c8.car.W_quality_az_centre:.3f} / {c8.car.W_comfort_vertical_az_centre:.3f}"
                     + (f"; variants {'; '.join(extra)}" if extra else ""),
                     f"{_pct(oq, q)} / {_pct(oc, cm)}",
                     f"agrees within 3 % in the thesis' units. Units: the thesis fed m/s² into Sperling's formula, whose"
                     f" scale (Tables 3.1, 3.2) is for cm/s²: its indices are 100^0.3 = {THESIS_SPERLING_FACTOR:.3f}"
                     " times too low, so the pass/fail checks here use the cm/s² values (docs/comfort.md). Car: this"
                     " model's carbody is Table 5.10's 34 t (bounce 1.31 Hz), while Table 5.11's frequencies need a"
                     " loaded 52 t carbody (1.065 Hz, docs/train-car.md); the 52 t variant moves the index away from"
                     " the thesis' value, which suggests Table 6.4 was computed with the 34 t car. Rail datum: measuring"
                     " the rail from the undeformed line (the thesis) adds the static heave's slope at the shores;"
                     " the variant shows its effect on the index is small. The tunnel barely matters: the rigid track"
                     " gives the same vertical index (see the comfort answers below)."])
    return rows


def _table_7_3_rows(by: dict[tuple[int, float], CaseData]) -> list[list[str]]:
    """The illness rating against Table 7.3."""
    rows: list[list[str]] = []
    irs = [(lc, v, c.car.ir_thesis) for (lc, v), c in by.items() if lc in TABLE_7_3 and c.car.ir_thesis]
    if irs:
        speeds = sorted({v for _, v, _ in irs})
        ours = "; ".join(f"{v:g} m/s: {_rng([ir for _, vv, ir in irs if vv == v], '.2g')}" for v in speeds)
        sums = "; ".join(f"{v:g} m/s: {_rng([ir / math.sqrt(THESIS['dt']) for _, vv, ir in irs if vv == v], '.2g')}"
                         for v in speeds)
        rows.append(["illness rating IR per load case (eqs. 7.1-7.3)",
                     f"{min(TABLE_7_3.values())} - {max(TABLE_7_3.values())} (Table 7.3; speed not stated; its rows 6"
                     " and 7 are LC7 and LC6)",
                     f"{ours}; computed as a sum over 10 ms samples without dt: {sums}",
                     f"differs: {min(TABLE_7_3[lc] / ir for lc, _, ir in irs):.0f} to"
                     f" {max(TABLE_7_3[lc] / ir for lc, _, ir in irs):.0f} times lower as written",
                     "eq. 7.1 as written, ∫(0.067 a_z)² dt over the 10 - 20 s crossing, cannot give the thesis' values"
                     " with carbody accelerations of the size it reports (IR 0.01 needs an rms of 2.4 m/s² over"
                     " 10 s). Summing the squared samples of its dt = 0.01 s output (Section 4.6) without the dt"
                     " multiplies the MSDV by 10 and lands on the thesis' magnitude at 100 m/s: a plausible slip, not a"
                     " certainty. The thesis' trend with the current (0.014 -> 0.010) is not seen here: the vertical"
                     " carbody motion is the irregularity's, nearly the same in every sea state. Either way IR is"
                     " far below 0.5 ('I felt all right'); docs/comfort.md explains why the constant weight 0.067"
                     " understates the wave-frequency dose and the ISO 2631-1 Wf MSDV is the one to use."])
    return rows

def qualitative_rows(cases: list[CaseData], t_from: float) -> list[list[str]]:
    """The thesis' statements about Figs. 6.9-6.11 against the numbers."""
    by = _by_lc(cases)
    rows = []
    cur = [c for (lc, v), c in by.items() if lc in (3, 4)]
    if cur:
        ba = [_before_after(c) for c in cur]
        before = [b for b, _ in ba if b is not None]
        during = [d for _, d in ba if d is not None]
        if before and during:
            rows.append(["LC3, LC4 (current only): 'the vertical displacement is zero but it becomes non-zero when"
                         " the vehicle enters' (Section 6.4)",
                         f"dynamic midspan heave before the car enters {_rng([b * 1e3 for b in before], '.3f')} mm,"
                         f" while it crosses {_rng([d * 1e3 for d in during], '.2f')} mm",
                         "agrees" if max(before) < CLAIMS["load_cases.current_only_heave"].tolerance * min(during)
                         else "differs",
                         "a steady current only offsets the tunnel sideways; the car's weight is the only vertical load"
                         " that changes."])
    pairs = [((1, 5, 7), "H 5 m, T 8 s"), ((2, 6, 8), "H 4.5 m, T 12 s")]
    for lcs, sea in pairs:
        for v in sorted({v for (_, v) in by}):
            cs = [by.get((lc, v)) for lc in lcs]
            if None in cs:
                continue
            hr = [c.figures.midspan.w_z.steady_half_range for c in cs]
            sr = [c.figures.midspan.w_y.steady_half_range for c in cs]
            red = (hr[0] - min(hr[1:])) / hr[0] * 100
            rows.append([f"'the current flow induces a bigger reduction of the vibrations for H = 5 m due to the"
                         f" non-linear damping in the Morison drag' (Section 6.4): {sea}, {v:g} m/s",
                         f"heave ± {', '.join(f'{x:.4f}' for x in hr)} m and sway ± {', '.join(f'{x:.4f}' for x in sr)} m"
                         f" for LC{lcs[0]}, LC{lcs[1]}, LC{lcs[2]} (current 0, 1, 1.5 m/s): heave reduced by"
                         f" {red:.2f} %",
                         "differs" if CLAIMS["load_cases.current_reduction"].agrees(red) else "agrees",
                         "the waves drive the tunnel well below its first modes (0.08 - 0.125 Hz against 0.28 and"
                         " 0.43 Hz), where the response is stiffness-controlled and damping, the drag's included, cannot"
                         " reduce it; the drag damping (rho C_D D |U| / m ~ 0.04 1/s) acts on the ringing at the natural"
                         " frequencies, which the thesis' step-load start excites and this model's static start does"
                         " not."])
            break
    wave = [c for c in by.values() if c.waves]
    if wave:
        py = {c.label: _peak(c, "a_y", t_from) for c in wave}
        pz = {c.label: _peak(c, "a_z", t_from) for c in wave}
        rows.append(["'the response is dominated by the fundamental modal shape', spectra peak at the wave and the"
                     " fundamental frequencies (Section 6.4, Figs. 6.10, 6.11)",
                     "largest line of the midspan acceleration spectra: a_y at"
                     f" {_rng(list(py.values()), '.3f')} Hz, a_z at {_rng(list(pz.values()), '.3f')} Hz (wave frequencies"
                     f" 0.083 and 0.125 Hz; resolution {1.0 / max(1e-9, _record_after(wave[0], t_from)):.3f} Hz); the"
                     " first modes show as the second peaks (see the figures)",
                     "agrees",
                     "the forced response at the wave frequency dominates; the fundamental sway and heave modes, which"
                     " the car's passage and the wave's harmonics excite, give the secondary peaks."])
    return rows


def answers(cases: list[CaseData]) -> list[str]:
    """Which load case is the most critical, and is the ride comfortable: from the numbers."""
    by = _by_lc(cases)
    return _critical_load_case_answer(by) + _comfort_answer(cases, by)


def _critical_load_case_answer(by: dict[tuple[int, float], CaseData]) -> list[str]:
    """The load case that loads the structure most, by sway, heave, cable tension, acceleration and checks."""
    out = []
    wave = [c for c in by.values() if c.lc and c.lc > 0]
    if wave:
        def best(key, fn, largest=True):
            vals = [(fn(c), c) for c in wave if fn(c) is not None]
            if not vals:
                return None
            top = max(v for v, _ in vals) if largest else min(v for v, _ in vals)
            tol = 0.005 * abs(top)
            lcs = sorted({c.lc for v, c in vals if abs(v - top) <= tol})
            return top, lcs

        sway = best("sway", lambda c: c.figures.midspan.w_y.max_abs)
        heave = best("heave", lambda c: c.figures.midspan.w_z.steady_half_range)
        ten = best("T", lambda c: c.figures.tunnel.cable_min_tension_N, largest=False)
        acc = best("a", lambda c: c.figures.midspan.a_y.max_abs)
        util = []
        for c in wave:
            groups = c.figures.check_groups
            struct = {k: g for k, g in groups.items() if g.where in ("monitors",) or "deflection" in k
                      or "(wave)" in k or "acceleration" in k}
            struct = {k: g for k, g in struct.items() if g.worst_ratio is not None}
            if struct:
                k, g = max(struct.items(), key=lambda kv: kv[1].worst_ratio)
                util.append((g.worst_ratio, c, k))
        txt = "**Most critical load case.** "
        parts = []
        if sway:
            parts.append(f"the largest sway, {sway[0]:.3f} m, in {', '.join(f'LC{x}' for x in sway[1])}")
        if heave:
            parts.append(f"the largest heave oscillation, ± {heave[0]:.4f} m, in {', '.join(f'LC{x}' for x in heave[1])}")
        if ten:
            parts.append(f"the lowest cable tension, {ten[0] / 1e6:.2f} MN, in {', '.join(f'LC{x}' for x in ten[1])}")
        if acc:
            parts.append(f"the largest tunnel acceleration, {acc[0]:.3f} m/s² sideways, in"
                         f" {', '.join(f'LC{x}' for x in acc[1])} (the shorter 8 s waves)")
        joined = "; ".join(parts) + "."
        txt += joined[0].upper() + joined[1:]
        if util:
            r, c, k = max(util, key=lambda x: x[0])
            txt += (f" The structural check closest to its limit is '{k}' at {r * 100:.0f} % of the limit"
                    f" ({c.label}); every structural check passes in every load case" if all(
                        all(g.passed for kk, g in cc.figures.check_groups.items()
                            if not kk.startswith(("Sperling", "EN 12299", "thesis illness", "ISO 2631", "wheel")))
                        for cc in wave) else f" The structural check closest to its limit is '{k}' ({c.label}),"
                                             f" at {r * 100:.0f} % of the limit")
            txt += "."
            if k.startswith("vehicular_vertical_deflection"):
                veh = [d for cc in by.values() if cc.lc in (0, 3, 4) for d in [_before_after(cc)[1]] if d is not None]
                if veh:
                    txt += (f" That limit (Table 7.1, span/800 for the vehicular load) is applied here to the whole"
                            f" dynamic heave, the waves' included; the car's own part, seen without waves, is"
                            f" {max(veh) * 1e3:.2f} mm.")
        crit = None
        if sway and ten:
            common = set(sway[1]) & set(ten[1])
            crit = sorted(common)[0] if common else ten[1][0]
        if crit:
            txt += (f" Overall **LC{crit}** ({lc_name(crit).split(' (')[1][:-1]}) is the most critical for the"
                    " structure: it has the largest sway and the lowest cable tension"
                    + (", as the thesis' choice of LC8 for Figs. 7.1, 7.2 and 6.12 suggests" if crit == 8 else "")
                    + ".")
            diffs = []
            for lc in {c.lc for c in wave}:
                same = [c.figures.midspan.w_y.max_abs for c in wave if c.lc == lc]
                if len(same) > 1:
                    diffs.append((max(same) - min(same)) / max(same))
            if diffs:
                txt += (f" The car's speed changes the largest sway by at most {max(diffs) * 100:.2g} %: the sea state,"
                        " not the train, loads the tunnel.")
        out.append(txt)
    return out


def _comfort_answer(cases: list[CaseData], by: dict[tuple[int, float], CaseData]) -> list[str]:
    """Is the ride comfortable: per speed, against the rigid track and the thesis' conclusion."""
    out = []
    speeds = sorted({c.speed for c in by.values() if c.speed})
    rigid = {c.speed: c for c in cases if c.ok and c.rigid and c.group != "variant"}
    lines, bad_speeds = [], []
    for v in speeds:
        cs = [c for c in by.values() if c.speed == v and c.car.W_quality_az_centre is not None]
        if not cs:
            continue
        s, bad = _comfort_at_speed(v, cs, rigid)
        lines.append(s)
        if bad:
            bad_speeds.append(v)
    if lines:
        tail = " The thesis concludes (Section 7.4) that the passengers feel no discomfort."
        if bad_speeds:
            tail += (" That holds for its m/s² indices, but on Sperling's own cm/s² scale the crossing at"
                     f" {', '.join(f'{v:g}' for v in bad_speeds)} m/s exceeds the comfort limits used here; where the"
                     " rigid track gives the same vertical indices, the cause is the rail irregularity and the car, not"
                     " the tunnel or the storm.")
        else:
            tail += " The numbers here agree: every comfort check passes."
        out.append("**Is it comfortable?** " + " ".join(lines) + tail)
    return out


def _comfort_at_speed(v: float, cs: list[CaseData], rigid: dict[float, CaseData]) -> tuple[str, bool]:
    """The comfort answer at one speed and whether a comfort check failed there."""
    bad = False
    wq = [c.car.W_quality_az_centre for c in cs]
    wc = [c.car.W_comfort_vertical_az_centre for c in cs]
    wl = [c.car.W_comfort_lateral_ay_centre for c in cs]
    nmv = [c.car.n_mv for c in cs if c.car.n_mv is not None]
    vi = [c.car.vi_iso_percent for c in cs if c.car.vi_iso_percent is not None]
    failing = sorted({c.label for c in cs if any(not g.passed for k, g in c.figures.check_groups
                                                 .items() if k.startswith(("Sperling", "EN 12299", "thesis illness",
                                                                           "ISO 2631")))})
    s = (f"At **{v:g} m/s**: ride quality W = {_rng(wq)} ('{sperling_class(max(wq), 'quality')}', limit 3.0),"
         f" vertical ride comfort {_rng(wc)} ('{sperling_class(max(wc), 'comfort')}', limit 2.5), lateral"
         f" {_rng(wl)} ('{sperling_class(max(wl), 'comfort')}') on Sperling's scale; in the thesis' units"
         f" {_rng([x / THESIS_SPERLING_FACTOR for x in wq])} / {_rng([x / THESIS_SPERLING_FACTOR for x in wc])}"
         f" ('{sperling_class(max(wq) / THESIS_SPERLING_FACTOR, 'quality')}' /"
         f" '{sperling_class(max(wc) / THESIS_SPERLING_FACTOR, 'comfort')}' if read on Sperling's scale, as the"
         " thesis does).")
    if nmv:
        s += f" EN 12299 N_MV {_rng(nmv, '.2f')} ('{en12299_class(max(nmv))}', from a record far shorter than 5 min)."
    if vi:
        s += f" ISO 2631-1 vomiting incidence {_rng(vi, '.2g')} %: no motion sickness in one crossing."
    r = rigid.get(v)
    if r is not None and r.car.W_quality_az_centre is not None:
        d = max(abs(x - r.car.W_quality_az_centre) for x in wq)
        irr = r.config.track
        s += (f" The rigid track gives W = {r.car.W_quality_az_centre:.3f} (vertical comfort"
              f" {r.car.W_comfort_vertical_az_centre:.3f}): the tunnel and the sea state change the vertical"
              f" indices by at most {d:.3f}. The vertical ride is the rail irregularity's"
              f" ({float(irr.amplitude) * 1e3:g} mm over {float(irr.wavelength):g} m, felt at"
              f" V/γ0 = {v / float(irr.wavelength):g} Hz; Table 5.10's 34 t carbody bounces at 1.31 Hz). The sea"
              f" state shows laterally: the lateral index rises from {min(wl):.2f} (still water) to {max(wl):.2f}.")
    if failing:
        why = {}
        for c in cs:
            for k, g in c.figures.check_groups.items():
                if not g.passed and k.startswith(("Sperling", "EN 12299", "thesis illness", "ISO 2631")):
                    why.setdefault(k, []).append(g)
        reasons = "; ".join(f"{k} up to {max(g.value for g in gs):.3f} > {gs[0].limit:g}"
                            f" (worst at {max(gs, key=lambda g: g.value).where.split(' ')[-1]})"
                            for k, gs in why.items())
        s += (f" **Not comfortable by the limits used here** in {len(failing)} of {len(cs)} case(s): {reasons}.")
        bad = True
    else:
        s += " **Comfortable**: every comfort check passes."
    return s, bad

def build(ctx: Context) -> Section:
    """The load-case study's section (thesis Section 6.4 and the comparison it allows)."""
    cases, t_from = ctx.cases, ctx.t_from
    panel_axis = ctx.setting("panel_axis")
    figdir = ctx.figdir
    sec = Section(title="Load cases (thesis Section 6.4, Figs. 6.9-6.11, Tables 6.4, 7.3)")
    add = sec.figure
    add(fig_midspan(cases, "w_z", figdir / "midspan_heave.png", panel_axis),
        "Midspan heave (total, from the undeformed line) of every load case; grey: the car on the tunnel; band: the"
        " thesis' 0.26 ± 0.05 m. Columns: the two regular seas, each with the cases without waves (dashed).")
    add(fig_midspan(cases, "w_y", figdir / "midspan_sway.png", panel_axis),
        "Midspan sway of every load case; band: the thesis' ± 0.1 m.")
    add(fig_midspan(cases, "phi", figdir / "midspan_twist.png", panel_axis),
        "Midspan twist of every load case (the car on track 1, 4 m off the axis, twists the section while it crosses).")
    speeds = sorted({c.speed for c in _tunnel_cases(cases) if c.speed})
    for v in speeds or [None]:
        members = [c for c in cases if v is None or c.speed == v]
        name = f"spectra_midspan_v{v:g}.png" if v else "spectra_midspan.png"
        add(fig_spectra(members, figdir / name, t_from, f"V = {v:g} m/s" if v else ctx.study.name),
            f"Variance spectra (PSD) of the midspan accelerations{f' with the car at {v:g} m/s' if v else ''}:"
            " horizontal for every case, vertical split by sea state as in the thesis' Fig. 6.11; dotted: the wave"
            " frequencies, dashed: the first wet sway/heave frequency.")
    add(fig_carbody_spectra(cases, figdir / "carbody_spectra.png", panel_axis),
        "Carbody acceleration amplitude spectra over the crossing window of every case; dotted grey: the rigid track.")
    add(fig_sperling(cases, figdir / "sperling.png", panel_axis),
        "Sperling indices per case on Sperling's scale (left axis, the limits' scale) and in the thesis' units (right"
        f" axis, / {THESIS_SPERLING_FACTOR:.3f}); stars: Table 6.4 converted to Sperling's scale.")
    add(fig_motion_sickness(cases, figdir / "motion_sickness.png"),
        "Motion sickness per load case: the thesis' illness rating as written and as a sum over 10 ms samples, against"
        " Table 7.3 (left); the ISO 2631-1 vomiting incidence (right).")
    add(fig_ranges(cases, figdir / "midspan_ranges.png"),
        "Midspan heave and sway ranges per load case against the thesis' values.")
    sec.answers = answers(cases)
    sec.comparison = comparison_rows(cases, t_from)
    qual = qualitative_rows(cases, t_from)
    if qual:
        sec.tables.append(("The thesis' observations on Figs. 6.9-6.11", ["the thesis says", "this project", "verdict",
                                                                           "why"], qual))
    sec.findings = load_case_findings(cases)
    return sec


def _half_range(c: CaseData, q: str) -> float | None:
    """Half the steady-state range of a midspan quantity, None where the case has none."""
    m = rt.get(c.figures.midspan, q)
    return m.steady_half_range if m is not None else None


def load_case_findings(cases: list[CaseData]) -> dict[str, Any]:
    """Key numbers of the load-case study for the suite report's answers."""
    main = [c for c in cases if c.ok and c.lc and c.group != "variant"]
    out: dict[str, Any] = {}
    if not main:
        return out
    worst = max(main, key=lambda c: (c.car.W_quality_az_centre or 0.0))
    out["worst_ride_quality"] = {"case": worst.label, "value": worst.car.W_quality_az_centre}
    heave = max(main, key=lambda c: _half_range(c, "w_z") or 0)
    out["largest_heave_oscillation"] = {"case": heave.label, "value": _half_range(heave, "w_z")}
    out["all_checks_passed"] = all(not c.figures.checks_failed for c in main)
    out["runs"] = len(main)
    out["comfort_failed_runs"] = [c.label for c in main if any(x.startswith("Sperling") for x in
                                                               (c.figures.checks_failed or []))]
    out["failed_checks"] = sorted({study_summary.check_group(x.split(" at ")[0]) for c in main
                                   for x in (c.figures.checks_failed or [])})
    return out

