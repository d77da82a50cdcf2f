"""What a 1000-run sweep costs on this machine, with the local pool and on a dask cluster.

    .venv/bin/python harness/benchmarks/sweep_cost.py            # about 3 min on 2 cores
    .venv/bin/python harness/benchmarks/sweep_cost.py --copies 2 # quicker, rougher

Measures, each as a small study of identical cases (``--copies`` of each kind):

1. per-run wall time and CPU time of three representative runs with the local process
   pool at the default jobs (``os.cpu_count()``): load case 8 with one 6-DOF car and
   120 s simulated, with its plots (a case of the default study); a critical-speed run
   (one moving load at 150 m/s over the still-water tunnel, no plots); the 8-car train
   (preset ``train8``, with plots);
2. the disk per run (the case folder) and the peak memory of a worker process;
3. the cost a dask cluster adds per case, on a LocalCluster of one single-threaded
   worker per core on loopback: tiny cases (the rigid track, 1 s simulated) through
   both backends, a no-op task's round trip, and the LC8 case (37 MB of results to ship
   back) through both;

then prints what 1000 runs of each kind cost here: wall time on this machine, CPU-hours,
disk. The machine's load average is printed with the figures: other work on the
machine inflates them.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path

from sft_harness import study

KINDS = {
    "lc8 one car, 120 s, plots": {
        "base": "lc8", "plots": True,
        "set": {"run.duration": 120.0, "trains.entry_time": 60.0}},
    "critical speed, moving load 150 m/s": {
        "base": "thesis", "plots": False,
        "set": {"vehicles.car.parameters.vehicle_model": "moving_load", "track.irregularity": "none",
                "trains.speed": 150.0, "trains.entry_time": 1.0, "run.tail": 6.0}},
    "8-car train (train8), plots": {"base": "train8", "plots": True, "set": {}},
}
LC8 = "lc8 one car, 120 s, plots"
TINY = {"base": "rigid", "plots": False, "set": {"run.duration": 1.0}}


def kind_study(name: str, spec: dict, copies: int) -> study.Study:
    """`copies` identical cases of one kind (the copy number is only in the label)."""
    return study.parse_study({"name": name, "base": spec["base"], "label": "copy{copy}", "plots": spec["plots"],
                              "set": spec["set"], "axes": {"copy": list(range(1, copies + 1))}})


class PeakRss:
    """The largest resident memory of any child process (pool or dask workers), sampled."""

    def __init__(self, every: float = 0.2):
        import psutil

        self.me, self.every, self.peak = psutil.Process(), every, 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._sample, daemon=True)

    def _sample(self) -> None:
        while not self._stop.is_set():
            for p in self.me.children(recursive=True):
                try:
                    self.peak = max(self.peak, p.memory_info().rss)
                except Exception:  # the process ended meanwhile
                    pass
            self._stop.wait(self.every)

    def __enter__(self) -> "PeakRss":
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()


def children_cpu() -> float:
    """CPU seconds of the child processes waited for so far (the pool's, after it shut down)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def folder_bytes(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file())


def run_kind(st: study.Study, out: Path, scheduler: str | None = None, keep: bool = False) -> dict:
    """One study from an empty folder: wall, CPU (local pool only), disk and memory per case."""
    shutil.rmtree(out, ignore_errors=True)
    cpu0, t0 = children_cpu(), time.perf_counter()
    with PeakRss() as rss:
        res = study.run_study(st, out, progress=False, log=lambda m: None, scheduler=scheduler)
    wall = time.perf_counter() - t0
    if res.failed:
        raise SystemExit(f"{st.name}: cases failed: {[(k, res.records[k].get('error')) for k in res.failed]}")
    n = len(st.cases)
    cpu = children_cpu() - cpu0
    sizes = [folder_bytes(out / "cases" / c.label) for c in st.cases]
    t0 = time.perf_counter()  # a rerun finds every case finished: the client's planning and checks
    study.run_study(st, out, jobs=1, progress=False, log=lambda m: None)
    if not keep:
        shutil.rmtree(out, ignore_errors=True)
    return {"n": n, "wall": wall, "per_run": wall / n, "cpu_per_run": cpu / n,
            "run_wall": sum(r["wall_s"] for r in res.records.values()) / n,
            "disk": sum(sizes) / n, "rss": rss.peak, "plan": (time.perf_counter() - t0) / n}


def noop_round_trip(client, n: int = 200) -> float:
    """Seconds per no-op task, submitted all at once and gathered as they finish."""
    from distributed import as_completed

    t0 = time.perf_counter()
    futs = [client.submit(int, i, pure=False) for i in range(n)]
    for f in as_completed(futs, loop=client.loop):
        f.result()
    return (time.perf_counter() - t0) / n


def gb(x: float) -> str:
    return f"{x / 1e9:.1f} GB"


def hours(s: float) -> str:
    return f"{s / 3600:.2f} h" if s >= 3600 else f"{s / 60:.1f} min"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--copies", type=int, default=4, help="cases per kind (default 4: two per core here)")
    ap.add_argument("--tiny", type=int, default=24, help="tiny cases for the dask overhead (default 24)")
    a = ap.parse_args(argv)
    cores = os.cpu_count() or 1
    tmp = Path(tempfile.mkdtemp(prefix="sft-sweep-cost-"))
    print(f"machine: {cores} cores, load average {os.getloadavg()[0]:.2f} at the start; local pool jobs = {cores}")
    figures = {}
    try:
        for i, (name, spec) in enumerate(KINDS.items()):
            f = run_kind(kind_study(f"kind{i}", spec, a.copies), tmp / f"kind{i}", keep=i == 0)
            figures[name] = f
            print(f"  {name}: {f['per_run']:.2f} s wall per run ({f['n']} runs in {f['wall']:.1f} s,"
                  f" {f['run_wall']:.2f} s each in its worker), {f['cpu_per_run']:.2f} CPU s per run,"
                  f" {f['disk'] / 1e6:.1f} MB per run, worker peak RSS {f['rss'] / 1e6:.0f} MB; the client plans and"
                  f" checks a case in {f['plan']:.2f} s", flush=True)
        dask_figs = measure_dask(tmp, cores, a.tiny, tmp / "kind0" / "cases" / "copy1")
        print(f"load average {os.getloadavg()[0]:.2f} at the end")
        print_sweep(figures, dask_figs, cores)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


def ship_back(client, folder: Path, into: Path, repeat: int = 3) -> float:
    """Seconds to send one case folder back as the cluster backend does: tar it on a
    worker, move the bytes to the client, unpack and rename it into place (best of `repeat`)."""
    from sft_harness import cluster

    best = float("inf")
    for i in range(repeat):
        t0 = time.perf_counter()
        fut = client.submit(cluster._tar, folder, pure=False)
        cluster.unpack(fut.result(), into / "cases" / f"copy{i}")
        fut.release()
        best = min(best, time.perf_counter() - t0)
    return best


def measure_dask(tmp: Path, cores: int, n_tiny: int, lc8_folder: Path) -> dict:
    from distributed import Client, LocalCluster

    tiny = kind_study("tiny", TINY, n_tiny)
    local_tiny = run_kind(tiny, tmp / "tiny-local")
    with LocalCluster(n_workers=cores, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as lc, Client(lc, set_as_default=False) as client:
        run_kind(kind_study("warm", TINY, cores), tmp / "warm", lc.scheduler_address)  # imports on the workers
        noop = noop_round_trip(client)
        dask_tiny = run_kind(tiny, tmp / "tiny-dask", lc.scheduler_address)
        back = ship_back(client, lc8_folder, tmp / "shipped")
        dask_lc8 = run_kind(kind_study("lc8", KINDS[LC8], cores), tmp / "lc8-dask", lc.scheduler_address)
    out = {"noop": noop, "overhead": (dask_tiny["per_run"] - local_tiny["per_run"]) * cores, "ship_back": back,
           "dask_rss": dask_lc8["rss"], "lc8_mb": folder_bytes(lc8_folder) / 1e6}
    print(f"  dask on loopback ({cores} workers x 1 thread): no-op task {noop * 1e3:.1f} ms; tiny case"
          f" {dask_tiny['per_run']:.3f} s per run against {local_tiny['per_run']:.3f} s in the local pool:"
          f" {out['overhead']:.3f} worker-s added per case; sending an lc8 folder back ({out['lc8_mb']:.0f} MB:"
          f" tar, transfer, unpack) {back:.2f} s; lc8 on dask {dask_lc8['per_run']:.2f} s per run, dask worker"
          f" peak RSS {dask_lc8['rss'] / 1e6:.0f} MB", flush=True)
    return out


def print_sweep(figures: dict, d: dict, cores: int) -> None:
    print(f"\nA 1000-run sweep here ({cores} cores): the wall time as measured (under this run's load average),"
          f" and on an idle machine (1000 x CPU per run / {cores} cores), in the local pool and on dask on loopback"
          " (+ its overhead and each folder's trip back):")
    print(f"  {'kind':<38} {'measured':>9} {'idle':>9} {'idle, dask':>11} {'CPU-hours':>10} {'disk':>8}")
    for name, f in figures.items():
        extra = d["overhead"] + d["ship_back"] * f["disk"] / 1e6 / d["lc8_mb"]   # worker-s per case
        idle = 1000 * f["cpu_per_run"] / cores
        print(f"  {name:<38} {hours(1000 * f['per_run']):>9} {hours(idle):>9}"
              f" {hours(idle + 1000 * max(extra, 0.0) / cores):>11} {1000 * f['cpu_per_run'] / 3600:>10.2f}"
              f" {gb(1000 * f['disk']):>8}")
    lc8 = figures[LC8]
    print(f"  on N cores of a cluster: about 1000 x {lc8['cpu_per_run']:.1f} CPU s / N for lc8-like runs"
          f" (e.g. {hours(1000 * lc8['cpu_per_run'] / 32)} on 32 cores), plus {gb(1000 * lc8['disk'])} of results"
          f" through the client's network ({hours(1000 * lc8['disk'] * 8 / 1e9)} at 1 Gbit/s)")
    plan = max(f["plan"] for f in figures.values())
    print(f"  the client plans (and, on a rerun, checks) the cases one after another before they start:"
          f" up to {plan:.2f} s each, {hours(1000 * plan)} for 1000")
    print(f"  memory: a local pool worker peaks at {max(f['rss'] for f in figures.values()) / 1e6:.0f} MB,"
          f" a dask worker process at {d['dask_rss'] / 1e6:.0f} MB")


if __name__ == "__main__":
    sys.exit(main())
