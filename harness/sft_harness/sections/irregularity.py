"""Thesis Sections 6.5 and 6.6, Tables 6.2 and 5.12, Figs. 6.12-6.14: the rail's
longitudinal level on the storm case.

The study has a smooth-rail case per speed (group ``smooth``) and the grid of Table
5.12's amplitudes (axis ``r0_mm``, values in m) and wavelengths (axis ``gamma0``) per
speed (axis ``speed``). The harmonic defect forces the car at f0 = V / gamma0 (eq. 6.4).
"""

from __future__ import annotations

import numpy as np

from .base import Context, Section
from . import common
from ..study_summary import THESIS_SPERLING_FACTOR
from ..thesis_claims import CLAIMS

TABLE_6_2 = tuple(CLAIMS.value("model.table_6_2"))
W_COMFORT_LIMIT, W_QUALITY_LIMIT = 2.5, 3.0


def _find(cases, speed, r0=None, gamma0=None, smooth=False):
    for c in cases:
        if not c.ok or c.values.get("speed") != speed:
            continue
        if smooth and c.group == "smooth":
            return c
        if not smooth and c.group != "smooth" and abs(float(c.values.get("r0_mm", -1)) - r0) < 1e-12 \
                and c.values.get("gamma0") == gamma0:
            return c
    return None


def _z_difference(a, b) -> float | None:
    """Largest |body.z(irregular) - body.z(smooth)| over the crossing (m)."""
    ca, cb = common.channel(a, "car.body.z"), common.channel(b, "car.body.z")
    w = common.window(a)
    if ca is None or cb is None or not w or ca[0].size != cb[0].size:
        return None
    keep = (ca[0] >= w[0]) & (ca[0] < w[1])
    return float(np.max(np.abs(ca[1][keep] - cb[1][keep])))


def build(ctx: Context) -> Section:
    sec = Section(title="Rail irregularity (thesis Sections 6.5, 6.6, Tables 6.2, 5.12, Figs. 6.12-6.14)")
    cases = ctx.cases
    speeds = sorted({c.values.get("speed") for c in cases if c.values.get("speed") is not None})
    names = {f"{v:g}": f"V = {v:g} m/s" for v in speeds}
    names.update({"smooth": "smooth rail"})
    pairs = []
    for v in speeds:
        s_, i_ = _find(cases, v, smooth=True), _find(cases, v, *TABLE_6_2)
        if s_ and i_:
            pairs += [s_, i_]
    for c in pairs:
        c.values.setdefault("rail", "smooth" if c.group == "smooth" else "r0 7 mm, γ0 100 m")
    sec.figure(common.time_figure(
        pairs, ctx.figdir / "irregularity_body_z.png",
        quantities=[("car.body.z", "carbody z [m]", 1.0), ("car.body.az", "carbody a_z [m/s²]", 1.0)],
        series="rail", panels="speed", names=names, title="Carbody displacement and acceleration on the smooth rail"
        " and Table 6.2's defect, LC8 (thesis Fig. 6.12a)"),
        "The car's vertical displacement (absolute, it rides on the moving tunnel) and acceleration, smooth rail"
        " against r0 = 7 mm, γ0 = 100 m; grey: the car on the tunnel.")
    sec.figure(common.spectrum_figure(
        pairs, ctx.figdir / "irregularity_body_z_psd.png", quantity="car.body.z", series="rail", panels="speed",
        names=names, band=(0.03, 20.0), ylabel="PSD of body z [m²/Hz]",
        title="Variance spectrum of the carbody displacement over the crossing (thesis Fig. 6.12b)"),
        "Variance spectra of the carbody displacement over the crossing: the tunnel's wave motion at low frequency,"
        " the defect at V/γ0.")
    grid = [c for c in cases if c.group != "smooth" and c.values.get("gamma0") is not None]
    for v in speeds:
        g = [c for c in grid if c.values.get("speed") == v and abs(float(c.values["r0_mm"]) - 0.010) < 1e-12]
        sec.figure(common.spectrum_figure(
            g, ctx.figdir / f"irregularity_spectra_wavelength_v{v:g}.png", quantity="car.body.az", series="gamma0",
            kind="amplitude", band=(0.2, 30.0), names={f"{x:g}": f"γ0 = {x:g} m" for x in (5., 10., 30., 50., 100.)},
            ylabel="amplitude of body a_z [m/s²]",
            title=f"V = {v:g} m/s, r0 = 10 mm: carbody acceleration spectra for the wavelengths of Table 5.12"
                  " (thesis Fig. 6.13)"),
            f"Carbody centre acceleration amplitude spectra over the crossing at {v:g} m/s for each wavelength"
            " (r0 = 10 mm): each peaks at its V/γ0.")
    sec.figure(common.sweep_figure(
        grid, ctx.figdir / "irregularity_sperling.png", x="r0_mm", xscale=1000.0,
        y=["car.W_quality_az_centre", "car.W_comfort_vertical_az_centre"], ylabels=["ride quality", "ride comfort"],
        series="gamma0", panels="speed", names={**names, **{f"{x:g}": f"γ0 = {x:g} m" for x in (5., 10., 30., 50., 100.)}},
        xlabel="irregularity amplitude r0 [mm]", ylabel="Sperling W (Sperling's scale, cm/s²)",
        marks=_limits, title="Sperling indices against the irregularity amplitude and wavelength (thesis Fig. 6.14)"),
        "Ride quality (solid) and vertical ride comfort (dashed) at the carbody centre; dotted: the limits 3.0 and 2.5;"
        f" the thesis' units are {THESIS_SPERLING_FACTOR:.3f} times lower.")
    rows = []
    for v in speeds:
        for c in sorted([c for c in grid if c.values.get("speed") == v],
                        key=lambda c: (c.values["gamma0"], c.values["r0_mm"])):
            pk = common.spectral_peak(c)
            rows.append([c.label, f"{v:g}", f"{c.values['r0_mm'] * 1e3:g}", f"{c.values['gamma0']:g}",
                         f"{v / c.values['gamma0']:.3g}", common.f(pk[0] if pk else None, ".3g"),
                         common.f(pk[1] if pk else None, ".3g"),
                         common.f(common.value(c, "car.W_quality_az_centre"), ".2f"),
                         common.f(common.value(c, "car.W_comfort_vertical_az_centre"), ".2f"),
                         common.f(common.value(c, "car.body_az_max_abs_m_s2"), ".3g")])
    sec.tables.append(("Every amplitude and wavelength (carbody centre, over the crossing)",
                       ["case", "V [m/s]", "r0 [mm]", "γ0 [m]", "V/γ0 [Hz]", "spectral peak [Hz]",
                        "peak amplitude [m/s²]", "W quality", "W comfort (vert.)", "|a_z| max [m/s²]"], rows))
    sec.comparison, sec.answers, sec.findings = _compare(cases, grid, speeds)
    return sec


def _wheelbase(c) -> float | None:
    """The car's bogie wheelbase (m): its parameter in the case's configuration, else the
    FMU's default."""
    for v in c.config.vehicles.values():
        if "car.L_b" in v.parameters:
            return float(v.parameters["car.L_b"])
        fmu = v.fmu
        try:
            from fmpy import read_model_description
            from ..config import fmu_path
            md = read_model_description(str(fmu_path(fmu, None)))
            sv = next(x for x in md.modelVariables if x.name == "car.L_b")
            return float(sv.start)
        except Exception:
            return None
    return None


def _limits(ax, members) -> None:
    ax.axhline(W_QUALITY_LIMIT, color="0.3", ls=":", lw=0.8)
    ax.axhline(W_COMFORT_LIMIT, color="0.3", ls=":", lw=0.8)


def _compare(cases, grid, speeds):
    rows, answers, findings = [], [], {}
    for v in speeds:
        s_, i_ = _find(cases, v, smooth=True), _find(cases, v, *TABLE_6_2)
        if not (s_ and i_):
            continue
        d = _z_difference(i_, s_)
        thesis = "equal to r0 = 7 mm (superposition)" if v == 50 else "around 0.02 m (a small amplification)"
        rows.append([f"carbody displacement, irregular minus smooth rail, {v:g} m/s (Table 6.2 defect, LC8)",
                     f"{thesis} (Section 6.5, Fig. 6.12a)", f"{common.f(d * 1e3 if d else None, '.2f')} mm",
                     common.pct(d, 0.007 if v == 50 else 0.02),
                     "the car's transmissibility at f0 = V/γ0 against its bounce mode (this model "
                     f"{common.f(common.value(i_, 'car.natural_frequency[1]'), '.3f')} Hz with Table 5.10's 34 t carbody,"
                     " the thesis' 1.065 Hz used a loaded 52 t one, docs/train-car.md): at 50 m/s f0 = 0.5 Hz, well"
                     " below it, the car follows the rail (difference ≈ r0); at 100 m/s f0 = 1 Hz amplifies. The"
                     " thesis' 0.02 m is read from a figure."])
        for key, name in (("W_quality_az_centre", "ride quality"), ("W_comfort_vertical_az_centre", "ride comfort")):
            ws, wi = common.value(s_, "car." + key), common.value(i_, "car." + key)
            if ws is not None and wi is not None:
                rows.append([f"Sperling {name}, smooth -> Table 6.2 rail, {v:g} m/s", "indices 'pretty low, lower than"
                             " one' in its units (Section 7.4)", f"{ws:.2f} -> {wi:.2f} (thesis units"
                             f" {ws / THESIS_SPERLING_FACTOR:.3f} -> {wi / THESIS_SPERLING_FACTOR:.3f})",
                             "agrees (< 1 in the thesis' units)" if wi / THESIS_SPERLING_FACTOR < 1 else "differs",
                             "convention: the thesis evaluates W with accelerations in m/s², Sperling's scale (and its"
                             f" limits) uses cm/s², {THESIS_SPERLING_FACTOR:.3f} times higher."])
    worst = []
    for v in speeds:
        g = [c for c in grid if c.values.get("speed") == v and common.value(c, "car.W_quality_az_centre") is not None]
        if not g:
            continue
        top = max(g, key=lambda c: common.value(c, "car.W_quality_az_centre"))
        worst.append((v, top))
        rows.append([f"wavelength of the largest ride-quality index, {v:g} m/s",
                     "γ0 = 50 m at 50 m/s (1 Hz: 'resonance of the train car'); γ0 = 100 m at 100 m/s (Section 6.6)",
                     f"γ0 = {top.values['gamma0']:g} m (f0 = {v / top.values['gamma0']:.3g} Hz), W = "
                     f"{common.value(top, 'car.W_quality_az_centre'):.2f}",
                     "agrees" if top.values["gamma0"] == (50.0 if v == 50 else 100.0) else "differs",
                     "Sperling's weighting peaks at 4-8 Hz, so the short wavelengths (5 and 10 m: 5-20 Hz) weigh"
                     " heavily even where the car filters them; the carbody bounce is at "
                     f"{common.f(common.value(top, 'car.natural_frequency[1]'), '.3f')} Hz here (1.065 Hz in the thesis)."])
    short = [c for c in grid if c.values.get("gamma0") == 5.0]
    lb = _wheelbase(short[0]) if short else None
    if short and lb:
        dw = max(abs(common.value(c, "car.W_quality_az_centre") - common.value(
            _find(cases, c.values["speed"], smooth=True), "car.W_quality_az_centre")) for c in short
            if _find(cases, c.values["speed"], smooth=True))
        rows.append(["γ0 = 5 m (f0 = 10 Hz at 50 m/s)", "not discussed (Section 6.6 names peaks at 1, 5, 0.5 and 1.67 Hz)",
                     f"changes the ride-quality index by at most {dw:.2g} from the smooth rail",
                     "-", f"geometric filtering: a bogie's wheelbase L_b = {lb:g} m is half of γ0, so its two wheelsets"
                     f" ride in antiphase and the bogie's bounce input is |cos(π L_b/γ0)| = {abs(np.cos(np.pi * lb / 5.0)):.1e}"
                     " of the defect; only the bogie's pitch is excited, which does not reach the carbody."])
    peaks = [(common.spectral_peak(c), c) for c in grid]
    peaks = [(p, c) for p, c in peaks if p]
    if peaks:
        p, c = max(peaks, key=lambda x: x[0][1])
        rows.append(["highest carbody acceleration spectral amplitude", "1.2 m/s² (Section 7.4)",
                     f"{p[1]:.3g} m/s² at {p[0]:.3g} Hz ({c.label})", common.pct(p[1], 1.2),
                     "amplitude of one line of the spectrum over the crossing (rectangular window), the Sperling"
                     " convention; the thesis does not say which spectrum its value is read from."])
        findings["max_spectral_amplitude"] = {"value": p[1], "f": p[0], "case": c.label}
    if worst:
        fails = [(v, c) for v, c in worst if common.value(c, "car.W_quality_az_centre") > W_QUALITY_LIMIT
                 or (common.value(c, "car.W_comfort_vertical_az_centre") or 0) > W_COMFORT_LIMIT]
        smooth = {v: _find(cases, v, smooth=True) for v in speeds}
        txt = "**Is the rail unevenness critical?** "
        parts = []
        for v, c in worst:
            s_ = smooth.get(v)
            parts.append(f"at {v:g} m/s the worst defect of Table 5.12 ({c.values['r0_mm'] * 1e3:g} mm, γ0"
                         f" {c.values['gamma0']:g} m) gives ride quality {common.value(c, 'car.W_quality_az_centre'):.2f}"
                         f" and comfort {common.value(c, 'car.W_comfort_vertical_az_centre'):.2f}"
                         + (f" against {common.value(s_, 'car.W_quality_az_centre'):.2f} /"
                            f" {common.value(s_, 'car.W_comfort_vertical_az_centre'):.2f} on the smooth rail"
                            if s_ else ""))
        txt += "; ".join(parts) + ". "
        txt += ("Yes: the worst defects exceed Sperling's limits (3.0 quality, 2.5 comfort, Sperling's scale), while"
                " the storm-loaded tunnel with a smooth rail gives the values after 'against'." if fails else
                "The indices stay within Sperling's limits (3.0, 2.5) for every defect of Table 5.12.")
        answers.append(txt)
        findings["worst_irregularity"] = [{"speed": v, "case": c.label,
                                           "W_quality": common.value(c, "car.W_quality_az_centre"),
                                           "W_comfort": common.value(c, "car.W_comfort_vertical_az_centre")}
                                          for v, c in worst]
        findings["smooth"] = {f"{v:g}": common.value(c, "car.W_quality_az_centre") for v, c in smooth.items() if c}
        findings["irregularity_exceeds_limits"] = bool(fails)
    return rows, answers, findings
