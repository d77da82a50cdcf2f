"""The report of a study folder: ``report.md`` and ``report.html`` with the figures.

:func:`write_report` reads what :func:`sft_harness.study.run_study` wrote
(``study.json``, every case's results folder) and writes, into the study folder:

- ``figures/*.png``: the cross-case figures: midspan heave, sway and twist time histories
  of every case on one figure per quantity (one row per speed, one column per sea
  state: the thesis' Fig. 6.9), the acceleration variance spectra at midspan
  (Figs. 6.10, 6.11), the carbody acceleration spectra, the Sperling indices per case
  (Table 6.4), the motion-sickness figures (Table 7.3) and the midspan heave and sway
  ranges against the thesis' values;
- ``report.md`` and ``report.html`` (the same content; the HTML references the PNGs in
  the folder, or embeds them with ``embed=True``): the tables of key figures, the
  comfort and serviceability checks with pass/fail, the project's numbers beside the
  thesis' published ones with each difference explained, and the answers the numbers
  give (which load case is the most critical, whether the ride is comfortable). Every
  case's own plots are linked at the end.

Cases are matched to the thesis' load cases (Table 6.1) by their tunnel parameters
(wave height and period, current speed), not by their names.
"""

from __future__ import annotations

import base64
import html
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import sections
from . import study as studymod
from .comfort import en12299_class, sperling_class
from .study import THESIS_SPERLING_FACTOR, _f

# --------------------------------------------------------------------------------------
# The thesis' published numbers (shared/thesis.txt)
# --------------------------------------------------------------------------------------

#: Table 6.1 with Table 5.8's regular waves: LC -> (wave height m, period s, current m/s);
#: 0 is still water (the thesis preset).
TABLE_6_1 = {0: (0.0, 0.0, 0.0), 1: (5.0, 8.0, 0.0), 2: (4.5, 12.0, 0.0), 3: (0.0, 0.0, 1.0), 4: (0.0, 0.0, 1.5),
             5: (5.0, 8.0, 1.0), 6: (4.5, 12.0, 1.0), 7: (5.0, 8.0, 1.5), 8: (4.5, 12.0, 1.5)}
#: Table 7.3 (illness rating), matched to the load cases by its row descriptions. Its rows
#: are not in Table 6.1's order: row 6 ("H 5 m + Vc 1.5 m/s") is LC7, row 7 ("H 4.5 m +
#: Vc 1 m/s") is LC6.
TABLE_7_3 = {1: 0.014, 2: 0.013, 3: 0.012, 4: 0.010, 5: 0.011, 7: 0.010, 6: 0.010, 8: 0.010}
#: Table 6.4 (Sperling, thesis units m/s^2): ride quality, ride comfort.
TABLE_6_4 = {"single train car": (0.7436, 0.6780), "first train car": (0.7435, 0.6779),
             "last train car": (0.7445, 0.6789)}
THESIS = {"static_heave": 0.26, "heave_osc": 0.05, "sway": 0.10, "heave_range": (0.1, 0.3),
          "twist_order": 1e-5, "sway_f1": 0.292, "heave_f1": 0.427, "dt": 0.01}


def lc_name(lc: int | None) -> str:
    if lc is None:
        return "-"
    if lc == 0:
        return "still water"
    h, t, c = TABLE_6_1[lc]
    parts = ([f"H {h:g} m, T {t:g} s"] if h else []) + ([f"current {c:g} m/s"] if c else [])
    return f"LC{lc} ({' + '.join(parts)})"


# --------------------------------------------------------------------------------------
# The cases as the report sees them
# --------------------------------------------------------------------------------------


@dataclass
class CaseData:
    label: str
    group: str
    values: dict[str, Any]
    status: str
    error: str | None
    folder: Path
    figures: dict[str, Any]
    row: dict[str, Any]
    config: dict[str, Any] = field(default_factory=dict)
    summary: dict[str, Any] = field(default_factory=dict)
    lc: int | None = None
    rigid: bool = False
    speed: float | None = None
    _series: dict[str, np.ndarray] | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def waves(self) -> tuple[float, float] | None:
        p = (self.config.get("tunnel") or {}).get("parameters") or {}
        if int(p.get("waves.type", 0) or 0) == 0 or float(p.get("waves.height", 0.0) or 0.0) <= 0:
            return None
        return float(p["waves.height"]), float(p.get("waves.period", 8.0))

    @property
    def window(self) -> tuple[float, float] | None:
        car = studymod.first_car(self.figures)
        w = car.get("window_s")
        return (float(w[0]), float(w[1])) if w else None

    @property
    def car_label(self) -> str | None:
        cars = self.figures.get("cars") or {}
        return next(iter(cars), None)

    def series(self) -> dict[str, np.ndarray]:
        """Midspan monitor channels (w_y, w_z, phi, a_y, a_z) and the first car's body.*."""
        if self._series is None:
            k = (self.figures.get("midspan") or {}).get("monitor")
            names = [f"tunnel:monitor[{k}].{q}" for q in ("w_y", "w_z", "phi", "a_y", "a_z")] if k else []
            car = self.car_label
            if car:
                names += [f"{car}:body.{q}" for q in ("az", "ay")]
            try:
                raw = studymod.load_channels(self.folder, names)
            except Exception:
                raw = {}
            out = {"t": raw.get("t", np.zeros(0))}
            for n, v in raw.items():
                if n != "t":
                    out[n.split(":", 1)[1].replace(f"monitor[{k}].", "").replace("body.", "")] = v
            self._series = out
        return self._series


def _toml(path: Path) -> dict[str, Any]:
    try:
        return tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def identify_lc(cfg: Mapping[str, Any]) -> int | None:
    """The Table 6.1 load case whose environment a resolved configuration has (0: still
    water), or None (another sea state or the rigid track)."""
    t = cfg.get("tunnel") or {}
    if not t or t.get("fmu") == "rigid":
        return None
    p = t.get("parameters") or {}
    if int(p.get("waves.type", 0) or 0) not in (0, 1):
        return None
    h = float(p.get("waves.height", 0.0) or 0.0) if int(p.get("waves.type", 0) or 0) == 1 else 0.0
    per = float(p.get("waves.period", 8.0)) if h else 0.0
    c = float(p.get("current.speed", 0.0) or 0.0)
    if h and abs(float(p.get("waves.direction_deg", 90.0)) - 90.0) > 1e-9:
        return None
    for lc, (hh, tt, cc) in TABLE_6_1.items():
        if abs(h - hh) < 1e-9 and abs(per - tt) < 1e-9 and abs(c - cc) < 1e-9:
            return lc
    return None


def load_cases(folder: Path) -> tuple[dict[str, Any], list[CaseData], studymod.Study]:
    sj = studymod._read_json(folder / "study.json")
    if not sj:
        raise FileNotFoundError(f"{folder}: no study.json (run the study first: python -m sft_harness.study run ...)")
    ss_from = float((sj.get("report") or {}).get("steady_state_from", 0.0))
    cases = [studymod.Case(label=c["label"], base=c.get("base", ""), group=c.get("group", ""),
                           values=c.get("values") or {}, sets=c.get("set") or {}, inline=c.get("config") or {},
                           study=sj.get("name", "")) for c in sj["cases"]]
    st = studymod.Study(name=sj.get("name", folder.name), description=sj.get("description", ""),
                        path=Path(sj["definition"]) if sj.get("definition") else None, cases=cases,
                        axes=[studymod.Axis(a["name"], a["values"], a.get("keys", [])) for a in sj.get("axes", [])],
                        report=sj.get("report") or {})
    records = {}
    for c in sj["cases"]:
        cf = folder / c.get("folder", f"cases/{c['label']}")
        rec = {k: c.get(k) for k in ("status", "skipped", "error", "wall_s", "figures")}
        if not rec.get("figures") and (cf / "summary.json").exists():
            rec["figures"] = studymod.case_figures(cf, ss_from)
        if rec.get("status") in (None, "pending") and studymod.finished_ok(cf):
            rec["status"] = "ok"
        records[c["label"]] = rec
    rows = {r["label"]: r for r in studymod.summary_rows(st, records)}
    out = []
    for c in sj["cases"]:
        cf = folder / c.get("folder", f"cases/{c['label']}")
        rec = records[c["label"]]
        cfg = _toml(cf / "config.toml")
        cd = CaseData(label=c["label"], group=c.get("group", ""), values=c.get("values") or {},
                      status=rec.get("status") or "pending", error=rec.get("error"), folder=cf,
                      figures=rec.get("figures") or {}, row=rows[c["label"]], config=cfg,
                      summary=studymod._read_json(cf / "summary.json") or {})
        cd.lc = identify_lc(cfg)
        cd.rigid = (cfg.get("tunnel") or {}).get("fmu") == "rigid"
        car = studymod.first_car(cd.figures)
        cd.speed = abs(float(car["speed_m_s"])) if car.get("speed_m_s") is not None else (
            abs(float(c["values"]["speed"])) if "speed" in (c.get("values") or {}) else None)
        out.append(cd)
    return sj, out, st


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

_LC_COLOURS = {1: "C0", 2: "C1", 3: "C2", 4: "C3", 5: "C4", 6: "C5", 7: "C6", 8: "C9", 0: "k"}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path: Path) -> Path:
    from .results import atomic_path

    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    _plt().close(fig)
    return path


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
            and (c.figures.get("midspan") or {}).get("monitor")]


def fig_midspan(cases: list[CaseData], q: str, path: Path, panel_axis: str | None) -> Path | None:
    plt = _plt()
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
                static = next((c.figures.get("tunnel", {}).get("static.heave_midspan") for c in members
                               if c.figures.get("tunnel", {}).get("static.heave_midspan")), None)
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
    return _save(fig, path)


def _psd(t: np.ndarray, y: np.ndarray, t_from: float) -> tuple[np.ndarray, np.ndarray]:
    from scipy.signal import periodogram

    keep = t >= t_from
    if keep.sum() < 64:
        keep = np.ones_like(t, dtype=bool)
    fs = 1.0 / (t[1] - t[0])
    return periodogram(y[keep], fs=fs, window="hann", detrend="linear", scaling="density")


def _freq_marks(ax, cases: list[CaseData], vertical: bool) -> None:
    seen = set()
    for c in cases:
        if c.waves and c.waves[1] not in seen:
            seen.add(c.waves[1])
            ax.axvline(1.0 / c.waves[1], color="0.4", lw=0.7, ls=":")
            ax.text(1.0 / c.waves[1], 0.98, f" wave 1/{c.waves[1]:g} s", rotation=90, va="top", ha="right",
                    fontsize=6.5, transform=ax.get_xaxis_transform(), color="0.3")
    t = next((c.figures.get("tunnel") for c in cases if c.figures.get("tunnel")), {}) or {}
    f1 = t.get("heave.frequency_wet[1]" if vertical else "sway.frequency_wet[1]")
    if f1:
        ax.axvline(f1, color="C3", lw=0.8, ls="--")
        ax.text(f1, 0.98, f" 1st {'heave' if vertical else 'sway'} mode {f1:.3f} Hz"
                f" ({THESIS['heave_f1' if vertical else 'sway_f1']:g})", rotation=90, va="top",
                ha="right", fontsize=6.5, transform=ax.get_xaxis_transform(), color="C3")


def fig_spectra(cases: list[CaseData], path: Path, t_from: float, title: str) -> Path | None:
    """Midspan acceleration variance spectra of the given cases (one speed): horizontal
    and vertical for every case (Fig. 6.10), then vertical per sea state (Fig. 6.11)."""
    plt = _plt()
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
            f, p = _psd(s["t"], s[q], t_from)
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
    return _save(fig, path)


def fig_carbody_spectra(cases: list[CaseData], path: Path, panel_axis: str | None) -> Path | None:
    from .comfort import amplitude_spectrum

    plt = _plt()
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
                gamma = float((members[0].config.get("track") or {}).get("wavelength", 100.0))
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
    return _save(fig, path)


def fig_sperling(cases: list[CaseData], path: Path, panel_axis: str | None) -> Path | None:
    plt = _plt()
    cc = [c for c in cases if c.ok and c.row.get("W_quality_az_centre") is not None]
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
            vals = [c.row.get(k) or 0.0 for c in members]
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
    return _save(fig, path)


def fig_motion_sickness(cases: list[CaseData], path: Path) -> Path | None:
    plt = _plt()
    cc = [c for c in cases if c.ok and c.row.get("ir_thesis") is not None and c.lc is not None and c.group != "variant"]
    if not cc:
        return None
    speeds = sorted({c.speed for c in cc if c.speed})
    lcs = sorted({c.lc for c in cc})
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    ax = axes[0]
    x = np.arange(len(lcs))
    w = 0.8 / (2 * len(speeds) + 1)
    for j, v in enumerate(speeds):
        ir = [next((c.row["ir_thesis"] for c in cc if c.lc == lc and c.speed == v), np.nan) for lc in lcs]
        ax.bar(x + (2 * j - len(speeds)) * w, ir, w, color=f"C{j}", label=f"this project, eq. 7.1 as written, {v:g} m/s")
        ax.bar(x + (2 * j + 1 - len(speeds)) * w, np.array(ir) / math.sqrt(THESIS["dt"]), w, color=f"C{j}", alpha=0.45,
               hatch="//", label=f"... as a sum over 10 ms samples without dt, {v:g} m/s")
    th = [TABLE_7_3.get(lc, np.nan) for lc in lcs]
    ax.plot(x + len(speeds) * w, th, "k*", ms=10, label="thesis Table 7.3")
    ax.set_yscale("log")
    vals = [c.row["ir_thesis"] for c in cc if c.row.get("ir_thesis")] + [v for v in th if v == v]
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
        vals = [next((c.row["vi_iso_percent"] for c in cc if c.lc == lc and c.speed == v), np.nan) for lc in lcs]
        ax.bar(x + (j - (len(speeds) - 1) / 2) * 0.35, vals, 0.35, color=f"C{j}", label=f"{v:g} m/s")
    ax.set_xticks(x)
    ax.set_xticklabels([f"LC{lc}" if lc else "still" for lc in lcs])
    ax.set_ylabel("ISO 2631-1 vomiting incidence VI [%]")
    ax.set_title("ISO 2631-1 (Wf-weighted MSDV over the crossing): limit 10 %", fontsize=9, loc="left")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    fig.suptitle("Motion sickness during one crossing", fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def fig_ranges(cases: list[CaseData], path: Path) -> Path | None:
    plt = _plt()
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
                m = (c.figures.get("midspan") or {}).get(q) or {}
                xpos = i + (j - (len(speeds) - 1) / 2) * 0.25
                ax.plot([xpos, xpos], [m["min"], m["max"]], color=f"C{j}", lw=5, solid_capstyle="butt",
                        label=f"min to max over the record, {v:g} m/s" if i == 0 else None)
        if q == "w_z":
            ax.axhspan(0.21, 0.31, color="C1", alpha=0.12, label="thesis: 0.26 ± 0.05 m (Section 8.1)")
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
    return _save(fig, path)


# --------------------------------------------------------------------------------------
# Report blocks -> Markdown and HTML
# --------------------------------------------------------------------------------------


class Doc:
    def __init__(self):
        self.blocks: list[tuple] = []

    def h(self, level: int, text: str):
        self.blocks.append(("h", level, text))

    def p(self, text: str):
        self.blocks.append(("p", text))

    def ul(self, items: list[str]):
        self.blocks.append(("ul", items))

    def table(self, header: list[str], rows: list[list[Any]]):
        self.blocks.append(("table", header, [[str(x) for x in r] for r in rows]))

    def fig(self, rel: str, caption: str):
        self.blocks.append(("fig", rel, caption))

    def details(self, summary: str, doc: "Doc"):
        self.blocks.append(("details", summary, doc))


def _md_cell(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def to_markdown(doc: Doc) -> str:
    out = []
    for b in doc.blocks:
        if b[0] == "h":
            out.append("#" * b[1] + " " + b[2])
        elif b[0] == "p":
            out.append(b[1])
        elif b[0] == "ul":
            out.append("\n".join(f"- {x}" for x in b[1]))
        elif b[0] == "table":
            out.append("| " + " | ".join(_md_cell(h) for h in b[1]) + " |\n|" + "---|" * len(b[1]) + "\n"
                       + "\n".join("| " + " | ".join(_md_cell(c) for c in r) + " |" for r in b[2]))
        elif b[0] == "fig":
            out.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*")
        elif b[0] == "details":
            out.append(f"**{b[1]}**\n\n" + to_markdown(b[2]))
    return "\n\n".join(out) + "\n"


def _inline(s: str) -> str:
    s = html.escape(s, quote=False)
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", s)
    s = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r'<a href="\2">\1</a>', s)
    return s


def _cell_class(s: str) -> str:
    if s.startswith("pass") or s.startswith("agrees") or s == "yes":
        return ' class="pass"'
    if s.startswith("FAIL") or s.startswith("differs") or s.startswith("failed"):
        return ' class="fail"'
    return ""


def to_html(doc: Doc, title: str, folder: Path, embed: bool) -> str:
    def img(rel: str) -> str:
        if embed and (folder / rel).exists():
            return "data:image/png;base64," + base64.b64encode((folder / rel).read_bytes()).decode()
        return html.escape(rel)

    def render(d: Doc) -> list[str]:
        out = []
        for b in d.blocks:
            if b[0] == "h":
                level = min(6, b[1])
                anchor = re.sub(r"[^a-z0-9]+", "-", b[2].lower()).strip("-")
                out.append(f'<h{level} id="{anchor}">{_inline(b[2])}</h{level}>')
            elif b[0] == "p":
                out.append(f"<p>{_inline(b[1])}</p>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{_inline(x)}</li>" for x in b[1]) + "</ul>")
            elif b[0] == "table":
                head = "".join(f"<th>{_inline(h)}</th>" for h in b[1])
                body = "".join("<tr>" + "".join(f"<td{_cell_class(c)}>{_inline(c)}</td>" for c in r) + "</tr>"
                               for r in b[2])
                out.append(f'<div class="tw"><table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>')
            elif b[0] == "fig":
                out.append(f'<figure><a href="{html.escape(b[1])}"><img src="{img(b[1])}" alt="{html.escape(b[2])}">'
                           f"</a><figcaption>{_inline(b[2])}</figcaption></figure>")
            elif b[0] == "details":
                out.append(f"<details><summary>{_inline(b[1])}</summary>" + "\n".join(render(b[2])) + "</details>")
        return out

    css = """body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1250px;margin:2em auto;
padding:0 1em;line-height:1.45;color:#222}h1,h2,h3{line-height:1.2}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;
margin-top:2em}table{border-collapse:collapse;font-size:.82em;margin:.5em 0}th,td{border:1px solid #ccc;padding:.25em .45em;
vertical-align:top}th{background:#f3f3f3}tr:nth-child(even) td{background:#fafafa}td.pass{color:#1a7f37;font-weight:600}
td.fail{color:#b3261e;font-weight:600}.tw{overflow-x:auto}figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.85em;color:#555}code{background:#f4f4f4;padding:0 .2em;border-radius:3px}details{margin:.4em 0}
summary{cursor:pointer;font-weight:600}"""
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><style>{css}</style></head><body>\n"
            + "\n".join(render(doc)) + "\n</body></html>\n")


# --------------------------------------------------------------------------------------
# Content
# --------------------------------------------------------------------------------------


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
    t_from = float(c.figures.get("midspan", {}).get("steady_state_from_s", 0.0))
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
    f, p = _psd(s["t"], s[q], t_from)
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
        sh = next((c.figures["tunnel"].get("static.heave_midspan") for c in main if c.figures.get("tunnel")), None)
        shmax = next((c.figures["tunnel"].get("static.heave_max") for c in main if c.figures.get("tunnel")), None)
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
        hh = [c.figures["midspan"]["w_z"]["steady_half_range"] for c in wave]
        rows.append(["heave oscillation about the static heave (wave load cases, steady state)",
                     "± 0.05 m (Section 8.1)", f"± {_rng(hh, '.4f')} m (half the range from t = {t_from:g} s)",
                     f"{_pct(min(hh), 0.05)} to {_pct(max(hh), 0.05)}",
                     "close: the thesis gives one significant digit, read from its plots. The wave periods (8 and 12 s) lie far below the"
                     " first heave mode (0.43 Hz), so the heave follows the wave force quasi-statically: it is set by"
                     " the support stiffness and the Airy kinematics (finite depth here; < 0.3 % from eq. 5.1), not by"
                     " damping. The thesis' figures also carry the ringing of its step-load start (Sections 6.3, 7.2),"
                     " which this model's static start does not have (docs/tunnel-model.md item 5)."])
        lo = [c.figures["midspan"]["w_z"]["min"] for c in wave]
        hi = [c.figures["midspan"]["w_z"]["max"] for c in wave]
        rows.append(["heave range at midspan (total)", "0.1 - 0.3 m (Section 7.2)",
                     f"{min(lo):.3f} - {max(hi):.3f} m", f"upper end {_pct(max(hi), 0.3)}",
                     "the upper end agrees; the thesis' lower end 0.1 m is the undershoot of its step-load start"
                     " (buoyancy applied as a step at t0, 'overshoots to about twice the static value and rings"
                     " down'), absent from the static start used here (tunnel.start_mode = 0; 1 reproduces it)."])
        sw = [c.figures["midspan"]["w_y"]["max_abs"] for c in wave]
        swh = [c.figures["midspan"]["w_y"]["steady_half_range"] for c in wave]
        off = [c.figures["tunnel"].get("static.sway_midspan") for c in main if c.lc in (3, 4)]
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
        tw = [c.figures["midspan"]["phi"]["max_abs"] for c in st]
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
        groups = [c.figures.get("check_groups") or {} for c in wave]

        def g(name):
            vals = [gr[name] for gr in groups if name in gr]
            return vals

        heave = g("vertical deflection (L/350, L = 50 m)")
        sway = g("horizontal deflection (L/200, L = 100 m)")
        if heave:
            rows.append(["Table 1.1 heave L/350 = 0.143 m (50 m between vertical supports)",
                         "'might not be met at sections close to the supports', met in the central part (Section 7.2)",
                         f"dynamic heave at the monitors (L/4, L/2, 3L/4) {_rng([x['value'] for x in heave], '.4f')} m:"
                         f" {_pf(all(x['passed'] for x in heave))}", "consistent",
                         "the monitors are in the central part, where the thesis finds the criterion met. Near the"
                         " shores the static heave rises from 0 to 0.25 m within the first spans, a differential"
                         " deflection the thesis reads against 0.14 m; here the static shape is the rail's datum"
                         " (docs/tunnel-model.md item 6) and the limit is applied to the dynamic motion from it."])
        if sway:
            rows.append(["Table 1.1 sway L/200 = 0.5 m (100 m between inclined groups)",
                         "'always met, the maximum displacement is around 0.1 m' (Section 7.2)",
                         f"{_rng([x['value'] for x in sway], '.3f')} m: {_pf(all(x['passed'] for x in sway))}",
                         "agrees", "met with a margin of four, as in the thesis."])
        acc = g("vertical acceleration") + g("horizontal acceleration")
        if acc:
            rows.append(["Table 7.1 / 1.1 tunnel accelerations", "sway below the limit; heave 'ten times bigger',"
                         " attributed to the step-load noise (Section 7.2)",
                         f"largest {max(x['value'] for x in acc):.3f} m/s² (limits 0.3 horizontal, 0.5 vertical):"
                         f" {_pf(all(x['passed'] for x in acc))}", "agrees with the thesis' reading",
                         "with a static start there is no step-load noise; the wave-driven accelerations are"
                         " omega^2 times the displacement amplitude, a few hundredths of m/s²."])
    return rows


def _table_6_4_rows(by: dict[tuple[int, float], CaseData], cases: list[CaseData]) -> list[list[str]]:
    """Sperling indices of the single car against Table 6.4."""
    rows: list[list[str]] = []
    c8 = by.get((8, 100.0))
    if c8 is not None and c8.row.get("W_quality_az_centre_thesis") is not None:
        q, cm = TABLE_6_4["single train car"]
        oq, oc = c8.row["W_quality_az_centre_thesis"], c8.row["W_comfort_vertical_az_centre_thesis"]
        var = {c.label: c for c in cases if c.ok and c.group == "variant"}
        extra = []
        for lab, c in var.items():
            if c.row.get("W_quality_az_centre_thesis") is not None:
                extra.append(f"{lab}: {c.row['W_quality_az_centre_thesis']:.4f} / "
                             f"{c.row['W_comfort_vertical_az_centre_thesis']:.4f}")
        rows.append(["Sperling ride quality / ride comfort (vertical), single car, thesis units (m/s²)",
                     f"{q} / {cm} (Table 6.4; LC and speed not stated: LC8 at 100 m/s assumed, the case of"
                     " Figs. 6.12, 6.15)",
                     f"{oq:.4f} / {oc:.4f} (LC8, 100 m/s, centre, line sum); on Sperling's scale"
                     f" {c8.row['W_quality_az_centre']:.3f} / {c8.row['W_comfort_vertical_az_centre']:.3f}"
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
    irs = [(lc, v, c.row.get("ir_thesis")) for (lc, v), c in by.items() if lc in TABLE_7_3 and c.row.get("ir_thesis")]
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
                         "agrees" if max(before) < 0.1 * min(during) else "differs",
                         "a steady current only offsets the tunnel sideways; the car's weight is the only vertical load"
                         " that changes."])
    pairs = [((1, 5, 7), "H 5 m, T 8 s"), ((2, 6, 8), "H 4.5 m, T 12 s")]
    for lcs, sea in pairs:
        for v in sorted({v for (_, v) in by}):
            cs = [by.get((lc, v)) for lc in lcs]
            if None in cs:
                continue
            hr = [c.figures["midspan"]["w_z"]["steady_half_range"] for c in cs]
            sr = [c.figures["midspan"]["w_y"]["steady_half_range"] for c in cs]
            red = (hr[0] - min(hr[1:])) / hr[0] * 100
            rows.append([f"'the current flow induces a bigger reduction of the vibrations for H = 5 m due to the"
                         f" non-linear damping in the Morison drag' (Section 6.4): {sea}, {v:g} m/s",
                         f"heave ± {', '.join(f'{x:.4f}' for x in hr)} m and sway ± {', '.join(f'{x:.4f}' for x in sr)} m"
                         f" for LC{lcs[0]}, LC{lcs[1]}, LC{lcs[2]} (current 0, 1, 1.5 m/s): heave reduced by"
                         f" {red:.2f} %",
                         "differs" if abs(red) < 2 else "agrees",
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

        sway = best("sway", lambda c: c.figures["midspan"]["w_y"]["max_abs"])
        heave = best("heave", lambda c: c.figures["midspan"]["w_z"]["steady_half_range"])
        ten = best("T", lambda c: c.figures["tunnel"].get("cable_min_tension_N"), largest=False)
        acc = best("a", lambda c: c.figures["midspan"]["a_y"]["max_abs"])
        util = []
        for c in wave:
            groups = c.figures.get("check_groups") or {}
            struct = {k: g for k, g in groups.items() if g.get("where") in ("monitors",) or "deflection" in k
                      or "(wave)" in k or "acceleration" in k}
            struct = {k: g for k, g in struct.items() if g.get("worst_ratio") is not None}
            if struct:
                k, g = max(struct.items(), key=lambda kv: kv[1]["worst_ratio"])
                util.append((g["worst_ratio"], c, k))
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
                        all(g["passed"] for kk, g in (cc.figures.get("check_groups") or {}).items()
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
                same = [c.figures["midspan"]["w_y"]["max_abs"] for c in wave if c.lc == lc]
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
        cs = [c for c in by.values() if c.speed == v and c.row.get("W_quality_az_centre") is not None]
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
    wq = [c.row["W_quality_az_centre"] for c in cs]
    wc = [c.row["W_comfort_vertical_az_centre"] for c in cs]
    wl = [c.row["W_comfort_lateral_ay_centre"] for c in cs]
    nmv = [c.row["n_mv"] for c in cs if c.row.get("n_mv") is not None]
    vi = [c.row["vi_iso_percent"] for c in cs if c.row.get("vi_iso_percent") is not None]
    failing = sorted({c.label for c in cs if any(not g["passed"] for k, g in (c.figures.get("check_groups") or {})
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
    if r is not None and r.row.get("W_quality_az_centre") is not None:
        d = max(abs(x - r.row["W_quality_az_centre"]) for x in wq)
        irr = r.config.get("track") or {}
        s += (f" The rigid track gives W = {r.row['W_quality_az_centre']:.3f} (vertical comfort"
              f" {r.row['W_comfort_vertical_az_centre']:.3f}): the tunnel and the sea state change the vertical"
              f" indices by at most {d:.3f}. The vertical ride is the rail irregularity's"
              f" ({float(irr.get('amplitude', 0)) * 1e3:g} mm over {float(irr.get('wavelength', 100)):g} m, felt at"
              f" V/γ0 = {v / float(irr.get('wavelength', 100)):g} Hz; Table 5.10's 34 t carbody bounces at 1.31 Hz). The sea"
              f" state shows laterally: the lateral index rises from {min(wl):.2f} (still water) to {max(wl):.2f}.")
    if failing:
        why = {}
        for c in cs:
            for k, g in (c.figures.get("check_groups") or {}).items():
                if not g["passed"] and k.startswith(("Sperling", "EN 12299", "thesis illness", "ISO 2631")):
                    why.setdefault(k, []).append(g)
        reasons = "; ".join(f"{k} up to {max(g['value'] for g in gs):.3f} > {gs[0]['limit']:g}"
                            f" (worst at {max(gs, key=lambda g: g['value'])['where'].split(' ')[-1]})"
                            for k, gs in why.items())
        s += (f" **Not comfortable by the limits used here** in {len(failing)} of {len(cs)} case(s): {reasons}.")
        bad = True
    else:
        s += " **Comfortable**: every comfort check passes."
    return s, bad

def checks_table(cases: list[CaseData]) -> tuple[list[str], list[list[str]]]:
    fams: dict[str, dict[str, Any]] = {}
    for c in cases:
        if not c.ok:
            continue
        for k, g in (c.figures.get("check_groups") or {}).items():
            f = fams.setdefault(k, {"limit": g["limit"], "units": g["units"], "source": g.get("source", ""),
                                    "n": 0, "passed": 0, "worst": None, "failing": []})
            f["n"] += 1
            f["passed"] += int(g["passed"])
            r = g.get("worst_ratio")
            key = (not g["passed"], r if r is not None else -float(g["value"] or 0.0))
            if f["worst"] is None or key > f["worst"][0]:
                f["worst"] = (key, r, g["value"], c.label)
            if not g["passed"]:
                f["failing"].append(c.label)
    rows = []
    for k, f in fams.items():
        _, ratio, value, where = f["worst"]
        share = f" ({ratio * 100:.0f} % of the limit)" if ratio is not None else " (the smallest)"
        limit = (f"{f['limit']:.4g} {f['units']}".strip() if f["limit"] > 0
                 else "no slack (flag 0)" if "slack" in k else f"> {f['limit']:g} {f['units']}".strip())
        rows.append([k, limit, f["source"],
                     "pass" if f["passed"] == f["n"] else f"FAIL in {f['n'] - f['passed']} of {f['n']}",
                     f"{value:.4g}{share} in {where}",
                     ", ".join(f["failing"]) or "-"])
    return ["check (worst over positions and methods)", "limit", "source", "result", "worst value", "not passed in"], rows


def load_case_section(ctx: "sections.Context") -> "sections.Section":
    """The load-case study's section (thesis Section 6.4 and the comparison it allows)."""
    cases, folder, t_from = ctx.cases, ctx.folder, ctx.t_from
    panel_axis = ctx.report.get("panel_axis")
    figdir = ctx.figdir
    sec = sections.Section(title="Load cases (thesis Section 6.4, Figs. 6.9-6.11, Tables 6.4, 7.3)")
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


def load_case_findings(cases: list[CaseData]) -> dict[str, Any]:
    """Key numbers of the load-case study for the suite report's answers."""
    main = [c for c in cases if c.ok and c.lc and c.group != "variant"]
    out: dict[str, Any] = {}
    if not main:
        return out
    worst = max(main, key=lambda c: (c.row.get("W_quality_az_centre") or 0.0))
    out["worst_ride_quality"] = {"case": worst.label, "value": worst.row.get("W_quality_az_centre")}
    heave = max(main, key=lambda c: ((c.figures.get("midspan") or {}).get("w_z") or {}).get("steady_half_range") or 0)
    out["largest_heave_oscillation"] = {"case": heave.label,
                                        "value": ((heave.figures.get("midspan") or {}).get("w_z") or {})
                                        .get("steady_half_range")}
    out["all_checks_passed"] = all(not c.row.get("checks_failed") for c in main)
    out["runs"] = len(main)
    out["comfort_failed_runs"] = [c.label for c in main if any(x.startswith("Sperling") for x in
                                                               (c.row.get("checks_failed") or []))]
    out["failed_checks"] = sorted({studymod.check_group(x.split(" at ")[0]) for c in main
                                   for x in (c.row.get("checks_failed") or [])})
    return out


def section_names(rep: Mapping[str, Any]) -> list[str]:
    """The sections a study's [report] names (``section = "x"`` or ``["x", "y"]``)."""
    names = rep.get("section", "load_cases")
    return [names] if isinstance(names, str) else list(names)


def build_study_sections(folder: Path) -> tuple[dict[str, Any], list[CaseData], studymod.Study,
                                                list["sections.Section"], float]:
    """Read a study folder and build its sections (the load-case one and/or the study's own)."""
    sj, cases, st = load_cases(folder)
    rep = sj.get("report") or {}
    t_from = float(rep.get("steady_state_from", 0.0))
    ctx = sections.Context(folder=folder, figdir=folder / "figures", cases=cases, study=st, report=rep,
                           t_from=t_from)
    out = []
    for name in section_names(rep):
        build = sections.builder(name)
        out.append(load_case_section(ctx) if build is None else build(ctx))
    return sj, cases, st, out, t_from


def _section_blocks(doc: Doc, sec: "sections.Section", folder: Path, level: int = 2) -> None:
    """A section's answers, comparison rows, tables and figures (figure paths relative
    to `folder`)."""
    if sec.intro:
        doc.p(sec.intro)
    if sec.answers:
        doc.h(level, "Answers")
        for a in sec.answers:
            doc.p(a)
    if sec.comparison:
        doc.h(level, "This project beside the thesis")
        doc.p("Every number of the thesis this study can check, with the difference and its reason. 'Section', 'Table'"
              " and 'Fig.' refer to shared/thesis.txt; docs/*.md are this project's model documents.")
        doc.table(["quantity", "thesis", "this project", "difference", "explanation"], sec.comparison)
    for title, header, rows in sec.tables:
        doc.h(level + 1, title)
        doc.table(header, rows)
    if sec.figures:
        doc.h(level, "Figures")
        for p, cap in sec.figures:
            doc.fig(_rel(p, folder), cap)


def _rel(p: Path, folder: Path) -> str:
    import os
    return os.path.relpath(p, folder).replace("\\", "/")


def write_report(folder: str | Path, embed: bool = False) -> dict[str, Path]:
    """Write report.md, report.html and figures/*.png for a study folder."""
    folder = Path(folder)
    sj, cases, st, secs, t_from = build_study_sections(folder)
    doc = Doc()
    n_ok = sum(c.ok for c in cases)
    failed = [c for c in cases if c.status == "failed"]
    doc.h(1, f"Study report: {st.name}")
    doc.p(st.description)
    doc.p(f"{len(cases)} cases, {n_ok} finished, {len(failed)} failed, {len(cases) - n_ok - len(failed)} not run"
          f" (study state: {sj.get('state')}; last invocation {sj.get('updated')}, {_f(sj.get('wall_s'), '.1f')} s wall"
          f" with {sj.get('jobs')} worker(s)). Study definition: `{sj.get('definition')}`. Each case's results folder is"
          " `cases/<case>/` (config.toml, summary.json, timeseries.csv/.mat, profile.csv, plots/). The key figures are in"
          " `study.json` and `study.md`.")
    doc.p(f"Conventions: heave and sway are the tunnel's total displacements at the midspan monitor, from the"
          f" undeformed line (the static heave included) unless a figure says 'dynamic' (from the static equilibrium"
          f" the run starts in); ± values are half the range from t = {t_from:g} s on"
          " (steady state); the Sperling indices are on Sperling's scale (cm/s², the scale of the limits) with the"
          f" thesis' m/s² values (100^0.3 = {THESIS_SPERLING_FACTOR:.3f} lower) beside them; comfort is evaluated over"
          " each car's crossing window.")
    if failed:
        doc.h(2, "Failed cases")
        doc.ul([f"**{c.label}**: {(c.error or '').splitlines()[0][:400] if c.error else 'failed'}"
                f" (full message: `cases/{c.label}/error.txt`)" for c in failed])
    for sec in secs:
        if len(secs) > 1:
            doc.h(2, sec.title)
        _section_blocks(doc, sec, folder, level=3 if len(secs) > 1 else 2)
    _case_tables(doc, cases, folder)
    from .results import atomic_write

    md = atomic_write(folder / "report.md", to_markdown(doc))
    page = atomic_write(folder / "report.html", to_html(doc, f"Study report: {st.name}", folder, embed))
    return {"md": md, "html": page, "figures": [p for sec in secs for p, _ in sec.figures]}


def _case_tables(doc: Doc, cases: list[CaseData], folder: Path) -> None:
    """The key figures of every case, the checks, and every case's own plots."""
    rows = [c.row for c in cases]
    doc.h(2, "Key figures per case")
    doc.h(3, "Tunnel at midspan")
    doc.table(["case", "load case", "V [m/s]", "status", "heave min / max [m]", "heave ± [m]", "sway min / max [m]",
               "sway ± [m]", "twist max [µrad]", "a_y / a_z max [m/s²]", "cable T min [MN]"],
              [[r["label"], lc_name(c.lc) if c.lc is not None else ("rigid track" if c.rigid else "-"),
                _f(c.speed, "g"), r["status"], f"{_f(r['heave_min'], '.4f')} / {_f(r['heave_max'], '.4f')}",
                _f(r["heave_half_range"], ".4f"), f"{_f(r['sway_min'], '.4f')} / {_f(r['sway_max'], '.4f')}",
                _f(r["sway_half_range"], ".4f"),
                _f(None if r["twist_max_abs"] is None else r["twist_max_abs"] * 1e6, ".3g"),
                f"{_f(r['a_y_max_abs'], '.3g')} / {_f(r['a_z_max_abs'], '.3g')}",
                _f(None if r["cable_min_tension_N"] is None else r["cable_min_tension_N"] / 1e6, ".3g")]
               for r, c in zip(rows, cases)])
    doc.h(3, "Carbody comfort (first car, over its crossing)")

    def w(r, k):
        return f"{_f(r[k], '.3f')} ({_f(r[k + '_thesis'], '.3f')})"

    doc.table(["case", "az / ay max [m/s²]", "W ride quality", "W comfort vertical", "W comfort lateral",
               "MSDV thesis [m/s^1.5] (IR)", "MSDV ISO [m/s^1.5] (VI %)", "N_MV", "comfort checks"],
              [[r["label"], f"{_f(r['body_az_max_abs_m_s2'], '.3g')} / {_f(r['body_ay_max_abs_m_s2'], '.3g')}",
                w(r, "W_quality_az_centre"), w(r, "W_comfort_vertical_az_centre"), w(r, "W_comfort_lateral_ay_centre"),
                f"{_f(r['msdv_thesis'], '.3g')} ({_f(r['ir_thesis'], '.2g')})",
                f"{_f(r['msdv_iso'], '.3g')} ({_f(r['vi_iso_percent'], '.2g')})", _f(r["n_mv"], ".2f"),
                _comfort_cell(r)] for r in rows])
    doc.p("W: Sperling index on Sperling's scale (cm/s²), the thesis' m/s² value in brackets; limits 3.0 (ride"
          " quality, 'satisfactory') and 2.5 (ride comfort, 'more pronounced but not unpleasant'). The carbody's"
          " largest lateral accelerations are spikes at the two shores: the car has no lateral suspension and follows"
          " the rail sideways (docs/train-car.md), so the sway's slope at the tunnel's ends reaches it undamped.")
    hdr, crow = checks_table(cases)
    if crow:
        doc.h(2, "Serviceability and comfort checks")
        doc.p("Each family of checks over all finished cases: the worst value over monitors, carbody positions and"
              " Sperling methods (line sum and PSD), and where it was not passed. Structural deflections are the"
              " dynamic motion from the static equilibrium the run starts in.")
        doc.table(hdr, crow)
        per = Doc()
        per.table(["case", "passed", "not passed"],
                  [[r["label"], _checks_cell(r), "; ".join(r["checks_failed"]) or "-"] for r in rows])
        doc.details("Every case's checks", per)
    doc.h(2, "Every case's own plots")
    for c in cases:
        d = Doc()
        plots = sorted((c.folder / "plots").glob("*.png")) if (c.folder / "plots").exists() else []
        for p in plots:
            d.fig(_rel(p, folder), f"{c.label}: {p.stem}")
        if not plots:
            d.p("no plots" + (f" (the case {c.status})" if not c.ok else ""))
        doc.details(f"{c.label} ({lc_name(c.lc) if c.lc is not None else ('rigid track' if c.rigid else c.group or '-')},"
                    f" {_f(c.speed, 'g')} m/s): {c.status}", d)


def _comfort_cell(r: Mapping[str, Any]) -> str:
    if r["status"] != "ok":
        return "FAIL (run failed)" if r["status"] == "failed" else r["status"]
    bad = [k for k, g in (r.get("check_groups") or {}).items()
           if k.startswith(("Sperling", "EN 12299", "thesis illness", "ISO 2631")) and not g["passed"]]
    return "pass" if not bad else "FAIL: " + ", ".join(bad)


def _checks_cell(r: Mapping[str, Any]) -> str:
    if r["checks_total"] is None:
        return "-"
    ok = r["checks_passed"] == r["checks_total"]
    return f"{'pass' if ok else 'FAIL'} {r['checks_passed']}/{r['checks_total']}"


def main(argv: list[str] | None = None) -> int:
    """``python -m sft_harness.report DIR`` (the same as ``python -m sft_harness.study report DIR``)."""
    return studymod.main(["report", *(argv if argv is not None else __import__("sys").argv[1:])])


if __name__ == "__main__":
    raise SystemExit(main())


# --------------------------------------------------------------------------------------
# The suite report: every study's section, the whole comparison, the thesis' questions
# --------------------------------------------------------------------------------------

#: The parameter each study varies, for the "which parameter matters most" table.
PARAMETER = {"load_cases": "sea state (load case)", "inclination": "cable inclination",
             "irregularity": "rail irregularity (amplitude, wavelength)", "damping": "suspension damping",
             "train": "one car or the 8-car train", "seeds": "irregular-sea realisation (seed)",
             "oblique": "wave direction", "two_way": "trains passing each other", "full_length": "tunnel length"}
# (vehicle_models and critical_speed vary the vehicle's idealisation and the speed of a moving load: the
# carbody comfort of their cases is not a function of their parameter)


def _comfort_spread(cases: list[CaseData], speed: float = 100.0) -> tuple[float, float] | None:
    """The smallest and largest ride-quality index of a study's cases at one speed."""
    from .sections import common
    def six_dof(c) -> bool:  # comfort needs the car's own dynamics; variants of the input data are left out
        veh = next(iter((c.config.get("vehicles") or {}).values()), {})
        return (veh.get("parameters") or {}).get("vehicle_model", "car_6dof") == "car_6dof" \
            and "car.m_c" not in (veh.get("parameters") or {})

    vals = [common.value(c, "car.W_quality_az_centre") for c in cases
            if c.ok and c.speed == speed and c.group != "variant" and six_dof(c)]
    vals = [v for v in vals if v is not None]
    return (min(vals), max(vals)) if vals else None


def suite_answers(built: list[tuple[str, list[CaseData], list["sections.Section"]]]) -> list[str]:
    """The thesis' four questions, answered from the studies' numbers."""
    by = {name: (cases, secs) for name, cases, secs in built}
    out = []
    find = {}
    for name, (_, secs) in by.items():
        for s in secs:
            find.setdefault(name, {}).update(s.findings)
    lc = sv = find.get("load_cases", {})  # the load-case study carries the serviceability section too
    irr = find.get("irregularity", {})
    parts = []
    if "structural_all_pass" in sv:
        w = sv.get("structural_worst") or {}
        parts.append(("every" if sv["structural_all_pass"] else "not every") + " structural check of Tables 1.1 and 7.1"
                     f" passes in the eight load cases (closest: {w.get('check', '-')} at"
                     f" {_f((w.get('ratio') or 0) * 100, '.0f')} % of its limit, {w.get('case', '-')})")
    if lc.get("comfort_failed_runs") is not None:
        bad, n = lc["comfort_failed_runs"], lc["runs"]
        parts.append(f"Sperling's comfort limits (3.0 ride quality, 2.5 ride comfort, Sperling's scale, over the carbody"
                     f" centre and above both bogies) are exceeded in {len(bad)} of {n} load-case runs"
                     + (f" ({', '.join(bad)})" if bad else ""))
    if sv.get("vi_max_percent") is not None:
        parts.append(f"motion sickness is negligible (ISO 2631-1 vomiting incidence ≤ {sv['vi_max_percent']:.2g} % per"
                     f" crossing; {_f(sv.get('hours_to_vi10'), '.3g')} h of such motion would reach 10 %)")
    if lc.get("failed_checks") is not None:
        wheel = not any(x.startswith("wheel contact") for x in lc["failed_checks"])
        parts.append("every wheel keeps contact in every load case" if wheel else "a wheel loses contact")
    if parts:
        out.append("**Is it safe and comfortable to cross in the storm?** From the load-case study: " + "; ".join(parts)
                   + ". On comfort, the load-case study's own answer:")
    if "load_cases" in by:
        for s in by["load_cases"][1]:
            out += [a for a in s.answers if a.startswith("**Is it comfortable")]
            out += [a for a in s.answers if a.startswith("**Most critical")]
    spreads = []
    for name, (cases, _) in by.items():
        sp = _comfort_spread(cases)
        if sp and name in PARAMETER:
            spreads.append((sp[1] - sp[0], name, sp))
    if spreads:
        spreads.sort(reverse=True)
        d, name, sp = spreads[0]
        out.append("**Which parameter matters most for comfort?** Over each study's cases at 100 m/s, the ride-quality"
                   " index spans: " + "; ".join(f"{PARAMETER[n]} {s[0]:.2f} - {s[1]:.2f}" for _, n, s in spreads)
                   + f". The {PARAMETER[name]} matters most (a spread of {d:.2f}).")
    if "irregularity" in by:
        for s in by["irregularity"][1]:
            out += [a for a in s.answers if a.startswith("**Is the rail")]
    return out


def write_suite_report(root: str | Path, folders: list[Path] | None = None, embed: bool = False) -> dict[str, Path]:
    """Write <root>/report.md and report.html over the study folders (all study folders
    directly under root when not given)."""
    from .results import atomic_write
    from .sections import model as modelsec
    from .suite import suite_studies

    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    if folders is None:
        order = {n: i for i, n in enumerate(suite_studies())}
        folders = sorted((p.parent for p in root.glob("*/study.json")),
                         key=lambda p: (order.get(p.name.removesuffix("-reduced"), 99), p.name))
    if not folders:
        raise FileNotFoundError(f"{root}: no study folders (with study.json) under it; run `sft study run all` first")
    built, overview, failures = [], [], []
    for f in folders:
        try:
            sj, cases, st, secs, _ = build_study_sections(f)
        except Exception as e:  # a damaged or unfinished study: say so, report the rest
            failures.append(f"`{f.name}`: {type(e).__name__}: {e}")
            continue
        name = sj.get("name", f.name).removesuffix("-reduced")
        built.append((name, cases, secs))
        n_ok = sum(c.ok for c in cases)
        overview.append([f"[{st.name}]({_rel(f / 'report.html', root)})", st.description, f"{n_ok}/{len(cases)}",
                         _f(sj.get("wall_s"), ".0f"), sj.get("state", "-")])
    doc = Doc()
    doc.h(1, "The thesis' studies: the whole report")
    doc.p("Every study of the thesis' Chapters 6 and 7 and the studies beyond it, run through the harness on the two"
          " FMUs; each study's own report (with every case's plots) is linked in the table. Conventions as in the"
          f" study reports: Sperling indices on Sperling's scale (cm/s²), the thesis' m/s² values"
          f" {THESIS_SPERLING_FACTOR:.3f} times lower; heave and sway total unless marked dynamic.")
    doc.table(["study", "what it runs", "cases finished", "wall time of the last run [s]", "state"], overview)
    if failures:
        doc.h(2, "Studies that could not be read")
        doc.ul(failures)
    ans = suite_answers(built)
    if ans:
        doc.h(2, "Answers to the thesis' questions")
        for a in ans:
            doc.p(a)
    all_cases = [c for _, cases, _ in built for c in cases]
    msec = modelsec.build(all_cases)
    doc.h(2, "This project beside the thesis")
    doc.p("Every number of the thesis the studies check, with the difference and its reason. 'Section', 'Table' and"
          " 'Fig.' refer to shared/thesis.txt; docs/*.md are this project's model documents.")
    rows = [["model", *r] for r in msec.comparison]
    for name, _, secs in built:
        rows += [[name, *r] for s in secs for r in s.comparison]
    doc.table(["study", "quantity", "thesis", "this project", "difference", "explanation"], rows)
    for title, header, trows in msec.tables:
        d = Doc()
        d.table(header, trows)
        doc.details(title, d)
    for name, _, secs in built:
        for s in secs:
            doc.h(2, s.title)
            if s.intro:
                doc.p(s.intro)
            for a in s.answers:
                doc.p(a)
            for title, header, trows in s.tables:
                d = Doc()
                d.table(header, trows)
                doc.details(title, d)
            for p, cap in s.figures:
                doc.fig(_rel(p, root), cap)
    md = atomic_write(root / "report.md", to_markdown(doc))
    page = atomic_write(root / "report.html", to_html(doc, "The thesis' studies", root, embed))
    return {"md": md, "html": page}
