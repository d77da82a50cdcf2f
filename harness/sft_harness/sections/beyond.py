"""Helpers shared by the four studies beyond the thesis (its Section 8.2 recommendations).

Each study has its own section module:

- :mod:`.seeds` (studies/seeds.toml): irregular seas. JONSWAP (eq. 2.9) with the thesis'
  significant wave heights and peak periods (Table 5.8) and a 1.5 m/s current, ten
  random-phase seeds per sea state, one car at 100 and 50 m/s; the spread over the seeds
  (mean, standard deviation, min-max, the 5-95 % range) of the tunnel's midspan motion,
  its accelerations, the smallest cable tension and the car's comfort, against the
  regular-wave load cases of the same H / T (LC7, LC8), and the regular-wave amplitude
  against the most probable largest response of a 3-hour storm estimated from the
  seeds' standard deviations and zero-upcrossing periods.
- :mod:`.oblique` (studies/oblique.toml): the wave direction from beam (90 deg) to head
  seas (0 deg) for LC8's and LC7's storms; the midspan amplitudes against two closed forms
  from the runs' calculated parameters: the infinite beam on an elastic foundation under
  a load travelling along it with the wavenumber ``k cos(beta)``, and the first mode's
  modal-force factor.
- :mod:`.two_way` (studies/two_way.toml): an eastbound and a westbound train on the two
  eccentric tracks (+-4 m), meeting at midspan, at 3L/4 or not at all, against one train
  alone; in LC8 the tunnel's response without any train (case ``lc8-notrain``) is
  subtracted to isolate what the trains do; in still water the meeting is checked
  against the superposition of the lone train's run with its mirror image.
- :mod:`.full_length` (studies/full_length.toml): 1 to 30 km tunnels with the same cable
  pattern and 10 modes per km, one car and the 8-car train over the whole length: the
  cost (wall time, real-time factor), the first natural frequencies against the smeared
  foundation's closed form, the midspan motion and the comfort over the full crossing.

Every number comes from the runs (the key figures of :func:`sft_harness.study.case_figures`,
the recorded channels, the calculated parameters in summary.json); the thesis' numbers
are quoted from the thesis (thesis_claims.toml) with where they stand. This module holds what more than
one of the four sections needs: the thesis' numbers they compare with, and readers of a
case's parameters, calculated parameters, cars and midspan motion.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Iterable

import numpy as np

from .base import Context
from . import common as cm
# the case readers every section shares, under the names these studies use
from .common import car_speed, tunnel_length  # noqa: F401 (re-exported)
from .common import tunnel_calculated as calc
from .. import result_types as rt
from .. import study_summary as studymod
from ..thesis_claims import CLAIMS

#: The thesis' Sperling indices are in m/s², this factor below Sperling's cm/s² scale
F = studymod.THESIS_SPERLING_FACTOR
#: thesis Section 8.1: heave oscillates +- 0.05 m about the static heave, sway within +- 0.1 m
THESIS_HEAVE_OSC = CLAIMS.value("load_cases.heave_oscillation")
THESIS_SWAY_OSC = CLAIMS.value("load_cases.sway_oscillation")
#: Table 6.4, single train car (thesis units, m/s^2): ride quality, ride comfort
TABLE_6_4_SINGLE = tuple(CLAIMS.value("train.table_6_4")["single train car"])


# --------------------------------------------------------------------------------------
# Records and statistics
# --------------------------------------------------------------------------------------


def channel_from(c, name: str, t0: float | None = None) -> tuple[np.ndarray, np.ndarray] | None:
    """A channel (:func:`.common.channel`) from t0 on; the whole record where t0 is None or
    fewer than 10 samples would remain (a reduced run shorter than the steady state)."""
    ch = cm.channel(c, name)
    if ch is None:
        return None
    t, y = ch
    if t0 is not None:
        keep = t >= t0
        if keep.sum() >= 10:
            return t[keep], y[keep]
    return t, y


def half_range(y: np.ndarray) -> float:
    """Half the range of a record: the amplitude of an oscillation about its middle."""
    return float((np.max(y) - np.min(y)) / 2.0)


def spread(vals: Iterable[float | None]) -> dict[str, float] | None:
    """The spread of a figure over several runs (None and non-finite values left out): n,
    mean, sample standard deviation (0 for one value), min, max and the 5 and 95 %
    percentiles; None where no value is left."""
    arr = np.array([v for v in vals if v is not None and math.isfinite(v)], dtype=float)
    if arr.size == 0:
        return None
    return {"n": int(arr.size), "mean": float(arr.mean()), "std": float(arr.std(ddof=1)) if arr.size > 1 else 0.0,
            "min": float(arr.min()), "max": float(arr.max()), "p5": float(np.percentile(arr, 5)),
            "p95": float(np.percentile(arr, 95))}


# --------------------------------------------------------------------------------------
# A case's parameters and calculated parameters
# --------------------------------------------------------------------------------------


def wet_mass(c) -> float:
    """The tube's mass per length with the added mass of the water (kg/m; 0 where not calculated)."""
    return (calc(c, "section.mass_per_length") or 0.0) + (calc(c, "section.added_mass") or 0.0)


def sea_state(c) -> tuple[int, float, float]:
    """(waves.type, height, period) of a case: type 1 is a regular wave, 2 and above an irregular sea."""
    return (int(c.tunnel_param("waves.type", 0) or 0), float(c.tunnel_param("waves.height", 0.0) or 0.0),
            float(c.tunnel_param("waves.period", 8.0)))


def steady_from(ctx: Context, c) -> float:
    """Start of the steady state: the study's steady_state_from, or 5 s after the wave
    ramp where the record is shorter (the reduced versions)."""
    ramp = float(c.tunnel_param("waves.ramp_duration", 20.0))
    return min(float(ctx.t_from or 25.0), ramp + 5.0)


def min_tension(c) -> float | None:
    """The smallest cable tension of the run (N)."""
    return cm._num(c.figures.tunnel.cable_min_tension_N if c.figures.tunnel else None)


def midspan_amplitudes(c, t0: float) -> dict[str, float | None]:
    """The midspan motion from t0 on: half the range of sway and heave (w_y, w_z), the
    largest |acceleration| (a_y, a_z), and the largest sway and heave along the tunnel from
    the static shape (env_w_y, env_w_z)."""
    out: dict[str, float | None] = {}
    for q in ("w_y", "w_z", "a_y", "a_z"):
        s = channel_from(c, f"midspan.{q}", t0)
        out[q] = None if s is None else (half_range(s[1]) if q.startswith("w") else float(np.max(np.abs(s[1]))))
    out["env_w_y"] = cm.value(c, "profile.w_y.dynamic_max_abs")
    out["env_w_z"] = cm.value(c, "profile.w_z.dynamic_max_abs")
    return out


# --------------------------------------------------------------------------------------
# A case's cars
# --------------------------------------------------------------------------------------


def car_labels(c, train: str | None = None) -> list[str]:
    """The case's car labels ("T1.car1" ...), all or those of one train."""
    return [lab for lab in cm.car_labels(c) if train is None or lab.split(".")[0] == train]


def car_value(c, label: str, key: str) -> float | None:
    """One comfort figure of one car."""
    return cm._num(rt.get(c.figures.cars.get(label), key))


def worst_car(c, key: str, train: str | None = None) -> float | None:
    """The largest value of a comfort figure over the cars (of one train)."""
    vals = [car_value(c, lab, key) for lab in car_labels(c, train)]
    vals = [v for v in vals if v is not None]
    return max(vals) if vals else None


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------


def with_values(c, **values):
    """The case with other axis values: the common figures (:mod:`.common`) name their
    series and panels by axis values, which these studies derive from the runs."""
    return dataclasses.replace(c, values=values)
