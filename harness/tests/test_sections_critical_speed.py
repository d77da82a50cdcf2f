"""The critical-speed study (thesis Section 6.2, Figs. 6.2-6.6, eqs. 6.2, 6.3): its closed
forms against hand values, and its reduced version run through the study machinery with
its report section (needs dist/SftTunnel.fmu; about 15 s on 2 cores)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sft_harness import report, sections, study
from sft_harness.sections import critical_speed as cs

needs_tunnel = pytest.mark.needs_tunnel


# --------------------------------------------------------------------------------------
# Closed forms
# --------------------------------------------------------------------------------------


def test_eq62_per_mode_against_hand_values():
    # L = pi: k_n = n. n = 1: sqrt(EI/m + kf/m) = sqrt(4 + 5) = 3
    assert cs.vcr_mode(1, math.pi, 4.0, 1.0, 5.0) == pytest.approx(3.0, rel=1e-12)
    # n = 2: sqrt(16 * 4 + 5) / 2 = sqrt(69) / 2
    assert cs.vcr_mode(2, math.pi, 4.0, 1.0, 5.0) == pytest.approx(math.sqrt(69) / 2, rel=1e-12)
    v = cs.vcr_modes(math.pi, 4.0, 1.0, 5.0, 3)
    assert v.shape == (3,) and v[0] == pytest.approx(3.0) and v[2] == pytest.approx(math.sqrt(81 * 4 + 5) / 3)


def test_eq63_against_hand_value_and_as_the_minimum_of_eq62():
    # (4 kf EI / m^2)^(1/4) = (4 * 4 * 4 / 4)^(1/4) = 2
    assert cs.vcr_graff(4.0, 4.0, 2.0) == pytest.approx(2.0, rel=1e-12)
    # eq. 6.3 is eq. 6.2's minimum over a continuous wavenumber: on a very long beam the lowest mode meets it
    EI, m, kf = 9.0e13, 4.27e5, 3.0e6
    n, v = cs.vcr_lowest_mode(1.0e6, EI, m, kf)
    assert v == pytest.approx(cs.vcr_graff(kf, EI, m), rel=1e-5)
    assert n == pytest.approx(cs.critical_wavenumber(kf, EI) * 1.0e6 / math.pi, abs=1)
    # ... and on a short one the lowest mode lies above it
    n, v = cs.vcr_lowest_mode(1000.0, EI, m, kf)
    assert n == 4 and v > cs.vcr_graff(kf, EI, m)
    # the thesis tunnel's numbers, by hand: V = sqrt(2 sqrt(kf EI) / m)
    assert cs.vcr_graff(kf, EI, m) == pytest.approx(math.sqrt(2 * math.sqrt(kf * EI) / m), rel=1e-12)


def test_static_deflections_against_hand_values():
    EI, kf, P = 9.0e13, 3.0e6, 1.6e5
    beta = (kf / (4 * EI)) ** 0.25
    assert cs.static_infinite([0.0], P, kf, EI) == pytest.approx(P * beta / (2 * kf), rel=1e-12)
    # a load at beta x = pi/2: e^(-pi/2) (cos + sin) = e^(-pi/2)
    x = math.pi / 2 / beta
    assert cs.static_infinite([x], P, kf, EI) == pytest.approx(P * beta / (2 * kf) * math.exp(-math.pi / 2), rel=1e-9)
    # the hinged modal beam with many modes, loaded at midspan of a long span, is the infinite beam
    L = 20000.0
    assert cs.static_modal(L / 2, [L / 2], P, L, EI, kf, 2000) == pytest.approx(
        cs.static_infinite([0.0], P, kf, EI), rel=2e-3)
    # one mode by hand: (2/L) sin^2(pi/2) P / (EI (pi/L)^4 + kf)
    L = 1000.0
    assert cs.static_modal(L / 2, [L / 2], P, L, EI, kf, 1) == pytest.approx(
        2 / L * P / (EI * (math.pi / L) ** 4 + kf), rel=1e-12)
    # loads off the beam do nothing
    assert cs.static_modal(L / 2, [-5.0, L + 5.0], P, L, EI, kf, 10) == 0.0
    # the largest over the car's positions at least the value with the car centred
    off = [0.0, 2.5, 18.0, 20.5]
    centred = cs.static_modal(L / 2, [L / 2 + 10.25 - o for o in off], P, L, EI, kf, 10)
    assert cs.quasi_static_max(L / 2, off, P, L, EI, kf, 10) >= centred * (1 - 1e-6)


def test_peak_and_plateau():
    xs = [1.0, 2.0, 3.0, 4.0, 5.0]
    ys = [-(x - 2.7) ** 2 + 10 for x in xs]
    x, y, i = cs.peak(xs, ys)
    assert x == pytest.approx(2.7) and y == pytest.approx(10.0) and i == 2
    # unsorted and uneven samples; the largest at an end of the range stays the sample
    assert cs.peak([3.0, 1.0, 2.0], [1.0, 3.0, 2.0])[:2] == (1.0, 3.0)
    assert cs.peak([], []) is None
    # coarse uneven samples: the vertex stays within half a step of the largest sample
    assert cs.peak([50.0, 280.0, 600.0], [1.0, 2.0, 1.2])[0] <= 440.0
    # plateau: within 98 % of the largest sample, linear between the samples
    lo, hi = cs.plateau([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 0.5, 0.0], frac=0.75)
    assert lo == pytest.approx(0.75) and hi == pytest.approx(1.5)
    assert cs.plateau([0.0, 1.0], [2.0, 1.0], frac=0.9) == (0.0, pytest.approx(0.2))   # the largest at an end


# --------------------------------------------------------------------------------------
# The reduced study and its section
# --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def reduced(tmp_path_factory):
    from sft_harness import DIST
    if not (DIST / "SftTunnel.fmu").exists():
        pytest.fail(f"{DIST / 'SftTunnel.fmu'} does not exist: build it with `make fmus`", pytrace=False)
    out = tmp_path_factory.mktemp("critical_speed")
    st = study.reduced(study.load_study("critical_speed"))
    res = study.run_study(st, out, jobs=2, progress=False, log=lambda m: None)
    sj, cases, st2 = report.load_cases(out)
    ctx = sections.Context(folder=out, figdir=out / "figures", cases=cases, study=st2, report=sj.report or {})
    return out, res, cases, cs.build(ctx)


@needs_tunnel
def test_reduced_study_runs_its_cases(reduced):
    _, res, cases, _ = reduced
    assert sorted(c.label for c in res.study.cases) == ["boef-v50", "boes-v280", "boes-v50", "boes-v600"]
    assert res.failed == [] and all(c.ok for c in cases)
    # the monitors the study sets (a String parameter) are where it asks
    c = next(c for c in cases if c.label == "boes-v280")
    assert c.summary.tunnel.monitors_x_m == {"1": 500.0, "2": 750.0, "3": 900.0}
    assert cs.support(c) == "BOES" and cs.support(next(c for c in cases if c.label == "boef-v50")) == "BOEF"


@needs_tunnel
def test_reduced_section_has_its_figures_rows_and_physics(reduced):
    _, _, cases, sec = reduced
    names = {p.name for p, _ in sec.figures}
    assert {"eq62_modes.png", "midspan_vs_speed.png", "envelope_critical.png", "time_critical.png"} <= names
    assert all(p.exists() and p.stat().st_size > 10_000 for p, _ in sec.figures)
    rows = {r[0].split(":")[0].split(" (")[0]: r for r in sec.comparison}
    assert any(k.startswith("critical speed") for k in rows)
    assert any(k.startswith("eq. 6.3") for k in rows)
    assert any(k.startswith("lowest critical speed of eq. 6.2") for k in rows)
    assert all(len(r) == 5 and all(r) for r in sec.comparison)
    by = {c.label: c for c in cases}
    mid = {lab: by[lab].figures.midspan.w_z.dynamic_max_abs for lab in by}
    # the resonance: the response near eq. 6.2's lowest mode is about twice the one well below or above it
    assert mid["boes-v280"] > 1.6 * mid["boes-v50"] and mid["boes-v280"] > 1.4 * mid["boes-v600"]
    f = sec.findings
    assert 150.0 < f["critical_speed_m_s"] < 450.0
    # the closed forms from the runs' own parameters: eq. 6.3 at or just below eq. 6.2's lowest mode,
    # the structural mass alone sqrt((m + m_a)/m) higher
    m, ma = cs.calc(by["boes-v50"], "section.mass_per_length"), cs.calc(by["boes-v50"], "section.added_mass")
    assert f["eq63_m_s"] <= f["eq62_lowest_m_s"] < 1.03 * f["eq63_m_s"]
    assert f["eq63_structural_m_s"] / f["eq63_m_s"] == pytest.approx(math.sqrt((m + ma) / m), rel=1e-9)
    # at 50 m/s the smeared foundation's midspan heave is the quasi-static modal closed form under the
    # four wheel loads (dynamic amplification below 3 %); the discrete supports within 10 % of it
    qs = cs.closed_forms(by["boef-v50"]).quasi_static_modal
    assert mid["boef-v50"] == pytest.approx(qs, rel=0.03)
    assert mid["boes-v50"] == pytest.approx(qs, rel=0.10)
    # the largest displacement at the critical speed lies in the right part of the tunnel, near the last monitor
    x = by["boes-v280"].figures.profile.w_z.x_dynamic_max
    assert x > 0.75 * cs.length(by["boes-v280"])
    d = cs.derived(by["boes-v280"])
    assert d["t_exit"] == pytest.approx(1.0 + (1000.0 + 20.5) / 280.0, abs=0.01)
    assert np.isfinite(d["right"]["max"]) and d["right"]["x"] == 900.0
