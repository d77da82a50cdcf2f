"""The cases of a study folder as the report reads them.

:func:`load_cases` reads ``study.json`` and every case's folder (``config.toml``,
``summary.json``, the key figures) into :class:`CaseData`; each case is matched to the
thesis' load cases (Table 6.1) by its tunnel parameters (wave height and period,
current speed), not by its name (:func:`identify_lc`).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import study as studymod
from .thesis_claims import CLAIMS

#: Table 6.1 with Table 5.8's regular waves: LC -> (wave height m, period s, current m/s);
#: 0 is still water (the thesis preset).
TABLE_6_1 = CLAIMS.load_cases()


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


@dataclass
class CaseData:
    label: str
    group: str
    values: dict[str, Any]
    status: str
    error: str | None
    folder: Path
    figures: dict[str, Any]
    row: dict[str, Any]
    config: dict[str, Any] = field(default_factory=dict)
    summary: dict[str, Any] = field(default_factory=dict)
    lc: int | None = None
    rigid: bool = False
    speed: float | None = None
    _series: dict[str, np.ndarray] | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def waves(self) -> tuple[float, float] | None:
        p = (self.config.get("tunnel") or {}).get("parameters") or {}
        if int(p.get("waves.type", 0) or 0) == 0 or float(p.get("waves.height", 0.0) or 0.0) <= 0:
            return None
        return float(p["waves.height"]), float(p.get("waves.period", 8.0))

    @property
    def window(self) -> tuple[float, float] | None:
        car = studymod.first_car(self.figures)
        w = car.get("window_s")
        return (float(w[0]), float(w[1])) if w else None

    @property
    def car_label(self) -> str | None:
        cars = self.figures.get("cars") or {}
        return next(iter(cars), None)

    def series(self) -> dict[str, np.ndarray]:
        """Midspan monitor channels (w_y, w_z, phi, a_y, a_z) and the first car's body.*."""
        if self._series is None:
            k = (self.figures.get("midspan") or {}).get("monitor")
            names = [f"tunnel:monitor[{k}].{q}" for q in ("w_y", "w_z", "phi", "a_y", "a_z")] if k else []
            car = self.car_label
            if car:
                names += [f"{car}:body.{q}" for q in ("az", "ay")]
            try:
                raw = studymod.load_channels(self.folder, names)
            except Exception:
                raw = {}
            out = {"t": raw.get("t", np.zeros(0))}
            for n, v in raw.items():
                if n != "t":
                    out[n.split(":", 1)[1].replace(f"monitor[{k}].", "").replace("body.", "")] = v
            self._series = out
        return self._series


def _toml(path: Path) -> dict[str, Any]:
    try:
        return tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def identify_lc(cfg: Mapping[str, Any]) -> int | None:
    """The Table 6.1 load case whose environment a resolved configuration has (0: still
    water), or None (another sea state or the rigid track)."""
    t = cfg.get("tunnel") or {}
    if not t or t.get("fmu") == "rigid":
        return None
    p = t.get("parameters") or {}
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


def load_cases(folder: Path) -> tuple[dict[str, Any], list[CaseData], studymod.Study]:
    sj = studymod._read_json(folder / "study.json")
    if not sj:
        raise FileNotFoundError(f"{folder}: no study.json (run the study first: python -m sft_harness.study run ...)")
    ss_from = float((sj.get("report") or {}).get("steady_state_from", 0.0))
    cases = [studymod.Case(label=c["label"], base=c.get("base", ""), group=c.get("group", ""),
                           values=c.get("values") or {}, sets=c.get("set") or {}, inline=c.get("config") or {},
                           study=sj.get("name", "")) for c in sj["cases"]]
    st = studymod.Study(name=sj.get("name", folder.name), description=sj.get("description", ""),
                        path=Path(sj["definition"]) if sj.get("definition") else None, cases=cases,
                        axes=[studymod.Axis(a["name"], a["values"], a.get("keys", [])) for a in sj.get("axes", [])],
                        report=sj.get("report") or {})
    records = {}
    for c in sj["cases"]:
        cf = folder / c.get("folder", f"cases/{c['label']}")
        rec = {k: c.get(k) for k in ("status", "skipped", "error", "wall_s", "figures")}
        if not rec.get("figures") and (cf / "summary.json").exists():
            rec["figures"] = studymod.case_figures(cf, ss_from)
        if rec.get("status") in (None, "pending") and studymod.finished_ok(cf):
            rec["status"] = "ok"
        records[c["label"]] = rec
    rows = {r["label"]: r for r in studymod.summary_rows(st, records)}
    out = []
    for c in sj["cases"]:
        cf = folder / c.get("folder", f"cases/{c['label']}")
        rec = records[c["label"]]
        cfg = _toml(cf / "config.toml")
        cd = CaseData(label=c["label"], group=c.get("group", ""), values=c.get("values") or {},
                      status=rec.get("status") or "pending", error=rec.get("error"), folder=cf,
                      figures=rec.get("figures") or {}, row=rows[c["label"]], config=cfg,
                      summary=studymod._read_json(cf / "summary.json") or {})
        cd.lc = identify_lc(cfg)
        cd.rigid = (cfg.get("tunnel") or {}).get("fmu") == "rigid"
        car = studymod.first_car(cd.figures)
        cd.speed = abs(float(car["speed_m_s"])) if car.get("speed_m_s") is not None else (
            abs(float(c["values"]["speed"])) if "speed" in (c.get("values") or {}) else None)
        out.append(cd)
    return sj, out, st

