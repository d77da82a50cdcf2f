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

from . import Context, Section
from . import common as cm

MODELS = ("moving_load", "moving_mass", "sprung_mass", "car_6dof")
MODEL_NAMES = {"moving_load": "moving load", "moving_mass": "moving mass", "sprung_mass": "sprung mass",
               "car_6dof": "6-DOF car"}
RAIL_NAMES = {"none": "smooth rail", "harmonic": "Table 6.2 irregularity"}
#: The thesis' numbers of Section 6.2 (shared/thesis.txt).
THESIS = {"twist_difference": 0.05, "twist_order": 1e-5, "R_ext": 9.0, "twist_share": 0.10,
          "passage": {50.0: 20.0, 100.0: 10.0}, "L": 1000.0, "P0": 160e3}


# --------------------------------------------------------------------------------------
# What a case is
# --------------------------------------------------------------------------------------


def _params(c) -> dict[str, Any]:
    return (((c.config.get("vehicles") or {}).get("car") or {}).get("parameters")) or {}


def model(c) -> str:
    return str(_params(c).get("vehicle_model", "car_6dof"))


def rail(c) -> str:
    return str((c.config.get("track") or {}).get("irregularity", "none"))


def n_cars(c) -> int:
    return len((c.figures.get("cars") or {})) or int(c.values.get("train") or 1)


def speed(c) -> float | None:
    car = next(iter((c.figures.get("cars") or {}).values()), {})
    v = car.get("speed_m_s")
    if v is None:
        v = c.values.get("speed")
        v = v[0] if isinstance(v, list) else v
    return None if v is None else abs(float(v))


def length(c) -> float:
    return float((c.config.get("resolved") or {}).get("length_m") or c.config.get("tunnel", {}).get("length") or 1000.0)


def entry(c) -> float:
    w = cm.window(c)
    return w[0] if w else 0.0


def static_wheel_load(c) -> float | None:
    car = next(iter((c.summary.get("cars") or {}).values()), {})
    return cm._num((car.get("calculated") or {}).get("static_wheel_load"))


def outer_radius(c) -> float | None:
    d = cm._num((((c.summary.get("tunnel") or {}).get("calculated")) or {}).get("section.outer_diameter"))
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


# --------------------------------------------------------------------------------------
# The comparison against the moving load
# --------------------------------------------------------------------------------------


def _peak(c, q: str) -> float | None:
    return cm.value(c, f"midspan.{q}.dynamic_max_abs")


def torsion_thesis(c) -> bool:
    """The case runs the thesis' (diametral) torsional inertia."""
    p = (c.config.get("tunnel") or {}).get("parameters") or {}
    return int(p.get("section.torsional_inertia_model", 0) or 0) == 1


def _family(c) -> tuple:
    w = static_wheel_load(c)
    return (rail(c), n_cars(c), speed(c), torsion_thesis(c), None if w is None else round(w))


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
            row[f"{q}_hist_rel"] = None
            if r is not None and r is not c:
                a, b = dynamic(c, q), dynamic(r, q)
                if a is not None and b is not None:
                    n = min(len(a[1]), len(b[1]))
                    if n and np.allclose(a[0][:n], b[0][:n], atol=1e-9):
                        top = float(np.max(np.abs(b[1][:n])))
                        if top > 0:
                            row[f"{q}_hist_rel"] = float(np.max(np.abs(a[1][:n] - b[1][:n]))) / top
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
        table = c.config.get("tunnel") or {}
    else:
        table = (c.config.get("vehicles") or {}).get("car") or {}
    v = (table.get("parameters") or {}).get(name)
    if v is None:
        v = _starts(table.get("fmu")).get(name)
    return cm._num(v)


def quasi_static(c) -> dict[str, float] | None:
    """The largest midspan heave and twist of the train's static wheel loads moving
    slowly over the tunnel, from the modal static solution with the run's mode counts and
    calculated section and smeared-foundation stiffnesses (EI, GJ, k_f,z, k_f,phi):
    w(L/2) = sum_n (2/L) sum_k W sin(k_n x_k) sin(k_n L/2) / (EI k_n^4 + k_f,z) and
    phi(L/2) the same with the torque e W over GJ k_n^2 + k_f,phi, k_n = n pi / L, for
    every position of the train (the wheels 0, L_b, L_c, L_c + L_b behind each car's
    leading wheel, the cars car_length apart)."""
    cal = ((c.summary.get("tunnel") or {}).get("calculated")) or {}
    EI, GJ = cm._num(cal.get("section.EI")), cm._num(cal.get("section.GJ"))
    kz, kp = cm._num(cal.get("foundation.kf_z")), cm._num(cal.get("foundation.kf_phi"))
    W = static_wheel_load(c)
    trains = c.config.get("trains") or [{}]
    track = int(trains[0].get("track", 1) or 1)
    e = _param(c, "tunnel", f"rail.eccentricity_{track}")
    nz, nphi = _param(c, "tunnel", "tunnel.n_modes_z"), _param(c, "tunnel", "tunnel.n_modes_phi")
    Lb, Lc = _param(c, "car", "car.L_b"), _param(c, "car", "car.L_c")
    nw = _param(c, "car", "n_wheels") or 4
    if None in (EI, GJ, kz, kp, W, e, nz, nphi, Lb, Lc):
        return None
    L = length(c)
    pitch = float(trains[0].get("car_length", 25.0) or 25.0)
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


def _time_axis(ax, bottom: bool) -> None:
    ax.set_xlim(left=-2.0)
    ax.grid(alpha=0.3)
    if bottom:
        ax.set_xlabel("time from the leading wheel's entry t - t_entry [s]")


def fig_histories(cases, path: Path, rail_kind: str) -> Path | None:
    """Fig. 6.1 a-d: the dynamic midspan heave and twist of every model, one column per
    speed; rows: heave of one car, heave of the train, twist of one car, twist of the train."""
    sel = [c for c in cases if c.ok and c.group != "variant" and rail(c) == rail_kind]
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
            for c in sel:
                if speed(c) != v or n_cars(c) != n:
                    continue
                d = dynamic(c, q)
                if d is None:
                    continue
                m = model(c)
                i = MODELS.index(m) if m in MODELS else 4
                ax.plot(d[0], d[1] * scale, color=f"C{i}", lw=(2.6 if m == "moving_load" else 1.0),
                        ls=("-", "--", "-.", ":")[i % 4], label=MODEL_NAMES.get(m, m))
            L = length(sel[0])
            ax.axvline(L / v, color="0.4", lw=0.8, ls=":")
            ax.annotate(f"L/V = {L / v:g} s", (L / v, 0.97), xycoords=("data", "axes fraction"), fontsize=7,
                        ha="left", va="top", color="0.3")
            ax.axhline(0, color="0.6", lw=0.5)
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


def fig_differences(cases, path: Path, rail_kind: str) -> Path | None:
    """Each model's midspan heave and twist minus the moving load's (same rail, train and
    speed), in % of the moving load's largest value."""
    sel = [c for c in cases if c.ok and c.group != "variant" and rail(c) == rail_kind]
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
            for c in sel:
                r = ref.get((n_cars(c), speed(c)))
                if speed(c) != v or r is None or r is c:
                    continue
                a, b = dynamic(c, q), dynamic(r, q)
                if a is None or b is None:
                    continue
                n = min(len(a[1]), len(b[1]))
                top = float(np.max(np.abs(b[1][:n])))
                if not top:
                    continue
                m = model(c)
                i = MODELS.index(m) if m in MODELS else 4
                ax.plot(a[0][:n], (a[1][:n] - b[1][:n]) / top * 100, color=f"C{i}", lw=1.0,
                        ls=("-" if n_cars(c) == 1 else "--"),
                        label=f"{MODEL_NAMES.get(m, m)}, {train_name(n_cars(c))}")
                drawn = True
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


# --------------------------------------------------------------------------------------
# The section
# --------------------------------------------------------------------------------------


def _pc(x: float | None, fmt: str = "+.2f") -> str:
    return "-" if x is None else f"{x * 100:{fmt}} %"


def _where(r: dict[str, Any] | None) -> str:
    if r is None:
        return "-"
    c = r["case"]
    return f"{MODEL_NAMES.get(model(c), model(c))}, {train_name(n_cars(c))}, {speed(c):g} m/s"


def _torsion_f1(c) -> float | None:
    return cm._num((((c.summary.get("tunnel") or {}).get("calculated")) or {}).get("torsion.frequency[1]"))


def build(ctx: Context) -> Section:
    cases = ctx.cases
    sec = Section(title="Influence of the vehicle model (thesis Section 6.2, Fig. 6.1)")
    ok = [c for c in cases if c.ok]
    if not ok:
        sec.intro = "No finished case: run the study first."
        return sec
    main = [c for c in ok if c.group != "variant"]
    rails = [r for r in ("none", "harmonic") if any(rail(c) == r for c in main)]
    loads = sorted({round(x) for x in (static_wheel_load(c) for c in main) if x})
    sec.intro = (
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
    rows = differences(cases)
    for rk in rails:
        tag = "smooth" if rk == "none" else "irregular"
        sec.figure(fig_histories(cases, ctx.figdir / f"midspan_{tag}.png", rk),
                   f"Midspan dynamic heave (mm) and twist (µrad) of the four vehicle models, one car and the 8-car"
                   f" train, at 50 and 100 m/s, {RAIL_NAMES[rk]} (the thesis' Fig. 6.1 a-d, with one car and the"
                   " train in separate rows so that both are readable). Dotted: the leading wheel's passage time"
                   " L/V (eq. 6.1). The moving load is drawn thick; the other models lie on it.")
        sec.figure(fig_differences(cases, ctx.figdir / f"difference_{tag}.png", rk),
                   f"Each model's midspan heave and twist minus the moving load's, in % of the moving load's largest"
                   f" value, {RAIL_NAMES[rk]} (solid: one car, dashed: the train).")

    # the table of every case
    hdr = ["case", "rail", "train", "model", "V [m/s]", "static wheel load [kN]", "wheel Fz range [kN]",
           "heave peak [mm]", "at t - t_entry [s]", "twist peak [µrad]", "heave peak vs ML", "twist peak vs ML",
           "heave history vs ML", "twist history vs ML", "phi R_ext / w_z"]
    body = []
    for r in rows:
        c = r["case"]
        cars = (c.figures.get("cars") or {}).values()
        lo = [x.get("wheel_Fz_min_N") for x in cars if x.get("wheel_Fz_min_N") is not None]
        hi = [x.get("wheel_Fz_max_N") for x in cars if x.get("wheel_Fz_max_N") is not None]
        tpk = cm.value(c, "midspan.w_z.t_dynamic_max")
        w = static_wheel_load(c)
        body.append([c.label, RAIL_NAMES.get(rail(c), rail(c)), train_name(n_cars(c)),
                     MODEL_NAMES.get(model(c), model(c)), cm.f(speed(c), "g"),
                     cm.f(None if w is None else w / 1e3, ".3f"),
                     f"{min(lo) / 1e3:.1f} .. {max(hi) / 1e3:.1f}" if lo and hi else "-",
                     cm.f(None if r["w_z_peak"] is None else r["w_z_peak"] * 1e3, ".4f"),
                     cm.f(None if tpk is None else tpk - entry(c), ".2f"),
                     cm.f(None if r["phi_peak"] is None else r["phi_peak"] * 1e6, ".4g"),
                     _pc(r["w_z_peak_rel"], "+.3f"), _pc(r["phi_peak_rel"]),
                     _pc(r["w_z_hist_rel"], ".3f"), _pc(r["phi_hist_rel"], ".2f"),
                     _pc(r["twist_share"], ".1f")])
    sec.tables.append(("Midspan peaks of every case and their differences from the moving load (ML) of the same"
                       " rail, train, speed and tunnel", hdr, body))

    # quasi-static closed forms against the moving-load runs
    qs_rows, qs = [], {}
    for c in ok:
        if model(c) != "moving_load" or rail(c) != "none" or torsion_thesis(c):
            continue
        q = quasi_static(c)
        if q is None:
            continue
        qs[c.label] = q
        wz, ph = _peak(c, "w_z"), _peak(c, "phi")
        qs_rows.append([c.label, train_name(n_cars(c)), cm.f(speed(c), "g"),
                        f"{q['w_z'] * 1e3:.4f}", cm.f(None if wz is None else wz * 1e3, ".4f"), cm.pct(wz, q["w_z"]),
                        f"{q['phi'] * 1e6:.4g}", cm.f(None if ph is None else ph * 1e6, ".4g"), cm.pct(ph, q["phi"])])
    if qs_rows:
        sec.tables.append((
            "The moving load's peaks against the quasi-static closed form (modal static solution with the run's mode"
            " counts, EI, GJ and the smeared foundation k_f,z, k_f,phi of its calculated parameters)",
            ["case", "train", "V [m/s]", "heave, closed form [mm]", "heave, run [mm]", "run vs closed form",
             "twist, closed form [µrad]", "twist, run [µrad]", "run vs closed form"], qs_rows))

    # --- comparison with the thesis ---
    comp = sec.comparison
    for v in _speeds(main):
        members = [c for c in main if speed(c) == v]
        ws = [cm.window(c) for c in members if cm.window(c)]
        if not ws:
            continue
        dur = [w[1] - w[0] for w in ws]
        L = length(members[0])
        Lb, Lc = _param(members[0], "car", "car.L_b"), _param(members[0], "car", "car.L_c")
        tail = (Lb or 0) + (Lc or 0)
        pitch = float((members[0].config.get("trains") or [{}])[0].get("car_length", 25.0) or 25.0)
        th = THESIS["passage"].get(v)
        comp.append([f"passage time t = L/V at {v:g} m/s (eq. 6.1)",
                     f"{th:g} s (eq. 6.1{'a' if v == 50 else 'b'}, L = {THESIS['L']:g} m)" if th else "-",
                     f"{np.mean(dur):.4g} s (the leading wheel from shore to shore, {len(dur)} runs, spread"
                     f" {max(dur) - min(dur):.1g} s); the whole car {(L + tail) / v:.4g} s, the 8-car train"
                     f" {(L + 7 * pitch + tail) / v:.4g} s",
                     "0" if th is None or abs(np.mean(dur) - th) < 1e-6 else cm.pct(float(np.mean(dur)), th),
                     f"the same L = {L:g} m and V; the crossing window (the comfort window) is the leading wheel's time"
                     f" on the tunnel. A car's last wheel is L_c + L_b = {tail:g} m behind its first, the train's"
                     f" {7 * pitch + tail:g} m."])
    tf1 = next((_torsion_f1(c) for c in main if _torsion_f1(c)), None)
    tvar = [r for r in rows if r["variant"] and torsion_thesis(r["case"]) and model(r["case"]) != "moving_load"
            and r["phi_peak_rel"] is not None]
    tvar_f1 = next((_torsion_f1(r["case"]) for r in tvar if _torsion_f1(r["case"])), None)
    for rk in rails:
        big = _largest(rows, "phi_peak_rel", rk)
        bigh = _largest(rows, "phi_hist_rel", rk)
        if big is None:
            continue
        named = [r for r in rows if not r["variant"] and rail(r["case"]) == rk
                 and model(r["case"]) in ("sprung_mass", "car_6dof") and r["phi_peak_rel"] is not None]
        named_big = max(named, key=lambda r: abs(r["phi_peak_rel"])) if named else None
        if rk == "none":
            ref_w = cm.value(big["ref"], "midspan.w_z.dynamic_max_abs") if big["ref"] is not None else None
            explain = (f"on the smooth rail the only interaction is through the tunnel's own deflection (under one car"
                       f" {cm.f(None if ref_w is None else ref_w * 1e3, '.2g')} mm at midspan, spread over hundreds of"
                       " metres): the wheels' accelerations are tiny, so every model's wheel forces, and the twist"
                       " they cause, are the moving load's. The thesis' 5 % cannot come from this.")
            diff = f"{(abs(big['phi_peak_rel']) - THESIS['twist_difference']) * 100:+.1f} points"
        else:
            trains = [r for r in rows if not r["variant"] and rail(r["case"]) == rk and n_cars(r["case"]) > 1
                      and r["phi_peak_rel"] is not None and model(r["case"]) != "moving_load"]
            tmax = max((abs(r["phi_peak_rel"]) for r in trains), default=None)
            explain = (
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
            diff = (f"{(abs(big['phi_peak_rel']) - THESIS['twist_difference']) * 100:+.1f} points"
                    + (f" (sprung mass / 6-DOF car, the thesis' Figs. 4.3 / 4.4: up to"
                       f" {_pc(abs(named_big['phi_peak_rel']), '.1f')})" if named_big else ""))
        comp.append([f"largest twist difference between models, against the moving load ({RAIL_NAMES[rk]})",
                     "'a small difference ... for the cases where the vehicle is modelled as shown in Figure 4.3 and"
                     " Figure 4.4 [sprung mass, 6-DOF car] ... more visible for the rotation ... a maximum value of"
                     " 5 % compared to the moving load' (Section 6.2)",
                     f"peak: {_pc(big['phi_peak_rel'])} ({_where(big)}); whole history: max |diff| / max |ML| ="
                     f" {_pc(bigh['phi_hist_rel'], '.2f') if bigh else '-'} ({_where(bigh)})",
                     diff, explain])
    hq = [cm._num(_peak(c, "w_z")) / qs[c.label]["w_z"] - 1 for c in ok if c.label in qs and _peak(c, "w_z")]
    heave_qs = f"{min(hq) * 100:+.1f} to {max(hq) * 100:+.1f} %" if hq else "-"
    amps = []
    for c in ok:
        if c.label in qs and speed(c) == 100.0:
            twin = next((x for x in ok if x.label in qs and speed(x) == 50.0 and n_cars(x) == n_cars(c)
                         and static_wheel_load(x) == static_wheel_load(c)), None)
            if twin is not None and _peak(twin, "w_z"):
                amps.append(_peak(c, "w_z") / _peak(twin, "w_z") - 1)
    amp = f"{min(amps) * 100:+.0f} to {max(amps) * 100:+.0f} %" if amps else "-"
    for rk in rails:
        big = _largest(rows, "w_z_peak_rel", rk)
        bigh = _largest(rows, "w_z_hist_rel", rk)
        if big is None:
            continue
        comp.append([f"largest heave difference between models, against the moving load ({RAIL_NAMES[rk]})",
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
                     + " The thesis' 'two lines' are one car and the train."])
    shares = [(r["twist_share"], r) for r in rows if r.get("twist_share") is not None and not r["variant"]
              and model(r["case"]) == "moving_load" and rail(r["case"]) == rails[0]]
    if shares:
        lo, hi = min(shares, key=lambda x: x[0]), max(shares, key=lambda x: x[0])
        R = outer_radius(lo[1]["case"])
        phis = [r["phi_peak"] for _, r in shares]
        c0 = lo[1]["case"]
        cal = ((c0.summary.get("tunnel") or {}).get("calculated")) or {}
        EI, GJ, kz = (cm._num(cal.get(k)) for k in ("section.EI", "section.GJ", "foundation.kf_z"))
        e = _param(c0, "tunnel", "rail.eccentricity_1")
        beta = (kz / (4 * EI)) ** 0.25 if EI and kz else None
        share_cf = (e * R * length(c0) * kz / (2 * GJ * beta)) if beta and GJ and e and R else None
        one = [s for s, r in shares if n_cars(r["case"]) == 1]
        many = [s for s, r in shares if n_cars(r["case"]) > 1]
        comp.append(["twist's contribution to the vertical deflection, phi R_ext / w_z (moving load)",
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
                     f" {_pc(np.mean(one), '.1f') if one else '-'} for one car)."])
    phis = [(r["phi_peak"], r) for r in rows if r.get("phi_peak") is not None and not r["variant"]]
    if phis:
        lo, hi = min(phis, key=lambda x: x[0]), max(phis, key=lambda x: x[0])
        qsv = [(qs[k]["phi"], _peak(next(c for c in ok if c.label == k), "phi")) for k in qs]
        worst = max((abs(p / q - 1) for q, p in qsv if p and q), default=None)
        comp.append(["order of magnitude of the midspan twist",
                     f"{THESIS['twist_order']:.0e} rad (Section 6.2)",
                     f"{lo[0] * 1e6:.3g} µrad ({_where(lo[1])}) to {hi[0] * 1e6:.3g} µrad ({_where(hi[1])})",
                     "same order",
                     "the eccentric load's torque e W over the torsion field, quasi-static: the moving load's twist"
                     f" is within {_pc(worst, '.1f')} of the static closed form (table below). It depends on GJ and the"
                     " cables' small torsional stiffness, not on the torsional inertia that makes this model's torsion"
                     " frequencies lower than the thesis' (docs/tunnel-model.md item 2)."])
    for c in [c for c in ok if c.group == "variant" and model(c) == "moving_load" and not torsion_thesis(c)]:
        ref = next((x for x in main if model(x) == "car_6dof" and rail(x) == rail(c) and n_cars(x) == n_cars(c)
                    and speed(x) == speed(c)), None)
        if ref is None or not _peak(ref, "w_z") or not _peak(ref, "phi"):
            continue
        dh = (_peak(c, "w_z") or 0) / _peak(ref, "w_z") - 1
        dp = (_peak(c, "phi") or 0) / _peak(ref, "phi") - 1
        comp.append([f"moving load with Table 5.10's P0 against the 6-DOF car, one car, {speed(c):g} m/s",
                     f"P0 = {THESIS['P0'] / 1e3:g} kN (Table 5.10); the models within 5 % (Section 6.2)",
                     f"P0 = {static_wheel_load(c) / 1e3:.1f} kN against the car's {static_wheel_load(ref) / 1e3:.3f} kN"
                     f" per wheel: heave peak {_pc(dh, '+.1f')}, twist peak {_pc(dp, '+.1f')}",
                     f"{_pc(dh, '+.1f')} against <= 5 %",
                     "the deflection is linear in the load, so models that keep Table 5.10's two inconsistent weights"
                     " differ by the weights' ratio. The thesis' <= 5 % means its models carried nearly equal wheel"
                     " loads, as this study's main cases do (docs/train-car.md: a 52.8 t carbody, which Table 5.11's"
                     " frequencies also point to, makes the car weigh 160 kN per wheel)."])

    # --- answers ---
    sm = {rk: _largest(rows, "phi_peak_rel", rk) for rk in rails}
    smh = {rk: _largest(rows, "w_z_peak_rel", rk) for rk in rails}
    ans = []
    if sm.get("none"):
        ans.append(
            f"Does the vehicle model change the tunnel's response? No. On the smooth rail the four models' midspan heave"
            f" peaks agree to {_pc(abs(smh['none']['w_z_peak_rel']), '.3f')} and their twist peaks to"
            f" {_pc(abs(sm['none']['phi_peak_rel']), '.2f')} (largest: {_where(sm['none'])}): the tunnel's"
            " deflection under the cars is too small and too long to excite them, so the wheel forces stay the static"
            " loads; the vehicle-structure interaction is negligible, as the thesis concludes. Both the heave and the"
            " twist are the quasi-static response to the cars' weight (closed forms below).")
    if sm.get("harmonic"):
        ans.append(
            f"With Table 6.2's irregularity the wheel forces of the models with inertia oscillate, and the twist peak"
            f" differs from the moving load's by up to {_pc(sm['harmonic']['phi_peak_rel'], '+.1f')}"
            f" ({_where(sm['harmonic'])}), the heave peak by at most {_pc(abs(smh['harmonic']['w_z_peak_rel']), '.2f')}:"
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
    sec.answers = ans
    sec.findings = {
        "largest_twist_difference_smooth": sm["none"]["phi_peak_rel"] if sm.get("none") else None,
        "largest_twist_difference_irregular": sm["harmonic"]["phi_peak_rel"] if sm.get("harmonic") else None,
        "largest_heave_difference_smooth": smh["none"]["w_z_peak_rel"] if smh.get("none") else None,
        "largest_heave_difference_irregular": smh["harmonic"]["w_z_peak_rel"] if smh.get("harmonic") else None,
        "twist_difference_thesis_torsion": {model(r["case"]): r["phi_peak_rel"] for r in tvar},
        "twist_share_range": [min(s for s, _ in shares), max(s for s, _ in shares)] if shares else None,
    }
    return sec
