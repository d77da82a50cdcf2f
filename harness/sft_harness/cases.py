"""The cases of a study folder as the report reads them.

:func:`load_cases` reads ``study.json`` and every case's folder (``config.toml``,
``summary.json``, the key figures) into :class:`CaseData`; each case is matched to the
thesis' load cases (Table 6.1) by its tunnel parameters (wave height and period,
current speed), not by its name (:func:`identify_lc`).
"""

from __future__ import annotations

import json
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import study_definition, study_summary
from .config import Config, ConfigError, Train, TunnelSettings, VehicleType, load_config
from .result_types import (CarFigures, KeyFigures, RunSummary, SeriesStats, StudyIndex, key_figures, read_study,
                           read_summary)
from .thesis_claims import CLAIMS

#: Table 6.1 with Table 5.8's regular waves: LC -> (wave height m, period s, current m/s);
#: 0 is still water (the thesis preset).
TABLE_6_1 = {int(k): tuple(v) for k, v in CLAIMS.value("load_cases.table_6_1").items()}


def lc_name(lc: int | None) -> str:
    if lc is None:
        return "-"
    if lc == 0:
        return "still water"
    h, t, c = TABLE_6_1[lc]
    parts = ([f"H {h:g} m, T {t:g} s"] if h else []) + ([f"current {c:g} m/s"] if c else [])
    return f"LC{lc} ({' + '.join(parts)})"


# --------------------------------------------------------------------------------------
# The cases as the report sees them
# --------------------------------------------------------------------------------------

#: a channel the case did not record
_NO_STATS = SeriesStats(**{f: None for f in SeriesStats.__dataclass_fields__ if f not in ("extra", "absent")})


@dataclass
class CaseData:
    """One case of a study: its definition, state, key figures (typed, study.json), the
    run's summary (typed, summary.json; None before it ran), its configuration, and what
    the report derives (the Table 6.1 load case, the speed)."""

    label: str
    group: str
    values: dict[str, Any]
    status: str
    error: str | None
    folder: Path
    figures: KeyFigures
    wall_s: float | None = None   # the case's wall time as study.json recorded it
    #: the resolved configuration the case ran with (its config.toml; where the folder has
    #: none yet, the defaults without vehicles or trains: nothing the case did not set)
    config: Config = field(default_factory=Config)
    #: the tunnel length the run used (config.toml's [resolved] length_m), None where not recorded
    length_m: float | None = None
    summary: RunSummary | None = None
    lc: int | None = None
    rigid: bool = False
    speed: float | None = None
    _series: dict[str, np.ndarray] | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def tunnel_param(self, name: str, default: Any = None) -> Any:
        """A tunnel FMU parameter as the case set it (``waves.period``), else `default`
        (the FMU's own default, which the configuration leaves out)."""
        return self.config.tunnel.parameters.get(name, default)

    def vehicle(self, name: str | None = None) -> VehicleType | None:
        """A vehicle type of the case's configuration by name, the first one without a name."""
        vehicles = self.config.vehicles
        return vehicles.get(name) if name is not None else next(iter(vehicles.values()), None)

    def vehicle_param(self, name: str, default: Any = None, vehicle: str | None = None) -> Any:
        """A vehicle FMU parameter as the case set it (the first vehicle type's unless
        `vehicle` names one), else `default`."""
        v = self.vehicle(vehicle)
        return v.parameters.get(name, default) if v is not None else default

    def train(self, i: int = 0) -> Train:
        """The case's i-th train ([[trains]]), the default train where it has none."""
        trains = self.config.trains
        return trains[i] if i < len(trains) else Train()

    def six_dof_car(self) -> bool:
        """The first vehicle type is the 6-DOF car with Table 5.10's parameters (no
        vehicle_model other than car_6dof, no car mass of its own); True where none is set."""
        return self.vehicle_param("vehicle_model", "car_6dof") == "car_6dof" and self.vehicle_param("car.m_c") is None

    @property
    def car(self) -> CarFigures:
        """The first car's key figures (comfort, MSDV, N_MV ...; all None where no car ran)."""
        return self.figures.first_car() or CarFigures()

    def midspan_stats(self, q: str) -> SeriesStats:
        """The midspan monitor's figures of channel `q` (w_y, w_z, phi, a_y, a_z; all None
        where not recorded)."""
        mid = self.figures.midspan
        stats = getattr(mid, q, None) if mid is not None else None
        return stats if stats is not None else _NO_STATS

    @property
    def waves(self) -> tuple[float, float] | None:
        if int(self.tunnel_param("waves.type", 0) or 0) == 0 or float(self.tunnel_param("waves.height", 0.0) or 0.0) <= 0:
            return None
        return float(self.tunnel_param("waves.height")), float(self.tunnel_param("waves.period", 8.0))

    @property
    def window(self) -> tuple[float, float] | None:
        car = self.figures.first_car()
        w = car.window_s if car else None
        return (float(w[0]), float(w[1])) if w else None

    @property
    def car_label(self) -> str | None:
        return next(iter(self.figures.cars), None)

    def series(self) -> dict[str, np.ndarray]:
        """Midspan monitor channels (w_y, w_z, phi, a_y, a_z) and the first car's body.*."""
        if self._series is None:
            k = self.figures.midspan.monitor if self.figures.midspan else None
            names = [f"tunnel:monitor[{k}].{q}" for q in ("w_y", "w_z", "phi", "a_y", "a_z")] if k else []
            car = self.car_label
            if car:
                names += [f"{car}:body.{q}" for q in ("az", "ay")]
            try:
                raw = study_summary.load_channels(self.folder, names)
            except Exception:
                raw = {}
            out = {"t": raw.get("t", np.zeros(0))}
            for n, v in raw.items():
                if n != "t":
                    out[n.split(":", 1)[1].replace(f"monitor[{k}].", "").replace("body.", "")] = v
            self._series = out
        return self._series


def read_case_config(path: Path) -> tuple[Config | None, float | None]:
    """A case's resolved configuration (config.toml, read as every configuration is:
    :func:`sft_harness.config.load_config`) and the tunnel length its run used; None where
    the file is missing (the case did not get that far) or refused (then said on stderr:
    the report shows that case without its configuration, never silently)."""
    if not path.exists():
        return None, None
    try:
        cfg = load_config(path)
    except ConfigError as e:
        warnings.warn(f"{e}; the report shows this case without its configuration", stacklevel=2)
        return None, None
    return cfg, _resolved_length(path)


def _resolved_length(path: Path) -> float | None:
    """length_m of config.toml's [resolved] notes (the run's own record, which the typed
    configuration does not hold), None where absent."""
    try:
        v = tomllib.loads(path.read_text())["resolved"]["length_m"]
    except (OSError, tomllib.TOMLDecodeError, KeyError, TypeError):
        return None
    return float(v) if isinstance(v, (int, float)) else None


def identify_lc(tunnel: TunnelSettings | None) -> int | None:
    """The Table 6.1 load case whose environment a resolved configuration's tunnel has
    (0: still water), or None (another sea state, the rigid track, no configuration)."""
    if tunnel is None or tunnel.fmu == "rigid":
        return None
    p = tunnel.parameters
    if int(p.get("waves.type", 0) or 0) not in (0, 1):
        return None
    h = float(p.get("waves.height", 0.0) or 0.0) if int(p.get("waves.type", 0) or 0) == 1 else 0.0
    per = float(p.get("waves.period", 8.0)) if h else 0.0
    c = float(p.get("current.speed", 0.0) or 0.0)
    if h and abs(float(p.get("waves.direction_deg", 90.0)) - 90.0) > 1e-9:
        return None
    for lc, (hh, tt, cc) in TABLE_6_1.items():
        if abs(h - hh) < 1e-9 and abs(per - tt) < 1e-9 and abs(c - cc) < 1e-9:
            return lc
    return None


def _summary(path: Path) -> RunSummary | None:
    try:
        return read_summary(path)
    except (OSError, json.JSONDecodeError):  # not written (yet), or cut short: the case has no summary
        return None


def read_index(folder: Path) -> StudyIndex:
    """A study folder's study.json (FormatError: of a newer major version, or damaged)."""
    path = folder / "study.json"
    if not path.exists():
        raise FileNotFoundError(f"{folder}: no study.json (run the study first: python -m sft_harness.study run ...)")
    return read_study(path)


def _study(index: StudyIndex, folder: Path) -> study_definition.Study:
    """The study definition as the index recorded it."""
    cases = [study_definition.Case(label=c.label, base=c.base or "", group=c.group or "", values=c.values or {},
                           sets=c.set or {}, inline=c.config or {}, study=index.name or "") for c in index.cases]
    return study_definition.Study(name=index.name or folder.name, description=index.description or "",
                          path=Path(index.definition) if index.definition else None, cases=cases,
                          axes=[study_definition.Axis(a.name, a.values, a.keys or []) for a in index.axes],
                          report=index.report or {})


def load_cases(folder: Path) -> tuple[StudyIndex, list[CaseData], study_definition.Study]:
    """The study index, its cases as the report reads them, and the study definition."""
    index = read_index(folder)
    ss_from = float(index.report_setting("steady_state_from", 0.0))
    st = _study(index, folder)
    out = []
    for c in index.cases:
        cf = folder / (c.folder or f"cases/{c.label}")
        fig = c.figures
        if not to_plain(fig) and (cf / "summary.json").exists():  # an index written before the case finished
            fig = key_figures(study_summary.case_figures(cf, ss_from), f"{cf}: key figures")
        status = c.status
        if status in (None, "pending") and study_summary.finished_ok(cf):
            status = "ok"
        cfg, length = read_case_config(cf / "config.toml")
        cd = CaseData(label=c.label, group=c.group or "", values=c.values or {}, status=status or "pending",
                      error=c.error, folder=cf, figures=fig or KeyFigures(), wall_s=c.wall_s,
                      config=cfg or Config(vehicles={}, trains=[]), length_m=length, summary=_summary(cf / "summary.json"))
        cd.lc = identify_lc(cfg.tunnel if cfg is not None else None)
        cd.rigid = cd.config.tunnel.fmu == "rigid"
        car = cd.figures.first_car()
        cd.speed = abs(float(car.speed_m_s)) if car and car.speed_m_s is not None else (
            abs(float(c.values["speed"])) if "speed" in (c.values or {}) else None)
        out.append(cd)
    return index, out, st


def to_plain(fig: KeyFigures | None) -> dict[str, Any]:
    """Key figures as the plain dict they are in study.json ({} where there are none)."""
    from .result_types import to_obj
    return to_obj(fig) if fig is not None else {}
