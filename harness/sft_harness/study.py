"""Studies: named lists of runs, run in parallel, resumable, summarised.

A study is a TOML file (the shipped ones are in ``sft_harness/studies/``)::

    name = "load_cases"
    description = "Thesis Section 6.4: Table 6.1's load cases at 50 and 100 m/s"
    base = "lc{load_case}"            # the preset or configuration file every case starts from
    label = "lc{load_case}-v{speed:g}"  # each case's name and folder (str.format of the axis values)

    [set]                             # configuration keys set on every case: "path" = value
    "run.duration" = 120.0
    "trains.entry_time" = 60.0

    [axes]                            # the cases are the cartesian product of the axes, in file order
    load_case = [1, 2, 3, 4, 5, 6, 7, 8]                    # a value used in `base`/`label` only
    speed = { key = "trains.speed", values = [50.0, 100.0] }  # ... or set on a configuration key

    [[cases]]                         # more cases, each its own small sweep (axes optional)
    base = "thesis"
    label = "still-v{speed:g}"
    group = "reference"
    axes = { speed = { key = "trains.speed", values = [50.0, 100.0] } }

    [report]                          # read by sft_harness.report
    steady_state_from = 30.0          # s: the spectra and the oscillation amplitudes start here

**Paths** name a configuration key as TOML would write it, dots between tables and
quotes around a key that has dots of its own: ``"run.step"``,
``'tunnel.parameters."current.speed"'``. ``trains`` (an array of tables) means every
train, ``trains[0]`` the first one. An axis may set several keys at once
(``keys = ["a", "b"]`` with each value a list of as many items), and may name its values
for the labels (``labels = ["calm", "storm"]``). A ``[[cases]]`` entry takes ``base``,
``label``, ``group``, ``set``, ``axes`` and ``config`` (tables merged on top of the base
as a configuration file's are; FMU paths relative to the study file).

**Running** (:func:`run_study`): every case runs in its own process
(``concurrent.futures.ProcessPoolExecutor``, ``os.cpu_count()`` workers unless ``jobs``)
into ``<out>/cases/<label>/``, a results folder written by :func:`sft_harness.run.run`
(each file atomically). A case whose folder holds a finished run (``status.json`` and
``summary.json`` say ok) of the same resolved configuration is skipped, so an
interrupted study resumes where it stopped; a failed case keeps its ``error.txt`` and
the others go on. After every case ``<out>/study.json`` is rewritten, and at the end
``<out>/study.md`` (a table of the key figures per case) and, unless told not to, the
report (:mod:`sft_harness.report`).

Command line: ``python -m sft_harness.study run|report|list|show ...`` (``--help``).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import copy
import datetime as _dt
import hashlib
import json
import math
import os
import re
import shutil
import sys
import time
import tomllib
import traceback
import warnings
from dataclasses import dataclass, field
from itertools import product
from pathlib import Path
from typing import Any, Mapping

from . import ROOT
from . import config as cfgmod
from .config import ConfigError

STUDY_DIR = Path(__file__).with_name("studies")
DEFAULT_STUDY = "load_cases"
#: The thesis' Sperling values are computed in m/s^2 instead of cm/s^2: 100^0.3 lower.
THESIS_SPERLING_FACTOR = 100.0 ** 0.3
#: Version of :func:`case_figures`; cached figures (case.json) of another version are recomputed.
FIGURES_VERSION = 3


class StudyError(ValueError):
    """A study definition that cannot be run; the message names the key and the reason."""


# --------------------------------------------------------------------------------------
# Paths into a configuration ("tunnel.parameters.\"current.speed\"", "trains[0].speed")
# --------------------------------------------------------------------------------------

_SEGMENT = re.compile(r'\s*(?:"((?:[^"\\]|\\.)*)"|\'([^\']*)\'|([A-Za-z0-9_-]+))\s*(?:\[\s*(\d+)\s*\])?\s*')


def parse_path(path: str) -> list[tuple[str, int | None]]:
    """``'tunnel.parameters."waves.height"'`` -> [("tunnel", None), ("parameters", None),
    ("waves.height", None)]; ``"trains[0].speed"`` -> [("trains", 0), ("speed", None)]."""
    out, pos = [], 0
    while True:
        m = _SEGMENT.match(path, pos)
        if not m or m.end() == pos:
            raise StudyError(f"path {path!r}: cannot read a key at character {pos + 1}"
                             " (write dotted keys as TOML does: 'tunnel.parameters.\"current.speed\"')")
        key = next(g for g in m.groups()[:3] if g is not None)
        idx = int(m.group(4)) if m.group(4) is not None else None
        out.append((key, idx))
        pos = m.end()
        if pos == len(path):
            return out
        if path[pos] != ".":
            raise StudyError(f"path {path!r}: expected '.' at character {pos + 1}")
        pos += 1


def set_path(raw: dict, path: str, value: Any) -> None:
    """Set a configuration key in raw (merged TOML) tables; an array of tables without an
    index gets the key in every element; missing tables are created."""
    segs = parse_path(path)

    def walk(node: Any, i: int, where: str) -> None:
        key, idx = segs[i]
        last = i == len(segs) - 1
        if isinstance(node, list):  # an array of tables reached without an index: each element
            for k, item in enumerate(node):
                walk(item, i, f"{where}[{k}]")
            return
        if not isinstance(node, dict):
            raise StudyError(f"path {path!r}: {where or 'the configuration'} is not a table")
        here = f"{where}.{key}" if where else key
        if idx is not None:
            arr = node.get(key)
            if not isinstance(arr, list):
                raise StudyError(f"path {path!r}: {here} is not an array (no [{idx}])")
            if idx >= len(arr):
                raise StudyError(f"path {path!r}: {here} has {len(arr)} element(s), no [{idx}]")
            if last:
                arr[idx] = copy.deepcopy(value)
            else:
                walk(arr[idx], i + 1, f"{here}[{idx}]")
            return
        if last:
            if isinstance(node.get(key), list) and node[key] and all(isinstance(x, dict) for x in node[key]) \
                    and not isinstance(value, list):
                raise StudyError(f"path {path!r}: {here} is an array of tables; name a key inside it")
            node[key] = copy.deepcopy(value)
            return
        if key not in node:
            node[key] = {}
        walk(node[key], i + 1, here)

    walk(raw, 0, "")




# --------------------------------------------------------------------------------------
# The study definition
# --------------------------------------------------------------------------------------


@dataclass
class Axis:
    name: str
    values: list[Any]
    keys: list[str] = field(default_factory=list)
    labels: list[str] | None = None


@dataclass
class Case:
    """One run of a study: its label (folder name), where it starts from and what it sets."""

    label: str
    base: str
    group: str = ""
    values: dict[str, Any] = field(default_factory=dict)   # axis name -> value
    sets: dict[str, Any] = field(default_factory=dict)      # path -> value, in order
    inline: dict[str, Any] = field(default_factory=dict)    # configuration tables merged on the base
    study: str = ""

    def raw(self) -> tuple[dict, list[str]]:
        """The merged configuration tables and the chain of sources."""
        raw, chain = cfgmod.load_raw(self.base)
        if self.inline:
            raw = cfgmod.merge(raw, self.inline)
        for path, value in self.sets.items():
            set_path(raw, path, value)
        return raw, chain

    def config(self) -> cfgmod.Config:
        """The checked configuration (raises ConfigError or StudyError)."""
        try:
            raw, chain = self.raw()
        except StudyError as e:
            raise ConfigError(str(e)) from None
        raw.pop("preset", None)
        cfg = cfgmod.from_dict(raw)
        cfg.sources = [f"study {self.study} case {self.label}"] + chain
        cfg.run.name = self.label
        return cfg

    def to_dict(self) -> dict[str, Any]:
        return {"label": self.label, "group": self.group, "base": self.base, "values": self.values,
                "set": self.sets, "config": self.inline}


@dataclass
class Study:
    name: str
    description: str
    path: Path | None
    cases: list[Case]
    axes: list[Axis]
    report: dict[str, Any] = field(default_factory=dict)
    plots: bool = True
    text: str = ""
    reduced_spec: dict[str, Any] | None = None

    def case(self, label: str) -> Case:
        return next(c for c in self.cases if c.label == label)


_TOP_KEYS = {"name", "description", "base", "label", "group", "set", "axes", "cases", "config", "report", "plots",
             "reduced"}
_REDUCED_KEYS = {"cases", "set"}
_CASE_KEYS = {"base", "label", "group", "set", "axes", "config"}
_AXIS_KEYS = {"values", "key", "keys", "labels"}
_REPORT_KEYS = {"steady_state_from", "panel_axis", "thesis", "section", "names", "options"}
_SAFE = re.compile(r"[^A-Za-z0-9._+-]+")


def study_path(source: str | Path) -> Path:
    """A study file, or the name of a shipped study (``list_studies()``)."""
    p = Path(source)
    if p.suffix:
        if not p.is_file():
            raise StudyError(f"study file {p} does not exist")
        return p.resolve()
    shipped = STUDY_DIR / f"{source}.toml"
    if shipped.is_file():
        return shipped
    raise StudyError(f"{source!r} is neither a study file nor a shipped study"
                     f"{cfgmod.nearest(str(source), list_studies())} (shipped: {', '.join(list_studies())})")


def list_studies() -> list[str]:
    return sorted(p.stem for p in STUDY_DIR.glob("*.toml"))


def _check_keys(table: Mapping, known: set[str], where: str) -> None:
    for k in table:
        if k not in known:
            raise StudyError(f"{where}: unknown key '{k}'{cfgmod.nearest(k, known)} (known: {', '.join(sorted(known))})")


def _axes(table: Any, where: str) -> list[Axis]:
    if table is None:
        return []
    if not isinstance(table, Mapping):
        raise StudyError(f"{where}: must be a table of axes (name = [values] or name = {{ key = ..., values = [...] }})")
    out = []
    for name, spec in table.items():
        w = f"{where}.{name}"
        if isinstance(spec, list):
            spec = {"values": spec}
        if not isinstance(spec, Mapping):
            raise StudyError(f"{w}: a list of values or a table with values = [...]")
        _check_keys(spec, _AXIS_KEYS, w)
        values = spec.get("values")
        if not isinstance(values, list) or not values:
            raise StudyError(f"{w}: values must be a non-empty list")
        if "key" in spec and "keys" in spec:
            raise StudyError(f"{w}: give key or keys, not both")
        keys = [spec["key"]] if "key" in spec else list(spec.get("keys", []))
        for k in keys:
            if not isinstance(k, str):
                raise StudyError(f"{w}: a key must be a string path such as \"trains.speed\", got {k!r}")
            parse_path(k)
        if len(keys) > 1:
            for v in values:
                if not isinstance(v, list) or len(v) != len(keys):
                    raise StudyError(f"{w}: with {len(keys)} keys each value must be a list of {len(keys)} items,"
                                     f" got {v!r}")
        labels = spec.get("labels")
        if labels is not None and (not isinstance(labels, list) or len(labels) != len(values)
                                   or not all(isinstance(x, str) for x in labels)):
            raise StudyError(f"{w}: labels must be a list of {len(values)} strings (one per value)")
        out.append(Axis(name, list(values), keys, labels))
    return out


def _fmt(template: str, values: dict[str, Any], where: str) -> str:
    try:
        return template.format(**values)
    except KeyError as e:
        raise StudyError(f"{where}: {template!r} names {{{e.args[0]}}}, which is not an axis here"
                         f" (axes: {', '.join(values) or 'none'})") from None
    except (ValueError, IndexError) as e:
        raise StudyError(f"{where}: cannot format {template!r} with {values}: {e}") from None


def _absolute_fmus(inline: dict, folder: Path) -> dict:
    """FMU paths in inline configuration tables, relative to the study file's folder."""
    inline = copy.deepcopy(inline)
    tables = [inline.get("tunnel")] + list((inline.get("vehicles") or {}).values())
    for t in tables:
        if isinstance(t, dict) and isinstance(t.get("fmu"), str):
            p = Path(t["fmu"])
            if (p.suffix or "/" in t["fmu"]) and not p.is_absolute():
                t["fmu"] = str((folder / p).resolve())
    return inline


def _base_ref(base: str, folder: Path) -> str:
    """A base that is a file is taken from the study file's folder."""
    p = Path(base)
    if p.suffix and not p.is_absolute():
        return str((folder / p).resolve())
    return base


def _expand(spec: Mapping, name: str, folder: Path, common_sets: dict, where: str,
            default_base: str | None, default_label: str | None) -> tuple[list[Case], list[Axis]]:
    axes = _axes(spec.get("axes"), f"{where} axes")
    base = spec.get("base", default_base)
    inline = spec.get("config") or {}
    if not isinstance(inline, Mapping):
        raise StudyError(f"{where} config: must be a table (configuration tables)")
    inline = dict(inline)
    if base is None and "preset" in inline:
        base = inline.pop("preset")
    if not isinstance(base, str) or not base:
        raise StudyError(f"{where}: base is missing (a preset name or a configuration file to start from)")
    label = spec.get("label", default_label)
    if label is None:
        label = "-".join(f"{a.name}{{{a.name}}}" for a in axes) or "case"
    if not isinstance(label, str):
        raise StudyError(f"{where} label: must be a string template")
    sets = spec.get("set") or {}
    if not isinstance(sets, Mapping):
        raise StudyError(f"{where} set: must be a table of \"path\" = value")
    for p in sets:
        parse_path(p)
    group = spec.get("group", "")
    cases = []
    for combo in product(*[range(len(a.values)) for a in axes]) if axes else [()]:
        values, shown, case_sets = {}, {}, dict(common_sets)
        case_sets.update(sets)
        for a, i in zip(axes, combo):
            v = a.values[i]
            values[a.name] = v
            shown[a.name] = a.labels[i] if a.labels else v
            if len(a.keys) == 1:
                case_sets[a.keys[0]] = v
            elif len(a.keys) > 1:
                for k, item in zip(a.keys, v):
                    case_sets[k] = item
        lab = _SAFE.sub("_", _fmt(label, shown, f"{where} label")).strip("_")
        b = _base_ref(_fmt(base, shown, f"{where} base"), folder)
        cases.append(Case(label=lab, base=b, group=str(group), values=values, sets=case_sets,
                          inline=_absolute_fmus(inline, folder), study=name))
    return cases, axes


def parse_study(data: Mapping[str, Any], path: Path | None = None, text: str = "") -> Study:
    """A study from its TOML tables (checked: unknown keys, axes, paths, labels)."""
    where = str(path) if path else "study"
    _check_keys(data, _TOP_KEYS, where)
    name = data.get("name") or (path.stem if path else "study")
    folder = path.parent if path else Path.cwd()
    common = data.get("set") or {}
    if not isinstance(common, Mapping):
        raise StudyError(f"{where} [set]: must be a table of \"path\" = value")
    for p in common:
        parse_path(p)
    cases, axes = [], []
    if "axes" in data or "base" in data:
        main = {k: v for k, v in data.items() if k in {"base", "label", "group", "axes", "config"}}
        cases, axes = _expand(main, name, folder, {}, where, None, None)
        for c in cases:  # the study's [set] first, then the axis values
            c.sets = {**common, **c.sets}
    extra = data.get("cases") or []
    if not isinstance(extra, list):
        raise StudyError(f"{where}: cases must be an array of tables ([[cases]])")
    for i, spec in enumerate(extra):
        w = f"{where} [[cases]] #{i + 1}"
        if not isinstance(spec, Mapping):
            raise StudyError(f"{w}: must be a table")
        _check_keys(spec, _CASE_KEYS, w)
        more, _ = _expand(spec, name, folder, dict(common), w, data.get("base"), None)
        cases += more
    if not cases:
        raise StudyError(f"{where}: no cases (give base and [axes], or [[cases]])")
    seen: dict[str, int] = {}
    for c in cases:
        seen[c.label] = seen.get(c.label, 0) + 1
    dup = [k for k, n in seen.items() if n > 1]
    if dup:
        raise StudyError(f"{where}: case labels must be unique; {', '.join(dup)} occur more than once"
                         " (put every axis in label)")
    report = dict(data.get("report") or {})
    _check_keys(report, _REPORT_KEYS, f"{where} [report]")
    from .sections import MODULES
    secs = report.get("section", "load_cases")
    for sec in [secs] if isinstance(secs, str) else secs:
        if sec != "load_cases" and sec not in MODULES:
            raise StudyError(f"{where} [report] section = {sec!r}: not a known section"
                             f"{cfgmod.nearest(str(sec), list(MODULES))} (known: load_cases, {', '.join(sorted(MODULES))})")
    plots = data.get("plots", True)
    if not isinstance(plots, bool):
        raise StudyError(f"{where} plots: true or false")
    st = Study(name=str(name), description=str(data.get("description", "")), path=path, cases=cases,
               axes=axes, report=report, plots=plots, text=text)
    st.reduced_spec = _reduced_spec(data.get("reduced"), st, where)
    return st


def _reduced_spec(table: Any, st: Study, where: str) -> dict[str, Any] | None:
    """The study's [reduced] table: the few cases (labels or fnmatch patterns) and the
    settings (short records) of the version CI runs to check the machinery."""
    if table is None:
        return None
    if not isinstance(table, Mapping):
        raise StudyError(f"{where} [reduced]: must be a table with cases = [...] and set = {{...}}")
    _check_keys(table, _REDUCED_KEYS, f"{where} [reduced]")
    pats = table.get("cases", ["*"])
    if not isinstance(pats, list) or not all(isinstance(x, str) for x in pats):
        raise StudyError(f"{where} [reduced] cases: a list of case labels or patterns such as \"v100-*\"")
    from fnmatch import fnmatchcase
    for pat in pats:
        if not any(fnmatchcase(c.label, pat) for c in st.cases):
            raise StudyError(f"{where} [reduced] cases: {pat!r} matches no case"
                             f"{cfgmod.nearest(pat, [c.label for c in st.cases])}")
    sets = table.get("set") or {}
    if not isinstance(sets, Mapping):
        raise StudyError(f"{where} [reduced] set: must be a table of \"path\" = value")
    for p_ in sets:
        parse_path(p_)
    return {"cases": list(pats), "set": dict(sets)}


def reduced(st: Study) -> Study:
    """The study's reduced version ([reduced]: few cases, short records), named
    ``<name>-reduced``; a study without [reduced] is its own reduced version."""
    from fnmatch import fnmatchcase

    spec = getattr(st, "reduced_spec", None)
    if not spec:
        return st
    keep = [copy.deepcopy(c) for c in st.cases if any(fnmatchcase(c.label, p) for p in spec["cases"])]
    for c in keep:
        c.sets = {**c.sets, **spec["set"]}
        c.study = st.name + "-reduced"
    out = Study(name=st.name + "-reduced", description=st.description + " (reduced: few cases, short records)",
                path=st.path, cases=keep, axes=st.axes, report=st.report, plots=False, text=st.text)
    return out


def load_study(source: str | Path) -> Study:
    """Read a study file or a shipped study by name."""
    path = study_path(source)
    text = path.read_text()
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: not valid TOML: {e}") from None
    return parse_study(data, path, text)


# --------------------------------------------------------------------------------------
# Resolved configurations, completion and fingerprints
# --------------------------------------------------------------------------------------


def _normalised(resolved: Mapping[str, Any]) -> dict[str, Any]:
    """A resolved configuration as its config.toml reads back, without the description
    (which names where the study file was)."""
    d = tomllib.loads(cfgmod.to_toml(resolved))
    d.pop("description", None)
    return d


def fingerprint(resolved: Mapping[str, Any]) -> str:
    text = json.dumps(_normalised(resolved), sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def finished_ok(folder: Path) -> bool:
    """The folder holds a run that finished: status ok, and summary.json says ok."""
    st = _read_json(folder / "status.json")
    s = _read_json(folder / "summary.json")
    return bool(st and st.get("status") == "ok" and s and s.get("run", {}).get("status") == "ok")


def same_configuration(folder: Path, resolved: Mapping[str, Any]) -> bool:
    try:
        on_disk = tomllib.loads((folder / "config.toml").read_text())
    except (OSError, tomllib.TOMLDecodeError):
        return False
    on_disk.pop("description", None)
    return on_disk == _normalised(resolved)


# --------------------------------------------------------------------------------------
# Key figures of a finished case
# --------------------------------------------------------------------------------------


def load_channels(folder: Path, names: list[str] | None = None) -> dict[str, Any]:
    """{"t": array, name: array, ...} from a case's timeseries.mat (or .csv); `names`
    are the column names ("tunnel:monitor[2].w_z", "T1.car1:body.az"); all if None."""
    import numpy as np

    mat = folder / "timeseries.mat"
    if mat.exists():
        from scipy.io import loadmat
        m = loadmat(str(mat), variable_names=["t", "names", "data"])
        cols = [str(np.asarray(x).ravel()[0]) if np.asarray(x).size else "" for x in np.asarray(m["names"]).ravel()]
        t = np.asarray(m["t"]).ravel()
        data = np.asarray(m["data"])
    else:
        csv = folder / "timeseries.csv"
        with open(csv) as f:
            cols = f.readline().strip().split(",")[1:]
        arr = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
        t, data = arr[:, 0], arr[:, 1:]
    want = cols if names is None else names
    out: dict[str, Any] = {"t": t}
    index = {c: i for i, c in enumerate(cols)}
    for n in want:
        if n in index:
            out[n] = data[:, index[n]]
    return out


def midspan_monitor(summary: Mapping[str, Any], length: float) -> int | None:
    xs = (summary.get("tunnel") or {}).get("monitors_x_m") or {}
    if not xs:
        return None
    return int(min(xs, key=lambda k: abs(float(xs[k]) - length / 2)))


def _length(folder: Path) -> float:
    try:
        c = tomllib.loads((folder / "config.toml").read_text())
        return float(c["resolved"]["length_m"])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError):
        return 1000.0


def _finite(x: Any) -> float | None:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def check_group(name: str) -> str:
    """A check's family: Sperling indices without their method, others as named."""
    m = re.match(r"^(Sperling \w+) \(", name)
    return m.group(1) if m else name


def case_figures(folder: Path, steady_state_from: float = 0.0) -> dict[str, Any]:
    """The key figures of a finished (or failed) case folder."""
    import numpy as np

    s = _read_json(folder / "summary.json") or {}
    run = s.get("run", {})
    out: dict[str, Any] = {"status": run.get("status", "failed"), "duration_s": run.get("duration_s"),
                           "sim_wall_s": run.get("wall_s"), "realtime_ratio": run.get("realtime_ratio"),
                           "passed": s.get("passed")}
    checks = s.get("checks") or []
    out["checks_total"] = len(checks)
    out["checks_passed"] = sum(1 for c in checks if c.get("passed"))
    out["checks_failed"] = [f"{c['name']} at {c['where']}: {c['value']:.4g} > {c['limit']:.4g} {c['units']}"
                            for c in checks if not c.get("passed")]
    groups: dict[str, dict[str, Any]] = {}
    for c in checks:
        g = groups.setdefault(check_group(c["name"]), {"passed": True, "worst_ratio": None, "value": None,
                                                       "limit": c["limit"], "units": c["units"],
                                                       "source": c.get("source", ""), "where": ""})
        g["passed"] = g["passed"] and bool(c["passed"])
        if c["limit"] > 0:  # an upper limit: the worst is the largest share of it
            ratio = abs(c["value"]) / c["limit"]
            if g["worst_ratio"] is None or ratio > g["worst_ratio"]:
                g.update(worst_ratio=ratio, value=c["value"], where=c.get("where", ""))
        elif g["value"] is None or c["value"] < g["value"]:  # a lower bound (wheel force > 0, no slack)
            g.update(value=c["value"], where=c.get("where", ""))
    out["check_groups"] = groups
    t_fig = s.get("tunnel") or {}
    calc = t_fig.get("calculated") or {}
    out["tunnel"] = {k: _finite(calc.get(k)) for k in ("static.heave_midspan", "static.heave_max",
                                                      "static.sway_midspan", "sway.frequency_wet[1]",
                                                      "heave.frequency_wet[1]")}
    out["tunnel"]["cable_min_tension_N"] = _finite(t_fig.get("cable_min_tension_N"))
    out["tunnel"]["cable_slack"] = calc.get("cables.slack_ever")
    cars = s.get("cars") or {}
    out["cars"] = {}
    for label, car in cars.items():
        cf_ = car.get("comfort") or {}
        rep = cf_.get("report") or {}
        sp = rep.get("sperling") or {}
        fig = {"speed_m_s": car.get("speed_m_s"), "window_s": cf_.get("window_s"),
               "body_az_max_abs_m_s2": car.get("body_az_max_abs_m_s2"),
               "body_ay_max_abs_m_s2": car.get("body_ay_max_abs_m_s2"),
               "wheel_Fz_min_N": car.get("wheel_Fz_min_N"), "wheel_Fz_max_N": car.get("wheel_Fz_max_N"),
               "skipped": cf_.get("skipped")}
        for ch, idx in (("az_centre", "quality"), ("az_centre", "comfort_vertical"), ("ay_centre", "comfort_lateral"),
                        ("az_front", "quality"), ("az_rear", "quality"), ("az_front", "comfort_vertical"),
                        ("az_rear", "comfort_vertical")):
            d = (sp.get(ch) or {}).get(idx) or {}
            if d:
                fig[f"W_{idx}_{ch}"] = _finite(d.get("line_sum"))
                fig[f"W_{idx}_{ch}_thesis"] = _finite(d.get("line_sum_thesis"))
                fig[f"W_{idx}_{ch}_psd"] = _finite(d.get("psd"))
        mt, mi = rep.get("msdv_thesis") or {}, rep.get("msdv_iso") or {}
        fig.update(msdv_thesis=_finite(mt.get("msdv")), ir_thesis=_finite(mt.get("ir")),
                   vi_thesis=_finite(mt.get("vi")), msdv_iso=_finite(mi.get("msdv")),
                   vi_iso_percent=_finite(mi.get("vi_percent")), wf_rms_vertical=_finite(rep.get("wf_rms_vertical")),
                   wf_rms_lateral=_finite(rep.get("wf_rms_lateral")),
                   n_mv=_finite((rep.get("en12299") or {}).get("n_mv")))
        out["cars"][label] = fig
    # midspan extremes from the recorded series
    L = _length(folder)
    k = midspan_monitor(s, L)
    out["midspan"] = {}
    if k is not None and ((folder / "timeseries.mat").exists() or (folder / "timeseries.csv").exists()):
        qs = ("w_y", "w_z", "phi", "a_y", "a_z")
        names = [f"tunnel:monitor[{k}].{q}" for q in qs]
        try:
            ch = load_channels(folder, names)
        except Exception as e:  # a damaged series: say so, keep the rest
            out["midspan"] = {"error": f"{type(e).__name__}: {e}"}
            ch = {}
        t = ch.get("t")
        for q, n in zip(qs, names):
            if n not in ch:
                continue
            y = ch[n]
            ss = y[t >= steady_state_from] if np.any(t >= steady_state_from) else y
            out["midspan"][q] = {"min": float(y.min()), "max": float(y.max()), "start": float(y[0]),
                                 "max_abs": float(np.max(np.abs(y))),
                                 "steady_min": float(ss.min()), "steady_max": float(ss.max()),
                                 "steady_half_range": float((ss.max() - ss.min()) / 2),
                                 "steady_mean": float(ss.mean()),
                                 "dynamic_max_abs": float(np.max(np.abs(y - y[0]))),
                                 "t_dynamic_max": float(t[int(np.argmax(np.abs(y - y[0])))])}
        out["midspan"]["monitor"] = k
        out["midspan"]["steady_state_from_s"] = steady_state_from
    out["profile"] = profile_figures(folder)
    return out


def profile_figures(folder: Path) -> dict[str, Any]:
    """The envelopes along the tunnel (profile.csv): per quantity the largest change from
    the static shape over the run and where, and the largest total value."""
    import numpy as np

    p = folder / "profile.csv"
    if not p.exists():
        return {}
    try:
        with open(p) as f:
            cols = f.readline().strip().split(",")
        data = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        return {"error": f"{type(e).__name__}: {e}"}
    col = {n: data[:, i] for i, n in enumerate(cols)}
    out: dict[str, Any] = {}
    for q in ("w_y", "w_z", "phi", "M_y", "M_z"):
        if f"{q}_max" not in col or "x" not in col:
            continue
        base = col.get(f"{q}_start", np.zeros_like(col["x"]))
        dyn = np.maximum(np.abs(col[f"{q}_max"] - base), np.abs(col[f"{q}_min"] - base))
        i = int(np.argmax(dyn))
        out[q] = {"dynamic_max_abs": float(dyn[i]), "x_dynamic_max": float(col["x"][i]),
                  "max_abs": float(np.max(np.maximum(np.abs(col[f"{q}_max"]), np.abs(col[f"{q}_min"])))),
                  "has_start": f"{q}_start" in col}
    return out


# --------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------


def _atomic_json(path: Path, obj: Any) -> None:
    from .results import atomic_write

    atomic_write(path, json.dumps(obj, indent=2, default=str, allow_nan=False) + "\n")


def _clean_nans(obj: Any) -> Any:
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _clean_nans(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_clean_nans(v) for v in obj]
    return obj


_STOP = None  # the study's stop event, in a worker process


def _init_worker(stop) -> None:
    global _STOP
    _STOP = stop


def run_case(task: Mapping[str, Any]) -> dict[str, Any]:
    """Run one case into its folder (in a worker process): returns a small record."""
    from . import results, run
    from .ports import PortContractError

    case = Case(**task["case"])
    folder = Path(task["folder"])
    if _STOP is not None and _STOP.is_set():  # the study was interrupted: start nothing new
        return {"label": case.label, "folder": str(folder), "status": "cancelled", "error": None}
    start = time.perf_counter()
    rec: dict[str, Any] = {"label": case.label, "folder": str(folder), "status": "failed", "error": None,
                           "stage": None, "pid": os.getpid()}
    if folder.exists():  # an unfinished, failed or outdated run: start afresh
        shutil.rmtree(folder)
    caught: list[str] = []
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        try:
            cfg = task["config"] if task.get("config") is not None else case.config()
        except (ConfigError, StudyError) as e:
            folder.mkdir(parents=True, exist_ok=True)
            results.RunFolder(folder).write_error(e, stage="configuration")
            rec.update(error=str(e), stage="configuration")
        else:
            try:
                run.run(cfg, folder, progress=False, plots=task.get("plots", True), overwrite=True)
                rec["status"] = "ok"
            except (ConfigError, PortContractError) as e:
                rec.update(error=str(e), stage="configuration")
            except run.RunFailed as e:
                rec.update(error=str(e), stage="co-simulation")
            except Exception as e:  # anything else: in error.txt by run.run, here in short
                rec.update(error=f"{type(e).__name__}: {e}", stage="unexpected",
                           traceback="".join(traceback.format_exception(e))[-4000:])
        caught = [f"{x.category.__name__}: {x.message}" for x in w]
    rec["warnings"] = sorted(set(caught))
    try:
        rec["figures"] = case_figures(folder, task.get("steady_state_from", 0.0))
    except Exception as e:
        rec["figures"] = {"error": f"{type(e).__name__}: {e}"}
    rec["wall_s"] = time.perf_counter() - start
    if rec["status"] == "ok" and task.get("fingerprint"):
        _atomic_json(folder / "case.json", _clean_nans({"label": case.label, "fingerprint": task["fingerprint"],
                                                       "figures_version": FIGURES_VERSION,
                                                       "steady_state_from": task.get("steady_state_from", 0.0),
                                                       "case": case.to_dict(), "figures": rec["figures"],
                                                       "wall_s": rec["wall_s"]}))
    return _clean_nans(rec)


def _default_out(study: Study) -> Path:
    return ROOT / "results" / study.name


def _case_folder(out: Path, case: Case) -> Path:
    return out / "cases" / case.label


def _planned(case: Case) -> tuple[dict | None, str | None]:
    """(resolved configuration, None) or (None, why it cannot be planned)."""
    from . import run

    try:
        return run.plan(case.config()).resolved(), None
    except Exception as e:
        return None, f"{type(e).__name__}: {e}"


@dataclass
class StudyResult:
    study: Study
    out: Path
    records: dict[str, dict[str, Any]]
    wall_s: float
    interrupted: bool = False

    @property
    def failed(self) -> list[str]:
        return [k for k, r in self.records.items() if r.get("status") != "ok"]

    @property
    def ran(self) -> list[str]:
        return [k for k, r in self.records.items() if not r.get("skipped") and r.get("status") in ("ok", "failed")]

    @property
    def skipped(self) -> list[str]:
        return [k for k, r in self.records.items() if r.get("skipped")]


def _write_study_json(out: Path, study: Study, records: dict, state: str, started: str, wall: float,
                      jobs: int) -> None:
    cases = []
    for c in study.cases:
        r = records.get(c.label, {"status": "pending"})
        cases.append({**c.to_dict(), "folder": str(Path("cases") / c.label),
                      **{k: v for k, v in r.items() if k not in ("label", "folder", "pid")}})
    from .result_types import study_text  # the one writer of study.json (format_version added)
    from .results import atomic_write
    atomic_write(out / "study.json", study_text(_clean_nans({
        "name": study.name, "description": study.description,
        "definition": str(study.path) if study.path else None, "state": state, "started": started,
        "updated": _dt.datetime.now().isoformat(timespec="seconds"), "wall_s": wall, "jobs": jobs,
        "axes": [{"name": a.name, "values": a.values, "keys": a.keys} for a in study.axes],
        "report": study.report,
        "counts": {"cases": len(study.cases),
                   "ok": sum(1 for r in records.values() if r.get("status") == "ok"),
                   "failed": sum(1 for r in records.values() if r.get("status") == "failed"),
                   "skipped": sum(1 for r in records.values() if r.get("skipped")),
                   "pending": len(study.cases) - len(records)},
        "cases": cases})))


def run_study(study: Study | str | Path, out: str | Path | None = None, *, jobs: int | None = None,
              progress: bool = True, force: bool = False, plots: bool | None = None,
              report: bool = False, log=None, scheduler: str | None = None) -> StudyResult:
    """Run every case of a study that has not finished with the same configuration;
    returns the records (status, error, key figures, wall time) by label.

    The cases run in a local process pool of `jobs` workers, or, given the `scheduler`
    address of a dask.distributed cluster (``tcp://host:8786``), on its workers
    (:mod:`sft_harness.cluster`); the bookkeeping is the same."""
    say = log or (lambda msg: print(msg, file=sys.stderr))
    st = study if isinstance(study, Study) else load_study(study)
    backend = _backend(scheduler, jobs, say)  # connects first: a scheduler that cannot be used changes nothing
    try:
        return _run_study(st, out, backend, progress=progress, force=force, plots=plots, report=report, say=say)
    finally:
        backend.close()


class _LocalPool:
    """The default backend: a process pool of `jobs` workers on this machine (:func:`_execute`)."""

    def __init__(self, jobs: int | None):
        self.workers = max(1, int(jobs or os.cpu_count() or 1))

    def run(self, todo: list[tuple[Case, dict]], finished, write) -> None:
        _execute(todo, min(self.workers, len(todo)), finished, write)

    def close(self) -> None:
        pass


def _backend(scheduler: str | None, jobs: int | None, say):
    """What runs the cases: ``.workers`` (how many at once), ``.run(todo, finished,
    write)`` (calls ``finished(record)`` as each case ends, its folder written) and
    ``.close()``."""
    if scheduler is None:
        return _LocalPool(jobs)
    from .cluster import DaskBackend
    return DaskBackend(scheduler, log=say)


def _run_study(st: Study, out: str | Path | None, backend, *, progress: bool, force: bool, plots: bool | None,
               report: bool, say) -> StudyResult:
    from .results import atomic_write

    out = Path(out) if out is not None else _default_out(st)
    out.mkdir(parents=True, exist_ok=True)
    (out / "cases").mkdir(exist_ok=True)
    if st.text:
        atomic_write(out / "study.toml", st.text)
    plots = st.plots if plots is None else plots
    ss_from = float(st.report.get("steady_state_from", 0.0))
    jobs = backend.workers
    started = _dt.datetime.now().isoformat(timespec="seconds")
    t_start = time.perf_counter()

    records: dict[str, dict[str, Any]] = {}
    todo: list[tuple[Case, dict]] = []
    for c in st.cases:
        folder = _case_folder(out, c)
        resolved, why = _planned(c)
        fp = fingerprint(resolved) if resolved is not None else None
        if not force and resolved is not None and finished_ok(folder) and same_configuration(folder, resolved):
            cached = _read_json(folder / "case.json") or {}
            figures = cached.get("figures") if (cached.get("fingerprint") == fp
                                                and cached.get("steady_state_from") == ss_from
                                                and cached.get("figures_version") == FIGURES_VERSION) else None
            if figures is None:
                figures = case_figures(folder, ss_from)
                _atomic_json(folder / "case.json", _clean_nans({"label": c.label, "fingerprint": fp,
                                                               "figures_version": FIGURES_VERSION,
                                                               "steady_state_from": ss_from, "case": c.to_dict(),
                                                               "figures": figures,
                                                               "wall_s": cached.get("wall_s")}))
            records[c.label] = {"label": c.label, "status": "ok", "skipped": True, "error": None,
                                "figures": figures, "wall_s": cached.get("wall_s")}
            continue
        todo.append((c, {"case": c.__dict__.copy(), "folder": str(folder), "plots": plots,
                         "steady_state_from": ss_from, "fingerprint": fp, "resolved": resolved}))
    _write_study_json(out, st, records, "running", started, 0.0, jobs)
    if records:
        say(f"study {st.name}: {len(records)} of {len(st.cases)} cases already finished with the same"
            f" configuration (skipped; --force reruns them)")

    bar = None
    if progress and todo:
        from tqdm import tqdm
        bar = tqdm(total=len(todo), desc=f"study {st.name}", unit="case", dynamic_ncols=True, file=sys.stderr,
                   bar_format="{desc}: {n}/{total} cases |{bar}| [{elapsed}<{remaining}] {postfix}")
    write = (bar.write if bar is not None else say)
    n_failed = 0

    def finished(rec: dict[str, Any]) -> None:
        nonlocal n_failed
        records[rec["label"]] = rec
        if rec["status"] != "ok":
            n_failed += 1
            first = (rec.get("error") or "").splitlines()[0][:200] if rec.get("error") else ""
            write(f"  FAILED {rec['label']} ({rec.get('stage')}): {first}")
        else:
            write(f"  ok     {rec['label']} ({rec.get('wall_s', 0):.1f} s)")
        if bar is not None:
            bar.set_postfix_str(f"{n_failed} failed" if n_failed else "")
            bar.update(1)
        _write_study_json(out, st, records, "running", started, time.perf_counter() - t_start, jobs)

    interrupted = False
    if todo:  # import once here: forked workers start with everything loaded
        from . import evaluate, plots as _plots, results as _results  # noqa: F401
        import scipy.io  # noqa: F401
    try:
        if todo:
            backend.run(todo, finished, write)
    except KeyboardInterrupt:
        interrupted = True
        write(f"study {st.name}: interrupted; {len(records)} cases finished and kept."
              " Run the same command again to resume.")
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t_start
    state = "interrupted" if interrupted else ("failed cases" if any(r["status"] != "ok" for r in records.values())
                                               else "complete")
    _write_study_json(out, st, records, state, started, wall, jobs)
    result = StudyResult(st, out, records, wall, interrupted)
    atomic_write(out / "study.md", summary_markdown(st, records, wall, state))
    if report and not interrupted:
        from . import report as reportmod
        reportmod.write_report(out)
    return result


def _execute(todo: list[tuple[Case, dict]], jobs: int, finished, write) -> None:
    """Run the tasks in a process pool. A worker that dies (killed, out of memory, a crash
    inside an FMU) breaks the pool: the cases it may have been running are then run
    alone, one at a time, and a case that kills its worker alone is reported failed;
    the others go on in a fresh pool."""
    from concurrent.futures.process import BrokenProcessPool

    import multiprocessing

    ctx = multiprocessing.get_context()
    stop = ctx.Event()
    pending = {c.label: task for c, task in todo}
    suspects: set[str] = set()
    while pending:
        alone = [k for k in pending if k in suspects]
        batch = {alone[0]: pending[alone[0]]} if alone else dict(pending)
        width = 1 if alone else jobs
        broken = False
        with cf.ProcessPoolExecutor(max_workers=width, mp_context=ctx, initializer=_init_worker,
                                    initargs=(stop,)) as ex:
            futures = {ex.submit(run_case, task): label for label, task in batch.items()}
            try:
                for fut in cf.as_completed(futures):
                    label = futures[fut]
                    try:
                        rec = fut.result()
                    except BrokenProcessPool:
                        broken = True
                        continue
                    except Exception as e:  # run_case catches everything; this is a pickling problem or so
                        rec = {"label": label, "status": "failed", "stage": "worker",
                               "error": f"{type(e).__name__}: {e}", "folder": batch[label]["folder"]}
                    pending.pop(label, None)
                    finished(rec)
            except KeyboardInterrupt:  # the cases running stop (they got the signal too) or finish;
                stop.set()              # the queued ones start nothing
                for f in futures:
                    f.cancel()
                ex.shutdown(wait=False, cancel_futures=True)
                raise
        if not broken:
            continue
        if alone:
            k = alone[0]
            msg = "the worker process running this case died (killed, out of memory, or a crash inside an FMU)"
            _write_crash(Path(pending[k]["folder"]), msg)
            pending.pop(k)
            finished({"label": k, "status": "failed", "stage": "worker", "error": msg,
                      "folder": batch[k]["folder"]})
            continue
        running = [k for k in batch if k in pending and _status(batch[k]["folder"]) == "running"]
        suspects.update(running or [k for k in batch if k in pending])
        write(f"  a worker process died; running {', '.join(sorted(suspects & set(pending)))} alone, then the rest")


def _status(folder: str) -> str | None:
    st = _read_json(Path(folder) / "status.json")
    return st.get("status") if st else None


def _write_crash(folder: Path, msg: str) -> None:
    from .results import RunFolder

    folder.mkdir(parents=True, exist_ok=True)
    RunFolder(folder).write_error(RuntimeError(msg), stage="co-simulation (worker process)")


# --------------------------------------------------------------------------------------
# The study summary (study.md)
# --------------------------------------------------------------------------------------


def _f(x: Any, fmt: str = ".3g", none: str = "-") -> str:
    if x is None:
        return none
    try:
        return format(float(x), fmt)
    except (TypeError, ValueError):
        return str(x)


def first_car(fig: Mapping[str, Any]) -> dict[str, Any]:
    cars = fig.get("cars") or {}
    return next(iter(cars.values()), {}) if cars else {}


def summary_rows(study: Study, records: Mapping[str, dict]) -> list[dict[str, Any]]:
    """One flat row of key figures per case (the first car's comfort)."""
    rows = []
    for c in study.cases:
        r = records.get(c.label, {})
        fig = r.get("figures") or {}
        mid = fig.get("midspan") or {}
        car = first_car(fig)
        row = {"label": c.label, "group": c.group, "values": c.values, "status": r.get("status", "pending"),
               "skipped": bool(r.get("skipped")), "error": r.get("error"),
               "heave_min": (mid.get("w_z") or {}).get("min"), "heave_max": (mid.get("w_z") or {}).get("max"),
               "heave_half_range": (mid.get("w_z") or {}).get("steady_half_range"),
               "sway_min": (mid.get("w_y") or {}).get("min"), "sway_max": (mid.get("w_y") or {}).get("max"),
               "sway_half_range": (mid.get("w_y") or {}).get("steady_half_range"),
               "twist_max_abs": (mid.get("phi") or {}).get("max_abs"),
               "a_y_max_abs": (mid.get("a_y") or {}).get("max_abs"),
               "a_z_max_abs": (mid.get("a_z") or {}).get("max_abs"),
               "static_heave": (fig.get("tunnel") or {}).get("static.heave_midspan"),
               "cable_min_tension_N": (fig.get("tunnel") or {}).get("cable_min_tension_N"),
               "checks_passed": fig.get("checks_passed"), "checks_total": fig.get("checks_total"),
               "checks_failed": fig.get("checks_failed") or [], "check_groups": fig.get("check_groups") or {},
               "wall_s": r.get("wall_s")}
        for k in ("body_az_max_abs_m_s2", "body_ay_max_abs_m_s2", "W_quality_az_centre", "W_quality_az_centre_thesis",
                  "W_comfort_vertical_az_centre", "W_comfort_vertical_az_centre_thesis",
                  "W_comfort_lateral_ay_centre", "W_comfort_lateral_ay_centre_thesis", "msdv_thesis", "ir_thesis",
                  "msdv_iso", "vi_iso_percent", "n_mv", "speed_m_s", "skipped"):
            row["car_" + k if k == "skipped" else k] = car.get(k)
        rows.append(row)
    return rows


def summary_markdown(study: Study, records: Mapping[str, dict], wall: float, state: str) -> str:
    rows = summary_rows(study, records)
    ok = sum(1 for r in rows if r["status"] == "ok")
    lines = [f"# Study `{study.name}`", "", study.description, "",
             f"{len(rows)} cases: {ok} ok, {sum(1 for r in rows if r['status'] == 'failed')} failed,"
             f" {sum(1 for r in rows if r['status'] == 'pending')} not run; state: {state};"
             f" wall time of this invocation {wall:.1f} s. Each case's folder is `cases/<case>/`.", "",
             "## Tunnel at midspan (whole record; +- = half the range from the steady state on)", "",
             "| case | status | heave min / max [m] | heave +- [m] | sway min / max [m] | sway +- [m] |"
             " twist max [urad] | a_y / a_z max [m/s2] | cable T min [MN] | checks passed |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['label']} | {_status_cell(r)} | {_f(r['heave_min'], '.4f')} / {_f(r['heave_max'], '.4f')}"
                     f" | {_f(r['heave_half_range'], '.4f')} | {_f(r['sway_min'], '.4f')} / {_f(r['sway_max'], '.4f')}"
                     f" | {_f(r['sway_half_range'], '.4f')}"
                     f" | {_f(None if r['twist_max_abs'] is None else r['twist_max_abs'] * 1e6, '.3g')}"
                     f" | {_f(r['a_y_max_abs'], '.3g')} / {_f(r['a_z_max_abs'], '.3g')}"
                     f" | {_f(None if r['cable_min_tension_N'] is None else r['cable_min_tension_N'] / 1e6, '.3g')}"
                     f" | {_checks_cell(r)} |")
    lines += ["", "## Carbody comfort (first car, its crossing window)", "",
              "Sperling indices W on Sperling's scale (accelerations in cm/s2), in brackets the thesis' units"
              f" (m/s2, lower by 100^0.3 = {THESIS_SPERLING_FACTOR:.3f}). MSDV: the thesis' eqs. 7.1-7.3"
              " (constant weight 0.067) and ISO 2631-1 (Wf).", "",
              "| case | az / ay max [m/s2] | W ride quality | W comfort vertical | W comfort lateral |"
              " MSDV thesis [m/s^1.5] (IR) | MSDV ISO [m/s^1.5] (VI %) | N_MV | passed |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        def w(key):
            return f"{_f(r[key], '.3f')} ({_f(r[key + '_thesis'], '.3f')})"
        lines.append(f"| {r['label']} | {_f(r['body_az_max_abs_m_s2'], '.3g')} / {_f(r['body_ay_max_abs_m_s2'], '.3g')}"
                     f" | {w('W_quality_az_centre')} | {w('W_comfort_vertical_az_centre')}"
                     f" | {w('W_comfort_lateral_ay_centre')} | {_f(r['msdv_thesis'], '.3g')} ({_f(r['ir_thesis'], '.2g')})"
                     f" | {_f(r['msdv_iso'], '.3g')} ({_f(r['vi_iso_percent'], '.2g')}) | {_f(r['n_mv'], '.2f')}"
                     f" | {_pass_cell(r)} |")
    fails = [r for r in rows if r["checks_failed"] or r["status"] == "failed"]
    if fails:
        lines += ["", "## Not passed", ""]
        for r in fails:
            if r["status"] == "failed":
                lines.append(f"- **{r['label']}** failed: {(r['error'] or '').splitlines()[0] if r['error'] else ''}"
                             f" (see `cases/{r['label']}/error.txt`)")
            for c in r["checks_failed"]:
                lines.append(f"- {r['label']}: {c}")
    return "\n".join(lines) + "\n"


def _status_cell(r: Mapping[str, Any]) -> str:
    s = r["status"]
    return f"{s} (kept)" if r.get("skipped") else s


def _checks_cell(r: Mapping[str, Any]) -> str:
    if r["checks_total"] is None:
        return "-"
    return f"{r['checks_passed']}/{r['checks_total']}"


def _pass_cell(r: Mapping[str, Any]) -> str:
    if r["status"] != "ok":
        return "FAIL (run failed)"
    if not r["checks_failed"]:
        return "pass"
    return f"FAIL ({len(r['checks_failed'])} checks)"


# --------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------

EXAMPLES = """
examples:
  python -m sft_harness.study run load_cases                 the default study: Table 6.1's eight load
                                                             cases at 50 and 100 m/s (+ references)
  python -m sft_harness.study run all                        every study of the thesis and beyond, then
                                                             the suite report results/report.html
  python -m sft_harness.study run all --reduced              the same, reduced (few cases, short: CI)
  python -m sft_harness.study run load_cases --jobs 2 --out results/lc
  python -m sft_harness.study run smoke --out /tmp/smoke      the tiny CI study (2 cases, short)
  python -m sft_harness.study run my-study.toml               a study file of your own
  python -m sft_harness.study run load_cases --scheduler tcp://10.0.0.5:8786
                                                             on the workers of a dask cluster
  python -m sft_harness.study report results/load_cases       (re)write report.md and report.html
  python -m sft_harness.study show load_cases                 list the cases without running them
  python -m sft_harness.study list                            the shipped studies

Rerunning a study skips the cases that finished with the same configuration and redoes
the rest (failed, interrupted, changed); --force reruns everything.
"""


def _cmd_run(a: argparse.Namespace) -> int:
    from . import suite
    if a.study == suite.NAME:  # every study of the suite, then the suite report
        return suite.cmd_run(a)
    try:
        st = load_study(a.study)
    except (StudyError, ConfigError) as e:
        print(f"study run: {e}", file=sys.stderr)
        return 2
    if a.reduced:
        st = reduced(st)
    out = a.out or _default_out(st)
    if a.scheduler and a.jobs:
        print("study run: --jobs is for the local process pool; on a dask cluster (--scheduler) the cases"
              " run on every thread of its workers", file=sys.stderr)
        return 2
    where = f"on the dask cluster at {a.scheduler}" if a.scheduler else f"with {a.jobs or os.cpu_count()} worker(s)"
    print(f"study {st.name}: {len(st.cases)} cases into {out} {where}", file=sys.stderr)
    try:
        res = run_study(st, out, jobs=a.jobs, progress=not a.quiet, force=a.force,
                        plots=False if a.no_plots else None, report=False, scheduler=a.scheduler)
    except StudyError as e:  # cluster.ClusterError: the scheduler cannot be reached or used
        print(f"study run: {e}", file=sys.stderr)
        return 2
    print(f"study {st.name}: {len(res.ran)} run, {len(res.skipped)} kept, {len(res.failed)} failed"
          f" in {res.wall_s:.1f} s; summary {res.out / 'study.md'}")
    for k in res.failed:
        r = res.records.get(k, {})
        print(f"  failed: {k}: {(r.get('error') or 'not run').splitlines()[0][:300]}"
              f" (cases/{k}/error.txt)")
    if res.interrupted:
        return 130
    if not a.no_report:
        from . import report as reportmod
        paths = reportmod.write_report(res.out, embed=a.embed)
        print(f"report: {paths['html']}  (Markdown: {paths['md']})")
    return 1 if res.failed else 0


def _cmd_report(a: argparse.Namespace) -> int:
    from . import report as reportmod

    try:
        if not (Path(a.folder) / "study.json").exists() and any(Path(a.folder).glob("*/study.json")):
            paths = reportmod.write_suite_report(a.folder, embed=a.embed)  # a folder of study folders
        else:
            paths = reportmod.write_report(a.folder, embed=a.embed)
    except (StudyError, FileNotFoundError) as e:
        print(f"study report: {e}", file=sys.stderr)
        return 2
    print(f"report: {paths['html']}  (Markdown: {paths['md']})")
    return 0


def _cmd_list(a: argparse.Namespace) -> int:
    for n in list_studies():
        st = load_study(n)
        print(f"{n:<12} {len(st.cases):>3} cases  {st.description}")
    return 0


def _cmd_show(a: argparse.Namespace) -> int:
    try:
        st = load_study(a.study)
    except (StudyError, ConfigError) as e:
        print(f"study show: {e}", file=sys.stderr)
        return 2
    print(f"study {st.name}: {st.description}\n{len(st.cases)} cases:")
    for c in st.cases:
        sets = ", ".join(f"{k} = {v!r}" for k, v in c.sets.items())
        print(f"  {c.label:<16} base {Path(c.base).name if Path(c.base).suffix else c.base}: {sets}")
    bad = 0
    for c in st.cases:
        try:
            c.config()
        except (ConfigError, StudyError) as e:
            bad += 1
            print(f"  {c.label}: configuration error: {e}", file=sys.stderr)
    return 1 if bad else 0


def parser() -> argparse.ArgumentParser:
    fmt = argparse.RawDescriptionHelpFormatter
    p = argparse.ArgumentParser(prog="python -m sft_harness.study",
                                description="Run a study (many runs in parallel, resumable) and write its report.",
                                epilog=EXAMPLES, formatter_class=fmt)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    r = sub.add_parser("run", help="run a study's cases in parallel, then write its summary and report",
                       description="Run every case of a study into <out>/cases/<case>/ in parallel (one process"
                                   " per case), skipping those already finished with the same configuration;"
                                   " a failed case is reported and the others go on. Then write study.json,"
                                   " study.md and the report.", epilog=EXAMPLES, formatter_class=fmt)
    r.add_argument("study", help=f"a study TOML file, a shipped study ({', '.join(list_studies())}), or 'all':"
                                 " every study of the thesis, then the suite report results/report.html")
    r.add_argument("--only", nargs="+", default=None, metavar="STUDY",
                   help="with 'all': only these studies (the suite report covers them)")
    r.add_argument("--out", type=Path, default=None, help="study folder (default: results/<study name> in the"
                                                          " repository, so that a rerun resumes)")
    r.add_argument("--jobs", "-j", type=int, default=None, help="worker processes (default: os.cpu_count())")
    r.add_argument("--force", action="store_true", help="rerun the cases that already finished")
    r.add_argument("--no-plots", action="store_true", help="no per-case PNG plots (the report still has its own)")
    r.add_argument("--no-report", action="store_true", help="do not write report.md / report.html")
    r.add_argument("--embed", action="store_true", help="embed the figures in report.html (base64)")
    r.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    r.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="run the cases on a dask.distributed cluster: its scheduler's address, e.g."
                        " tcp://10.0.0.5:8786 (the workers need sft-harness installed; docs/studies.md)")
    r.add_argument("--reduced", action="store_true",
                   help="the study's reduced version (its [reduced] table: few cases, short records; what CI runs)"
                        " into results/<name>-reduced")
    r.set_defaults(func=_cmd_run)
    g = sub.add_parser("report", help="write report.md and report.html for a study folder",
                       description="Write report.md and report.html (figures in <folder>/figures/) for a study"
                                   " folder written by `run`: the figures, the comfort and serviceability"
                                   " tables with pass/fail, and the comparison with the thesis.",
                       epilog="examples:\n  python -m sft_harness.study report results/load_cases\n"
                              "  python -m sft_harness.study report results/load_cases --embed",
                       formatter_class=fmt)
    g.add_argument("folder", type=Path, help="the study folder (holds study.json), or a folder of study folders"
                                             " (results/: the suite report)")
    g.add_argument("--embed", action="store_true", help="embed the figures in report.html (base64)")
    g.set_defaults(func=_cmd_report)
    s = sub.add_parser("show", help="list a study's cases and check their configurations, without running",
                       epilog="examples:\n  python -m sft_harness.study show load_cases", formatter_class=fmt)
    s.add_argument("study")
    s.set_defaults(func=_cmd_show)
    ls = sub.add_parser("list", help="the shipped studies", epilog="examples:\n  python -m sft_harness.study list",
                        formatter_class=fmt)
    ls.set_defaults(func=_cmd_list)
    return p


def main(argv: list[str] | None = None) -> int:
    a = parser().parse_args(argv)
    if getattr(a, "jobs", None) is not None and a.jobs < 1:
        print("study run: --jobs must be >= 1", file=sys.stderr)
        return 2
    return a.func(a)


if __name__ == "__main__":
    sys.exit(main())
