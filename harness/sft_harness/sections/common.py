"""What every study section shares: a case's key figures by path, its recorded channels,
and the four kinds of study figure (a key figure against a swept parameter, time
histories, spectra, envelopes along the tunnel).

**Key-figure paths** (:func:`value`) read :func:`sft_harness.study.case_figures`:

- ``midspan.<q>.<stat>``: ``q`` in w_y, w_z, phi, a_y, a_z; ``stat`` in min, max, start,
  max_abs, dynamic_max_abs (largest change from the start), t_dynamic_max, steady_min,
  steady_max, steady_half_range, steady_mean;
- ``profile.<q>.<stat>``: the envelope along the tunnel (``q`` in w_y, w_z, phi, M_y,
  M_z; ``stat`` dynamic_max_abs, x_dynamic_max, max_abs);
- ``car.<key>``, ``car[<i>].<key>``, ``car[last].<key>``: a car's comfort figures
  (``W_quality_az_centre``, ``W_comfort_vertical_az_front``, ``msdv_iso``, ``n_mv`` ...),
  else its calculated parameters (``natural_frequency[1]``, ``zeta_s2``); ``car`` is the
  first car;
- ``tunnel.<key>``: the tunnel's key figures (``cable_min_tension_N``), else its
  calculated parameters (``static.heave_midspan``, ``foundation.kf_z``, ``section.EI``).

**Channel names** (:func:`channel`): ``midspan.<q>`` (the midspan monitor),
``car.<output>`` / ``car[last].<output>`` (``car.body.az``), or a recorded column as
written (``tunnel:cables.min_tension``).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from .. import figures
from .. import result_types as rt
from .. import study_summary as studymod

_CAR = re.compile(r"^car(?:\[(last|\d+)\])?$")


# --------------------------------------------------------------------------------------
# Key figures and channels of one case
# --------------------------------------------------------------------------------------


def car_labels(c) -> list[str]:
    return list(c.figures.cars.keys())


def _car_label(c, sel: str | None) -> str | None:
    labels = car_labels(c)
    if not labels:
        return None
    if sel is None:
        return labels[0]
    if sel == "last":
        return labels[-1]
    i = int(sel) - 1
    return labels[i] if 0 <= i < len(labels) else None


def value(c, path: str) -> float | None:
    """A key figure of a case by path (module docstring); None where it has none."""
    head, _, rest = path.partition(".")
    fig = c.figures
    m = _CAR.match(head)
    if m:  # the car's key figures, else its calculated parameters
        label = _car_label(c, m.group(1))
        d = fig.cars.get(label)
        if rt.has(d, rest):
            return _num(rt.get(d, rest))
        return _num(_calculated(c, label).get(rest))
    if head == "tunnel":  # the tunnel's key figures, else its calculated parameters
        x = rt.get(fig.tunnel, rest)
        if x is not None:
            return _num(x)
        return _num(_calculated(c, tunnel=True).get(rest))
    if head in ("midspan", "profile"):
        q, _, stat = rest.partition(".")
        return _num(rt.get(rt.get(rt.get(fig, head), q), stat))
    raise KeyError(f"key figure {path!r}: starts with midspan, profile, car, car[i], car[last] or tunnel")


def _calculated(c, car: str | None = None, tunnel: bool = False) -> rt.CalculatedParameters:
    """The calculated parameters of the tunnel or of the car labelled `car` (summary.json)."""
    s = c.summary
    part = None if s is None else s.tunnel if tunnel else s.cars.get(car)
    return (part.calculated if part is not None else None) or rt.CalculatedParameters()


def _num(x: Any) -> float | None:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def column(c, name: str) -> str | None:
    """The recorded column a channel name stands for."""
    head, _, rest = name.partition(".")
    if ":" in head:
        return name
    if head == "midspan":
        k = c.figures.midspan.monitor if c.figures.midspan else None
        return f"tunnel:monitor[{k}].{rest}" if k else None
    m = _CAR.match(head)
    if m:
        label = _car_label(c, m.group(1))
        return f"{label}:{rest}" if label else None
    raise KeyError(f"channel {name!r}: midspan.<q>, car.<output>, car[last].<output> or a column 'who:name'")


def channel(c, name: str) -> tuple[np.ndarray, np.ndarray] | None:
    """(t, y) of a case's recorded channel, or None where it was not recorded."""
    col = column(c, name)
    if col is None:
        return None
    cache = c.__dict__.setdefault("_columns", {})
    if col not in cache:
        try:
            ch = studymod.load_channels(c.folder, [col])
        except Exception:
            ch = {}
        cache[col] = (ch["t"], ch[col]) if col in ch else None
    return cache[col]


def window(c, car: str = "car") -> tuple[float, float] | None:
    """A car's crossing window (s)."""
    label = _car_label(c, _CAR.match(car).group(1) if _CAR.match(car) else None)
    w = rt.get(c.figures.cars.get(label), "window_s")
    return (float(w[0]), float(w[1])) if w else None


def monitors_x(c) -> dict[str, float]:
    """The tunnel's monitors: number (as a string) -> x (m), from summary.json."""
    t = c.summary.tunnel if c.summary is not None else None
    return (t.monitors_x_m if t is not None else None) or {}


def profile(c) -> dict[str, np.ndarray]:
    """profile.csv of a case as columns (x, w_z, w_z_min, w_z_max, w_z_start, ...)."""
    p = c.folder / "profile.csv"
    if not p.exists():
        return {}
    with open(p) as f:
        cols = f.readline().strip().split(",")
    data = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(cols)}


# --------------------------------------------------------------------------------------
# Grouping and naming
# --------------------------------------------------------------------------------------


def axis_value(c, axis: str) -> Any:
    return c.values.get(axis)


def groups(cases: Sequence, axis: str | None) -> list[tuple[Any, list]]:
    """Cases grouped by an axis' value, in first-seen order ([(None, cases)] without axis)."""
    if not axis:
        return [(None, list(cases))]
    out: list[tuple[Any, list]] = []
    for c in cases:
        v = c.group if axis == "group" else c.values.get(axis)
        for g in out:
            if g[0] == v:
                g[1].append(c)
                break
        else:
            out.append((v, [c]))
    return out


def fmt_value(axis: str | None, v: Any, names: dict[str, str] | None = None) -> str:
    """An axis value as a legend or panel label: ``names`` maps values to words."""
    if names:
        for key in (str(v), f"{v:g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else None):
            if key is not None and key in names:
                return names[key]
    if axis is None:
        return ""
    if isinstance(v, float):
        v = f"{v:g}"
    return f"{axis} = {v}"


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def plt():
    return figures.plt()


def save(fig, path: Path) -> Path:
    return figures.save(fig, path)


def _grid(n: int, width: float, height: float, sharex: bool = False):
    ncol = 1 if n == 1 else 2
    nrow = (n + ncol - 1) // ncol
    fig, axes = plt().subplots(nrow, ncol, figsize=(width * ncol, height * nrow + 0.9), squeeze=False, sharex=sharex)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    return fig, list(axes.ravel()[:n])


def sweep_figure(cases: Sequence, path: Path, *, x: str, y: str | Sequence[str], series: str | None = None,
                 panels: str | None = None, xlabel: str, ylabel: str, title: str, scale: float = 1.0,
                 names: dict[str, str] | None = None, ylabels: Sequence[str] | None = None,
                 marks: Callable[[Any, list], None] | None = None, logx: bool = False,
                 xscale: float = 1.0) -> Path | None:
    """A key figure (or several, one line style each) against a swept axis, one line per
    value of `series`, one panel per value of `panels`; `marks(ax, panel_cases)` adds
    reference lines (a closed form, the thesis' value)."""
    ys = [y] if isinstance(y, str) else list(y)
    ok = [c for c in cases if c.ok and c.values.get(x) is not None]
    if not ok:
        return None
    pg = groups(ok, panels)
    fig, axes = _grid(len(pg), 6.6, 4.2)
    for ax, (pv, members) in zip(axes, pg):
        for si, (sv, sc) in enumerate(groups(members, series)):
            sc = sorted(sc, key=lambda c: float(c.values[x]))
            xs = np.array([float(c.values[x]) * xscale for c in sc])
            for yi, key in enumerate(ys):
                got = [value(c, key) for c in sc]
                vals = np.array([(np.nan if v is None else v) * scale for v in got])
                lab = ", ".join(s for s in (fmt_value(series, sv, names),
                                            (ylabels[yi] if ylabels else "") if len(ys) > 1 else "") if s)
                ax.plot(xs, vals, marker="o", ms=3.5, color=f"C{si % 10}", ls=("-", "--", ":", "-.")[yi % 4],
                        label=lab or None)
        if marks:
            marks(ax, members)
        if logx:
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if pv is not None:
            ax.set_title(fmt_value(panels, pv, names), fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6.5, framealpha=0.85, loc="best", ncol=2 if len(ax.get_lines()) > 6 else 1)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save(fig, path)


def time_figure(cases: Sequence, path: Path, *, quantities: Sequence[tuple[str, str, float]],
                series: str | None = None, panels: str | None = None, dynamic: bool = False,
                title: str, names: dict[str, str] | None = None, t_range: tuple[float, float] | None = None,
                shade_window: bool = True) -> Path | None:
    """Time histories: one row per quantity (channel, y label, scale), one column per
    value of `panels`, one line per case (named by `series`). `dynamic` subtracts each
    record's first value (the motion from the static equilibrium)."""
    ok = [c for c in cases if c.ok]
    if not ok:
        return None
    pg = groups(ok, panels)
    plt_ = plt()
    fig, axes = plt_.subplots(len(quantities), len(pg), figsize=(6.6 * len(pg), 3.0 * len(quantities) + 0.9),
                              squeeze=False, sharex="col")
    for col, (pv, members) in enumerate(pg):
        for row, (name, ylabel, scale) in enumerate(quantities):
            ax = axes[row, col]
            shaded = False
            for i, c in enumerate(members):
                ch = channel(c, name)
                if ch is None:
                    continue
                t, yv = ch
                yv = (yv - yv[0]) if dynamic else yv
                keep = np.ones_like(t, dtype=bool) if t_range is None else (t >= t_range[0]) & (t <= t_range[1])
                lab = fmt_value(series, c.values.get(series), names) if series else c.label
                ax.plot(t[keep], yv[keep] * scale, lw=1.0, color=f"C{i % 10}",
                        ls=("-", "--", "-.", ":")[(i // 10) % 4], label=lab)
                w = window(c)
                if shade_window and w and not shaded:
                    ax.axvspan(*w, color="0.92", zorder=0)
                    shaded = True
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
            if row == 0 and pv is not None:
                ax.set_title(fmt_value(panels, pv, names), fontsize=9, loc="left")
            if row == len(quantities) - 1:
                ax.set_xlabel("time t [s]" + (" (grey: the first car on the tunnel)" if shade_window else ""))
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6.5, ncol=2, framealpha=0.9)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save(fig, path)


def spectrum(t: np.ndarray, y: np.ndarray, t0: float, t1: float, kind: str = "psd") -> tuple[np.ndarray, np.ndarray]:
    """The spectrum of y over [t0, t1): "psd" a Hann periodogram (variance density),
    "amplitude" the one-sided amplitude spectrum (rectangular window, as for Sperling)."""
    keep = (t >= t0) & (t < t1)
    if keep.sum() < 32:
        return np.zeros(0), np.zeros(0)
    fs = 1.0 / (t[1] - t[0])
    seg = y[keep]
    if kind == "amplitude":
        from ..comfort import amplitude_spectrum
        return amplitude_spectrum(seg - seg.mean(), fs)
    from scipy.signal import periodogram
    return periodogram(seg, fs=fs, window="hann", detrend="linear", scaling="density")


def spectral_peak(c, quantity: str = "car.body.az", band: tuple[float, float] = (0.3, 30.0),
                  car: str = "car") -> tuple[float, float] | None:
    """(frequency, amplitude) of the largest line of a channel's amplitude spectrum over
    the car's crossing, within `band` (Hz)."""
    ch, w = channel(c, quantity), window(c, car)
    if ch is None or not w:
        return None
    fr, amp = spectrum(ch[0], ch[1], w[0], w[1], "amplitude")
    keep = (fr >= band[0]) & (fr <= band[1])
    if not np.any(keep):
        return None
    i = int(np.argmax(np.where(keep, amp, -1.0)))
    return float(fr[i]), float(amp[i])


def spectrum_figure(cases: Sequence, path: Path, *, quantity: str, series: str | None = None,
                    panels: str | None = None, span: str | tuple[float, float] = "crossing",
                    kind: str = "psd", band: tuple[float, float] = (0.05, 30.0), title: str,
                    ylabel: str | None = None, names: dict[str, str] | None = None,
                    marks: Callable[[Any, list], None] | None = None, t_from: float = 0.0,
                    car: str = "car") -> Path | None:
    """Spectra of one channel per case over the crossing window of `car` ("crossing"),
    from t_from on ("steady") or a fixed span; one panel per value of `panels`."""
    ok = [c for c in cases if c.ok]
    if not ok:
        return None
    pg = groups(ok, panels)
    fig, axes = _grid(len(pg), 6.6, 4.2)
    drawn = False
    for ax, (pv, members) in zip(axes, pg):
        top = 0.0
        for i, c in enumerate(members):
            ch = channel(c, quantity)
            if ch is None:
                continue
            t, yv = ch
            if span == "crossing":
                w = window(c, car)
                if not w:
                    continue
                t0, t1 = w
            elif span == "steady":
                t0, t1 = t_from, float(t[-1]) + 1.0
            else:
                t0, t1 = span
            f, p = spectrum(t, yv, t0, t1, kind)
            keep = (f >= band[0]) & (f <= band[1])
            if not np.any(p[keep] > 0):
                continue
            lab = fmt_value(series, c.values.get(series), names) if series else c.label
            ax.loglog(f[keep], p[keep], lw=1.0, color=f"C{i % 10}", ls=("-", "--", "-.", ":")[(i // 10) % 4],
                      label=lab)
            top = max(top, float(p[keep].max()))
            drawn = True
        if top > 0:
            ax.set_ylim(top * (1e-8 if kind == "psd" else 1e-4), top * 4)
        if marks:
            marks(ax, members)
        ax.set_xlim(*band)
        ax.set_xlabel("frequency f [Hz]")
        ax.set_ylabel(ylabel or ("PSD [(unit)²/Hz]" if kind == "psd" else "amplitude of the spectral line"))
        if pv is not None:
            ax.set_title(fmt_value(panels, pv, names), fontsize=9, loc="left")
        ax.grid(alpha=0.3, which="both")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=6.5, ncol=2, framealpha=0.9)
    if not drawn:
        plt().close(fig)
        return None
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save(fig, path)


def envelope_figure(cases: Sequence, path: Path, *, quantities: Sequence[tuple[str, str, float]],
                    series: str | None = None, title: str, names: dict[str, str] | None = None,
                    dynamic: bool = True) -> Path | None:
    """Envelopes along the tunnel (profile.csv): per quantity (q, y label, scale) the
    largest and smallest value over the run at every station, from the static shape
    (`dynamic`) or total."""
    ok = [c for c in cases if c.ok and (c.folder / "profile.csv").exists()]
    if not ok:
        return None
    fig, axes = _grid(len(quantities), 6.6, 3.8)
    for ax, (q, ylabel, scale) in zip(axes, quantities):
        for i, c in enumerate(ok):
            pr = profile(c)
            if f"{q}_max" not in pr:
                continue
            base = pr.get(f"{q}_start", np.zeros_like(pr["x"])) if dynamic else 0.0
            lab = fmt_value(series, c.values.get(series), names) if series else c.label
            col = f"C{i % 10}"
            ax.plot(pr["x"], (pr[f"{q}_max"] - base) * scale, color=col, lw=1.1, label=lab)
            ax.plot(pr["x"], (pr[f"{q}_min"] - base) * scale, color=col, lw=1.1, ls="--")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_xlabel("x along the tunnel [m]")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, framealpha=0.9, title="solid: largest, dashed: smallest", title_fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save(fig, path)


# --------------------------------------------------------------------------------------
# Table cells
# --------------------------------------------------------------------------------------


def f(x: Any, fmt: str = ".3g") -> str:
    return studymod._f(x, fmt)


def pct(ours: float | None, theirs: float | None) -> str:
    if ours is None or theirs is None or theirs == 0:
        return "-"
    return f"{(ours - theirs) / abs(theirs) * 100:+.1f} %"


def _plain(v: Any) -> str:
    if v is None:
        return "-"
    return f"{v:g}" if isinstance(v, float) else str(v)


def key_table(cases: Iterable, columns: Sequence[tuple[str, str, str, float]],
              axes: Sequence[str] = ()) -> tuple[list[str], list[list[str]]]:
    """A table of key figures: one row per case, its axis values, then (header, path,
    format, scale) columns."""
    header = ["case", *axes, *[h for h, _, _, _ in columns]]
    rows = []
    for c in cases:
        row = [c.label, *[_plain(c.values.get(a)) for a in axes]]
        for _, p, fm, sc in columns:
            v = value(c, p) if c.ok else None
            row.append(f(None if v is None else v * sc, fm) if c.ok else c.status)
        rows.append(row)
    return header, rows


# --------------------------------------------------------------------------------------
# A moving-vehicle case: its speed, train, tunnel length and calculated parameters
# --------------------------------------------------------------------------------------


def car_speed(c) -> float | None:
    """The first car's speed (m/s, unsigned): the recorded one, else the study's `speed`
    axis (the first entry where the axis gives one speed per train)."""
    car = c.figures.first_car()
    v = car.speed_m_s if car else None
    if v is None:
        v = c.values.get("speed")
        v = v[0] if isinstance(v, list) else v
    return None if v is None else abs(float(v))


def n_cars(c) -> int:
    """The number of cars that ran (the recorded cars, else the study's `train` axis)."""
    return len(c.figures.cars) or int(c.values.get("train") or 1)


def tunnel_length(c) -> float:
    """The tunnel length the run used (m): the resolved one, else the configured one."""
    return float(c.length_m or c.config.tunnel.length or 1000.0)


def first_car_calculated(c, name: str) -> float | None:
    """A calculated parameter of the case's first car (summary.json), e.g. static_wheel_load.
    Unlike ``value(c, "car.<name>")`` this never reads the car's key figures."""
    first = next(iter(c.summary.cars), None) if c.summary is not None else None
    return _num(_calculated(c, first).get(name)) if first else None


def tunnel_calculated(c, name: str) -> float | None:
    """A calculated parameter of the tunnel (summary.json), e.g. section.EI. Unlike
    ``value(c, "tunnel.<name>")`` this never reads the tunnel's key figures."""
    return _num(_calculated(c, tunnel=True).get(name))


def percent(x: float | None, fmt: str = "+.2f") -> str:
    """A ratio as a percentage cell ("-" where missing)."""
    return "-" if x is None else f"{x * 100:{fmt}} %"


def scaled(x: float | None, scale: float, fmt: str) -> str:
    """A value in other units (x * scale) as a cell ("-" where missing)."""
    return f(None if x is None else x * scale, fmt)
