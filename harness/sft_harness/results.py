"""A run's results folder, written so that nothing is lost.

Layout::

    <folder>/
      config.toml        the resolved configuration (runs again as it is)
      status.json        "running", then "ok" or "failed"
      timeseries.csv     t and every recorded channel
      timeseries.mat     the same for MATLAB (scipy.io.savemat): t, data, names, structs
      profile.csv        the tunnel's profile stations and envelopes (if it has them)
      summary.json       comfort, maxima, limit checks with pass/fail
      plots/*.png        midspan, carbody, spectra, envelopes
      error.txt          only when the run failed: the stage, the time and the message

Every file is written to a temporary name in the same folder and renamed into place,
so a file that exists is complete. A run that fails part-way writes everything it
recorded up to the failure, the summary of that, and its error.
"""

from __future__ import annotations

import contextlib
import csv
import datetime as _dt
import io
import json
import os
import re
import traceback
from pathlib import Path
from typing import Any, Callable, Iterator

import numpy as np

from . import ROOT, result_types
from .config import ConfigError, to_toml
from .ports import PortContractError


def atomic_write(path: Path, data: bytes | str) -> Path:
    """Write `data` to `path` through a temporary file and a rename."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return path


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """A temporary path to write to (by a library); renamed to `path` on success."""
    path = Path(path)
    tmp = path.with_name(f".tmp.{path.name}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _json(obj: Any) -> str:
    def default(o):
        if isinstance(o, (np.floating, np.integer)):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, Path):
            return str(o)
        return str(o)
    return json.dumps(obj, indent=2, default=default, allow_nan=False) + "\n"


def _mat_name(name: str) -> str:
    s = re.sub(r"[^0-9A-Za-z]+", "_", name).strip("_")
    if not s or not s[0].isalpha():
        s = "v_" + s
    return s[:63]


def channel_names(rec, labels: list[str]) -> list[str]:
    """Column names: ``tunnel:<name>`` and ``<car label>:<name>``."""
    names = [f"tunnel:{n}" for n in rec.tunnel_names]
    for label, vn in zip(labels, rec.vehicle_names):
        names += [f"{label}:{n}" for n in vn]
    return names


class RunFolder:
    """The folder of one run."""

    def __init__(self, path: Path):
        self.path = Path(path)

    @classmethod
    def create(cls, out_dir: str | Path | None, cfg, overwrite: bool = False) -> "RunFolder":
        """`out_dir` as given, or ``<run.out>/<run.name>-<timestamp>``; an existing folder
        that holds a finished run is kept unless `overwrite`."""
        if out_dir is None:
            base = Path(cfg.run.out)
            if not base.is_absolute():
                base = ROOT / base
            stamp = _dt.datetime.now().strftime("%Y%m%d-%H%M%S")
            path = base / f"{cfg.run.name}-{stamp}"
            n = 2
            while path.exists():
                path = base / f"{cfg.run.name}-{stamp}-{n}"
                n += 1
        else:
            path = Path(out_dir)
            if (path / "summary.json").exists() and not overwrite:
                raise ConfigError(f"{path} already holds a finished run (summary.json);"
                                  " choose another --out or pass --overwrite")
        path.mkdir(parents=True, exist_ok=True)
        folder = cls(path)
        for stale in ("error.txt",):
            with contextlib.suppress(FileNotFoundError):
                (path / stale).unlink()
        folder.write_status("running")
        return folder

    def write_status(self, status: str, **extra) -> None:
        atomic_write(self.path / "status.json", _json({"status": status, **extra}))

    def write_config(self, resolved: dict) -> None:
        atomic_write(self.path / "config.toml", "# resolved configuration of this run\n" + to_toml(resolved))

    def write_error(self, exc: BaseException, stage: str, t: float | None = None) -> None:
        when = f" at t = {t:.6g} s" if t is not None else ""
        text = f"stage: {stage}{when}\n{type(exc).__name__}: {exc}\n"
        if not isinstance(exc, (ConfigError, PortContractError)) and exc.__traceback__ is not None:
            text += "\n" + "".join(traceback.format_exception(exc))  # unexpected: say where
        atomic_write(self.path / "error.txt", text)
        self.write_status("failed", stage=stage, error=str(exc), failed_at_s=t)

    def write_results(self, outcome, summary: dict, plot: Callable[[Any, Path], Any] | None = None) -> None:
        """The series, the profile, summary.json, and the plots drawn by `plot(outcome, folder)`
        (sft_harness.plots.all_plots, passed in: the plots read these results, not the reverse)."""
        rec = outcome.recording
        labels = [cp.label for cp in outcome.plan.cars]
        if rec is not None and rec.n:
            self.write_timeseries(rec, labels)
        self.write_profile(outcome.final_tunnel, outcome.start_tunnel)
        atomic_write(self.path / "summary.json", result_types.summary_text(summary))  # (format_version added)
        if plot is not None and rec is not None and rec.n > 1:
            (self.path / "plots").mkdir(exist_ok=True)
            plot(outcome, self.path / "plots")
        if not outcome.error:
            self.write_status("ok")

    def write_timeseries(self, rec, labels: list[str]) -> None:
        names = channel_names(rec, labels)
        data = np.column_stack([rec.t[: rec.n], rec.tunnel[: rec.n]] + [v[: rec.n] for v in rec.vehicles])
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["t"] + names)
        np.savetxt(buf, data, delimiter=",", fmt="%.10g")
        atomic_write(self.path / "timeseries.csv", buf.getvalue())
        from scipy.io import savemat
        mat = {"t": rec.t[: rec.n], "data": data[:, 1:], "names": np.array(names, dtype=object),
               "tunnel": {_mat_name(n): rec.tunnel[: rec.n, c] for c, n in enumerate(rec.tunnel_names)},
               "cars": {_mat_name(label): {_mat_name(n): v[: rec.n, c] for c, n in enumerate(vn)}
                        for label, vn, v in zip(labels, rec.vehicle_names, rec.vehicles)}}
        with atomic_path(self.path / "timeseries.mat") as tmp:
            with open(tmp, "wb") as f:
                savemat(f, mat, do_compression=True, long_field_names=True)

    def write_profile(self, final: dict, start: dict | None = None) -> None:
        """profile.csv: per station x, the final values and running extremes, and the
        values at the start (``<q>_start``: the static shape, from which the dynamic
        envelopes are measured)."""
        from .evaluate import profile_arrays
        prof = profile_arrays(final)
        if not prof:
            return
        first = profile_arrays(start or {})
        prof.update({f"{q}_start": v for q, v in first.items()
                     if q != "x" and not q.endswith(("_min", "_max"))})
        n = max(a.size for a in prof.values())
        cols = {k: v for k, v in prof.items() if v.size == n}
        buf = io.StringIO()
        buf.write(",".join(cols) + "\n")
        np.savetxt(buf, np.column_stack(list(cols.values())), delimiter=",", fmt="%.10g")
        atomic_write(self.path / "profile.csv", buf.getvalue())


@contextlib.contextmanager
def progress_bar(n_steps: int, h: float, show: bool, name: str):
    """A tqdm bar over the communication steps, shown in simulated seconds; yields the
    update callable (steps done) or None."""
    if not show:
        yield None
        return
    from tqdm import tqdm
    with tqdm(total=n_steps, unit="s", unit_scale=h, desc=name, dynamic_ncols=True, mininterval=0.25,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.1f} s simulated"
                         " [{elapsed}<{remaining}]") as bar:
        yield bar.update
