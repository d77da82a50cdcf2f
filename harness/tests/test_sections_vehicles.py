"""The vehicle-model and whole-train studies (thesis Sections 6.2 and 6.8): their reduced
versions run through the real FMUs, their report sections are built, and the physics a
short run can check is checked."""

from __future__ import annotations

import numpy as np
import pytest

from sft_harness import report, study
from sft_harness.sections import common as cm
from sft_harness.sections import train as trainsec
from sft_harness.sections import vehicle_models as vm

pytestmark = pytest.mark.needs_tunnel


def _run(name: str, tmp_path, tunnel_fmu):
    st = study.reduced(study.load_study(name))
    res = study.run_study(st, tmp_path / name, jobs=2, progress=False)
    assert not res.failed, {k: res.records[k].get("error") for k in res.failed}
    _, cases, _, secs, _ = report.build_study_sections(tmp_path / name)
    assert all(c.ok for c in cases), [(c.label, c.status, c.error) for c in cases]
    return {c.label: c for c in cases}, secs[0]


@pytest.fixture(scope="module")
def vehicles(tmp_path_factory, tunnel_fmu):
    return _run("vehicle_models", tmp_path_factory.mktemp("vm"), tunnel_fmu)


@pytest.fixture(scope="module")
def whole_train(tmp_path_factory, tunnel_fmu):
    return _run("train", tmp_path_factory.mktemp("train"), tunnel_fmu)


def test_vehicle_models_section_has_its_figures_rows_and_answers(vehicles):
    cases, sec = vehicles
    assert len(sec.figures) == 4 and all(p.exists() and p.stat().st_size > 10_000 for p, _ in sec.figures)
    names = [r[0] for r in sec.comparison]
    assert any(n.startswith("passage time t = L/V at 100 m/s") for n in names)
    for rail in ("smooth rail", "Table 6.2 irregularity"):
        assert any("twist difference" in n and rail in n for n in names)
        assert any("heave difference" in n and rail in n for n in names)
    assert any(n.startswith("twist's contribution") for n in names)
    assert all(len(r) == 5 and all(str(x).strip() for x in r) for r in sec.comparison)
    assert len(sec.answers) == 3 and sec.findings["largest_twist_difference_irregular"] is not None


def test_vehicle_models_physics(vehicles):
    cases, _ = vehicles
    ml = cases["smooth-car-moving_load-v100"]
    # the passage time of the leading wheel is L / V
    w = cm.window(ml)
    assert w[1] - w[0] == pytest.approx(vm.length(ml) / 100.0, abs=1e-9)
    # equal static wheel loads in every model
    assert {round(vm.static_wheel_load(c)) for c in cases.values() if c.group != "variant"} == {113796}
    # smooth rail: the models agree (interaction through the tunnel's deflection only)
    for m in ("moving_mass", "sprung_mass", "car_6dof"):
        c = cases[f"smooth-car-{m}-v100"]
        assert vm._peak(c, "w_z") == pytest.approx(vm._peak(ml, "w_z"), rel=1e-3)
        assert vm._peak(c, "phi") == pytest.approx(vm._peak(ml, "phi"), rel=5e-3)
    # the moving load does not feel the irregularity: the same history on both rails
    a, b = vm.dynamic(ml, "w_z"), vm.dynamic(cases["irregular-car-moving_load-v100"], "w_z")
    assert np.max(np.abs(a[1] - b[1])) <= 1e-12 * np.max(np.abs(a[1]))
    # ... while the 6-DOF car's oscillating wheel forces change the twist by more than 2 %
    rows = {r["case"].label: r for r in vm.differences(list(cases.values()))}
    assert abs(rows["irregular-car-car_6dof-v100"]["phi_peak_rel"]) > 0.02
    assert abs(rows["smooth-car-car_6dof-v100"]["phi_peak_rel"]) < 0.005
    # linear in the load: P0 = 160 kN scales heave and twist by 160 / 113.796
    big = cases["smooth-car-moving_load_P160kN-v100"]
    for q in ("w_z", "phi"):
        assert vm._peak(big, q) / vm._peak(ml, q) == pytest.approx(160000.0 / 113796.0, rel=1e-6)
    # quasi-static closed form (modal static solution, smeared foundation): the twist is
    # quasi-static; the heave differs by the discrete cables and the dynamic amplification
    qs = vm.quasi_static(ml)
    assert vm._peak(ml, "phi") == pytest.approx(qs["phi"], rel=0.02)
    assert vm._peak(ml, "w_z") == pytest.approx(qs["w_z"], rel=0.10)


def test_train_section_has_its_figures_rows_and_answers(whole_train):
    cases, sec = whole_train
    assert len(sec.figures) == 5 and all(p.exists() and p.stat().st_size > 10_000 for p, _ in sec.figures)
    names = [r[0] for r in sec.comparison]
    assert "speed of Table 6.4" in names
    for role in ("single train car", "first car of the train", "last car of the train"):
        assert any(role in n for n in names)
    assert any(n.startswith("displacement envelopes") for n in names)
    assert any(n.startswith("heave-plane moment envelope M_z") for n in names)
    assert any(n.startswith("comfort along the train") for n in names)
    assert all(len(r) == 5 and all(str(x).strip() for x in r) for r in sec.comparison)
    assert sec.answers


def test_train_physics(whole_train):
    cases, _ = whole_train
    single, train = cases["car-v100"], cases["train8-v100"]
    assert trainsec.n_cars(train) == 8
    # each car's own crossing: L / V long, the cars car_length / V apart
    ws = [cm.window(train, f"car[{i}]") for i in range(1, 9)]
    assert all(w[1] - w[0] == pytest.approx(10.0, abs=1e-9) for w in ws)
    assert np.diff([w[0] for w in ws]) == pytest.approx([0.25] * 7, abs=1e-9)
    # the first car of the train rides like the single car; no car differs by more than 2 %
    q1 = cm.value(single, "car.W_quality_az_centre")
    qs = [trainsec.car_key(train, i, "W_quality_az_centre") for i in range(1, 9)]
    assert qs[0] == pytest.approx(q1, rel=0.01)
    assert max(abs(q / q1 - 1) for q in qs) < 0.02
    # the thesis' units are 100^0.3 lower
    assert cm.value(single, "car.W_quality_az_centre_thesis") == pytest.approx(q1 / 100 ** 0.3, rel=1e-9)
    # the sway envelopes overlap; the train's weight raises the sagging moment in the central part
    ey = trainsec.envelope_comparison(single, train, "w_y")
    ez = trainsec.envelope_comparison(single, train, "M_z")
    assert ey["max_diff_rel"] < 0.01
    assert ez["min_central_abs_mean"] > 0 and ez["min_central_train_higher"] > ez["n_central"] // 2


def test_each_case_carries_its_configuration_typed(vehicles, tmp_path):
    """cases.py reads each case's config.toml once into the harness' own Config: the
    sections read its attributes and the FMU parameters through one accessor each, and
    the first car's figures as attributes."""
    from sft_harness import cases as casesmod
    from sft_harness.config import Config, TrackSettings, Train
    cases, _ = vehicles
    irr, ml = cases["irregular-car-car_6dof-v100"], cases["smooth-car-moving_load-v100"]
    assert isinstance(irr.config, Config) and isinstance(irr.config.track, TrackSettings)
    assert irr.config.track.irregularity == "harmonic" and vm.rail(irr) == "harmonic"
    assert ml.config.track.irregularity == "none"
    assert isinstance(irr.train(), Train) and irr.train().car_length == 25.0
    assert ml.vehicle_param("vehicle_model") == "moving_load" and vm.model(ml) == "moving_load"
    assert irr.six_dof_car() and not ml.six_dof_car()
    assert ml.tunnel_param("no.such.parameter", 1.5) == 1.5
    assert irr.length_m == 1000.0 and cm.tunnel_length(irr) == 1000.0
    assert irr.car.W_quality_az_centre == cm.value(irr, "car.W_quality_az_centre") is not None
    # a case folder without config.toml: no configuration, no load case; a damaged one: the
    # same, and said (never silently)
    assert casesmod.read_case_config(tmp_path / "config.toml") == (None, None)
    (tmp_path / "config.toml").write_text("[tunnel\n")
    with pytest.warns(UserWarning, match="not valid TOML.*without its configuration"):
        assert casesmod.read_case_config(tmp_path / "config.toml") == (None, None)
