"""PNG plots of a run: what a person would rather look at than read.

- ``midspan.png``: midspan sway, heave (total, the static heave marked) and twist
  against time, the time the train is on the tunnel shaded;
- ``carbody.png``: carbody accelerations (vertical at the centre and above both
  bogies, lateral at the centre) of the first and the last car, their crossing windows
  shaded;
- ``spectra.png``: amplitude spectra of those accelerations over the crossing window,
  with the Sperling-weighted spectrum ``a_i B(f_i)`` beside the raw one and the
  irregularity's frequency ``V / gamma0`` marked;
- ``envelopes.png``: displacement and bending-moment envelopes along the tunnel (the
  profile's running minima and maxima) with the shape at the end of the run.

A plot whose data the run does not have (a rigid track has no monitors) is left out.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import comfort, ports  # noqa: E402
from .evaluate import TunnelChannels, line_spectrum, profile_arrays  # noqa: E402
from .figures import save as _save  # noqa: E402  (the one way a figure is saved)


def _cars_to_show(outcome) -> list[int]:
    n = len(outcome.plan.cars)
    return [0] if n == 1 else [0, n - 1]


def _angle_scale(values: np.ndarray) -> tuple[float, str]:
    """A readable unit for small angles: (factor, unit)."""
    top = float(np.max(np.abs(values))) if values.size else 0.0
    if top < 1e-3:
        return 1e6, "µrad"
    if top < 1.0:
        return 1e3, "mrad"
    return 1.0, "rad"


def _moment_scale(values: np.ndarray) -> tuple[float, str]:
    top = float(np.max(np.abs(values))) if values.size else 0.0
    if top >= 1e8:
        return 1e-9, "GN m"
    if top >= 1e5:
        return 1e-6, "MN m"
    if top >= 1e2:
        return 1e-3, "kN m"
    return 1.0, "N m"


def _on_tunnel(p) -> tuple[float, float]:
    """From the first car's entry to the last car's exit (its last wheel off)."""
    return min(cp.window[0] for cp in p.cars), max(cp.window[1] for cp in p.cars)


def _subtitle(p) -> str:
    n = len(p.cars)
    speeds = sorted({abs(cp.speed) for cp in p.cars})
    return (f"{n} car{'s' if n > 1 else ''} at {', '.join(f'{v:g}' for v in speeds)} m/s, h = {p.h * 1e3:g} ms,"
            f" {p.config.run.coupling}")


def midspan(outcome, path: Path) -> bool:
    rec, p = outcome.recording, outcome.plan
    ch = TunnelChannels.of(rec.tunnel_names, rec.tunnel[: rec.n], outcome.final_tunnel, p.length)
    k = ch.midspan_station(p.length)
    if k is None:
        return False
    mid, xk = ch.stations[k], ch.x.get(k, p.length / 2)
    t = rec.t[: rec.n]
    rows = [q for q in ("w_y", "w_z", "phi") if q in mid]
    fig, axes = plt.subplots(len(rows), 1, sharex=True, figsize=(9, 2.4 * len(rows) + 0.9), squeeze=False)
    t_on = _on_tunnel(p)
    static = outcome.final_tunnel.get(ports.STATIC_HEAVE_MIDSPAN)
    for ax, q in zip(axes[:, 0], rows):
        y, unit, scale = mid[q], "m", 1.0
        if q == "phi":
            scale, unit = _angle_scale(y)
        ax.axvspan(*t_on, color="0.92", zorder=0, label="train on the tunnel")
        name = {"w_y": "sway w_y", "w_z": "heave w_z (total)", "phi": "twist phi"}[q]
        ax.plot(t, y * scale, lw=0.9, color={"w_y": "C0", "w_z": "C1", "phi": "C2"}[q], label=name)
        if q == "w_z" and static is not None:
            ax.axhline(float(static), color="k", ls="--", lw=0.8,
                       label=f"static heave {float(static):.4f} m (static.heave_midspan)")
        if q != "w_z":
            ax.axhline(0.0, color="0.5", lw=0.5)
        ax.set_ylabel(f"{name.split(' (')[0]} [{unit}]")
        ax.set_title({"w_y": "sway (+y: direction of the current and the waves)",
                      "w_z": "heave (+ up, from the undeformed line; static heave included)",
                      "phi": "twist (rotation about +x)"}[q], fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best", framealpha=0.85)
    axes[-1, 0].set_xlabel("time t [s]")
    fig.suptitle(f"{p.config.run.name}: tunnel at midspan, monitor[{k}] at x = {xk:g} m (L = {p.length:g} m)\n"
                 f"{_subtitle(p)}", fontsize=10)
    fig.tight_layout()
    _save(fig, path)
    return True


def _body(outcome, i: int) -> dict[str, np.ndarray]:
    rec = outcome.recording
    return {n: rec.vehicles[i][: rec.n, c] for c, n in enumerate(rec.vehicle_names[i])}


_BODY_LABELS = {"body.az": "centre (body.az)", "body.az_front": "above the front bogie (body.az_front)",
                "body.az_rear": "above the rear bogie (body.az_rear)", "body.ay": "lateral, centre (body.ay)"}


def _robust_limits(ax, y: np.ndarray, keep: np.ndarray) -> None:
    """Limits that show the ride rather than a few isolated peaks, saying what was clipped."""
    if not np.any(keep):
        return
    top = float(np.max(np.abs(y)))
    typical = float(np.percentile(np.abs(y[keep]), 99.0))
    if typical > 0 and top > 8.0 * typical:
        lim = 4.0 * typical
        ax.set_ylim(-lim, lim)
        i = int(np.argmax(np.abs(y)))
        n_out = int(np.sum(np.abs(y) > lim))
        ax.text(0.01, 0.04, f"{n_out} sample{'s' if n_out != 1 else ''} beyond ±{lim:.3g} clipped"
                f" (largest {y[i]:+.3g} m/s²)", transform=ax.transAxes, fontsize=7, color="C3")


def carbody(outcome, path: Path) -> bool:
    rec, p = outcome.recording, outcome.plan
    t = rec.t[: rec.n]
    show = _cars_to_show(outcome)
    fig, axes = plt.subplots(2, len(show), sharex=True, figsize=(6.5 * len(show), 6.2), squeeze=False)
    for col, i in enumerate(show):
        d, cp = _body(outcome, i), p.cars[i]
        keep = (t >= cp.window[0]) & (t < cp.window[1])
        ax = axes[0, col]
        ax.axvspan(*cp.window, color="0.92", zorder=0, label="on the tunnel (comfort window)")
        for name, colour in (("body.az", "C0"), ("body.az_front", "C1"), ("body.az_rear", "C2")):
            ax.plot(t, d[name], lw=0.6, color=colour, label=_BODY_LABELS[name])
        top = max(float(np.max(np.abs(d[n]))) for n in ("body.az", "body.az_front", "body.az_rear")) or 1.0
        ax.set_ylim(-1.1 * top, 1.75 * top)   # room for the legend above the record
        ax.set_ylabel("vertical acceleration [m/s²]")
        ax.set_title(f"{cp.label}: vertical (+ up)", fontsize=9, loc="left")
        ax.legend(fontsize=7, loc="upper right", ncol=2)
        ax = axes[1, col]
        ax.axvspan(*cp.window, color="0.92", zorder=0, label="on the tunnel (comfort window)")
        ax.plot(t, d["body.ay"], lw=0.6, color="C3", label=_BODY_LABELS["body.ay"])
        _robust_limits(ax, d["body.ay"], keep)
        ax.set_ylabel("lateral acceleration [m/s²]")
        ax.set_title(f"{cp.label}: lateral (+y)", fontsize=9, loc="left")
        ax.set_xlabel("time t [s]")
        ax.legend(fontsize=7, loc="upper right")
        for a in axes[:, col]:
            a.grid(alpha=0.3)
    fig.suptitle(f"{p.config.run.name}: carbody accelerations ({_subtitle(p)})", fontsize=10)
    fig.tight_layout()
    _save(fig, path)
    return True


def spectra(outcome, path: Path) -> bool:
    rec, p = outcome.recording, outcome.plan
    t = rec.t[: rec.n]
    fs = 1.0 / (t[1] - t[0])
    show = _cars_to_show(outcome)
    irr = p.config.track
    fig, axes = plt.subplots(2, len(show), figsize=(6.5 * len(show), 7.0), squeeze=False)
    for col, i in enumerate(show):
        d, cp = _body(outcome, i), p.cars[i]
        keep = (t >= cp.window[0]) & (t < cp.window[1])
        whole = keep.sum() < 16
        if whole:
            keep = np.ones_like(t, dtype=bool)
        for row, (names, index) in enumerate(((("body.az", "body.az_front", "body.az_rear"), "quality"),
                                              (("body.ay",), "comfort_lateral"))):
            ax = axes[row, col]
            for name, colour in zip(names, ("C0", "C1", "C2") if row == 0 else ("C3",)):
                a = d[name][keep]
                f, amp = line_spectrum(a - a.mean(), fs)
                band = (f >= comfort.SPERLING_BAND[0]) & (f <= min(comfort.SPERLING_BAND[1], fs / 2))
                if not np.any(amp[1:] > 0):
                    ax.text(0.5, 0.5 - 0.08 * len(ax.texts), f"{name}: no motion", transform=ax.transAxes,
                            ha="center")
                    continue
                short = _BODY_LABELS[name].split(" (")[0]
                ax.loglog(f[1:], amp[1:], lw=0.6, color=colour, label=f"{short}: a_i")
                ax.loglog(f[band], amp[band] * comfort.sperling_weighting(f[band], index), lw=1.0, ls="--",
                          color=colour, label=f"{short}: a_i B(f_i)")
            if ax.lines:
                top = max(float(np.max(ln.get_ydata())) for ln in ax.lines)
                # five decades: the lines that matter; room above them for the legend
                ax.set_ylim(top * 1e-5, top * (60 if row == 0 else 3))
            ax.axvspan(comfort.SPERLING_BAND[0], min(comfort.SPERLING_BAND[1], fs / 2), color="0.95", zorder=0,
                       label=f"Sperling band {comfort.SPERLING_BAND[0]:g}-{comfort.SPERLING_BAND[1]:g} Hz")
            if irr.irregularity != "none":
                f0 = abs(cp.speed) / irr.wavelength
                ax.axvline(f0, color="k", ls=":", lw=0.8, label=f"V/gamma0 = {f0:.3g} Hz (irregularity)")
            weighting = {"quality": "ride quality, eq. 3.3",
                         "comfort_lateral": "lateral ride comfort, eq. 3.4 (k = 0.737)"}[index]
            ax.set_title(f"{cp.label}: {'vertical' if row == 0 else 'lateral'}; B(f): {weighting}",
                         fontsize=9, loc="left")
            ax.set_ylabel("amplitude of the spectral line [m/s²]")
            ax.set_xlabel("frequency f [Hz]")
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=6.5, loc="upper right" if row == 0 else "best", ncol=2 if row == 0 else 1,
                      framealpha=0.85)
    w = p.cars[show[0]].window
    fig.suptitle(f"{p.config.run.name}: carbody amplitude spectra over the crossing window"
                 f" ({w[1] - w[0]:.3g} s, resolution {1 / (w[1] - w[0]):.2g} Hz)\n"
                 "solid: spectral line a_i; dashed: Sperling-weighted a_i B(f_i)", fontsize=10)
    fig.tight_layout()
    _save(fig, path)
    return True


def envelopes(outcome, path: Path) -> bool:
    prof = profile_arrays(outcome.final_tunnel)
    qs = [q for q in ports.PROFILE_QUANTITIES if f"{q}_min" in prof and f"{q}_max" in prof]
    if not qs:
        return False
    n = prof[f"{qs[0]}_min"].size
    x = prof["x"] if "x" in prof and prof["x"].size == n else np.linspace(0.0, outcome.plan.length, n)
    titles = {"w_y": ("sway w_y", "+y: with the current"), "w_z": ("heave w_z", "total, + up, static included"),
              "phi": ("twist phi", "about +x"), "M_y": ("bending moment M_y", "of the sway, -EI w_y''"),
              "M_z": ("bending moment M_z", "of the heave, -EI w_z''")}
    fig, axes = plt.subplots(len(qs), 1, sharex=True, figsize=(9, 1.9 * len(qs) + 1.0), squeeze=False)
    for ax, q in zip(axes[:, 0], qs):
        lo, hi = prof[f"{q}_min"], prof[f"{q}_max"]
        scale, unit = 1.0, ports.PROFILE_QUANTITIES[q]
        if unit == "rad":
            scale, unit = _angle_scale(np.concatenate([lo, hi]))
        elif unit == "N.m":
            scale, unit = _moment_scale(np.concatenate([lo, hi]))
        ax.fill_between(x, lo * scale, hi * scale, alpha=0.35, color="C0", label="envelope (min to max over the run)")
        ax.plot(x, lo * scale, lw=0.6, color="C0")
        ax.plot(x, hi * scale, lw=0.6, color="C0")
        if q in prof and prof[q].size == n:
            ax.plot(x, prof[q] * scale, lw=0.9, color="k", label="at the end of the run")
        ax.axhline(0.0, color="0.5", lw=0.5)
        name, note = titles[q]
        ax.set_ylabel(f"{name.split()[-1]} [{unit}]")
        ax.set_title(f"{name} ({note})", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("position along the tunnel x [m]")
    p = outcome.plan
    fig.suptitle(f"{p.config.run.name}: envelopes along the tunnel from the {n} profile stations\n{_subtitle(p)}",
                 fontsize=10)
    fig.tight_layout()
    _save(fig, path)
    return True


def all_plots(outcome, folder: Path) -> list[str]:
    """Every plot the run has data for; returns the names written."""
    written = []
    for name, fn in (("midspan", midspan), ("carbody", carbody), ("spectra", spectra), ("envelopes", envelopes)):
        if fn(outcome, folder / f"{name}.png"):
            written.append(f"{name}.png")
    return written
