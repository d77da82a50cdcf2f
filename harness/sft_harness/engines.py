"""Run an exported SSP (``sft export-ssp``) in co-simulation engines the project did
not write, and read back the same outputs from each::

    python -m sft_harness.engines fmpy     system.ssp out.npz tunnel.monitor[2].w_z T1_car1.body.az
    python -m sft_harness.engines libcosim system.ssp out.npz tunnel.monitor[2].w_z T1_car1.body.az
    python -m sft_harness.engines ecos     system.ssp out.npz tunnel.monitor[2].w_z T1_car1.body.az

An output is ``<component>.<variable>``. Each engine runs the package's DefaultExperiment
(start and stop time) with the step of its OSP annotation (``--step`` overrides it) and
returns the outputs at every communication point t_n = t0 + n h, n = 0..N, as the
values the engine read after the step that ends at t_n (n = 0: after initialization).

The engines, and what each needs (docs/interop.md):

- ``fmpy``: fmpy's SSP simulator (``fmpy.ssp.simulation.simulate_ssp``, PyPI fmpy). It
  does not apply the package's parameter bindings itself: it takes one parameter set
  with hierarchical names. :func:`run_fmpy` reads each component's bound .ssv with
  fmpy's own ``read_ssv`` and prefixes the component name. It also sets a Boolean
  parameter to ``value != 0.0``, which makes the SSV literal "false" true; the set it
  gets carries 0.0 and 1.0 for false and true. It records only the connectors the SSD
  declares, labels the outputs after the step from t with t (shifted to t + h here),
  sets every input to 0 for the first step (the inputs are its connectors' values,
  which start at 0) and accumulates its time as t += h.
- ``libcosim``: the Open Simulation Platform's libcosim through libcosimpy (PyPI),
  ``CosimExecution.from_ssp_file`` with its fixed-step (Jacobi) algorithm; time in
  integer nanoseconds, so h must be a whole number of ns.
- ``ecos``: ecos through ecospy (PyPI); its native library needs libtbb.so.12, which
  PyPI's ``tbb`` package installs into the environment's lib/ (loaded here before
  ecospy). It reads SSP 1.0 only; its time accumulates as t += h.

libcosim 0.0.6 and ecos 0.7 ignore FMI 2.0 Enumeration variables ("not supported ...
will be ignored"), so the SftTrainCar's ``vehicle_model`` and ``irregularity.kind`` and
the tunnel's enumerations would silently keep their defaults. Both therefore get a
copy of the package whose FMUs declare every Enumeration as an Integer
(:func:`sft_harness.ssp.integer_enumerations_ssp`; the binaries are the same bytes,
an Enumeration is an Integer at the C API).

:func:`run` starts each engine in its own Python process (a crash of an engine's
native code cannot take the caller down) and returns an :class:`EngineRun`.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import subprocess
import sys
import tempfile
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

ENGINES = ("fmpy", "libcosim", "ecos", "libcosim-osp")


class EngineError(RuntimeError):
    """An engine could not run the package; the message says which and why."""


@dataclass
class EngineRun:
    engine: str
    t: np.ndarray                     # t_n, n = 0..N (the engine's own time arithmetic)
    values: dict[str, np.ndarray]     # output -> samples at t_n (NaN where the engine has none)
    wall_s: float
    notes: list[str] = field(default_factory=list)


@dataclass
class Experiment:
    """Start, stop and step of a package (DefaultExperiment and the OSP annotation)."""

    t0: float
    stop: float
    step: float

    @property
    def n_steps(self) -> int:
        return int(round((self.stop - self.t0) / self.step))


def experiment_of(ssp: str | Path, step: float | None = None) -> Experiment:
    from lxml import etree

    from .ssp import OSP_SSP, SSD

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    de = root.find(f"{{{SSD}}}DefaultExperiment")
    if de is None or de.get("stopTime") is None:
        raise EngineError(f"{ssp}: no DefaultExperiment with a stopTime")
    alg = root.find(f".//{{{OSP_SSP}}}FixedStepAlgorithm")
    h = step if step is not None else (float(alg.get("baseStepSize")) if alg is not None else None)
    if h is None:
        raise EngineError(f"{ssp}: no step: give --step (no osp:FixedStepAlgorithm annotation)")
    return Experiment(float(de.get("startTime", 0.0)), float(de.get("stopTime")), h)


def _split(output: str) -> tuple[str, str]:
    comp, sep, var = output.partition(".")
    if not sep:
        raise EngineError(f"output {output!r}: expected <component>.<variable>")
    return comp, var


# --------------------------------------------------------------------------------------
# fmpy
# --------------------------------------------------------------------------------------


def fmpy_parameter_set(ssp: str | Path):
    """One fmpy ParameterSet of every component's bound parameter sets, with the
    component name prefixed (what simulate_ssp takes), Booleans as 0.0 / 1.0."""
    from fmpy.ssp.ssd import ParameterSet, read_ssd, read_ssv

    ssd = read_ssd(str(ssp))
    merged = ParameterSet(name="bound")
    for comp in ssd.system.elements:
        for b in comp.parameterBindings:
            if b.source is None:
                continue
            for p in read_ssv(str(ssp), resource=b.source).parameters:
                p.name = f"{comp.name}.{p.name}"
                if p.type == "Boolean":
                    p.value = 1.0 if p.value in ("true", "1") else 0.0
                merged.parameters.append(p)
    return merged


def run_fmpy(ssp: str | Path, outputs: Sequence[str], step: float | None = None) -> EngineRun:
    from fmpy.ssp.simulation import simulate_ssp

    ex = experiment_of(ssp, step)
    start = time.perf_counter()
    res = simulate_ssp(str(ssp), start_time=ex.t0, stop_time=ex.stop, step_size=ex.step,
                       parameter_set=fmpy_parameter_set(ssp))
    wall = time.perf_counter() - start
    n = ex.n_steps
    rows = res[:n]  # `while time < stop` with t += h may add one step past the stop time
    t = np.concatenate([[ex.t0], rows["time"] + ex.step])
    values = {}
    for o in outputs:
        if o not in res.dtype.names:
            raise EngineError(f"fmpy: {o} is not a connector of the package (fmpy records connectors only)")
        values[o] = np.concatenate([[np.nan], rows[o]])
    return EngineRun("fmpy", t, values, wall, [
        "no sample at t0 (fmpy records after each step)",
        "inputs 0 during the first step (connector values start at 0)"])


# --------------------------------------------------------------------------------------
# libcosim
# --------------------------------------------------------------------------------------


def run_libcosim(ssp: str | Path, outputs: Sequence[str], step: float | None = None) -> EngineRun:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    from .ssp import integer_enumerations_ssp

    log_output_level(CosimLogLevel.ERROR)
    ex = experiment_of(ssp, step)
    step_ns = round(ex.step * 1e9)
    if abs(step_ns / 1e9 - ex.step) > 1e-15 * max(1.0, ex.step) or step_ns <= 0:
        raise EngineError(f"libcosim: the step {ex.step!r} s is not a whole number of nanoseconds")
    with tempfile.TemporaryDirectory(prefix="sft-libcosim-") as tmp:
        copy = integer_enumerations_ssp(ssp, Path(tmp) / "system.ssp")
        start = time.perf_counter()
        return _libcosim_execution("libcosim", CosimExecution.from_ssp_file(str(copy), step_size=step_ns), ex,
                                   outputs, [f"integer-ns time: doStep(t_i, t_(i+1) - t_i), t_i = i * {step_ns} ns"],
                                   start)


def _libcosim_execution(name: str, execution, ex: Experiment, outputs: Sequence[str], notes: list[str],
                        start: float) -> EngineRun:
    """Step a libcosim execution N times, recording `outputs` with a time-series observer;
    `start` is when loading the system began (for the wall time)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    n = ex.n_steps
    index = {i.name.decode(): i.index for i in execution.slave_infos()}
    series = CosimObserver.create_time_series(buffer_size=n + 10)
    if not execution.add_observer(series):
        raise EngineError(f"{name}: cannot add the time-series observer")
    refs = {}
    for o in outputs:
        comp, var = _split(o)
        if comp not in index:
            raise EngineError(f"{name}: no component {comp!r} (has {', '.join(sorted(index))})")
        vr = {v.name.decode(): v.reference for v in execution.slave_variables(index[comp])}
        if var not in vr:
            raise EngineError(f"{name}: {comp} has no variable {var!r}")
        refs[o] = (index[comp], vr[var])
        series.start_time_series(index[comp], vr[var], CosimVariableType.REAL)
    if not execution.step(n):
        raise EngineError(f"{name}: the execution failed (its log says why)")
    wall = time.perf_counter() - start
    values, t = {}, None
    for o, (si, vr) in refs.items():
        got = {}
        for s in range(0, n + 1, 1000):
            times, steps, vals = series.time_series_real_samples(si, vr, from_step=s, sample_count=1001)
            got.update((st, (tt, v)) for st, tt, v in zip(steps, times, vals))
        if sorted(got) != list(range(n + 1)):
            raise EngineError(f"{name}: steps missing from the time series of {o}")
        values[o] = np.array([got[i][1] for i in range(n + 1)])
        t = np.array([got[i][0] for i in range(n + 1)]) / 1e9
    return EngineRun(name, t, values, wall, notes)


# --------------------------------------------------------------------------------------
# ecos
# --------------------------------------------------------------------------------------


def load_tbb() -> None:
    """libtbb.so.12 for ecospy's native library: from PyPI's tbb package in this
    environment's lib/, else the system's (Debian: libtbb12)."""
    for cand in (Path(sys.prefix) / "lib" / "libtbb.so.12", "libtbb.so.12"):
        try:
            ctypes.CDLL(str(cand), mode=ctypes.RTLD_GLOBAL)
            return
        except OSError:
            continue
    raise EngineError("ecos: libtbb.so.12 not found: pip install tbb (PyPI) or apt-get install libtbb12")


def run_ecos(ssp: str | Path, outputs: Sequence[str], step: float | None = None) -> EngineRun:
    load_tbb()
    from ecospy import EcosSimulation
    from ecospy.lib import EcosLib

    from .ssp import integer_enumerations_ssp

    EcosLib.set_log_level("err")
    ex = experiment_of(ssp, step)
    n = ex.n_steps
    with tempfile.TemporaryDirectory(prefix="sft-ecos-") as tmp:
        copy = integer_enumerations_ssp(ssp, Path(tmp) / "system.ssp")
        from lxml import etree

        with zipfile.ZipFile(copy) as z:
            names = {etree.fromstring(z.read(f)).get("name") for f in z.namelist() if f.endswith(".ssv")}
        if len(names) != 1:
            raise EngineError(f"ecos: expected one parameter-set name across the components, got {sorted(names)}")
        start = time.perf_counter()
        sim = EcosSimulation(step_size=ex.step, ssp_path=str(copy))
        try:
            if not sim.init(ex.t0, names.pop()):
                raise EngineError(f"ecos: init failed: {EcosLib.get_last_error()}")
            ids = [o.replace(".", "::", 1) for o in outputs]
            rec = np.empty((n + 1, len(ids)))
            t = np.empty(n + 1)
            get = sim.get_real
            rec[0] = [get(i) for i in ids]
            t[0] = sim.get_time()
            for i in range(1, n + 1):
                t[i] = sim.step(1)
                rec[i] = [get(x) for x in ids]
            wall = time.perf_counter() - start
        finally:
            sim.free()
    return EngineRun("ecos", t, {o: rec[:, q] for q, o in enumerate(outputs)}, wall,
                     ["accumulated time t += h"])


# --------------------------------------------------------------------------------------
# libcosim through the OSP interface descriptions
# --------------------------------------------------------------------------------------


def osp_system_structure(ssp_dir: Path, step: float, t0: float = 0.0) -> bytes:
    """An OspSystemStructure.xml (libcosim's OSP configuration) for an extracted
    package: the same simulators and start values, but every contact connected as
    OSP variable groups (``VariableGroupConnection`` of each typed group of
    wheel[k] to the same group of contact[j], :func:`ssp.contact_groups`) instead of
    variable by variable; the groups come from the FMUs' OspModelDescription files,
    which libcosim reads beside each FMU."""
    import xml.etree.ElementTree as ET

    from lxml import etree

    from . import ports
    from .ssp import SSD, SSV, contact_groups

    ns = {"ssd": SSD, "ssv": SSV}
    ssd = etree.parse(str(ssp_dir / "SystemStructure.ssd")).getroot()
    OSS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
    ET.register_namespace("", OSS)
    q = lambda tag: f"{{{OSS}}}{tag}"  # noqa: E731
    root = ET.Element(q("OspSystemStructure"), version="0.1")
    ET.SubElement(root, q("StartTime")).text = repr(t0)
    ET.SubElement(root, q("BaseStepSize")).text = repr(step)
    ET.SubElement(root, q("Algorithm")).text = "fixedStep"
    sims = ET.SubElement(root, q("Simulators"))
    for comp in ssd.iterfind(".//ssd:Component", ns):
        s = ET.SubElement(sims, q("Simulator"), name=comp.get("name"), source=comp.get("source"))
        iv = ET.SubElement(s, q("InitialValues"))
        for b in comp.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", ns):
            pset = etree.parse(str(ssp_dir / b.get("source"))).getroot()
            for p in pset.iterfind("ssv:Parameters/ssv:Parameter", ns):
                typed = p[0]
                kind = etree.QName(typed).localname
                e = ET.SubElement(iv, q("InitialValue"), variable=p.get("name"))
                ET.SubElement(e, q(kind), value=typed.get("value"))
    conns = ET.SubElement(root, q("Connections"))
    pairs = set()
    for c in ssd.iterfind(".//ssd:Connection", ns):
        a, b = (c.get("startElement"), c.get("startConnector")), (c.get("endElement"), c.get("endConnector"))
        (car, wheel), (tun, contact) = (a, b) if ports.indices([a[1]], "wheel") else (b, a)
        pairs.add((car, ports.indices([wheel], "wheel")[0], tun, ports.indices([contact], "contact")[0]))
    for car, k, tun, j in sorted(pairs):
        for gw, gc in zip(contact_groups("wheel", k), contact_groups("contact", j)):
            vgc = ET.SubElement(conns, q("VariableGroupConnection"))
            ET.SubElement(vgc, q("VariableGroup"), simulator=car, name=gw.name)
            ET.SubElement(vgc, q("VariableGroup"), simulator=tun, name=gc.name)
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="UTF-8", xml_declaration=False)


def run_libcosim_osp(ssp: str | Path, outputs: Sequence[str], step: float | None = None) -> EngineRun:
    """libcosim on the package's FMUs and start values, connected through the OSP
    variable groups (:func:`osp_system_structure`) rather than the SSD."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    from .ssp import integer_enumerations_ssp

    log_output_level(CosimLogLevel.ERROR)
    ex = experiment_of(ssp, step)
    with tempfile.TemporaryDirectory(prefix="sft-libcosim-osp-") as tmp:
        d = Path(tmp)
        with zipfile.ZipFile(integer_enumerations_ssp(ssp, d / "system.ssp")) as z:
            z.extractall(d / "system")
        missing = [f for f in ("SftTunnel", "SftTrainCar")
                   if not (d / "system" / "resources" / f"{f}_OspModelDescription.xml").exists()]
        if missing:
            raise EngineError(f"libcosim-osp: the package has no OspModelDescription for {', '.join(missing)}")
        cfg = d / "system" / "OspSystemStructure.xml"
        cfg.write_bytes(osp_system_structure(d / "system", ex.step, ex.t0))
        start = time.perf_counter()
        return _libcosim_execution("libcosim-osp", CosimExecution.from_osp_config_file(str(cfg)), ex, outputs,
                                   ["connected by OSP variable groups (OspSystemStructure.xml)"], start)


# --------------------------------------------------------------------------------------
# A minimal Jacobi loop in either exchange order (the explanation of the differences)
# --------------------------------------------------------------------------------------


def run_loop(ssp: str | Path, outputs: Sequence[str], step: float | None = None,
             order: str = "after-step") -> EngineRun:
    """Jacobi over the package's FMUs with fmpy's FMU2Slave, counted steps t_n = t0 + n h,
    the start values of its parameter sets; the exchange at each communication point in
    one of two orders:

    - ``after-step``: every FMU's outputs are read right after its doStep and become the
      other FMUs' inputs for the next step (what fmpy's SSP simulator, libcosim and ecos
      do): a vehicle's wheel forces at t_n are those it computed with the rail state it
      held through the step, not with the rail state at t_n;
    - ``after-set``: the tunnel's outputs are set on the vehicles first, and the
      vehicles' outputs are read again before they go to the tunnel (what the harness'
      master does, following the direct feedthrough of the wheel forces on the rail
      state that SftTrainCar declares): everything at t_n is consistent with the inputs
      at t_n.
    """
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.ssp.ssd import read_ssd, read_ssv

    if order not in ("after-step", "after-set"):
        raise EngineError(f"order {order!r}: 'after-step' or 'after-set'")
    ex = experiment_of(ssp, step)
    n, h = ex.n_steps, ex.step
    start = time.perf_counter()
    ssd = read_ssd(str(ssp))
    with tempfile.TemporaryDirectory(prefix="sft-loop-") as tmp:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(tmp)
        slaves, variables = {}, {}
        try:
            for comp in ssd.system.elements:
                fmu = str(Path(tmp) / comp.source)
                md = read_model_description(fmu)
                variables[comp.name] = {v.name: v for v in md.modelVariables}
                s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, str(Path(tmp) / comp.name)),
                              modelIdentifier=md.coSimulation.modelIdentifier, instanceName=comp.name)
                s.instantiate()
                slaves[comp.name] = s
                s.setupExperiment(startTime=ex.t0)
                for b in comp.parameterBindings:
                    for p in read_ssv(str(ssp), resource=b.source).parameters:
                        v = variables[comp.name][p.name]
                        if v.type == "Real":
                            s.setReal([v.valueReference], [float(p.value)])
                        elif v.type in ("Integer", "Enumeration"):
                            s.setInteger([v.valueReference], [int(p.value)])
                        elif v.type == "Boolean":
                            s.setBoolean([v.valueReference], [p.value in ("true", "1")])
                        else:
                            s.setString([v.valueReference], [p.value])
            for s in slaves.values():
                s.enterInitializationMode()
            for s in slaves.values():
                s.exitInitializationMode()
            vr = lambda c, name: variables[c][name].valueReference  # noqa: E731
            links = [(c.startElement, vr(c.startElement, c.startConnector), c.endElement, vr(c.endElement, c.endConnector))
                     for c in ssd.system.connections]
            tunnel = next(c.name for c in ssd.system.elements
                          if any(k.name.startswith("contact[") for k in c.connectors))
            first = [tunnel] + [c for c in slaves if c != tunnel]

            def exchange(from_comp: str | None = None) -> None:
                for a, va, b, vb in links:
                    if from_comp is None or a == from_comp:
                        slaves[b].setReal([vb], slaves[a].getReal([va]))

            probes = [(c, vr(c, v)) for c, v in map(_split, outputs)]
            rec = np.empty((n + 1, len(probes)))
            t = ex.t0 + np.arange(n + 1) * h
            for i in range(n + 1):
                if order == "after-set":
                    exchange(tunnel)                 # rail state at t_i to the vehicles,
                    for c in first[1:]:
                        exchange(c)                  # their forces, with it, to the tunnel
                rec[i] = [slaves[c].getReal([r])[0] for c, r in probes]
                if order == "after-step":
                    exchange()                       # outputs after the step -> inputs
                if i < n:
                    for s in slaves.values():
                        s.doStep(currentCommunicationPoint=t[i], communicationStepSize=h)
        finally:
            for s in slaves.values():
                s.terminate()
                s.freeInstance()
    return EngineRun(f"loop-{order}", t, {o: rec[:, q] for q, o in enumerate(outputs)}, time.perf_counter() - start,
                     [f"fmpy FMU2Slave Jacobi, outputs read {order.replace('-', ' ')}"])


RUNNERS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos, "libcosim-osp": run_libcosim_osp,
           "loop-after-step": lambda s, o, h=None: run_loop(s, o, h, "after-step"),
           "loop-after-set": lambda s, o, h=None: run_loop(s, o, h, "after-set")}


# --------------------------------------------------------------------------------------
# Each engine in its own process
# --------------------------------------------------------------------------------------


def run(engine: str, ssp: str | Path, outputs: Sequence[str], step: float | None = None,
        timeout: float = 600.0) -> EngineRun:
    """Run `engine` on `ssp` in a child Python process; raises :class:`EngineError`
    with the child's last lines when it fails or crashes."""
    if engine not in RUNNERS:
        raise EngineError(f"unknown engine {engine!r} (known: {', '.join(ENGINES)})")
    with tempfile.TemporaryDirectory(prefix="sft-engine-") as tmp:
        out = Path(tmp) / "run.npz"
        cmd = [sys.executable, "-m", "sft_harness.engines", engine, str(ssp), str(out), *outputs]
        if step is not None:
            cmd += ["--step", repr(step)]
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                              env={**os.environ, "PYTHONUNBUFFERED": "1"})
        if done.returncode != 0 or not out.exists():
            tail = "\n".join((done.stderr or done.stdout).strip().splitlines()[-8:])
            how = f"exit status {done.returncode}" if done.returncode >= 0 else f"signal {-done.returncode}"
            raise EngineError(f"{engine}: the run failed ({how}):\n{tail}")
        data = np.load(out, allow_pickle=False)
        meta = json.loads(str(data["meta"]))
        return EngineRun(engine, data["t"], {o: data[f"v{q}"] for q, o in enumerate(meta["outputs"])},
                         meta["wall_s"], meta["notes"])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sft_harness.engines", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("engine", choices=list(RUNNERS))
    ap.add_argument("ssp", type=Path)
    ap.add_argument("out", type=Path, help="the samples, as .npz (t, v0, v1, ... in the order of the outputs)")
    ap.add_argument("outputs", nargs="+", help="<component>.<variable>, e.g. tunnel.monitor[2].w_z")
    ap.add_argument("--step", type=float, default=None, help="communication step [s] (default: the package's)")
    a = ap.parse_args(argv)
    try:
        r = RUNNERS[a.engine](a.ssp, a.outputs, a.step)
    except EngineError as e:
        print(f"engines: {e}", file=sys.stderr)
        return 1
    meta = {"outputs": list(r.values), "wall_s": r.wall_s, "notes": r.notes}
    np.savez(a.out, t=r.t, meta=json.dumps(meta), **{f"v{q}": v for q, v in enumerate(r.values.values())})
    return 0


if __name__ == "__main__":
    sys.exit(main())
