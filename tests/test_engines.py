"""The exported SSP in co-simulation engines the project did not write, against the
harness' own master, on the short case of tests/interop_case.toml (the thesis car
entering the 1 km tunnel at 0.5 s, 6 s, h = 5 ms, Jacobi).

Engines (sft_harness.engines, each in its own process): fmpy's SSP simulator; libcosim
(libcosimpy) on the SSP; libcosim on the same FMUs and start values connected through
the OSP variable groups of the OspModelDescription files; ecos (ecospy, with libtbb
from PyPI's tbb). All of them install from PyPI with the project's own files
(harness/pyproject.toml [test]); none is skipped.

The tolerances, from the measured differences (docs/interop.md, the table printed by
harness/benchmarks/engines_agreement.py):

- the engines among themselves: they read every output right after doStep, and differ
  only in their time arithmetic (fmpy and ecos accumulate t += h; libcosim counts
  integer nanoseconds): measured <= 4.8e-13 of the dynamic amplitude; allowed 1e-11.
- each engine against the harness: the harness sets the tunnel's rail state on the cars
  at t_n and reads their wheel forces (and carbody accelerations) again before they go
  to the tunnel, following the direct feedthrough SftTrainCar declares; the engines
  pass on the forces the cars computed with the rail state they held through the
  step. Measured: midspan heave 3.9e-8 m (5.2e-5 of its dynamic amplitude 7.5e-4 m),
  carbody az 1.35e-6 m/s2 (2.1e-6 of 0.63 m/s2); allowed 2e-4 and 1e-5 of the
  amplitudes (four to five times the measured).
- that this is the whole difference: a plain Jacobi loop over fmpy's FMU2Slave that
  reads the outputs after the step reproduces the engines (measured <= 3e-13, allowed
  1e-11 of the amplitude), and the same loop that re-reads the cars' outputs after
  setting their inputs reproduces the harness (measured: bit for bit; allowed 1e-12).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sft_harness import config, engines, run, ssp

HERE = Path(__file__).resolve().parent
CASE = HERE / "interop_case.toml"
HEAVE, AZ = "tunnel.monitor[2].w_z", "T1_car1.body.az"
OUTPUTS = (HEAVE, AZ)
EXTERNAL = ("fmpy", "libcosim", "libcosim-osp", "ecos")
#: max |engine - harness| / dynamic amplitude allowed (measured 5.2e-5 and 2.1e-6)
TOL_HARNESS = {HEAVE: 2e-4, AZ: 1e-5}
TOL_SAME_ORDER = 1e-11


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    out = tmp_path_factory.mktemp("engines") / "interop.ssp"
    ssp.export_ssp(CASE, out)
    return out


@pytest.fixture(scope="module")
def harness_run():
    p = run.plan(config.load_config(CASE))
    outcome = run.execute(p)
    assert outcome.error is None, outcome.error
    rec = outcome.recording
    assert p.record_every == 1 and rec.n == p.n_steps + 1 == 1201
    return rec.t[: rec.n], {HEAVE: rec.tunnel_channel("monitor[2].w_z"), AZ: rec.vehicle_channel(0, "body.az")}


_RUNS: dict[str, engines.EngineRun] = {}


@pytest.fixture(scope="module")
def engine_run(package):
    def get(name: str) -> engines.EngineRun:
        if name not in _RUNS:
            if name.startswith("loop-"):
                _RUNS[name] = engines.run_loop(package, OUTPUTS, order=name[len("loop-"):])
            else:
                _RUNS[name] = engines.run(name, package, OUTPUTS)
        return _RUNS[name]
    return get


def _amplitude(v: np.ndarray) -> float:
    return float(np.max(np.abs(v - v[0])))


def test_the_case_has_a_response(harness_run):
    _, h = harness_run
    assert 5e-4 < _amplitude(h[HEAVE]) < 2e-3   # the car's load at midspan: ~0.75 mm
    assert 0.3 < _amplitude(h[AZ]) < 1.5        # the 1 Hz irregularity: ~0.6 m/s2


@pytest.mark.parametrize("engine", EXTERNAL)
def test_engine_agrees_with_the_harness(engine, engine_run, harness_run):
    t_h, h = harness_run
    r = engine_run(engine)
    assert r.t.shape == t_h.shape
    np.testing.assert_allclose(r.t, t_h, rtol=0, atol=1e-12)
    line = []
    for o in OUTPUTS:
        v = r.values[o]
        if engine == "fmpy":
            assert np.isnan(v[0])  # fmpy records after each step: no sample at t0
        d = np.abs(v[1:] - h[o][1:])
        assert np.all(np.isfinite(d)), o
        rel = d.max() / _amplitude(h[o])
        line.append(f"{o}: max|diff| {d.max():.3e} ({rel:.2e} of the amplitude)")
        assert rel <= TOL_HARNESS[o], (engine, o, d.max(), rel)
    print(f"\n{engine} vs the harness ({r.wall_s:.2f} s): " + "; ".join(line))


def test_engines_agree_with_each_other(engine_run, harness_run):
    """They read the outputs at the same place; only their time arithmetic differs."""
    _, h = harness_run
    ref = engine_run("loop-after-step")
    for engine in EXTERNAL:
        r = engine_run(engine)
        for o in OUTPUTS:
            d = np.nanmax(np.abs(r.values[o][1:] - ref.values[o][1:]))
            assert d <= TOL_SAME_ORDER * _amplitude(h[o]), (engine, o, d)
    # libcosim read through the SSD and through the OSP groups: the same wiring
    for o in OUTPUTS:
        np.testing.assert_array_equal(engine_run("libcosim").values[o], engine_run("libcosim-osp").values[o])


def test_the_exchange_order_is_the_whole_difference(engine_run, harness_run):
    _, h = harness_run
    after_set = engine_run("loop-after-set")
    after_step = engine_run("loop-after-step")
    for o in OUTPUTS:
        amp = _amplitude(h[o])
        assert np.max(np.abs(after_set.values[o] - h[o])) <= 1e-12 * amp, o
        # and the order matters at the size the engines differ from the harness
        assert np.max(np.abs(after_step.values[o][1:] - h[o][1:])) > 1e-3 * TOL_HARNESS[o] * amp, o


def test_an_engine_failure_is_reported_not_a_crash(package, tmp_path):
    with pytest.raises(engines.EngineError, match="no component 'nowhere'"):
        engines.run("libcosim", package, ["nowhere.x"])
    with pytest.raises(engines.EngineError, match="not a connector of the package"):
        engines.run("fmpy", package, ["tunnel.profile[1].w_z"])
    broken = tmp_path / "broken.ssp"
    broken.write_bytes(b"not a zip archive")
    with pytest.raises(engines.EngineError, match="ecos: the run failed"):
        engines.run("ecos", broken, list(OUTPUTS))
