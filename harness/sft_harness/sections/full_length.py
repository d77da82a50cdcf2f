"""The ``full_length`` study's section (studies/full_length.toml): the full-length crossing.

1 to 30 km tunnels with the same cable pattern and 10 modes per km, one car and the 8-car
train over the whole length in LC8: the cost (wall time, real-time factor), the first
natural frequencies against the smeared foundation's closed form, the midspan motion and
the comfort over the full crossing.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from .base import Context, Section
from . import common as cm
from ..thesis_claims import CLAIMS
from .beyond import (F, TABLE_6_4_SINGLE, THESIS_HEAVE_OSC, THESIS_SWAY_OSC, calc, car_labels, midspan_amplitudes,
                     min_tension, steady_from, tunnel_length, wet_mass, with_values, worst_car)

#: Table 5.5: first wet sway and heave frequencies of the 1 km tunnel (Hz)
TABLE_5_5_F1 = {"sway": CLAIMS.value("model.table_5_5_sway_wet")[0],
                "heave": CLAIMS.value("model.table_5_5_heave_wet")[0]}

Row = dict[str, Any]


# --------------------------------------------------------------------------------------
# The figures of every case
# --------------------------------------------------------------------------------------


def _foundation(c, L: float) -> Row:
    """Per field the smeared cables' k_f and what it sets: the limit sqrt(k_f/m)/2pi, the first
    mode sqrt((k_f + EI (pi/L)⁴)/m)/2pi, and the shores' reach at midspan under a uniform load."""
    d: Row = {}
    EI = calc(c, "section.EI")
    m = wet_mass(c)
    for f, kf in (("sway", calc(c, "foundation.kf_y")), ("heave", calc(c, "foundation.kf_z"))):
        d[f"kf_{f}"] = kf
        if kf and m and EI:
            d[f"f_inf_{f}"] = math.sqrt(kf / m) / (2 * math.pi)
            d[f"f_boef1_{f}"] = math.sqrt((kf + EI * (math.pi / L) ** 4) / m) / (2 * math.pi)
            # uniform load on a beam on an elastic foundation hinged at both shores: at midspan
            # w / (q / k_f) = 1 - 2 exp(-b L/2) cos(b L/2), b = (k_f / 4 EI)^(1/4)
            b = (kf / (4.0 * EI)) ** 0.25
            d[f"end_factor_{f}"] = 1.0 - 2.0 * math.exp(-b * L / 2) * math.cos(b * L / 2)
            d[f"decay_length_{f}"] = 1.0 / b
    return d


def full_length_rows(ctx: Context) -> list[Row]:
    """Per case its cost, frequencies, foundation closed forms, midspan motion and worst car's
    comfort; sorted with the mode variants last, then by cars and length."""
    out = []
    for c in ctx.ok:
        L = tunnel_length(c)
        d: Row = {"case": c, "L": L, "modes": int(c.tunnel_param("tunnel.n_modes_y", 10)),
                  "cars": len(car_labels(c)), "wall": None if c.wall_s is None else float(c.wall_s),
                  "sim_wall": cm._num(c.figures.sim_wall_s),
                  "duration": cm._num(c.figures.duration_s),
                  "realtime": cm._num(c.figures.realtime_ratio),
                  "linalg": cm._calculated(c, tunnel=True).get("solver.linear_algebra_used"),
                  "variant": c.group == "variant"}
        for f in ("sway", "heave"):
            d[f"f1_{f}"] = calc(c, f"{f}.frequency_wet[1]")
            d[f"f10_{f}"] = calc(c, f"{f}.frequency_wet[10]")
        d.update(_foundation(c, L))
        d.update(midspan_amplitudes(c, steady_from(ctx, c)))
        w = cm.window(c)
        d["window"] = None if w is None else w[1] - w[0]
        for key in ("W_quality_az_centre", "W_comfort_vertical_az_centre", "W_comfort_lateral_ay_centre", "n_mv",
                    "msdv_iso", "wf_rms_lateral", "wf_rms_vertical", "W_quality_az_centre_thesis"):
            d[key] = worst_car(c, key)
        d["tension_min"] = min_tension(c)
        d["T"] = float(c.tunnel_param("waves.period", 12.0))
        out.append(d)
    out.sort(key=lambda d: (d["variant"], d["cars"], d["L"]))
    return out


def _single_car(rows: list[Row]) -> list[Row]:
    """The one-car runs of every length (not the mode variants), shortest first."""
    return [d for d in rows if d["cars"] == 1 and not d["variant"]]


# --------------------------------------------------------------------------------------
# Closed forms and small numbers for the text
# --------------------------------------------------------------------------------------


def _deep_wavelength(f: float | None) -> float | None:
    """Deep-water wavelength g / (2 pi f²) of a wave of frequency f (Hz)."""
    return None if not f else 9.81 / (2 * math.pi * f * f)


def _decay_at_axis(c, f: float | None) -> float | None:
    """exp(-k d) of a deep-water wave of frequency f at the tunnel's axis depth d."""
    lam = _deep_wavelength(f)
    d = float(c.tunnel_param("tunnel.axis_depth", 30.0))
    return None if not lam else math.exp(-2 * math.pi / lam * d)


def _ratio(a: float | None, b: float | None) -> float | None:
    return a / b if a is not None and b else None


def _msdv_fit(rows: list[Row]) -> str:
    """MSDV² = a T + b over the single-car crossings of every length (least squares): sqrt(a)
    is the stationary Wf-weighted rms on the open tunnel, b the dose of the two shore transitions."""
    pts = [(d["window"], d["msdv_iso"] ** 2) for d in _single_car(rows) if d.get("window") and d.get("msdv_iso")]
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


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------

_INTRO = (
    "LC8 (H 4.5 m, T 12 s beam sea + 1.5 m/s current) on tunnels of several lengths with the same cable pattern"
    " (a station every 50 m, vertical and inclined groups alternating) and 10 modes per km in every field (the"
    " thesis' 10 per 1 km: the same shortest modal half-wave, 100 m, the same highest frequency, 2.3 Hz, so the"
    " thesis preset's 5 ms steps and substeps stay valid), one 6-DOF car and the 8-car train at 100 m/s over the"
    " whole length, entering at 25 s (after the 20 s wave ramp). The monitors are at L/4, L/2, 3L/4; the profile"
    " keeps its 41 stations (every L/40). Wall times are this machine's (2 cores, shared with other work while"
    " the study ran).")


def build(ctx: Context) -> Section:
    sec = Section(title="The full-length crossing: 1 to 30 km tunnels", intro=_INTRO)
    rows = full_length_rows(ctx)
    if not rows:
        sec.answers.append("No case has finished.")
        return sec
    sec.tables.append(("Every case (comfort: the worst car over its whole crossing)", _TABLE_HEAD,
                       [_table_row(d) for d in rows]))
    _figures(sec, ctx.figdir, rows)

    base = next((d for d in _single_car(rows) if abs(d["L"] - 1000.0) < 1e-6), None)   # the thesis' 1 km
    long1 = max(_single_car(rows), key=lambda d: d["L"], default=None)                 # the longest, one car
    longest = max((d for d in rows if not d["variant"]), key=lambda d: (d["L"], d["cars"]), default=None)
    if longest is not None:
        sec.comparison.append(_length_row(longest))
    if base and long1:
        sec.comparison.extend([_frequency_row(base, long1, f) for f in ("sway", "heave")])
        sec.comparison.append(_wave_frequency_row(long1))
        sec.comparison.extend([_oscillation_row(base, long1, key, f) for key, f in (("w_y", "sway"),
                                                                                    ("w_z", "heave"))])
        sec.comparison.append(_ride_quality_row(base, long1))

    sec.answers.append(_cost_answer(rows))
    if base and long1:
        sec.answers.append(_length_answer(rows, base, long1))
        sec.answers.append(_comfort_answer(rows, base, long1))
    sec.findings = {d["case"].label: {k: v for k, v in d.items() if k != "case"} for d in rows}
    return sec


# ---------------- table

_TABLE_HEAD = ["case", "L [km]", "modes per field", "cars", "linear algebra", "simulated [s]", "co-simulation wall [s]",
               "x real time", "case wall [s]", "first sway / heave frequency [Hz]",
               "sqrt(k_f/m)/2pi sway / heave [Hz]", "midspan sway ± [m]", "heave ± [m]",
               "largest |a_y| / |a_z| [m/s²]", "crossing [s]", "W_z quality", "W_z comfort", "W_y comfort", "N_MV",
               "MSDV_z [m/s^1.5]", "smallest tension [MN]"]


def _table_row(d: Row) -> list[str]:
    return [d["case"].label, f"{d['L'] / 1e3:g}", str(d["modes"]), str(d["cars"]), str(d["linalg"]),
            cm.f(d["duration"], ".1f"), cm.f(d["sim_wall"], ".1f"), cm.f(d["realtime"], ".1f"),
            cm.f(d["wall"], ".1f"), f"{cm.f(d['f1_sway'], '.4f')} / {cm.f(d['f1_heave'], '.4f')}",
            f"{cm.f(d.get('f_inf_sway'), '.4f')} / {cm.f(d.get('f_inf_heave'), '.4f')}",
            cm.f(d["w_y"], ".4f"), cm.f(d["w_z"], ".4f"),
            f"{cm.f(d['a_y'], '.3f')} / {cm.f(d['a_z'], '.3f')}",
            cm.f(d["window"], ".1f"), cm.f(d["W_quality_az_centre"], ".3f"),
            cm.f(d["W_comfort_vertical_az_centre"], ".3f"), cm.f(d["W_comfort_lateral_ay_centre"], ".3f"),
            cm.f(d["n_mv"], ".3f"), cm.f(d["msdv_iso"], ".4f"),
            cm.f(None if d["tension_min"] is None else d["tension_min"] * 1e-6, ".3f")]


# ---------------- figures


def _frequency_panel(ax, rs: list[Row]) -> None:
    """The first frequencies against length, with the smeared foundation's first mode and limit."""
    Ls = np.array([d["L"] for d in rs]) / 1e3
    for f, col in (("sway", "C0"), ("heave", "C1")):
        ax.plot(Ls, [d[f"f1_{f}"] for d in rs], "o", color=col, ms=6, label=f"first wet {f} frequency (calculated)")
        Lx = np.geomspace(Ls.min() * 0.8, Ls.max() * 1.2, 100)
        d0 = rs[-1]
        if d0.get(f"f_inf_{f}") and d0.get(f"f_boef1_{f}"):
            # the closed form's curve over L, with k_f / m and EI / m from the longest run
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


def _cost_panel(ax, rows: list[Row]) -> None:
    """Wall time per simulated second against length, of the co-simulation loop and of the whole case."""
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


def _frequency_figure(path: Path, rows: list[Row]) -> Path | None:
    rs = [d for d in _single_car(rows) if d.get("f1_sway")]
    if not rs:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(1, 2, figsize=(13.0, 4.4), squeeze=False)
    _frequency_panel(axes[0, 0], rs)
    _cost_panel(axes[0, 1], rows)
    fig.suptitle("The full-length crossing: frequencies and cost against the tunnel length", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _envelope_figure(path: Path, rows: list[Row]) -> Path | None:
    """Envelopes along the tunnel against x / L (the common envelope figure plots against x)."""
    rs = _single_car(rows)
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


def _figures(sec: Section, fd: Path, rows: list[Row]) -> None:
    sec.figure(_frequency_figure(fd / "full_length_frequencies.png", rows),
               "Left: the first wet sway and heave frequencies (the FMU's calculated parameters, from the"
               " eigenproblem of the first 40 modes per field) against the length, with the smeared foundation's"
               " first mode sqrt((k_f + EI (pi/L)⁴)/m)/2pi and its limit sqrt(k_f/m)/2pi, and the wave frequencies."
               " Right: wall time per simulated second of the co-simulation loop and of the whole case.")
    prox = [with_values(d["case"], length=f"{d['L'] / 1e3:g} km") for d in _single_car(rows)]
    names = {p.values["length"]: f"L = {p.values['length']}" for p in prox}
    sec.figure(cm.time_figure(prox, fd / "full_length_time.png",
                              quantities=[("midspan.w_y", "midspan sway, from the start [m]", 1.0),
                                          ("midspan.w_z", "midspan heave, from the static heave [m]", 1.0)],
                              series="length", dynamic=True, shade_window=False, names=names,
                              title="Midspan time histories, one car, LC8"),
               "Midspan sway and heave from the static equilibrium for every length: the same quasi-static response to"
               " the beam sea (the car crosses the midspan at 25 s + L/(2V)).")
    sec.figure(cm.spectrum_figure(prox, fd / "full_length_carbody_spectra.png", quantity="car.body.ay",
                                  series="length", span="crossing", kind="amplitude", band=(0.05, 30.0), names=names,
                                  ylabel="amplitude of the lateral carbody acceleration [m/s²]",
                                  title="Lateral carbody acceleration over the whole crossing (amplitude spectrum)"),
               "Amplitude spectra of the carbody's lateral acceleration over each crossing: the wave's sway at 1/T and"
               " the shore-joint impulses' broad band, which a longer crossing spreads over more lines.")
    sec.figure(_envelope_figure(fd / "full_length_envelopes.png", rows),
               "Envelopes of sway and heave from the static shape along the tunnel (x / L): the response is uniform"
               " away from the shores at every length.")


# ---------------- comparison with the thesis


def _length_row(longest: Row) -> list[str]:
    return [
        "tunnel length simulated",
        "1 km, 'to limit the computational time' (Sections 1.7, 5.3; the Hainan Strait crossing is 10 km)",
        f"up to {longest['L'] / 1e3:g} km ({longest['modes']} modes per field, {longest['cars']} car(s)):"
        f" {cm.f(longest['sim_wall'], '.0f')} s of co-simulation for {cm.f(longest['duration'], '.0f')} s"
        f" simulated ({cm.f(longest['realtime'], '.1f')} x real time), {cm.f(longest['wall'], '.0f')} s for the"
        " whole case",
        f"{longest['L'] / 1e3:g} x longer",
        "the modal model's cost grows about linearly with the modes (DST-based operator and preconditioned CG"
        " beyond 210 unknowns, docs/tunnel-model.md): 10 modes per km keep the resolution of the thesis' 1 km"
        " model, so the cost per simulated second grows with L and the crossing time with L again."]


def _frequency_row(base: Row, long1: Row, f: str) -> list[str]:
    # the FMU's smeared k_f counts 9 vertical and 10 inclined groups on 1 km, one of each per 100 m on a long tunnel
    kf_differs = abs((_ratio(base.get(f"kf_{f}"), long1.get(f"kf_{f}")) or 1.0) - 1.0) > 0.01
    return [
        f"first wet {f} frequency: 1 km and the full length",
        f"{TABLE_5_5_F1[f]} Hz at 1 km (Table 5.5); 'will reduce with the increase of the length'"
        " (Section 8.2)",
        f"{cm.f(base[f'f1_{f}'], '.4f')} Hz at 1 km, {cm.f(long1[f'f1_{f}'], '.4f')} Hz at"
        f" {long1['L'] / 1e3:g} km; limit sqrt(k_f/m)/2pi = {cm.f(long1.get(f'f_inf_{f}'), '.4f')} Hz",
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
           if kf_differs else "")]


def _wave_frequency_row(long1: Row) -> list[str]:
    fw = 1.0 / long1["T"]
    return [
        "the wave frequencies against the tunnel's at full length",
        "'the environmental conditions might be characterised by the same range of frequencies' (Section 8.2)",
        f"first sway frequency {cm.f(long1['f1_sway'], '.4f')} Hz at {long1['L'] / 1e3:g} km against the wave's"
        f" {fw:.4f} Hz (LC8) and 0.125 Hz (T 8 s): {long1['f1_sway'] / fw:.2f} and {long1['f1_sway'] / 0.125:.2f}"
        " times above",
        "not confirmed",
        f"the frequencies cannot fall below sqrt(k_f/m)/2pi ({cm.f(long1.get('f_inf_sway'), '.2f')} Hz in sway),"
        " which the cables fix whatever the length: the sea states of Table 5.8 stay quasi-static. Longer-period"
        " seas (swell) only widen the gap; waves at the tunnel's frequency (the thesis' third recommendation,"
        f" Section 8.2) are {cm.f(_deep_wavelength(long1.get('f1_sway')), '.0f')} m long in deep water and decay"
        f" to {cm.f(_decay_at_axis(long1['case'], long1.get('f1_sway')), '.1e')} of their surface kinematics at the"
        " axis depth: only a softer mooring (fewer or longer cables) would bring the two together."]


def _oscillation_row(base: Row, long1: Row, key: str, f: str) -> list[str]:
    word = f"midspan {f} oscillation"
    thesis = THESIS_SWAY_OSC if key == "w_y" else THESIS_HEAVE_OSC
    e1, eL = base.get(f"end_factor_{f}"), long1.get(f"end_factor_{f}")
    pred = (e1 / eL) if e1 and eL else None
    return [
        f"{word}, LC8, full length",
        f"± {thesis:g} m at 1 km (Section 8.1)",
        f"± {cm.f(base[key], '.4f')} m at 1 km, ± {cm.f(long1[key], '.4f')} m at {long1['L'] / 1e3:g} km"
        f" (1 km / full length {cm.f(base[key] / long1[key] if base[key] and long1[key] else None, '.3f')};"
        f" closed form {cm.f(pred, '.3f')})",
        f"{cm.pct(long1[key], base[key])} of 1 km",
        "the beam sea loads every section in phase and the tunnel answers quasi-statically, as a beam on the"
        " cables' elastic foundation hinged at the shores under a uniform load: at midspan"
        " w = q / k_f (1 - 2 e^(-b L/2) cos(b L/2)), b = (k_f / 4 EI)^(1/4) (decay length 1/b ="
        f" {cm.f(base.get(f'decay_length_{f}'), '.0f')} m). At 1 km the shores' decaying oscillation still"
        f" reaches the midspan (factor {cm.f(e1, '.3f')}); the full length has none ({cm.f(eL, '.3f')}). The"
        " 1 km difference from the thesis is the load-case study's."]


def _ride_quality_row(base: Row, long1: Row) -> list[str]:
    q1, qL = base.get("W_quality_az_centre_thesis"), long1.get("W_quality_az_centre_thesis")
    return [
        "Sperling ride quality over the crossing, single car, LC8, 100 m/s (thesis units, m/s²)",
        f"{TABLE_6_4_SINGLE[0]} at 1 km (Table 6.4)",
        f"{cm.f(q1, '.4f')} at 1 km, {cm.f(qL, '.4f')} over {long1['L'] / 1e3:g} km"
        f" ({cm.f(long1['window'], '.0f')} s); lateral comfort (cm/s² scale)"
        f" {cm.f(base['W_comfort_lateral_ay_centre'], '.3f')}"
        f" -> {cm.f(long1['W_comfort_lateral_ay_centre'], '.3f')}",
        f"{cm.pct(q1, TABLE_6_4_SINGLE[0])} (1 km vs thesis); {cm.pct(qL, q1)} (full length vs 1 km)",
        "the vertical index is the rail irregularity's stationary 1 Hz line, the same over any length (the 1 km"
        f" difference is the load-case study's: m/s² units, {F:.3f} times below Sperling's scale, carbody mass,"
        " rail datum); the lateral index falls because the two shore-joint impulses (docs/harness.md, known"
        " limits) are spread over a longer crossing."]


# ---------------- answers


def _cost_answer(rows: list[Row]) -> str:
    cost = "; ".join(f"{d['L'] / 1e3:g} km / {d['modes']} modes / {d['cars']} car(s):"
                     f" {cm.f(d['sim_wall'], '.1f')} s co-simulation ({cm.f(d['realtime'], '.1f')} x real time),"
                     f" {cm.f(d['wall'], '.0f')} s the whole case"
                     for d in rows if not d["variant"])
    return f"Cost on this machine (2 shared cores): {cost}."


def _modes_note(rows: list[Row]) -> str:
    """What halving the modes changes (the mode variant against the same length's run), or ""."""
    var = next((d for d in rows if d["variant"]), None)
    same_L = next((d for d in _single_car(rows) if var and d["L"] == var["L"]), None)
    if not (var and same_L):
        return ""
    return (f" Modes: halving them at {var['L'] / 1e3:g} km ({var['modes']} per field) changes the midspan sway by"
            f" {cm.pct(var['w_y'], same_L['w_y'])}, the heave by {cm.pct(var['w_z'], same_L['w_z'])} and the car's"
            f" ride quality by {cm.pct(var['W_quality_az_centre'], same_L['W_quality_az_centre'])}, but the smallest"
            f" cable tension by {cm.pct(var['tension_min'], same_L['tension_min'])}: the midspan motion is carried"
            " by long modes, the individual cables' tensions need the shape between stations 50 m apart, which 5"
            " modes per km (shortest half-wave 200 m) do not resolve.")


def _length_answer(rows: list[Row], base: Row, long1: Row) -> str:
    return (
        "What the length changes. The first natural frequencies barely move: sway"
        f" {cm.f(base['f1_sway'], '.4f')} -> {cm.f(long1['f1_sway'], '.4f')} Hz, heave"
        f" {cm.f(base['f1_heave'], '.4f')} -> {cm.f(long1['f1_heave'], '.4f')} Hz"
        f" from 1 to {long1['L'] / 1e3:g} km, against the smeared foundation's limits"
        f" {cm.f(long1.get('f_inf_sway'), '.4f')} / {cm.f(long1.get('f_inf_heave'), '.4f')} Hz: the cables, not the"
        " span, set them; what grows with length is the modal density (the first ten modes of each field lie"
        f" within {cm.f(long1.get('f10_sway'), '.4f')} / {cm.f(long1.get('f10_heave'), '.4f')} Hz at"
        f" {long1['L'] / 1e3:g} km). So the waves stay far below resonance and the midspan motion is the same up"
        f" to the shores' reach: sway ± {cm.f(base['w_y'], '.4f')} m at 1 km against"
        f" ± {cm.f(long1['w_y'], '.4f')} m"
        f" (x {cm.f(_ratio(base['w_y'], long1['w_y']), '.3f')}; the hinged"
        " shores' decaying oscillation, 1 - 2 e^(-b L/2) cos(b L/2) with b = (k_f / 4 EI)^(1/4), gives x"
        f" {cm.f(_ratio(base.get('end_factor_sway'), long1.get('end_factor_sway')), '.3f')}),"
        f" heave ± {cm.f(base['w_z'], '.4f')} against ± {cm.f(long1['w_z'], '.4f')} m. The thesis' expectation"
        " that a full-length tunnel would bring its natural frequencies into the waves' range does not hold for a"
        " cable-moored tube; it would for a self-bearing one without anchoring (Fig. 1.7.d), whose stiffness the"
        " span sets."
        + _modes_note(rows))


def _comfort_answer(rows: list[Row], base: Row, long1: Row) -> str:
    msdv_ratio = (long1["msdv_iso"] / base["msdv_iso"]) if base.get("msdv_iso") and long1.get("msdv_iso") else None
    win = (long1["window"] / base["window"]) if base.get("window") and long1.get("window") else None
    return (
        f"Comfort over the full crossing ({cm.f(long1['window'], '.0f')} s against"
        f" {cm.f(base['window'], '.0f')} s):"
        f" ride quality {cm.f(base['W_quality_az_centre'], '.3f')} -> {cm.f(long1['W_quality_az_centre'], '.3f')},"
        f" lateral comfort {cm.f(base['W_comfort_lateral_ay_centre'], '.3f')} ->"
        f" {cm.f(long1['W_comfort_lateral_ay_centre'], '.3f')}, N_MV {cm.f(base['n_mv'], '.3f')} ->"
        f" {cm.f(long1['n_mv'], '.3f')} (Sperling on the cm/s² scale). The indices that average over the crossing"
        " stay put or fall (the lateral one: the shore-joint impulses weigh less in a longer record); the motion"
        f" dose grows: ISO 2631-1's MSDV_z {cm.f(base['msdv_iso'], '.4f')} -> {cm.f(long1['msdv_iso'], '.4f')}"
        f" m/s^1.5 (x {cm.f(msdv_ratio, '.2f')}; a stationary motion would give sqrt(T_L / T_1km) ="
        f" {cm.f(math.sqrt(win) if win else None, '.2f')})" + _msdv_fit(rows)
        + ", far below any motion-sickness concern.")
