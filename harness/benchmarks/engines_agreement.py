"""The same case run by the harness and by co-simulation engines the project did not
write, through the exported SSP (not a test; tests/test_engines.py holds the limits)::

    .venv/bin/python harness/benchmarks/engines_agreement.py                  # tests/interop_case.toml, h = 5 ms
    .venv/bin/python harness/benchmarks/engines_agreement.py --step 0.005 --step 0.001
    .venv/bin/python harness/benchmarks/engines_agreement.py my.toml --output tunnel.monitor[1].w_z

For each communication step h it exports the configuration (``sft export-ssp``) with
that step, runs it in the harness (the reference) and in every engine of
:mod:`sft_harness.engines` (each in its own process), and prints a Markdown table: per
engine, its time arithmetic, where it reads the outputs, and max |engine - harness|
of each output (absolute, and relative to the output's dynamic amplitude
max |y - y(t0)| in the harness), then the same against the plain Jacobi loop that
reads the outputs after the step (``loop-after-step``), and the wall time of each run.
The outputs default to the midspan heave ``tunnel.monitor[2].w_z`` and the carbody
acceleration ``<first car>.body.az``. docs/interop.md quotes the table.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from sft_harness import ROOT, config, engines, ports, run, ssp

DEFAULT_CASE = ROOT / "tests" / "interop_case.toml"

#: (engine, time arithmetic, where it reads the outputs)
ROWS = [
    ("harness", "t_n = t0 + n h", "after setting the new inputs (direct feedthrough)"),
    ("loop-after-set", "t_n = t0 + n h", "after setting the new inputs"),
    ("fmpy", "t += h", "after doStep"),
    ("libcosim", "integer ns", "after doStep"),
    ("libcosim-osp", "integer ns", "after doStep"),
    ("ecos", "t += h", "after doStep"),
    ("loop-after-step", "t_n = t0 + n h", "after doStep"),
]
LABEL = {"harness": "harness master (reference)", "loop-after-set": "Jacobi loop, fmpy FMU2Slave, read after set",
         "fmpy": "fmpy SSP simulator (fmpy.ssp)", "libcosim": "libcosim (libcosimpy), the SSP",
         "libcosim-osp": "libcosim, OSP variable groups", "ecos": "ecos (ecospy), the SSP",
         "loop-after-step": "Jacobi loop, fmpy FMU2Slave, read after step"}


def harness_series(cfg, outputs, car_name):
    p = run.plan(cfg)
    start = time.perf_counter()
    out = run.execute(p)
    wall = time.perf_counter() - start
    if out.error:
        raise SystemExit(f"the harness run failed: {out.error}")
    rec = out.recording
    values = {}
    for o in outputs:
        comp, var = o.split(".", 1)
        if comp == "tunnel":
            values[o] = rec.tunnel_channel(var).copy()
        else:
            i = [ssp.component_name(cp.label) for cp in p.cars].index(comp)
            values[o] = rec.vehicle_channel(i, var).copy()
    return engines.EngineRun("harness", rec.t[: rec.n].copy(), values, wall), p


def table(h: float, runs: dict, outputs) -> str:
    ref, loop = runs["harness"], runs.get("loop-after-step")
    amp = {o: float(np.max(np.abs(ref.values[o] - ref.values[o][0]))) for o in outputs}
    head = ["engine", "time", "outputs read", *[f"max\\|Δ {o}\\| vs harness (rel.)" for o in outputs],
            *[f"vs loop-after-step {o}" for o in outputs], "wall [s]"]
    lines = [f"h = {h:g} s, {ref.t.size - 1} steps; dynamic amplitudes in the harness: "
             + ", ".join(f"{o} {amp[o]:.4g}" for o in outputs), "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, clock, where in ROWS:
        r = runs.get(name)
        if r is None:
            continue
        cells = [LABEL[name], clock, where]
        for o in outputs:
            d = np.nanmax(np.abs(r.values[o][1:] - ref.values[o][1:]))
            cells.append("0 (reference)" if name == "harness" else
                         ("0 (bit for bit)" if d == 0 else f"{d:.2e} ({d / amp[o]:.1e})"))
        for o in outputs:
            if loop is None:
                cells.append("")
                continue
            d = np.nanmax(np.abs(r.values[o][1:] - loop.values[o][1:]))
            cells.append("0" if d == 0 else f"{d:.1e}")
        cells.append(f"{r.wall_s:.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("config", nargs="?", default=str(DEFAULT_CASE), help="a TOML file or preset (default: %(default)s)")
    ap.add_argument("--step", type=float, action="append", help="communication step h [s] (repeatable; default: the"
                                                               " configuration's)")
    ap.add_argument("--output", action="append", help="<component>.<variable> (repeatable)")
    ap.add_argument("--engine", action="append", choices=[r[0] for r in ROWS if r[0] != "harness"],
                    help="only these engines (repeatable; default: all)")
    a = ap.parse_args(argv)
    base = config.load_config(a.config)
    steps = a.step or [base.run.step]
    first_car = ssp.component_name(run.plan(base).cars[0].label)
    outputs = a.output or ["tunnel.monitor[2].w_z", f"{first_car}.body.az"]
    chosen = a.engine or [r[0] for r in ROWS if r[0] != "harness"]
    for h in steps:
        cfg = config.load_config(a.config)
        cfg.run.step = h
        cfg.run.record_rate = 1.0 / h
        # The FMUs' substep limits stay as configured (the thesis presets': 5 ms and
        # 2.5 ms): with a limit equal to h, the substep count ceil(dt / limit) would
        # follow the last bit of the dt each engine passes (docs/interop.md).
        runs = {}
        runs["harness"], _ = harness_series(cfg, outputs, first_car)
        with tempfile.TemporaryDirectory(prefix="sft-agreement-") as tmp:
            package = Path(tmp) / "case.ssp"
            ssp.write_ssp(ssp.system_of(cfg), package)
            for name in chosen:
                try:
                    if name.startswith("loop-"):
                        runs[name] = engines.run_loop(package, outputs, order=name[len("loop-"):])
                    else:
                        runs[name] = engines.run(name, package, outputs)
                except engines.EngineError as e:
                    print(f"{name}: {e}", file=sys.stderr)
        print(table(h, runs, outputs))
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
