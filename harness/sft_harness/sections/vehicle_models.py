"""The vehicle-model study's section: thesis Section 6.2 (first half), Fig. 6.1.

The four vehicle models of SftTrainCar (moving load, moving mass, sprung mass, 6-DOF
car), one car and the 8-car train, 50 and 100 m/s, still water, on the smooth rail and
on Table 6.2's irregularity (studies/vehicle_models.toml). What it shows: the dynamic
midspan heave and twist of every model (Fig. 6.1 a-d), their differences from the
moving load (peaks and whole time histories), the passage time t = L/V (eq. 6.1) and
the twist's share of the vertical deflection (phi R_ext against w_z).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from .base import Context, Section
from . import common as cm
from ..thesis_claims import CLAIMS

MODELS = ("moving_load", "moving_mass", "sprung_mass", "car_6dof")
MODEL_NAMES = {"moving_load": "moving load", "moving_mass": "moving mass", "sprung_mass": "sprung mass",
               "car_6dof": "6-DOF car"}
RAIL_NAMES = {"none": "smooth rail", "harmonic": "Table 6.2 irregularity"}
#: The thesis' numbers of Section 6.2 (thesis_claims.toml).
THESIS = {"twist_difference": CLAIMS.value("vehicle_models.twist_difference"),
          "twist_order": CLAIMS.value("load_cases.twist_order"), "R_ext": CLAIMS.value("vehicle_models.R_ext"),
          "twist_share": CLAIMS.value("vehicle_models.twist_share"),
          "passage": {float(v): t for v, t in CLAIMS.value("vehicle_models.passage").items()},
          "L": CLAIMS.value("vehicle_models.L"), "P0": CLAIMS.value("vehicle_models.P0")}


# --------------------------------------------------------------------------------------
# What a case is
# --------------------------------------------------------------------------------------

# The vehicle and tunnel facts every moving-vehicle section reads (sections.common).
n_cars, speed, length = cm.n_cars, cm.car_speed, cm.tunnel_length


def model(c) -> str:
    return str(c.vehicle_param("vehicle_model", "car_6dof", vehicle="car"))


def rail(c) -> str:
    return str(c.config.track.irregularity)


def entry(c) -> float:
    w = cm.window(c)
    return w[0] if w else 0.0


def static_wheel_load(c) -> float | None:
    return cm.first_car_calculated(c, "static_wheel_load")


def outer_radius(c) -> float | None:
    d = cm.tunnel_calculated(c, "section.outer_diameter")
    return None if d is None else d / 2


def dynamic(c, q: str) -> tuple[np.ndarray, np.ndarray] | None:
    """(t - entry, y - y(0)) of a midspan channel: the motion from the static equilibrium
    the run starts in, on a time axis from the leading wheel's entry."""
    ch = cm.channel(c, f"midspan.{q}")
    if ch is None:
        return None
    t, y = ch
    return t - entry(c), y - y[0]


def train_name(n: int) -> str:
    return "one car" if n == 1 else f"{n}-car train"


def model_name(c) -> str:
    return MODEL_NAMES.get(model(c), model(c))


# --------------------------------------------------------------------------------------
# The comparison against the moving load
# --------------------------------------------------------------------------------------


def _peak(c, q: str) -> float | None:
    return cm.value(c, f"midspan.{q}.dynamic_max_abs")


def torsion_thesis(c) -> bool:
    """The case runs the thesis' (diametral) torsional inertia."""
    return int(c.tunnel_param("section.torsional_inertia_model", 0) or 0) == 1


def _family(c) -> tuple:
    """What a case shares with the moving load it is compared with."""
    w = static_wheel_load(c)
    return (rail(c), n_cars(c), speed(c), torsion_thesis(c), None if w is None else round(w))


def _aligned(c, r, q: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None:
    """(t, y, t_ref, y_ref): the dynamic midspan q of case c and of its reference r, both
    cut to the shorter record."""
    a, b = dynamic(c, q), dynamic(r, q)
    if a is None or b is None:
        return None
    n = min(len(a[1]), len(b[1]))
    return a[0][:n], a[1][:n], b[0][:n], b[1][:n]


def _history_difference(c, r, q: str) -> float | None:
    """max |y - y_ref| / max |y_ref| over the whole record; None unless both records
    share a time axis (a point-by-point difference means nothing otherwise)."""
    al = _aligned(c, r, q)
    if al is None:
        return None
    t, y, t_ref, y_ref = al
    if not len(t) or not np.allclose(t, t_ref, atol=1e-9):
        return None
    top = float(np.max(np.abs(y_ref)))
    return float(np.max(np.abs(y - y_ref))) / top if top > 0 else None


def differences(cases) -> list[dict[str, Any]]:
    """Per finished case: its peaks and its differences from the moving load of the same
    rail, train, speed, tunnel and wheel load: relative peak difference
    (peak - peak_ML) / peak_ML and the whole time history max |y - y_ML| / max |y_ML|."""
    ok = [c for c in cases if c.ok]
    ref = {_family(c): c for c in ok if model(c) == "moving_load"}
    out = []
    for c in ok:
        r = ref.get(_family(c))
        row: dict[str, Any] = {"case": c, "ref": r, "variant": c.group == "variant"}
        for q in ("w_z", "phi"):
            p, pr = _peak(c, q), (_peak(r, q) if r is not None else None)
            row[f"{q}_peak"] = p
            row[f"{q}_peak_rel"] = None if p is None or not pr else (p - pr) / pr
            row[f"{q}_hist_rel"] = _history_difference(c, r, q) if r is not None and r is not c else None
        R = outer_radius(c)
        row["twist_share"] = (row["phi_peak"] * R / row["w_z_peak"]
                              if R and row["phi_peak"] is not None and row["w_z_peak"] else None)
        out.append(row)
    return out


# --------------------------------------------------------------------------------------
# Quasi-static closed form
# --------------------------------------------------------------------------------------

_STARTS: dict[str, dict[str, Any]] = {}


def _starts(fmu: str | None) -> dict[str, Any]:
    """Start values of an FMU's parameters (its modelDescription), cached per path."""
    if not fmu:
        return {}
    if fmu not in _STARTS:
        try:
            from fmpy import read_model_description
            md = read_model_description(fmu, validate=False)
            _STARTS[fmu] = {v.name: v.start for v in md.modelVariables if v.start is not None}
        except Exception:
            _STARTS[fmu] = {}
    return _STARTS[fmu]


def _param(c, who: str, name: str) -> float | None:
    """A parameter of the run: the configuration's value, else the FMU's start value."""
    if who == "tunnel":
        v, fmu = c.tunnel_param(name), c.config.tunnel.fmu
    else:
        car = c.vehicle("car")
        v, fmu = c.vehicle_param(name, vehicle="car"), car.fmu if car else None
    if v is None:
        v = _starts(fmu).get(name)
    return cm._num(v)


def quasi_static(c) -> dict[str, float] | None:
    """The largest midspan heave and twist of the train's static wheel loads moving
    slowly over the tunnel, from the modal static solution with the run's mode counts and
    calculated section and smeared-foundation stiffnesses (EI, GJ, k_f,z, k_f,phi):
    w(L/2) = sum_n (2/L) sum_k W sin(k_n x_k) sin(k_n L/2) / (EI k_n^4 + k_f,z) and
    phi(L/2) the same with the torque e W over GJ k_n^2 + k_f,phi, k_n = n pi / L, for
    every position of the train (the wheels 0, L_b, L_c, L_c + L_b behind each car's
    leading wheel, the cars car_length apart)."""
    EI, GJ, kz, kp = (cm.tunnel_calculated(c, k) for k in ("section.EI", "section.GJ", "foundation.kf_z",
                                                            "foundation.kf_phi"))
    W = static_wheel_load(c)
    track = int(c.train().track or 1)
    e = _param(c, "tunnel", f"rail.eccentricity_{track}")
    nz, nphi = _param(c, "tunnel", "tunnel.n_modes_z"), _param(c, "tunnel", "tunnel.n_modes_phi")
    Lb, Lc = _param(c, "car", "car.L_b"), _param(c, "car", "car.L_c")
    nw = _param(c, "car", "n_wheels") or 4
    if None in (EI, GJ, kz, kp, W, e, nz, nphi, Lb, Lc):
        return None
    L = length(c)
    pitch = float(c.train().car_length or 25.0)
    wheel = np.array([0.0, Lb, Lc, Lc + Lb])[: int(nw)]
    offs = np.concatenate([-(k * pitch) - wheel for k in range(n_cars(c))])
    heads = np.linspace(0.0, L - offs.min(), 4001)
    X = heads[:, None] + offs[None, :]
    on = (X >= 0) & (X <= L)
    out = {}
    for key, n_modes, k_n_term, load in (("w_z", nz, lambda k: EI * k ** 4 + kz, W),
                                          ("phi", nphi, lambda k: GJ * k ** 2 + kp, e * W)):
        n = np.arange(1, int(n_modes) + 1)
        kn = n * np.pi / L
        modal = np.einsum("pw,pwn->pn", on * load, np.sin(X[:, :, None] * kn[None, None, :]))
        resp = (2 / L) * modal / k_n_term(kn)[None, :] @ np.sin(kn * L / 2)
        out[key] = float(np.max(np.abs(resp)))
    return out


def _largest(rows, key: str, rail_kind: str) -> dict[str, Any] | None:
    """The row (not a moving load) with the largest |key| on one rail."""
    sel = [r for r in rows if r.get(key) is not None and model(r["case"]) != "moving_load"
           and rail(r["case"]) == rail_kind and not r["variant"]]
    return max(sel, key=lambda r: abs(r[key])) if sel else None


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

_QUANT = (("w_z", "dynamic heave at midspan [mm]", 1e3), ("phi", "twist at midspan [µrad]", 1e6))


def _speeds(cases) -> list[float]:
    return sorted({speed(c) for c in cases if speed(c)})


def _main_on_rail(cases, rail_kind: str) -> list:
    """The finished main (not variant) cases on one rail."""
    return [c for c in cases if c.ok and c.group != "variant" and rail(c) == rail_kind]


def _model_index(m: str) -> int:
    """A model's colour and line style number (unknown models after the four)."""
    return MODELS.index(m) if m in MODELS else 4


def _time_axis(ax, bottom: bool) -> None:
    ax.set_xlim(left=-2.0)
    ax.grid(alpha=0.3)
    if bottom:
        ax.set_xlabel("time from the leading wheel's entry t - t_entry [s]")


def _histories_panel(ax, sel, v: float, q: str, n: int, scale: float) -> None:
    """Every model's dynamic midspan q of the n-car runs at speed v."""
    for c in sel:
        if speed(c) != v or n_cars(c) != n:
            continue
        d = dynamic(c, q)
        if d is None:
            continue
        m = model(c)
        i = _model_index(m)
        # the moving load thick underneath: the other models lie on it
        ax.plot(d[0], d[1] * scale, color=f"C{i}", lw=(2.6 if m == "moving_load" else 1.0),
                ls=("-", "--", "-.", ":")[i % 4], label=MODEL_NAMES.get(m, m))
    L = length(sel[0])
    ax.axvline(L / v, color="0.4", lw=0.8, ls=":")
    ax.annotate(f"L/V = {L / v:g} s", (L / v, 0.97), xycoords=("data", "axes fraction"), fontsize=7,
                ha="left", va="top", color="0.3")
    ax.axhline(0, color="0.6", lw=0.5)


def fig_histories(cases, path: Path, rail_kind: str) -> Path | None:
    """Fig. 6.1 a-d: the dynamic midspan heave and twist of every model, one column per
    speed; rows: heave of one car, heave of the train, twist of one car, twist of the train."""
    sel = _main_on_rail(cases, rail_kind)
    speeds = _speeds(sel)
    trains = sorted({n_cars(c) for c in sel})
    if not sel or not speeds:
        return None
    plt = cm.plt()
    rows = [(q, n) for q in ("w_z", "phi") for n in trains]
    fig, axes = plt.subplots(len(rows), len(speeds), figsize=(6.6 * len(speeds), 2.9 * len(rows) + 0.9),
                             squeeze=False, sharex="col")
    quant = dict((q, (lab, sc)) for q, lab, sc in _QUANT)
    for col, v in enumerate(speeds):
        for row, (q, n) in enumerate(rows):
            ax = axes[row, col]
            ylabel, scale = quant[q]
            _histories_panel(ax, sel, v, q, n, scale)
            ax.set_ylabel(f"{ylabel.replace(' at midspan', '')}\n{train_name(n)}", fontsize=8.5)
            if row == 0:
                ax.set_title(f"V = {v:g} m/s", fontsize=9, loc="left")
            _time_axis(ax, row == len(rows) - 1)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6.5, ncol=2, framealpha=0.9, loc="lower right")
    fig.suptitle(f"Midspan response of the four vehicle models (Fig. 6.1), still water,"
                 f" {RAIL_NAMES.get(rail_kind, rail_kind)}", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    return cm.save(fig, path)


def _differences_panel(ax, sel, ref, v: float, q: str) -> bool:
    """Each model's dynamic midspan q at speed v minus its moving load's; whether any was drawn."""
    drawn = False
    for c in sel:
        r = ref.get((n_cars(c), speed(c)))
        if speed(c) != v or r is None or r is c:
            continue
        al = _aligned(c, r, q)
        if al is None:
            continue
        t, y, _, y_ref = al
        top = float(np.max(np.abs(y_ref)))
        if not top:
            continue
        i = _model_index(model(c))
        ax.plot(t, (y - y_ref) / top * 100, color=f"C{i}", lw=1.0, ls=("-" if n_cars(c) == 1 else "--"),
                label=f"{model_name(c)}, {train_name(n_cars(c))}")
        drawn = True
    return drawn


def fig_differences(cases, path: Path, rail_kind: str) -> Path | None:
    """Each model's midspan heave and twist minus the moving load's (same rail, train and
    speed), in % of the moving load's largest value."""
    sel = _main_on_rail(cases, rail_kind)
    ref = {(n_cars(c), speed(c)): c for c in sel if model(c) == "moving_load"}
    speeds = _speeds(sel)
    if not ref or not speeds:
        return None
    plt = cm.plt()
    fig, axes = plt.subplots(2, len(speeds), figsize=(6.6 * len(speeds), 7.4), squeeze=False)
    drawn = False
    for col, v in enumerate(speeds):
        for row, (q, ylabel, _) in enumerate(_QUANT):
            ax = axes[row, col]
            drawn = _differences_panel(ax, sel, ref, v, q) or drawn
            ax.axhline(0, color="0.6", lw=0.5)
            ax.set_ylabel(f"{ylabel.split(' [')[0]}: model - moving load\n[% of the moving load's peak]")
            if row == 0:
                ax.set_title(f"V = {v:g} m/s", fontsize=9, loc="left")
            _time_axis(ax, row == len(_QUANT) - 1)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6.5, ncol=2, framealpha=0.9)
    if not drawn:
        plt.close(fig)
        return None
    fig.suptitle(f"Difference from the moving load, {RAIL_NAMES.get(rail_kind, rail_kind)}"
                 " (solid: one car, dashed: 8-car train)", fontsize=10)
    fig.tight_layout()
    return cm.save(fig, path)


def _figures(sec: Section, cases, figdir: Path, rails: list[str]) -> None:
    for rk in rails:
        tag = "smooth" if rk == "none" else "irregular"
        sec.figure(fig_histories(cases, figdir / f"midspan_{tag}.png", rk),
                   f"Midspan dynamic heave (mm) and twist (µrad) of the four vehicle models, one car and the 8-car"
                   f" train, at 50 and 100 m/s, {RAIL_NAMES[rk]} (the thesis' Fig. 6.1 a-d, with one car and the"
                   " train in separate rows so that both are readable). Dotted: the leading wheel's passage time"
                   " L/V (eq. 6.1). The moving load is drawn thick; the other models lie on it.")
        sec.figure(fig_differences(cases, figdir / f"difference_{tag}.png", rk),
                   f"Each model's midspan heave and twist minus the moving load's, in % of the moving load's largest"
                   f" value, {RAIL_NAMES[rk]} (solid: one car, dashed: the train).")


# --------------------------------------------------------------------------------------
# Tables
# --------------------------------------------------------------------------------------


_pc = cm.percent


def _where(r: dict[str, Any] | None) -> str:
    if r is None:
        return "-"
    c = r["case"]
    return f"{model_name(c)}, {train_name(n_cars(c))}, {speed(c):g} m/s"


def _torsion_f1(c) -> float | None:
    return cm.tunnel_calculated(c, "torsion.frequency[1]")


def _case_row(r: dict[str, Any]) -> list[str]:
    c = r["case"]
    cars = c.figures.cars.values()
    lo = [x.wheel_Fz_min_N for x in cars if x.wheel_Fz_min_N is not None]
    hi = [x.wheel_Fz_max_N for x in cars if x.wheel_Fz_max_N is not None]
    tpk = cm.value(c, "midspan.w_z.t_dynamic_max")
    w = static_wheel_load(c)
    return [c.label, RAIL_NAMES.get(rail(c), rail(c)), train_name(n_cars(c)), model_name(c), cm.f(speed(c), "g"),
            cm.f(None if w is None else w / 1e3, ".3f"),
            f"{min(lo) / 1e3:.1f} .. {max(hi) / 1e3:.1f}" if lo and hi else "-",
            cm.scaled(r["w_z_peak"], 1e3, ".4f"),
            cm.f(None if tpk is None else tpk - entry(c), ".2f"),
            cm.scaled(r["phi_peak"], 1e6, ".4g"),
            _pc(r["w_z_peak_rel"], "+.3f"), _pc(r["phi_peak_rel"]),
            _pc(r["w_z_hist_rel"], ".3f"), _pc(r["phi_hist_rel"], ".2f"),
            _pc(r["twist_share"], ".1f")]


def case_table(rows):
    hdr = ["case", "rail", "train", "model", "V [m/s]", "static wheel load [kN]", "wheel Fz range [kN]",
           "heave peak [mm]", "at t - t_entry [s]", "twist peak [µrad]", "heave peak vs ML", "twist peak vs ML",
           "heave history vs ML", "twist history vs ML", "phi R_ext / w_z"]
    return ("Midspan peaks of every case and their differences from the moving load (ML) of the same"
            " rail, train, speed and tunnel", hdr, [_case_row(r) for r in rows])


def quasi_static_table(ok) -> tuple[tuple | None, dict[str, dict[str, float]]]:
    """The table of the moving load's peaks against the quasi-static closed form (None
    without such a case), and the closed forms by case label."""
    rows, qs = [], {}
    for c in ok:
        # the closed form is the smooth rail's, with the section's own torsional inertia
        if model(c) != "moving_load" or rail(c) != "none" or torsion_thesis(c):
            continue
        q = quasi_static(c)
        if q is None:
            continue
        qs[c.label] = q
        wz, ph = _peak(c, "w_z"), _peak(c, "phi")
        rows.append([c.label, train_name(n_cars(c)), cm.f(speed(c), "g"),
                     f"{q['w_z'] * 1e3:.4f}", cm.scaled(wz, 1e3, ".4f"), cm.pct(wz, q["w_z"]),
                     f"{q['phi'] * 1e6:.4g}", cm.scaled(ph, 1e6, ".4g"), cm.pct(ph, q["phi"])])
    if not rows:
        return None, qs
    return (("The moving load's peaks against the quasi-static closed form (modal static solution with the run's mode"
             " counts, EI, GJ and the smeared foundation k_f,z, k_f,phi of its calculated parameters)",
             ["case", "train", "V [m/s]", "heave, closed form [mm]", "heave, run [mm]", "run vs closed form",
              "twist, closed form [µrad]", "twist, run [µrad]", "run vs closed form"], rows), qs)


# --------------------------------------------------------------------------------------
# The comparison with the thesis
# --------------------------------------------------------------------------------------


def _row_passage(v: float, members) -> list[str] | None:
    """Eq. 6.1 against the leading wheel's crossing window of the runs at speed v."""
    ws = [cm.window(c) for c in members if cm.window(c)]
    if not ws:
        return None
    dur = [w[1] - w[0] for w in ws]
    L = length(members[0])
    Lb, Lc = _param(members[0], "car", "car.L_b"), _param(members[0], "car", "car.L_c")
    tail = (Lb or 0) + (Lc or 0)
    pitch = float(members[0].train().car_length or 25.0)
    th = THESIS["passage"].get(v)
    return [f"passage time t = L/V at {v:g} m/s (eq. 6.1)",
            f"{th:g} s (eq. 6.1{'a' if v == 50 else 'b'}, L = {THESIS['L']:g} m)" if th else "-",
            f"{np.mean(dur):.4g} s (the leading wheel from shore to shore, {len(dur)} runs, spread"
            f" {max(dur) - min(dur):.1g} s); the whole car {(L + tail) / v:.4g} s, the 8-car train"
            f" {(L + 7 * pitch + tail) / v:.4g} s",
            "0" if th is None or abs(np.mean(dur) - th) < 1e-6 else cm.pct(float(np.mean(dur)), th),
            f"the same L = {L:g} m and V; the crossing window (the comfort window) is the leading wheel's time"
            f" on the tunnel. A car's last wheel is L_c + L_b = {tail:g} m behind its first, the train's"
            f" {7 * pitch + tail:g} m."]


def _thesis_torsion_rows(rows) -> list[dict[str, Any]]:
    """The variant cases with the thesis' torsional inertia (not the moving load)."""
    return [r for r in rows if r["variant"] and torsion_thesis(r["case"]) and model(r["case"]) != "moving_load"
            and r["phi_peak_rel"] is not None]


def _twist_smooth_explanation(big: dict[str, Any]) -> str:
    ref_w = cm.value(big["ref"], "midspan.w_z.dynamic_max_abs") if big["ref"] is not None else None
    return (f"on the smooth rail the only interaction is through the tunnel's own deflection (under one car"
            f" {cm.scaled(ref_w, 1e3, '.2g')} mm at midspan, spread over hundreds of"
            " metres): the wheels' accelerations are tiny, so every model's wheel forces, and the twist"
            " they cause, are the moving load's. The thesis' 5 % cannot come from this.")


def _twist_irregular_explanation(rows, rk: str, tf1: float | None, tvar, tvar_f1: float | None) -> str:
    trains = [r for r in rows if not r["variant"] and rail(r["case"]) == rk and n_cars(r["case"]) > 1
              and r["phi_peak_rel"] is not None and model(r["case"]) != "moving_load"]
    tmax = max((abs(r["phi_peak_rel"]) for r in trains), default=None)
    return (
        "the irregularity makes the wheel forces of the models with inertia oscillate at V/gamma0 (0.5 Hz at"
        " 50 m/s, 1 Hz at 100 m/s) while the moving load's stay constant, and the eccentric track (4 m)"
        " turns them into torque; the first torsion mode"
        f" ({cm.f(tf1, '.3g')} Hz here) is close to the 1 Hz forcing and amplifies it, the heave's weight-driven"
        " deflection is hardly changed, hence 'more visible for the rotation'. With the thesis' torsional"
        f" inertia (first torsion mode {cm.f(tvar_f1, '.3g')} Hz, nearer the thesis' 1.9 Hz, Table 5.6) the"
        " same cars give "
        + (", ".join(f"{MODEL_NAMES[model(r['case'])]} {_pc(r['phi_peak_rel'], '+.1f')}" for r in tvar)
           if tvar else "-")
        + " (variant cases): most of the difference to the thesis' 5 % is the torsion frequency"
        " (docs/tunnel-model.md item 2). At 50 m/s (0.5 Hz) the differences are tenths of a percent; for"
        f" the train at most {_pc(tmax, '.2f')}: its cars are 25 m apart, a quarter of gamma0, so the"
        " wheel-force oscillations of every second car are in antiphase and their torques cancel.")


def _row_twist_difference(rows, rk: str, tf1: float | None, tvar, tvar_f1: float | None) -> list[str] | None:
    big = _largest(rows, "phi_peak_rel", rk)
    bigh = _largest(rows, "phi_hist_rel", rk)
    if big is None:
        return None
    diff = f"{(abs(big['phi_peak_rel']) - THESIS['twist_difference']) * 100:+.1f} points"
    if rk == "none":
        explain = _twist_smooth_explanation(big)
    else:
        explain = _twist_irregular_explanation(rows, rk, tf1, tvar, tvar_f1)
        # the thesis names the sprung mass and the 6-DOF car: their largest difference beside
        named = [r for r in rows if not r["variant"] and rail(r["case"]) == rk
                 and model(r["case"]) in ("sprung_mass", "car_6dof") and r["phi_peak_rel"] is not None]
        named_big = max(named, key=lambda r: abs(r["phi_peak_rel"])) if named else None
        if named_big:
            diff += (f" (sprung mass / 6-DOF car, the thesis' Figs. 4.3 / 4.4: up to"
                     f" {_pc(abs(named_big['phi_peak_rel']), '.1f')})")
    return [f"largest twist difference between models, against the moving load ({RAIL_NAMES[rk]})",
            "'a small difference ... for the cases where the vehicle is modelled as shown in Figure 4.3 and"
            " Figure 4.4 [sprung mass, 6-DOF car] ... more visible for the rotation ... a maximum value of"
            " 5 % compared to the moving load' (Section 6.2)",
            f"peak: {_pc(big['phi_peak_rel'])} ({_where(big)}); whole history: max |diff| / max |ML| ="
            f" {_pc(bigh['phi_hist_rel'], '.2f') if bigh else '-'} ({_where(bigh)})",
            diff, explain]


def _heave_against_closed_form(ok, qs) -> str:
    """The range of the moving load's heave peaks over their quasi-static closed forms."""
    hq = [cm._num(_peak(c, "w_z")) / qs[c.label]["w_z"] - 1 for c in ok if c.label in qs and _peak(c, "w_z")]
    return f"{min(hq) * 100:+.1f} to {max(hq) * 100:+.1f} %" if hq else "-"


def _amplification(ok, qs) -> str:
    """The range of the heave peaks at 100 m/s over those at 50 m/s (same train and load)."""
    amps = []
    for c in ok:
        if c.label in qs and speed(c) == 100.0:
            twin = next((x for x in ok if x.label in qs and speed(x) == 50.0 and n_cars(x) == n_cars(c)
                         and static_wheel_load(x) == static_wheel_load(c)), None)
            if twin is not None and _peak(twin, "w_z"):
                amps.append(_peak(c, "w_z") / _peak(twin, "w_z") - 1)
    return f"{min(amps) * 100:+.0f} to {max(amps) * 100:+.0f} %" if amps else "-"


def _row_heave_difference(rows, rk: str, heave_qs: str, amp: str) -> list[str] | None:
    big = _largest(rows, "w_z_peak_rel", rk)
    bigh = _largest(rows, "w_z_hist_rel", rk)
    if big is None:
        return None
    return [f"largest heave difference between models, against the moving load ({RAIL_NAMES[rk]})",
            "'just two lines are visible ... [they] comprise all four vehicle models ... the"
            " vehicle-structure interaction is negligible' (Section 6.2, Fig. 6.1 a, b)",
            f"peak: {_pc(big['w_z_peak_rel'], '+.3f')} ({_where(big)}); whole history:"
            f" {_pc(bigh['w_z_hist_rel'], '.3f') if bigh else '-'} of the moving load's peak ({_where(bigh)})",
            "agrees" if rk == "none" else "agrees for the peaks and to the eye (the history differs by a few"
            " % of the peak, seen only in the difference plot)",
            "the heave is the deflection of the beam on its cables under the cars' weight, the same in every"
            f" model: the moving load's peak is {heave_qs} of the quasi-static closed form with the smeared"
            " foundation (table below; the discrete cable stations of the runs and, at 100 m/s, the dynamic"
            f" amplification, {amp} over 50 m/s, make the difference). "
            + ("On the smooth rail the wheel forces stay the weight." if rk == "none" else
               "The irregularity's wheel-force oscillation (a few % of the weight) adds a small oscillation"
               " of the heave modes that outlasts the car's crossing (difference plot).")
            + " The thesis' 'two lines' are one car and the train."]


def _twist_shares(rows, rails: list[str]) -> list[tuple[float, dict[str, Any]]]:
    """(phi R_ext / w_z, row) of the main moving-load cases on the first rail run."""
    return [(r["twist_share"], r) for r in rows if r.get("twist_share") is not None and not r["variant"]
            and model(r["case"]) == "moving_load" and rail(r["case"]) == rails[0]]


def _twist_share_closed_form(c, R: float | None) -> tuple[float | None, float | None]:
    """(phi R_ext / w_z, beta) of a point load from the quasi-static closed forms: twist
    e W L / (4 GJ) over heave W beta / (2 k_f,z), beta = (k_f,z / 4 EI)^(1/4)."""
    EI, GJ, kz = (cm.tunnel_calculated(c, k) for k in ("section.EI", "section.GJ", "foundation.kf_z"))
    e = _param(c, "tunnel", "rail.eccentricity_1")
    beta = (kz / (4 * EI)) ** 0.25 if EI and kz else None
    share = (e * R * length(c) * kz / (2 * GJ * beta)) if beta and GJ and e and R else None
    return share, beta


def _row_twist_share(shares) -> list[str]:
    lo, hi = min(shares, key=lambda x: x[0]), max(shares, key=lambda x: x[0])
    R = outer_radius(lo[1]["case"])
    phis = [r["phi_peak"] for _, r in shares]
    share_cf, beta = _twist_share_closed_form(lo[1]["case"], R)
    one = [s for s, r in shares if n_cars(r["case"]) == 1]
    many = [s for s, r in shares if n_cars(r["case"]) > 1]
    return ["twist's contribution to the vertical deflection, phi R_ext / w_z (moving load)",
            f"~{THESIS['twist_share'] * 100:g} % (Section 6.2: phi of order {THESIS['twist_order']:.0e} rad,"
            f" R_ext = {THESIS['R_ext']:g} m)",
            f"{lo[0] * 100:.1f} % ({_where(lo[1])}) to {hi[0] * 100:.1f} % ({_where(hi[1])}), with"
            f" R_ext = {R:g} m (`section.outer_diameter` / 2) and the peaks of phi"
            f" ({min(phis) * 1e6:.3g} - {max(phis) * 1e6:.3g} µrad) and w_z; at the rail (e = 4 m) 4/{R:g}"
            " of that",
            f"{(lo[0] - THESIS['twist_share']) * 100:+.1f} to {(hi[0] - THESIS['twist_share']) * 100:+.1f}"
            " points",
            "the same order: the thesis' 10 % is an estimate from orders of magnitude (1e-5 rad x 9 m against"
            " a deflection of about 1 mm). The ratio follows from the quasi-static closed forms: for a point"
            " load, twist e W L / (4 GJ) (the torsion, held by GJ with hardly any cable stiffness, has a"
            " triangular influence line over the whole span) over heave W beta / (2 k_f,z) (a beam on an"
            " elastic foundation, beta = (k_f,z / 4 EI)^(1/4)), i.e. phi R_ext / w_z = e R_ext L k_f,z /"
            f" (2 GJ beta) = {_pc(share_cf, '.1f')} with the runs' calculated EI, GJ, k_f,z"
            f" (1/beta = {cm.f(None if not beta else 1 / beta, '.0f')} m). Because the heave's influence"
            " length 1/beta is much shorter than the twist's, the twist grows more with the train's length"
            f" than the heave ({_pc(np.mean(many), '.1f') if many else '-'} for the train against"
            f" {_pc(np.mean(one), '.1f') if one else '-'} for one car)."]


def _row_twist_order(rows, ok, qs) -> list[str] | None:
    phis = [(r["phi_peak"], r) for r in rows if r.get("phi_peak") is not None and not r["variant"]]
    if not phis:
        return None
    lo, hi = min(phis, key=lambda x: x[0]), max(phis, key=lambda x: x[0])
    qsv = [(qs[k]["phi"], _peak(next(c for c in ok if c.label == k), "phi")) for k in qs]
    worst = max((abs(p / q - 1) for q, p in qsv if p and q), default=None)
    return ["order of magnitude of the midspan twist",
            f"{THESIS['twist_order']:.0e} rad (Section 6.2)",
            f"{lo[0] * 1e6:.3g} µrad ({_where(lo[1])}) to {hi[0] * 1e6:.3g} µrad ({_where(hi[1])})",
            "same order",
            "the eccentric load's torque e W over the torsion field, quasi-static: the moving load's twist"
            f" is within {_pc(worst, '.1f')} of the static closed form (table below). It depends on GJ and the"
            " cables' small torsional stiffness, not on the torsional inertia that makes this model's torsion"
            " frequencies lower than the thesis' (docs/tunnel-model.md item 2)."]


def _row_table510_load(c, main) -> list[str] | None:
    """A variant moving load with Table 5.10's P0 against the 6-DOF car of the same run."""
    ref = next((x for x in main if model(x) == "car_6dof" and rail(x) == rail(c) and n_cars(x) == n_cars(c)
                and speed(x) == speed(c)), None)
    if ref is None or not _peak(ref, "w_z") or not _peak(ref, "phi"):
        return None
    dh = (_peak(c, "w_z") or 0) / _peak(ref, "w_z") - 1
    dp = (_peak(c, "phi") or 0) / _peak(ref, "phi") - 1
    return [f"moving load with Table 5.10's P0 against the 6-DOF car, one car, {speed(c):g} m/s",
            f"P0 = {THESIS['P0'] / 1e3:g} kN (Table 5.10); the models within 5 % (Section 6.2)",
            f"P0 = {static_wheel_load(c) / 1e3:.1f} kN against the car's {static_wheel_load(ref) / 1e3:.3f} kN"
            f" per wheel: heave peak {_pc(dh, '+.1f')}, twist peak {_pc(dp, '+.1f')}",
            f"{_pc(dh, '+.1f')} against <= 5 %",
            "the deflection is linear in the load, so models that keep Table 5.10's two inconsistent weights"
            " differ by the weights' ratio. The thesis' <= 5 % means its models carried nearly equal wheel"
            " loads, as this study's main cases do (docs/train-car.md: a 52.8 t carbody, which Table 5.11's"
            " frequencies also point to, makes the car weigh 160 kN per wheel)."]


def comparison(rows, ok, main, rails: list[str], qs, tvar, shares) -> list[list[str]]:
    out = [_row_passage(v, [c for c in main if speed(c) == v]) for v in _speeds(main)]
    tf1 = next((_torsion_f1(c) for c in main if _torsion_f1(c)), None)
    tvar_f1 = next((_torsion_f1(r["case"]) for r in tvar if _torsion_f1(r["case"])), None)
    out += [_row_twist_difference(rows, rk, tf1, tvar, tvar_f1) for rk in rails]
    heave_qs, amp = _heave_against_closed_form(ok, qs), _amplification(ok, qs)
    out += [_row_heave_difference(rows, rk, heave_qs, amp) for rk in rails]
    if shares:
        out.append(_row_twist_share(shares))
    out.append(_row_twist_order(rows, ok, qs))
    # the variants that load the moving load with Table 5.10's own P0
    out += [_row_table510_load(c, main) for c in ok
            if c.group == "variant" and model(c) == "moving_load" and not torsion_thesis(c)]
    return [r for r in out if r is not None]


# --------------------------------------------------------------------------------------
# Answers, findings and the section
# --------------------------------------------------------------------------------------


def _largest_by_rail(rows, rails: list[str]):
    """The largest twist and heave peak differences from the moving load, per rail."""
    return ({rk: _largest(rows, "phi_peak_rel", rk) for rk in rails},
            {rk: _largest(rows, "w_z_peak_rel", rk) for rk in rails})


def answers(rows, rails: list[str], shares) -> list[str]:
    sm, smh = _largest_by_rail(rows, rails)
    ans = []
    if sm.get("none"):
        ans.append(
            f"Does the vehicle model change the tunnel's response? No. On the smooth rail the four models' midspan"
            f" heave peaks agree to {_pc(abs(smh['none']['w_z_peak_rel']), '.3f')} and their twist peaks to"
            f" {_pc(abs(sm['none']['phi_peak_rel']), '.2f')} (largest: {_where(sm['none'])}): the tunnel's"
            " deflection under the cars is too small and too long to excite them, so the wheel forces stay the static"
            " loads; the vehicle-structure interaction is negligible, as the thesis concludes. Both the heave and the"
            " twist are the quasi-static response to the cars' weight (closed forms below).")
    if sm.get("harmonic"):
        ans.append(
            f"With Table 6.2's irregularity the wheel forces of the models with inertia oscillate, and the twist peak"
            f" differs from the moving load's by up to {_pc(sm['harmonic']['phi_peak_rel'], '+.1f')}"
            f" ({_where(sm['harmonic'])}), the heave peak by at most"
            f" {_pc(abs(smh['harmonic']['w_z_peak_rel']), '.2f')}:"
            " the thesis' 'difference more visible for the rotation' is this effect of the rail, amplified by the"
            " first torsion mode near the 1 Hz forcing; with the thesis' stiffer-in-frequency torsion (variant cases)"
            " the difference comes near the thesis' 5 %. At 50 m/s, and for the 8-car train, it is a fraction of a"
            " percent.")
    if shares:
        ans.append(
            f"The twist adds {min(s for s, _ in shares) * 100:.1f} - {max(s for s, _ in shares) * 100:.1f} % of the"
            " midspan heave at the section's outer fibre (phi R_ext / w_z), the thesis' 'about 10 %' in order of"
            " magnitude. The choice of rail: both are run; the smooth rail answers Section 6.2's question (the"
            " structural response to the vehicle models), the irregular one shows where the thesis' 5 % comes from.")
    return ans


def findings(rows, rails: list[str], tvar, shares) -> dict[str, Any]:
    sm, smh = _largest_by_rail(rows, rails)
    return {
        "largest_twist_difference_smooth": sm["none"]["phi_peak_rel"] if sm.get("none") else None,
        "largest_twist_difference_irregular": sm["harmonic"]["phi_peak_rel"] if sm.get("harmonic") else None,
        "largest_heave_difference_smooth": smh["none"]["w_z_peak_rel"] if smh.get("none") else None,
        "largest_heave_difference_irregular": smh["harmonic"]["w_z_peak_rel"] if smh.get("harmonic") else None,
        "twist_difference_thesis_torsion": {model(r["case"]): r["phi_peak_rel"] for r in tvar},
        "twist_share_range": [min(s for s, _ in shares), max(s for s, _ in shares)] if shares else None,
    }


def _intro(main) -> str:
    loads = sorted({round(x) for x in (static_wheel_load(c) for c in main) if x})
    return (
        "The four vehicle models of SftTrainCar (docs/train-car.md) cross the 1 km tunnel in still water (the thesis"
        " preset without the environmental load, as in Section 6.2): one car and the 8-car train, at 50 and 100 m/s,"
        " on the smooth rail and on Table 6.2's irregularity (r0 = 7 mm, gamma0 = 100 m). All four carry the same"
        f" static wheel load ({', '.join(f'{x / 1e3:.3f} kN' for x in loads) or '-'} per wheel, the runs'"
        " `static_wheel_load`): the 6-DOF car and the sprung mass weigh what Table 5.10's masses weigh,"
        " (m_c/4 + m_b/2 + m_w) g (the sprung mass through its own parameters `sprung.mass`, `sprung.k`, `sprung.c`,"
        " whose defaults are the quarter car of Table 5.10 and do not follow `car.m_c`), and the moving load and"
        " moving mass get the same load through `load.P0` (Table 5.10's P0 = 160 kN does not agree with its own"
        " masses; variant cases run it). Rail: both are run. The smooth rail isolates the vehicle-structure"
        " interaction through the tunnel's own deflection, the structural question of Section 6.2; the irregular"
        " rail adds the dynamic wheel loads of the models with inertia, which is where the thesis' difference comes"
        " from. Heave and twist are dynamic (from the static equilibrium the run starts in); the time axis starts"
        " when the leading wheel enters.")


def build(ctx: Context) -> Section:
    cases = ctx.cases
    sec = Section(title="Influence of the vehicle model (thesis Section 6.2, Fig. 6.1)")
    ok = [c for c in cases if c.ok]
    if not ok:
        sec.intro = "No finished case: run the study first."
        return sec
    main = [c for c in ok if c.group != "variant"]
    rails = [r for r in ("none", "harmonic") if any(rail(c) == r for c in main)]
    sec.intro = _intro(main)
    rows = differences(cases)
    _figures(sec, cases, ctx.figdir, rails)
    sec.tables.append(case_table(rows))
    qs_table, qs = quasi_static_table(ok)
    if qs_table is not None:
        sec.tables.append(qs_table)
    tvar = _thesis_torsion_rows(rows)
    shares = _twist_shares(rows, rails)
    sec.comparison = comparison(rows, ok, main, rails, qs, tvar, shares)
    sec.answers = answers(rows, rails, shares)
    sec.findings = findings(rows, rails, tvar, shares)
    return sec
