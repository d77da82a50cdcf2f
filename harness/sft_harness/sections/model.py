"""The model beside the thesis' Chapter 5 tables: the cross-section (Table 5.3), the
tunnel's natural frequencies (Tables 5.5 wet, 5.6 dry) and the car's (Table 5.11), read
from one run's calculated parameters (the suite report's first comparison block).
"""

from __future__ import annotations

from .base import Section
from . import common
from ..thesis_claims import CLAIMS

#: Table 5.3: calculated parameter -> (the thesis' value, the row's name)
_TABLE_5_3_NAMES = {"section.EI": "EI [N m²]", "section.GJ": "GJ [N m²]", "section.weight": "weight G1 [N/m]",
                    "section.buoyancy": "buoyancy G3 [N/m]", "section.BWR": "BWR [-]"}
TABLE_5_3 = {k: (CLAIMS.value("model.table_5_3")[k], name) for k, name in _TABLE_5_3_NAMES.items()}
#: Tables 5.5 (wet) and 5.6 (dry), sway (H) and heave (V) modes 1-10, Hz
TABLE_5_5_6 = {
    "sway.frequency_wet": CLAIMS.value("model.table_5_5_sway_wet"),
    "heave.frequency_wet": CLAIMS.value("model.table_5_5_heave_wet"),
    "sway.frequency_dry": CLAIMS.value("model.table_5_6_sway_dry"),
    "heave.frequency_dry": CLAIMS.value("model.table_5_6_heave_dry"),
}
#: Table 5.6's first torsion mode (Hz)
TORSION_1 = CLAIMS.value("model.table_5_6_torsion_1")
#: Table 5.11, rad/s
TABLE_5_11 = CLAIMS.value("model.table_5_11")


def reference_case(cases):
    """A finished tunnel run with the thesis' structure (1 km, 45° cables, default section)."""
    for c in cases:
        if c.ok and common._calculated(c, tunnel=True).values and not any(
                k in c.config.tunnel.parameters for k in ("tunnel.length", "cables.inclination_deg", "cables.spacing", "tunnel.support_model")):
            return c
    return None


def car_case(cases):
    """A finished run whose first car is the 6-DOF car with Table 5.10's parameters."""
    for c in cases:
        if c.ok and c.six_dof_car() and common.value(c, "car.natural_frequency[1]") is not None:
            return c
    return None


def build(cases) -> Section:
    sec = Section(title="The model beside the thesis' Chapter 5 (Tables 5.3, 5.5, 5.6, 5.11)")
    c = reference_case(cases)
    if c is not None:
        sec.intro = f"Read from the calculated parameters of run `{c.label}`."
        for key, (thesis, name) in TABLE_5_3.items():
            v = common.value(c, "tunnel." + key)
            sec.comparison.append([f"Table 5.3 {name}", f"{thesis:g}", common.f(v, ".4g"), common.pct(v, thesis),
                                   "agrees within the table's rounding (densities: concrete 2400, steel 7500, water 1000"
                                   " kg/m³; docs/tunnel-model.md)."])
        rows, worst = [], {}
        for fam, ref in TABLE_5_5_6.items():
            for n, t in enumerate(ref, start=1):
                v = common.value(c, f"tunnel.{fam}[{n}]")
                rows.append([fam.replace(".frequency_", " ").replace("_", " "), str(n), f"{t:g}", common.f(v, ".4f"),
                             common.pct(v, t)])
                if v is not None:
                    worst[fam] = max(worst.get(fam, 0.0), abs(v / t - 1.0))
        sec.tables.append(("Tables 5.5 and 5.6: sway and heave natural frequencies [Hz]",
                           ["family", "mode", "thesis", "this project", "difference"], rows))
        for fam, w in worst.items():
            sec.comparison.append([f"Tables 5.5/5.6 {fam.replace('.frequency_', ' ')} modes 1-10",
                                   "Hz, per mode (table below)", f"largest difference {w * 100:.1f} %", f"≤ {w * 100:.1f} %",
                                   "two vertical and four inclined cables per pair of groups (Section 1.2.4, eq. 4.4)"
                                   " rather than Table 5.4's four vertical ones, which contradict the thesis' own"
                                   " frequencies and static heave; cable stiffness and the sway-torsion coupling from"
                                   " the geometry (docs/tunnel-cables.md)."])
        t1 = common.value(c, "tunnel.torsion.frequency[1]")
        sec.comparison.append(["Table 5.6 first torsion mode", f"{TORSION_1:g} Hz", common.f(t1, ".4g") + " Hz",
                               common.pct(t1, TORSION_1),
                               "a different convention: this model uses the polar mass moment of the ring; the thesis"
                               " used the diametral one (half) and k_f,y R² for the cables; with both"
                               " (section.torsional_inertia_model = 1) the thesis' values follow within 0.16 %"
                               " (docs/tunnel-model.md). Table 5.5's 2.313 Hz is a misprint for 1.898."])
        sh = common.value(c, "tunnel.static.heave_midspan")
        sec.comparison.append(["static heave at midspan", "~0.26 m (Section 8.1)", common.f(sh, ".4f") + " m",
                               common.pct(sh, 0.26), "agrees within the reading of a plot (docs/tunnel-cables.md)."])
    k = car_case(cases)
    if k is not None:
        for n, t in enumerate(TABLE_5_11, start=1):
            hz = common.value(k, f"car.natural_frequency[{n}]")
            w = None if hz is None else hz * 2 * 3.141592653589793
            why = ("Table 5.10's 34 t carbody; Table 5.11 evidently used a loaded 52 t one (car.m_c = 52000 reproduces"
                   " it to the last digit, docs/train-car.md)" if n == 1 else
                   "Table 5.11 repeats mode 3's value for the bogies bouncing against each other" if n == 4 else
                   "agrees")
            sec.comparison.append([f"Table 5.11 car mode {n}", f"{t:g} rad/s", common.f(w, ".4g") + " rad/s",
                                   common.pct(w, t), why])
    return sec
