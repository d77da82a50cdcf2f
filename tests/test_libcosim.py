"""Each FMU in an independent co-simulation engine: libcosim of the Open Simulation
Platform (libcosimpy), against fmpy stepping the same FMU through the same case.

libcosim 0.0.6 ignores FMI 2.0 <Enumeration> variables ("Enumeration variable type not
supported, variable ... will be ignored"): SftTrainCar's `vehicle_model` and
`irregularity.kind`, SftTunnel's `waves.type`, `cables.layout` and seven more, so they
cannot be given an initial value through it. The engine therefore gets a copy of the
FMU whose modelDescription declares every Enumeration variable as <Integer> with the
same value reference and start value (an Enumeration is an Integer at the C API); the
binary is byte for byte the one under test.

libcosim counts time in integer nanoseconds and calls fmi2DoStep(t_i, t_{i+1} - t_i)
with t_i = (i * step_ns) / 1e9 in double, so its step sizes differ from h in the last
bits; fmpy is run both with counted steps (t = i h, fixed h) and with libcosim's time
arithmetic.
"""

from __future__ import annotations

import math
import zipfile
from dataclasses import dataclass
from typing import Callable

import numpy as np
import pytest

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

STEP_NS = 1_000_000  # 1 ms
DURATION_S = 3
N = DURATION_S * 1_000_000_000 // STEP_NS


def prescribed_rail(i):
    """A rail moving under the car (a 3 Hz bounce, 2 mm, wheels in pairs), at t_i."""
    t = i * STEP_NS / 1e9
    w = 2 * np.pi * 3.0
    names, values = [], []
    for k in range(1, 5):
        phase = 0.0 if k <= 2 else 0.7
        names += [f"wheel[{k}].z", f"wheel[{k}].vz"]
        values += [2e-3 * np.sin(w * t + phase), 2e-3 * w * np.cos(w * t + phase)]
    return names, values


def moving_wheels(i):
    """Four wheels of a bogie pair rolling along track 1 at 50 m/s from x = 400 m, each
    pressing with 2 MN and a 4 Hz, 20 % dynamic part, at t_i."""
    t = i * STEP_NS / 1e9
    v = 50.0
    names, values = [], []
    for k, trail in zip(range(1, 5), (0.0, 2.5, 17.5, 20.0)):
        names += [f"contact[{k}].x", f"contact[{k}].vx", f"contact[{k}].Fz"]
        values += [400.0 - trail + v * t, v, 2e6 * (1 + 0.2 * math.sin(2 * math.pi * 4.0 * t + k))]
    return names, values


@dataclass(frozen=True)
class Case:
    real: dict            # initial values of Real parameters
    integer: dict         # ... and of Integer/Enumeration ones
    observed: list        # outputs compared in the free run
    min_amplitude: float  # the smallest dynamic amplitude max|y - y(0)| of each observed output
    label: str
    inputs: Callable      # inputs(i) -> (names, values), overridden every step
    override_observed: list
    override_min: float   # the response of the first override_observed output to the inputs


CASES = {
    "SftTrainCar": Case(
        real={"speed": 100.0, "irregularity.amplitude": 7e-3, "irregularity.wavelength": 50.0},
        integer={"vehicle_model": 4, "irregularity.kind": 1},
        observed=["body.az", "body.az_front", "body.az_rear"], min_amplitude=0.1,
        label="6-DOF car at 100 m/s over a rigid track, r0 = 7 mm, gamma0 = 50 m",
        inputs=prescribed_rail, override_observed=["body.az", "body.az_front", "body.az_rear"]
        + [f"wheel[{k}].Fz" for k in range(1, 5)], override_min=0.01),
    # LC8-like (Table 5.8's 4.5 m / 12 s beam sea and a 1.5 m/s current), with the
    # waves ramped in over 1 s instead of 20 s, so that 3 s show a response.
    "SftTunnel": Case(
        real={"waves.height": 4.5, "waves.period": 12.0, "current.speed": 1.5, "waves.ramp_duration": 1.0},
        integer={"waves.type": 1},
        observed=["monitor[2].w_y", "monitor[2].w_z", "monitor[2].a_y", "monitor[2].a_z", "monitor[1].M_y",
                  "cables.min_tension"], min_amplitude=1e-5,
        label="tunnel in LC8-like waves and current, waves ramped over 1 s",
        inputs=moving_wheels, override_observed=["monitor[2].w_z", "monitor[2].a_z", "monitor[2].phi"]
        + [f"contact[{k}].{q}" for k in (1, 4) for q in ("z", "vz", "y", "vy")], override_min=1e-5),
}


log_output_level(CosimLogLevel.ERROR)


@pytest.fixture(scope="module")
def libcosim_fmu(fmu, fmu_path, variables, tmp_path_factory):
    """The Integer copy of the FMU (sft_harness.ssp.integer_enumerations_copy, which
    the SSP tools of the harness use too)."""
    from sft_harness.ssp import integer_enumerations_copy

    enums = variables.of_type("Enumeration")
    out = tmp_path_factory.mktemp(f"libcosim-{fmu.name}") / f"{fmu.name}.fmu"
    count = integer_enumerations_copy(fmu_path, out)
    assert count == len(enums) > 0, f"expected the {len(enums)} Enumerations {enums}, replaced {count}"
    with zipfile.ZipFile(fmu_path) as zi, zipfile.ZipFile(out) as zo:
        assert zi.namelist() == zo.namelist()
        for name in zi.namelist():
            if name != "modelDescription.xml":
                assert zi.read(name) == zo.read(name), name
    return out


class LibcosimRun:
    """One execution with the FMU as its only slave."""

    def __init__(self, fmu_file, case, observed):
        self.ex = CosimExecution.from_step_size(step_size=STEP_NS)
        self.slave = CosimLocalSlave(fmu_path=str(fmu_file), instance_name="slave")
        self.idx = self.ex.add_local_slave(self.slave)
        assert self.idx >= 0
        self.vr = {v.name.decode(): v.reference for v in self.ex.slave_variables(self.idx)}
        self.series = CosimObserver.create_time_series()
        self.last = CosimObserver.create_last_value()
        self.override = CosimManipulator.create_override()
        assert self.ex.add_observer(self.series) and self.ex.add_observer(self.last)
        assert self.ex.add_manipulator(self.override)
        for name, v in case.real.items():
            assert self.ex.real_initial_value(self.idx, self.vr[name], v), name
        for name, v in case.integer.items():
            assert self.ex.integer_initial_value(self.idx, self.vr[name], v), name
        self.observed = observed
        for name in observed:
            assert self.series.start_time_series(self.idx, self.vr[name], CosimVariableType.REAL)

    def samples(self, name, n):
        """Samples of steps 0..n, in order (read in overlapping chunks: from_step=0
        returns one sample fewer than asked)."""
        got = {}
        for s in range(0, n + 1, 500):
            times, steps, values = self.series.time_series_real_samples(
                self.idx, self.vr[name], from_step=s, sample_count=501)
            got.update((st, (t, v)) for st, t, v in zip(steps, times, values))
        assert sorted(got) == list(range(n + 1)), f"steps missing from libcosim's time series of {name}"
        t_ns = np.array([got[i][0] for i in range(n + 1)])
        np.testing.assert_array_equal(t_ns, np.arange(n + 1) * STEP_NS)
        return np.array([got[i][1] for i in range(n + 1)])


def fmpy_run(new_slave, variables, case, n, observed, *, libcosim_time, inputs=None):
    """The same case through fmpy's FMU2Slave: outputs at steps 0..n."""
    s = new_slave(f"fmpy-{'ns' if libcosim_time else 'counted'}")
    s.setupExperiment(startTime=0.0)
    s.setReal([variables[k] for k in case.real], list(case.real.values()))
    s.setInteger([variables[k] for k in case.integer], list(case.integer.values()))
    s.enterInitializationMode()
    s.exitInitializationMode()
    vrs = [variables[k] for k in observed]
    rec = np.empty((n + 1, len(vrs)))
    rec[0] = s.getReal(vrs)
    h = STEP_NS / 1e9
    for i in range(n):
        if libcosim_time:
            t, t_next = (i * STEP_NS) / 1e9, ((i + 1) * STEP_NS) / 1e9
            args = (t, t_next - t)
        else:
            args = (i * h, h)
        if inputs is not None:
            names, values = inputs(i)
            s.setReal([variables[k] for k in names], values)
        s.doStep(*args)
        rec[i + 1] = s.getReal(vrs)
    s.terminate()
    s.freeInstance()
    return rec


def test_libcosim_loads_the_original_fmu(fmu, fmu_path, variables):
    """The original FMU loads; it shows why the Integer copy is needed."""
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="slave")
    idx = ex.add_local_slave(slave)
    assert idx >= 0, "libcosim refused to load the FMU"
    names = {v.name.decode() for v in ex.slave_variables(idx)}
    enums = set(variables.of_type("Enumeration"))
    missing = sorted(enums - names)
    print(f"\nlibcosim's variable list of the original {fmu.name} lacks: {missing}")
    case = CASES[fmu.name]
    assert {fmu.output, fmu.input, *case.real, *case.observed} <= names
    assert set(variables.by_name) - names == enums - names  # nothing but Enumerations is left out


def test_free_run_libcosim_equals_fmpy(fmu, libcosim_fmu, new_slave, variables):
    case = CASES[fmu.name]
    obs = case.observed
    run = LibcosimRun(libcosim_fmu, case, obs)
    assert run.ex.step(N), "libcosim execution step failed"
    assert run.ex.status().current_time == N * STEP_NS
    lc = np.column_stack([run.samples(name, N) for name in obs])
    last = run.last.last_real_values(run.idx, [run.vr[b] for b in obs])
    np.testing.assert_array_equal(lc[-1], last)

    counted = fmpy_run(new_slave, variables, case, N, obs, libcosim_time=False)
    same_time = fmpy_run(new_slave, variables, case, N, obs, libcosim_time=True)

    amplitude = np.max(np.abs(counted - counted[0]), axis=0)  # the dynamic part
    assert np.all(amplitude > case.min_amplitude), dict(zip(obs, amplitude))  # a real response
    rel = np.max(np.abs(lc - counted), axis=0) / amplitude
    rel_same = np.max(np.abs(lc - same_time), axis=0) / amplitude
    print(f"\n{fmu.name}: libcosimpy vs fmpy, {case.label}, h = 1 ms, {DURATION_S} s ({N} steps):")
    for name, a, r, r2 in zip(obs, amplitude, rel, rel_same):
        print(f"  {name:20s} max|y - y(0)| = {a:.6e}, max|diff|/max|y - y(0)|: vs fmpy counted steps t = n h: "
              f"{r:.3e}; vs fmpy with libcosim's ns time arithmetic: {r2:.3e}")
    # libcosim's step sizes (t_{i+1} - t_i from integer ns) differ from h in the last
    # bits (which changes the car's RK4 substep count of some steps); nothing else differs.
    assert np.all(rel < 1e-9)
    np.testing.assert_array_equal(lc, same_time)


def test_override_manipulator_inputs_libcosim_equals_fmpy(fmu, libcosim_fmu, new_slave, variables):
    """The inputs overridden every step through a CosimManipulator."""
    case = CASES[fmu.name]
    observed = case.override_observed
    n = 1000
    run = LibcosimRun(libcosim_fmu, case, observed)
    for i in range(n):
        names, values = case.inputs(i)
        assert run.override.slave_real_values(run.idx, [run.vr[k] for k in names], values)
        assert run.ex.step(1)
    lc = np.column_stack([run.samples(name, n) for name in observed])
    ref = fmpy_run(new_slave, variables, case, n, observed, libcosim_time=True, inputs=case.inputs)
    diff = np.max(np.abs(lc - ref), axis=0)
    print(f"\n{fmu.name}: libcosimpy (override manipulator) vs fmpy, prescribed inputs, {n} steps: "
          f"max|diff| per output {dict(zip(observed, diff.tolist()))}")
    assert np.max(np.abs(ref[:, 0] - ref[0, 0])) > case.override_min
    np.testing.assert_array_equal(lc, ref)
