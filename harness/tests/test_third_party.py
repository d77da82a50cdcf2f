"""A third-party vehicle: a moving sprung mass written in Python and built with
pythonfmu, run through the harness in place of SftTrainCar, against SftTrainCar's own
sprung-mass mode with the same parameters (vehicle_model = 3, n_wheels = 1, car.m_w = 0);
and the same vehicle as exporters deliver it: without units, or in mm, kN and km/h."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

from sft_harness import cli, config, ports, run
from fmu_helpers import _DEFS, _UNITS, SPRUNG_NAMES, _declare_units, edit_fmu

M, K, C = 10100.0, 589084.0, 39786.0   # the quarter car of SftTrainCar's sprung-mass default


def _vehicles(py_fmu, m=M, k=K, c=C) -> str:
    names = "\n".join(f'"{a}" = "{b}"' for a, b in SPRUNG_NAMES.items())
    return f'''
[vehicles.car]
fmu = "SftTrainCar"
[vehicles.car.parameters]
vehicle_model = "sprung_mass"
n_wheels = 1
"car.m_w" = 0.0
"sprung.mass" = {m!r}
"sprung.k" = {k!r}
"sprung.c" = {c!r}

[vehicles.py]
fmu = "{py_fmu}"
[vehicles.py.parameters]
mass = {m!r}
stiffness = {k!r}
damping = {c!r}
[vehicles.py.names]
{names}
'''


def _run_both(tmp_path, base: str, train: str, extra: str = ""):
    out = {}
    for vehicle in ("car", "py"):
        path = tmp_path / f"{vehicle}.toml"
        path.write_text(base + train.replace("VEHICLE", vehicle) + extra)
        cfg = config.load_config(path)
        cfg.run.progress = False
        p = run.plan(cfg)
        assert p.irregularity_side in ("tunnel", "vehicle")
        o = run.execute(p)
        assert o.error is None, o.error
        out[vehicle] = o
    return out


def test_python_vehicle_matches_the_train_car_on_a_rigid_track(tmp_path, sprung_vehicle_fmu):
    base = 'preset = "rigid"\n[run]\nduration = 8.0\nprogress = false\n' \
           '[track]\napplied_by = "tunnel"\n' + _vehicles(sprung_vehicle_fmu)
    train = '[[trains]]\nvehicle = "VEHICLE"\nspeed = 100.0\nentry_time = 1.0\n'
    res = _run_both(tmp_path, base, train)
    a = {v: o.recording.vehicle_channel(0, "body.az") for v, o in res.items()}
    fz = {v: o.recording.vehicle_channel(0, "wheel[1].Fz") for v, o in res.items()}
    peak = np.max(np.abs(a["car"]))
    assert peak > 0.05                                   # the 1 Hz irregularity excites the mass
    assert np.max(np.abs(a["py"])) == pytest.approx(peak, rel=0.01)
    assert np.max(np.abs(a["py"] - a["car"])) < 0.01 * peak
    assert np.max(np.abs(fz["py"] - fz["car"])) < 0.01 * (fz["car"].max() - fz["car"].min())


@pytest.mark.needs_tunnel
def test_python_vehicle_matches_the_train_car_on_the_tunnel(tmp_path, tunnel_fmu, sprung_vehicle_fmu):
    """Through SftTunnel (the Yang-Yau beam): midspan heave and carbody acceleration
    within 1% of SftTrainCar's sprung-mass mode."""
    base = 'preset = "yang-yau"\n' + _vehicles(sprung_vehicle_fmu, 5750.0, 1.595e6, 0.0)
    train = '[[trains]]\nname = "M"\nvehicle = "VEHICLE"\nspeed = 27.77777777777778\nx_start = 0.0\n'
    res = _run_both(tmp_path, base, train)
    assert res["py"].plan.config.track.irregularity == "none"    # the Yang-Yau beam: a smooth rail
    heave = {v: o.recording.tunnel_channel("monitor[2].w_z") for v, o in res.items()}   # x = L/2
    acc = {v: o.recording.vehicle_channel(0, "body.az") for v, o in res.items()}
    dh = {v: h - h[0] for v, h in heave.items()}
    peak_h, peak_a = np.max(np.abs(dh["car"])), np.max(np.abs(acc["car"]))
    assert peak_h == pytest.approx(2.407e-3, rel=0.01)         # the Yang-Yau figures (test_yang_yau.py)
    assert peak_a == pytest.approx(0.148, rel=0.01)
    assert np.max(np.abs(dh["py"])) == pytest.approx(peak_h, rel=0.01)
    assert np.max(np.abs(acc["py"])) == pytest.approx(peak_a, rel=0.01)
    # and the whole histories, not only their peaks
    assert np.max(np.abs(dh["py"] - dh["car"])) < 0.01 * peak_h
    assert np.max(np.abs(acc["py"] - acc["car"])) < 0.01 * peak_a


# --------------------------------------------------------------------------------------
# Third-party FMUs as they come: no units, or units other than SI
# --------------------------------------------------------------------------------------

#: The Python vehicle's wheel signals in mm, mm/s and kN, its placement in mm and km/h
#: (its carbody accelerations stay in m/s2): what an exporter working in mm may declare.
_KMH = 1 / 3.6
_MM_UNITS = {**_UNITS, "wheel[1].x": "mm", "wheel[1].z": "mm", "wheel[1].y": "mm", "wheel[1].vx": "mm/s",
             "wheel[1].vz": "mm/s", "wheel[1].vy": "mm/s", "wheel[1].Fz": "kN", "wheel[1].Fy": "kN",
             "v0": "km/h", "x0": "mm"}
_MM_DEFS = ('<UnitDefinitions><Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>'
            '<Unit name="mm/s"><BaseUnit m="1" s="-1" factor="0.001"/></Unit>'
            '<Unit name="kN"><BaseUnit kg="1" m="1" s="-2" factor="1000"/></Unit>'
            f'<Unit name="km/h"><BaseUnit m="1" s="-1" factor="{_KMH!r}"/></Unit>'
            '<Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit><Unit name="kg"><BaseUnit kg="1"/></Unit>'
            '<Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit><Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>'
            '<Unit name="s"><BaseUnit s="1"/></Unit></UnitDefinitions>')
#: The parameters that make the Python vehicle work in those units (SI per its unit).
_MM_PARAMETERS = {"length_unit": 0.001, "force_unit": 1000.0, "speed_unit": _KMH}


@pytest.fixture(scope="module")
def unitless_vehicle_fmu(sprung_vehicle_fmu) -> Path:
    """The Python vehicle as pythonfmu builds it: no unit on any variable (the
    conftest fixture builds it beside the copy whose units it declares)."""
    built = sprung_vehicle_fmu.with_name("SprungVehicle.fmu")
    assert built.exists(), built
    md = read_model_description(str(built))
    assert all(ports.effective_unit(v) is None for v in md.modelVariables)
    return built


@pytest.fixture(scope="module")
def mm_vehicle_fmu(unitless_vehicle_fmu, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("units") / "SprungVehicleMM.fmu"
    return edit_fmu(unitless_vehicle_fmu, out, lambda xml: _declare_units(xml, _MM_UNITS, _MM_DEFS))


def _rigid_case(fmu, *, assume_si: bool | None = None, parameters: dict | None = None) -> str:
    names = "\n".join(f'"{a}" = "{b}"' for a, b in SPRUNG_NAMES.items())
    params = {"mass": M, "stiffness": K, "damping": C, **(parameters or {})}
    flag = "" if assume_si is None else f"assume_si = {str(assume_si).lower()}\n"
    return ('preset = "rigid"\n[run]\nduration = 4.0\nprogress = false\n[track]\napplied_by = "tunnel"\n'
            f'[vehicles.py]\nfmu = "{fmu}"\n{flag}[vehicles.py.parameters]\n'
            + "".join(f"{k} = {v!r}\n" for k, v in params.items())
            + f"[vehicles.py.names]\n{names}\n"
            '[[trains]]\nvehicle = "py"\nspeed = 100.0\nentry_time = 1.0\n')


def _plan(tmp_path, text: str, name: str = "case.toml"):
    path = tmp_path / name
    path.write_text(text)
    cfg = config.load_config(path)
    cfg.run.progress = False
    return run.plan(cfg)


def _channels(outcome, *names):
    return {n: outcome.recording.vehicle_channel(0, n) for n in names}


def test_a_vehicle_without_units_is_refused_naming_them_and_the_option(tmp_path, unitless_vehicle_fmu):
    """Before: refused too, but with no word of a way in ("has no unit" per variable)."""
    with pytest.raises(ports.PortContractError) as e:
        _plan(tmp_path, _rigid_case(unitless_vehicle_fmu))
    msg = str(e.value)
    for name in ("wheel[1].x", "wheel[1].vx", "wheel[1].Fz", "wheel[1].Fy", "wheel[1].z", "wheel[1].vz",
                 "wheel[1].y", "wheel[1].vy", "body.az (mapped to 'carbody.acc_z')", "speed (mapped to 'v0')"):
        assert f"  {name}: has no unit, expected" in msg, name
    assert "14 variable(s) above declare no unit" in msg
    assert "`assume_si = true` in its [vehicles.NAME] table" in msg and "--assume-si" in msg


def test_check_vehicle_assume_si(unitless_vehicle_fmu, capsys):
    maps = [a for k, v in SPRUNG_NAMES.items() for a in ("--map", f"{k}={v}")]
    assert cli.main(["check-vehicle", str(unitless_vehicle_fmu), *maps]) == 1
    assert "sft check-vehicle --assume-si" in capsys.readouterr().out
    assert cli.main(["check-vehicle", str(unitless_vehicle_fmu), *maps, "--assume-si"]) == 0
    out = capsys.readouterr().out
    assert "OK, a vehicle with 1 wheel(s)" in out
    assert "warning: " in out and "14 variable(s) declare no unit and are taken as SI (assume_si)" in out


def test_assume_si_runs_it_with_a_warning_in_the_summary(tmp_path, unitless_vehicle_fmu, sprung_vehicle_fmu):
    """assume_si = true: the same run, bit for bit, as the copy that declares SI units,
    and summary.json says which variables were taken as SI."""
    folder = run.run(_plan(tmp_path, _rigid_case(unitless_vehicle_fmu, assume_si=True), "a.toml").config,
                     tmp_path / "unitless", plots=False)
    notes = json.loads((folder.path / "summary.json").read_text())["run"]["notes"]
    warning = [n for n in notes if n.startswith("warning: ")]
    assert len(warning) == 1 and "14 variable(s) declare no unit and are taken as SI (assume_si)" in warning[0]
    assert "wheel[1].Fz" in warning[0] and "carbody.acc_z" in warning[0] and "v0" in warning[0]
    si = run.execute(_plan(tmp_path, _rigid_case(sprung_vehicle_fmu), "b.toml"))
    p = _plan(tmp_path, _rigid_case(unitless_vehicle_fmu, assume_si=True), "c.toml")
    assert p.vehicle_checks["py"].scales == {}
    unitless = run.execute(p)
    assert unitless.error is None and si.error is None
    a, b = _channels(si, "body.az", "wheel[1].Fz"), _channels(unitless, "body.az", "wheel[1].Fz")
    assert np.max(np.abs(a["body.az"])) > 0.05
    assert all(np.array_equal(a[n], b[n]) for n in a)


def test_a_vehicle_in_mm_kn_and_kmh_gives_the_si_result(tmp_path, sprung_vehicle_fmu, mm_vehicle_fmu):
    """Declared mm, mm/s, kN, km/h (UnitDefinitions with factors): converted by the
    master both ways, the run agrees with the SI vehicle's to round-off. Before: refused
    ("unit 'mm' (= 0.001 m), expected 'm' (SI, no scaling)")."""
    p = _plan(tmp_path, _rigid_case(mm_vehicle_fmu, parameters=_MM_PARAMETERS), "mm.toml")
    scales = p.vehicle_checks["py"].scales
    assert scales["wheel[1].z"] == ports.UnitScale("mm", 0.001) and scales["wheel[1].Fz"] == ports.UnitScale("kN", 1000.0)
    assert scales["v0"] == ports.UnitScale("km/h", _KMH) and "carbody.acc_z" not in scales
    assert any("wheel[1].Fz in 'kN'" in n and "converted by the master" in n for n in p.notes)
    mm = run.execute(p)
    si = run.execute(_plan(tmp_path, _rigid_case(sprung_vehicle_fmu), "si.toml"))
    assert mm.error is None and si.error is None
    names = ("body.az", "wheel[1].Fz", "wheel[1].x", "wheel[1].vx")
    a, b = _channels(si, *names), _channels(mm, *names)
    assert np.max(np.abs(a["body.az"])) > 0.05
    for n in names:
        scale = np.max(np.abs(a[n]))
        assert np.max(np.abs(b[n] - a[n])) <= 1e-12 * scale, n       # round-off, not a unit's factor
    z_si = si.recording.tunnel_channel("contact[1].z")
    assert np.max(np.abs(mm.recording.tunnel_channel("contact[1].z") - z_si)) <= 1e-12 * np.max(np.abs(z_si))


@pytest.mark.parametrize("unit, definition, reason", [
    ("s", "", "unit 's' is of dimension s, not that of 'N' (kg.m.s-2)"),
    ("kp", '<Unit name="kp"/>', "unit 'kp' has no UnitDefinition with a BaseUnit in the modelDescription:"
                                " it cannot be converted to 'N'"),
])
def test_a_wrong_or_unknown_unit_is_still_refused(tmp_path, unitless_vehicle_fmu, unit, definition, reason):
    defs = _DEFS.replace("</UnitDefinitions>", definition + "</UnitDefinitions>")
    fmu = edit_fmu(unitless_vehicle_fmu, tmp_path / "Wrong.fmu",
                   lambda xml: _declare_units(xml, {**_UNITS, "wheel[1].Fz": unit}, defs))
    with pytest.raises(ports.PortContractError) as e:
        _plan(tmp_path, _rigid_case(fmu, assume_si=True))
    assert f"  wheel[1].Fz: {reason}" in str(e.value)
    assert "1 problem)" in str(e.value)


def _tunnel_case(fmu, *, assume_si: bool | None = None, parameters: dict | None = None) -> str:
    """The Yang-Yau beam (SftTunnel) with the Python vehicle, for the SSP export."""
    text = _rigid_case(fmu, assume_si=assume_si, parameters=parameters)
    return 'preset = "yang-yau"\n' + text[text.index("[vehicles.py]"):].replace("entry_time = 1.0", "x_start = 0.0")


@pytest.mark.needs_tunnel
def test_ssp_export_of_a_unitless_vehicle_and_refusal_of_a_scaled_one(tmp_path, tunnel_fmu, unitless_vehicle_fmu,
                                                                     mm_vehicle_fmu):
    from sft_harness import ssp
    cfg = _plan(tmp_path, _tunnel_case(unitless_vehicle_fmu, assume_si=True), "u.toml").config
    ssp.export_ssp(cfg, tmp_path / "unitless.ssp")
    assert ssp.validate_ssp(tmp_path / "unitless.ssp") == []
    cfg = _plan(tmp_path, _tunnel_case(mm_vehicle_fmu, parameters=_MM_PARAMETERS), "mm.toml").config
    with pytest.raises(ssp.SspError) as e:
        ssp.export_ssp(cfg, tmp_path / "mm.ssp")
    assert "[vehicles.py] declares scaled units (wheel[1].x in 'mm'" in str(e.value)
    assert "wheel[1].Fz in 'kN'" in str(e.value) and "v0 in 'km/h'" in str(e.value)
    assert not (tmp_path / "mm.ssp").exists()


@pytest.mark.needs_tunnel
def test_a_vehicle_in_mm_kn_and_kmh_on_the_tunnel(tmp_path, tunnel_fmu, sprung_vehicle_fmu, mm_vehicle_fmu):
    """The same through SftTunnel: the midspan heave and the carbody acceleration of the
    mm/kN/km/h copy are the SI copy's to round-off."""
    mm = run.execute(_plan(tmp_path, _tunnel_case(mm_vehicle_fmu, parameters=_MM_PARAMETERS), "mm.toml"))
    si = run.execute(_plan(tmp_path, _tunnel_case(sprung_vehicle_fmu), "si.toml"))
    assert mm.error is None and si.error is None
    for channel in (lambda o: o.recording.tunnel_channel("monitor[2].w_z"),
                    lambda o: o.recording.vehicle_channel(0, "body.az")):
        a, b = channel(si), channel(mm)
        a, b = a - a[0], b - b[0]
        assert np.max(np.abs(a)) > 0.0
        assert np.max(np.abs(b - a)) <= 1e-12 * np.max(np.abs(a))
