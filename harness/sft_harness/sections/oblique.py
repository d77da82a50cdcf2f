"""The ``oblique`` study's section (studies/oblique.toml): the wave direction.

Regular waves of LC8's and LC7's storms from beam (90 deg) to head seas (0 deg), one car
at 100 m/s. The midspan amplitudes relative to the beam sea are set beside two closed
forms from the runs' calculated parameters: the infinite beam on an elastic foundation
under a load travelling along it with the wavenumber ``k cos(beta)``, and the first
mode's modal-force factor.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from .base import Context, Section
from . import common as cm
from .beyond import (THESIS_SWAY_OSC, calc, car_speed, midspan_amplitudes, min_tension, sea_state,
                     steady_from, tunnel_length, wet_mass, with_values)

#: Smallest response relative to the beam sea at which the closed form is compared (below
#: it the midspan half range is a fraction of a millimetre, at the level of the monitor's
#: residual motions)
RATIO_FLOOR = 0.02

#: (direction, figures) of the cases of one sea state, keyed by (H, T)
Rows = dict[tuple[float, float], list[tuple[Any, dict[str, Any]]]]


# --------------------------------------------------------------------------------------
# Closed forms from a case's calculated parameters
# --------------------------------------------------------------------------------------


def oblique_closed_forms(c, beta_deg: float) -> dict[str, float] | None:
    """Closed forms from a case's calculated parameters for the amplitude at direction
    beta relative to the beam sea: the infinite beam on the smeared cable foundation under
    the travelling load q e^{i(kappa x - omega t)}, kappa = k cos(beta),
    w = q / (k_f - m omega² + EI kappa⁴) (sway: the load also scales with sin beta), and the
    first mode's modal-force factor |int_0^L sin(pi x/L) e^{i kappa x} dx| / (2L/pi)."""
    EI = calc(c, "section.EI")
    m = wet_mass(c)
    lam = calc(c, "morison.wavelength")
    kfy, kfz = calc(c, "foundation.kf_y"), calc(c, "foundation.kf_z")
    T = float(c.tunnel_param("waves.period", 8.0))
    if not (EI and m and lam and kfy and kfz):
        return None
    L = tunnel_length(c)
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
            "encounter_hz": abs(2 * math.pi / T - abs(car_speed(c) or 0.0) * kap) / (2 * math.pi)}


def _crossover(c) -> tuple[float, float] | None:
    """The wave directions (deg) below which EI (k cos beta)^4 exceeds k_f in sway and heave."""
    EI, lam = calc(c, "section.EI"), calc(c, "morison.wavelength")
    kfy, kfz = calc(c, "foundation.kf_y"), calc(c, "foundation.kf_z")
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
    fs = [calc(c, f"sway.frequency_wet[{i}]") for i in (1, 2, 3)]
    kf = calc(c, "foundation.kf_y")
    m = wet_mass(c)
    if None in fs or not kf or not m:
        return ""
    return (f" (the first sway modes at {fs[0]:.3f}, {fs[1]:.3f}, {fs[2]:.3f} Hz against the smeared cables'"
            f" sqrt(k_f/m)/2pi = {math.sqrt(kf / m) / (2 * math.pi):.3f} Hz)")


# --------------------------------------------------------------------------------------
# The figures of every case
# --------------------------------------------------------------------------------------


def _quiet_from(ctx: Context, c) -> float:
    """Start of the steady state without the cars: 5 s after the last car has left, where
    at least one wave period of record follows; otherwise steady_from. (The car's own dip
    of a few mm would mask the small responses of the oblique seas.)"""
    ends = [w[1] for w in (v.window_s for v in c.figures.cars.values()) if w]
    t_end = cm._num(c.figures.duration_s)
    period = float(c.tunnel_param("waves.period", 8.0))
    if ends and t_end is not None and max(ends) + 5.0 + period <= t_end:
        return max(max(ends) + 5.0, steady_from(ctx, c))
    return steady_from(ctx, c)


def _at(items: list[tuple[Any, dict[str, Any]]], direction: float) -> dict[str, Any] | None:
    """The figures of the case at one wave direction, or None."""
    return next((d for _, d in items if abs(d["direction"] - direction) < 1e-9), None)


def oblique_rows(ctx: Context) -> Rows:
    """Per sea state (H, T), the regular-wave cases sorted from beam to head seas with
    their figures (amplitudes, ratios to the beam sea, closed forms)."""
    out: Rows = {}
    for c in ctx.ok:
        ty, h, t = sea_state(c)
        if ty != 1:
            continue
        t0 = _quiet_from(ctx, c)
        d: dict[str, Any] = {"direction": float(c.tunnel_param("waves.direction_deg", 90.0)), "H": h, "T": t,
                             "t0": t0}
        d.update(midspan_amplitudes(c, t0))
        for key in ("W_quality_az_centre", "W_comfort_lateral_ay_centre", "n_mv", "msdv_iso", "wf_rms_lateral"):
            d[key] = cm.value(c, f"car.{key}")
        d["tension_min"] = min_tension(c)
        d["closed"] = oblique_closed_forms(c, d["direction"])
        out.setdefault((h, t), []).append((c, d))
    for items in out.values():
        items.sort(key=lambda x: -x[1]["direction"])
        beam = _at(items, 90.0)
        for _, d in items:
            for q in ("w_y", "w_z"):
                d[f"{q}_ratio"] = (d[q] / beam[q]) if beam and beam[q] and d[q] is not None else None
    return out


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------


def build(ctx: Context) -> Section:
    sec = Section(title="Oblique seas: the wave direction from beam to head seas")
    rows = oblique_rows(ctx)
    sec.intro = _intro(rows)
    if not rows:
        sec.answers.append("No regular-wave case has finished.")
        return sec
    sec.tables.append(("Midspan amplitudes, closed forms and comfort per direction", _TABLE_HEAD, _table_rows(rows)))
    _figures(sec, ctx.figdir, rows)
    for (h, t), items in rows.items():
        sec.comparison.extend(_comparison_rows(h, t, items))
    sec.answers.append(_response_answer(rows))
    sec.answers.extend(_car_answer(rows))
    sec.findings = _findings(rows)
    return sec


def _intro(rows: Rows) -> str:
    t0 = min((d['t0'] for items in rows.values() for _, d in items), default=None)
    return (
        "Regular waves of LC8 (H 4.5 m, T 12 s) and LC7 (H 5 m, T 8 s) with the 1.5 m/s current, the wave direction"
        " `waves.direction_deg` (the direction of travel from the +x axis: 90 deg is the beam sea of the thesis, every"
        " section in phase; 0 deg runs along the tunnel) swept down to 0, one car at 100 m/s on track 1 (+x, with the"
        " waves' along-tunnel component). Only the across-tunnel orbital velocity loads the tube in sway"
        " (u_h sin beta); the vertical one loads it in heave at every direction; the phase varies along the tunnel"
        " as k cos(beta) x. Amplitudes are half the range of the midspan motion over the steady state after the car"
        f" has left (from {cm.f(t0, '.0f')} s"
        " on; the car's own dip of a few mm would otherwise mask the small responses of the oblique seas).")


# ---------------- table

_TABLE_HEAD = ["case", "direction [deg]", "lambda_x = lambda / cos beta [m]", "sway ± [m]", "sway / beam",
               "closed form (beam on foundation)", "first-mode factor x sin beta", "heave ± [m]", "heave / beam",
               "closed form", "largest |a_y| [m/s²]", "largest |a_z| [m/s²]", "envelope max |w_y| [m]",
               "car encounter frequency [Hz]", "W_y lateral comfort", "W_z ride quality", "N_MV",
               "smallest tension [MN]"]


def _table_rows(rows: Rows) -> list[list[str]]:
    out = []
    for items in rows.values():
        for c, d in items:
            cf = d["closed"] or {}
            lam_x = "inf" if cf.get("lambda_x") == math.inf else cm.f(cf.get("lambda_x"), ".0f")
            out.append([c.label, f"{d['direction']:g}", lam_x, cm.f(d["w_y"], ".4f"), cm.f(d["w_y_ratio"], ".3f"),
                        cm.f(cf.get("sway_beam"), ".3f"),
                        cm.f(cf.get("sway_mode1"), ".3f"), cm.f(d["w_z"], ".4f"), cm.f(d["w_z_ratio"], ".3f"),
                        cm.f(cf.get("heave_beam"), ".3f"), cm.f(d["a_y"], ".3f"), cm.f(d["a_z"], ".3f"),
                        cm.f(d["env_w_y"], ".4f"), cm.f(cf.get("encounter_hz"), ".3f"),
                        cm.f(d["W_comfort_lateral_ay_centre"], ".3f"), cm.f(d["W_quality_az_centre"], ".3f"),
                        cm.f(d["n_mv"], ".3f"),
                        cm.f(None if d["tension_min"] is None else d["tension_min"] * 1e-6, ".3f")])
    return out


# ---------------- figures


def _ratio_figure(path: Path, rows: Rows) -> Path | None:
    """Midspan sway and heave relative to the beam sea against the direction, with both closed forms."""
    if not rows:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, 2, figsize=(13.2, 4.6), squeeze=False)
    betas = np.linspace(0.0, 90.0, 181)
    for si, ((h, t), items) in enumerate(rows.items()):
        col = f"C{si}"
        c0 = items[0][0]
        dirs = [d["direction"] for _, d in items]
        lam = calc(c0, "morison.wavelength")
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


#: The direction axis value as a legend label, however it was written (60 or 60.0)
_DIRECTION_NAMES = {f"{b:g}": f"{b:g} deg" for b in range(0, 91)} | {f"{float(b)}": f"{b:g} deg" for b in range(0, 91)}


def _figures(sec: Section, fd: Path, rows: Rows) -> None:
    sec.figure(_ratio_figure(fd / "oblique_ratio.png", rows),
               "Midspan sway and heave oscillation relative to the beam sea against the wave direction (points), with"
               " two closed forms from the runs' calculated parameters (EI, foundation stiffness k_f, wet mass,"
               " wavelength): the infinite beam on the smeared cable foundation under the load travelling with"
               " kappa = k cos(beta), (k_f - m omega²) / (k_f - m omega² + EI kappa⁴) (times sin beta in sway;"
               " solid),"
               " and the first mode's modal-force factor (dotted).")
    proxies = [with_values(c, direction=d["direction"], sea=f"H {h:g} m, T {t:g} s")
               for (h, t), items in rows.items() for c, d in items]
    sec.figure(cm.sweep_figure(proxies, fd / "oblique_comfort.png", x="direction",
                               y=["car.W_comfort_lateral_ay_centre", "car.W_quality_az_centre", "car.n_mv"],
                               ylabels=["W_y lateral comfort", "W_z ride quality", "N_MV"], series="sea",
                               xlabel="wave direction [deg] (90: beam sea)", ylabel="comfort index [-]",
                               title="The car's comfort against the wave direction (100 m/s)"),
               "The car's Sperling lateral comfort and vertical ride quality (cm/s² scale) and N_MV against the wave"
               " direction.")
    # the time histories and envelopes: 90, 60, 30 and 0 deg of the first sea state only
    sel = [p for p in proxies if p.values["sea"].startswith(f"H {next(iter(rows))[0]:g} m")
           and p.values["direction"] in (90.0, 60.0, 30.0, 0.0)]
    _direction_figures(sec, fd, sel)


def _direction_figures(sec: Section, fd: Path, sel: list) -> None:
    """Time histories and envelopes along the tunnel of a few directions."""
    sec.figure(cm.time_figure(sel, fd / "oblique_time.png",
                              quantities=[("midspan.w_y", "midspan sway, from the start [m]", 1.0),
                                          ("midspan.w_z", "midspan heave, from the static heave [m]", 1.0)],
                              series="direction", dynamic=True, names=_DIRECTION_NAMES,
                              title=f"Midspan time histories in {sel[0].values['sea'] if sel else ''}"
                                    " seas of several directions"),
               "Midspan sway and heave from the static equilibrium for 90, 60, 30 and 0 deg (grey: the car on the"
               " tunnel).")
    sec.figure(cm.envelope_figure(sel, fd / "oblique_envelopes.png",
                                  quantities=[("w_y", "sway envelope, from the static shape [m]", 1.0),
                                              ("w_z", "heave envelope, from the static shape [m]", 1.0)],
                                  series="direction", names=_DIRECTION_NAMES,
                                  title="Envelopes along the tunnel for several directions"),
               "Largest and smallest sway and heave along the tunnel (41 profile stations) from the static shape:"
               " in an oblique sea the response is a wave running along the tunnel with about the same amplitude"
               " everywhere away from the shores.")


# ---------------- comparison with the thesis


def _comparison_rows(h: float, t: float, items: list[tuple[Any, dict[str, Any]]]) -> list[list[str]]:
    """The design wave direction and the beam sea's sway against the thesis (none without a beam sea)."""
    beam, d60, d0 = _at(items, 90.0), _at(items, 60.0), _at(items, 0.0)
    if beam is None:
        return []
    worst_y = max(items, key=lambda x: x[1]["w_y"] or 0.0)[1]
    worst_z = max(items, key=lambda x: x[1]["w_z"] or 0.0)[1]
    direction_row = [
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
        f" {_closed(d60, 'EI_kappa4_over_kf_y') or 0:.2g}"
        " times the cables' sway stiffness at 60 deg; sway also loses sin beta of its load. The first mode's"
        " modal-force factor does not govern the midspan, which many modes carry (see the"
        " answers)."]
    sway_row = [
        f"midspan sway oscillation, beam sea H {h:g} m, T {t:g} s + 1.5 m/s",
        f"within ± {THESIS_SWAY_OSC:g} m (Sections 7.2, 8.1)", f"± {beam['w_y']:.4f} m",
        cm.pct(beam["w_y"], THESIS_SWAY_OSC),
        "the load-case study's difference: the first sway mode is 3.8 % below Table 5.5 (docs/tunnel-model.md"
        " difference 1) and the response is quasi-static; the inertia coefficient 1 + C_a = 2 sets the force."]
    return [direction_row, sway_row]


# ---------------- answers


def _closed_form_deviation(items: list[tuple[Any, dict[str, Any]]], q: str, key: str) -> list[float]:
    """|simulated ratio - beam-on-foundation ratio| / closed form, over the oblique directions
    whose response is large enough to measure (RATIO_FLOOR)."""
    return [abs(d[f"{q}_ratio"] - d["closed"][key]) / max(d["closed"][key], 1e-12)
            for _, d in items if d[f"{q}_ratio"] is not None and d["closed"] and d[f"{q}_ratio"] >= RATIO_FLOOR
            and d["direction"] < 90.0]


def _sea_answer(h: float, t: float, items: list[tuple[Any, dict[str, Any]]]) -> str:
    """One sea state's ratios to the beam sea and how well the closed forms follow them."""
    c0 = items[0][0]
    lam = calc(c0, "morison.wavelength")
    dev = _closed_form_deviation(items, "w_y", "sway_beam")
    devz = _closed_form_deviation(items, "w_z", "heave_beam")
    cross = _crossover(c0)
    d75 = _at(items, 75.0)
    return (
        f"H {h:g} m, T {t:g} s (lambda {cm.f(lam, '.0f')} m): "
        + ", ".join(f"{d['direction']:g} deg sway x {cm.f(d['w_y_ratio'], '.3f')} / heave x"
                    f" {cm.f(d['w_z_ratio'], '.3f')}"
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


def _response_answer(rows: Rows) -> str:
    """Why the response falls with obliquity, then every sea state's numbers."""
    return (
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
        " keeps its full vertical orbital load at every direction and falls only by the bending term. "
        + " ".join(_sea_answer(h, t, items) for (h, t), items in rows.items()))


def _car_answer(rows: Rows) -> list[str]:
    """The car's comfort against the direction (no answer without the car's figures)."""
    com = []
    for (h, t), items in rows.items():
        beam = _at(items, 90.0)
        rest = [d for _, d in items if d["direction"] <= 45.0]
        qz = [d["W_quality_az_centre"] for _, d in items if d["W_quality_az_centre"] is not None]
        nm = [d["n_mv"] for _, d in items if d["n_mv"] is not None]
        ly = [d["W_comfort_lateral_ay_centre"] for d in rest if d["W_comfort_lateral_ay_centre"] is not None]
        if beam and qz and nm and ly and beam["W_comfort_lateral_ay_centre"] is not None:
            com.append(f"H {h:g} m, T {t:g} s: lateral comfort {beam['W_comfort_lateral_ay_centre']:.3f} in the beam"
                       f" sea, {min(ly):.3f} - {max(ly):.3f} at 45 deg and below; ride quality {min(qz):.3f} -"
                       f" {max(qz):.3f} and N_MV {min(nm):.3f} - {max(nm):.3f} at every direction")
    if not com:
        return []
    return [
        "The car: only its lateral comfort follows the direction. " + "; ".join(com) + ". The vertical index is"
        " the rail irregularity's; the lateral one is mostly the shore-joint impulses', whose size is the"
        " tunnel's sway slope at the hinge when the wheels cross it (docs/harness.md, known limits): it falls"
        " with the wave's sway, down to the floor that the mean current's static sway (the same at every"
        " direction) leaves. The car meets an oblique wave at the encounter frequency |omega - V k cos beta| / 2 pi"
        " (table), still far below Sperling's band."]


_FINDING_KEYS = ("w_y", "w_z", "w_y_ratio", "w_z_ratio", "a_y", "a_z", "W_comfort_lateral_ay_centre",
                 "W_quality_az_centre", "n_mv")


def _closed(d: dict[str, Any] | None, key: str) -> float | None:
    """A closed form of a direction's row (None without the row or its closed forms)."""
    cf = d["closed"] if d else None
    return cf[key] if cf else None


def _findings(rows: Rows) -> dict[str, Any]:
    return {f"H {h:g} m, T {t:g} s": {f"{d['direction']:g}": {k: d[k] for k in _FINDING_KEYS}
                                      | {"closed_sway": _closed(d, "sway_beam"), "closed_heave": _closed(d, "heave_beam")}
                                      for _, d in items} for (h, t), items in rows.items()}
