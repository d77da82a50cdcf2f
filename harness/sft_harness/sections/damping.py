"""Thesis Section 6.7, Table 6.3, Figs. 6.15 and 6.16: the suspension damping ratios.

Two sweeps (groups ``primary`` and ``secondary``) of the damping ratio (axis ``zeta``,
eq. 6.5) at two speeds (axis ``run``: 50 m/s with gamma0 = 50 m, 100 m/s with 100 m,
both forcing at 1 Hz), the other suspension at Table 5.10's damping.
"""

from __future__ import annotations

from .base import Context, Section
from . import common
from ..study_summary import THESIS_SPERLING_FACTOR
from ..thesis_claims import CLAIMS

POSITIONS = (("centre", "carbody centre"), ("front", "above the front bogie"), ("rear", "above the rear bogie"))
THESIS_DROP_10X = CLAIMS.value("damping.drop_10x")  # "... 10 times the damping ... a reduction of around 50%"


def _sel(cases, group, run):
    return sorted([c for c in cases if c.ok and c.group == group and c.values.get("speed") == run],
                  key=lambda c: c.values["zeta"])


def _at(cases, zeta):
    return next((c for c in cases if abs(c.values["zeta"] - zeta) < 1e-12), None)


def build(ctx: Context) -> Section:
    sec = Section(title="Suspension damping (thesis Section 6.7, Table 6.3, Figs. 6.15, 6.16)")
    cases = [c for c in ctx.cases if c.values.get("zeta") is not None]
    for c in cases:  # the run axis sets (speed, wavelength) together: name it by the speed
        run = c.values.get("run")
        c.values["speed"] = run[0] if isinstance(run, list) else run
    runs = []
    for c in cases:
        if c.values["speed"] not in runs:
            runs.append(c.values["speed"])
    speed_names = {f"{r:g}": f"V = {r:g} m/s, γ0 = {r:g} m" for r in runs}
    zn = {f"{z:g}": f"ζ = {z:g}" for z in (0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)}
    for group, sym in (("primary", "ζs1"), ("secondary", "ζs2")):
        g = [c for c in cases if c.group == group]
        sec.figure(common.spectrum_figure(
            g, ctx.figdir / f"damping_spectra_{group}.png", quantity="car.body.az", series="zeta", panels="speed",
            kind="amplitude", band=(0.2, 20.0), names={**speed_names, **{k: v.replace("ζ", sym) for k, v in zn.items()}},
            ylabel="amplitude of body a_z [m/s²]",
            title=f"Carbody centre acceleration spectra for the {group} damping ratio {sym} (thesis Fig. 6.15)"),
            f"Carbody centre acceleration amplitude spectra over the crossing for each {sym} of Table 6.3, the other"
            " suspension at Table 5.10's damping.")
    for key, name in (("W_quality", "ride quality"), ("W_comfort_vertical", "ride comfort (vertical)")):
        sec.figure(common.sweep_figure(
            cases, ctx.figdir / f"damping_{key}.png", x="zeta",
            y=[f"car.{key}_az_{p}" for p, _ in POSITIONS], ylabels=[n for _, n in POSITIONS], series="speed",
            panels="group", names={**speed_names, "primary": "primary suspension ζs1 varied",
                                   "secondary": "secondary suspension ζs2 varied",
                                   "secondary-52t": "secondary ζs2 varied, the loaded 52 t carbody (Table 5.11)"},
            xlabel="damping ratio ζ (eq. 6.5)", ylabel=f"Sperling {name} W (Sperling's scale)",
            title=f"Sperling {name} at the carbody centre and above both bogies against the damping ratios"
                  " (thesis Fig. 6.16)"),
            f"Sperling {name} against ζs1 (left) and ζs2 (right): solid the centre, dashed above the front bogie,"
            f" dotted above the rear bogie; the thesis' units are {THESIS_SPERLING_FACTOR:.3f} times lower.")
    rows = []
    for c in sorted(cases, key=lambda c: (c.group, c.values["speed"], c.values["zeta"])):
        pk = common.spectral_peak(c)
        rows.append([c.label, c.group, f"{c.values['zeta']:g}",
                     common.f(common.value(c, "car.zeta_s1"), ".3f"), common.f(common.value(c, "car.zeta_s2"), ".3f"),
                     common.f(pk[0] if pk else None, ".3g"),
                     *[common.f(common.value(c, f"car.W_quality_az_{p}"), ".2f") for p, _ in POSITIONS],
                     common.f(common.value(c, "car.W_comfort_vertical_az_centre"), ".2f")])
    sec.tables.append(("Every damping ratio", ["case", "suspension", "ζ target", "ζs1 (car)", "ζs2 (car)",
                                               "spectral peak [Hz]", "W quality centre", "W quality front",
                                               "W quality rear", "W comfort centre"], rows))
    sec.comparison, sec.answers, sec.findings = _compare(cases, runs)
    return sec


def _drop(c0, c1, key) -> float | None:
    a, b = common.value(c0, key), common.value(c1, key)
    return None if a is None or b is None or a == 0 else 1.0 - b / a


def _ends(cases, group: str, run: float):
    """The sweep's ζ = 0.05 and 0.5 cases and the relative drop of the ride-quality and
    ride-comfort indices between them, or None where either case or index is missing
    (a crossing too short to evaluate)."""
    sel = _sel(cases, group, run)
    lo, hi = _at(sel, 0.05), _at(sel, 0.5)
    if not (lo and hi):
        return None
    dq = _drop(lo, hi, "car.W_quality_az_centre")
    dc = _drop(lo, hi, "car.W_comfort_vertical_az_centre")
    return None if dq is None or dc is None else (lo, hi, dq, dc)


def _compare(cases, runs):
    rows, answers, findings = [], [], {}
    drops = {}
    for run in runs:
        ends = _ends(cases, "secondary", run)
        if ends:
            lo, _, dq, dc = ends
            drops[run] = (dq, dc)
            rows.append([f"ride quality / comfort index drop for ζs2 0.05 -> 0.5 (ten times), {run:g} m/s",
                         "around 50 % (Section 6.7, Fig. 6.16)",
                         f"{dq * 100:.0f} % / {dc * 100:.0f} % (centre)",
                         f"{(dq - THESIS_DROP_10X) * 100:+.0f} / {(dc - THESIS_DROP_10X) * 100:+.0f} points",
                         "the ratio is the same in both Sperling conventions (the units scale W by a constant). More"
                         " damping moves the carbody response from its bounce (here "
                         f"{common.f(common.value(lo, 'car.natural_frequency[1]'), '.3f')} Hz, 34 t carbody; 1.065 Hz in"
                         " the thesis' loaded car) to the 1 Hz forcing; how much the index falls depends on how close"
                         " the forcing is to the bounce, which the carbody mass sets (docs/train-car.md)."])
        heavy = _ends(cases, "secondary-52t", run)
        if heavy:
            hlo, _, dq52, dc52 = heavy
            drops52 = findings.setdefault("secondary_drop_10x_52t", {})
            drops52[f"{run:g}"] = (dq52, dc52)
            rows.append([f"the same with the loaded 52 t carbody (bounce"
                         f" {common.f(common.value(hlo, 'car.natural_frequency[1]'), '.3f')} Hz), {run:g} m/s",
                         "around 50 % (Section 6.7)", f"{dq52 * 100:.0f} % / {dc52 * 100:.0f} % (centre)",
                         f"{(dq52 - THESIS_DROP_10X) * 100:+.0f} / {(dc52 - THESIS_DROP_10X) * 100:+.0f} points",
                         "the thesis' natural frequencies (Table 5.11) come from a loaded carbody (docs/train-car.md):"
                         " with it the 1 Hz forcing sits at the bounce and the secondary damping matters as much as the"
                         " thesis says; with Table 5.10's 34 t the forcing is below the bounce and damping matters"
                         " less. A modelling choice of the input data, not of the physics."])
        prim = _ends(cases, "primary", run)
        if prim:
            d = prim[2]
            rows.append([f"ride quality for ζs1 0.05 -> 0.5, {run:g} m/s", "'a regular reduction ... not a substantial"
                         " decrease' (Section 6.7)", f"{d * 100:+.0f} % change (centre; positive = lower index)",
                         "agrees" if CLAIMS["damping.primary_change"].agrees(d) else "differs",
                         "the bogie's mass and the soft secondary suspension isolate the carbody from the primary"
                         " damping at 1 Hz forcing, far below the bogie modes (6.6-6.9 Hz)."])
        sec_ = _sel(cases, "secondary", run)
        low, hi = _at(sec_, 0.0) or _at(sec_, 0.05), _at(sec_, 0.5)
        if low and hi:
            p0, p1 = common.spectral_peak(low), common.spectral_peak(hi)
            if p0 and p1:
                rows.append([f"carbody spectral peak, ζs2 = {low.values['zeta']:g} vs 0.5, {run:g} m/s",
                             "at the car's natural frequency for ζs2 ≤ 0.05, shifting to 1 Hz for larger damping"
                             " (Section 6.7, Fig. 6.15)", f"{p0[0]:.3g} Hz ({p0[1]:.3g} m/s²) -> {p1[0]:.3g} Hz"
                             f" ({p1[1]:.3g} m/s²)", "-",
                             "the forcing line is 1 Hz in every case; with little damping the free bounce rings at"
                             " the car's own frequency during the short crossing (the spectrum of a 10-20 s record"
                             " resolves 0.05-0.1 Hz)."])
    findings["secondary_drop_10x"] = {f"{k:g}": v for k, v in drops.items()}
    heavy = findings.get("secondary_drop_10x_52t") or {}
    if drops:
        answers.append("**Which parameter matters most for comfort?** Among the suspension's, the secondary damping: ten"
                       " times ζs2 (0.05 -> 0.5) lowers the ride-quality index at the carbody centre by "
                       + ", ".join(f"{v[0] * 100:.0f} % at {k:g} m/s" for k, v in drops.items())
                       + (" (with the thesis' loaded 52 t carbody: " + ", ".join(f"{v[0] * 100:.0f} % at {k} m/s"
                                                                                   for k, v in heavy.items()) + ")"
                          if heavy else "")
                       + "; the primary damping much less (the table above).")
    return rows, answers, findings
