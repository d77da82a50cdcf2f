"""Serviceability limits: Table 1.1 and Lwin's deflection and motion limits.

Part of :mod:`sft_harness.comfort` (docs/comfort.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .base import _DictLike, _check_choice


# --------------------------------------------------------------------------------------
# Serviceability limits
# --------------------------------------------------------------------------------------


@dataclass
class LimitCheck(_DictLike):
    """One serviceability check: ``value`` (largest magnitude) against ``limit``."""

    name: str
    value: float
    limit: float
    units: str
    passed: bool
    source: str


def _magnitude(value: Any, name: str) -> float:
    arr = np.atleast_1d(np.asarray(value, dtype=float))
    if arr.size == 0:
        raise ValueError(f"{name}: empty")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: contains NaN or inf")
    return float(np.max(np.abs(arr)))


def _limit_check(name: str, value: Any, limit: float, units: str, source: str) -> LimitCheck:
    v = _magnitude(value, "value")
    return LimitCheck(name=name, value=v, limit=float(limit), units=units,
                      passed=bool(v <= limit), source=source)


_HORIZONTAL = ("horizontal", "sway", "lateral", "y")
_VERTICAL = ("vertical", "heave", "z")


def _direction(direction: str) -> str:
    d = str(direction).lower()
    if d in _HORIZONTAL:
        return "horizontal"
    if d in _VERTICAL:
        return "vertical"
    raise ValueError(
        f"direction: {direction!r} is not horizontal ({', '.join(_HORIZONTAL)}) or vertical"
        f" ({', '.join(_VERTICAL)})"
    )


def check_table_1_1_deflection(deflection: Any, interaxis: float, direction: str) -> LimitCheck:
    """Table 1.1 (Statens vegvesen, Bjornafjorden) total deflection of the tunnel [m].

    Limit ``L/200`` horizontal (sway), ``L/350`` vertical (heave), ``L`` the cable
    interaxis [m] of the cables that carry that direction (thesis: 100 m between the
    inclined groups for sway -> 0.5 m; 50 m between vertical supports for heave ->
    0.143 m).  ``deflection``: a value or a time history; its largest magnitude is checked.
    """
    d = _direction(direction)
    interaxis = float(interaxis)
    if not math.isfinite(interaxis) or interaxis <= 0.0:
        raise ValueError(f"interaxis: must be a positive length in m, got {interaxis!r}")
    ratio = 200.0 if d == "horizontal" else 350.0
    return _limit_check(f"{d} deflection (L/{ratio:g}, L = {interaxis:g} m)", deflection,
                        interaxis / ratio, "m", "thesis Table 1.1")


def check_table_1_1_acceleration(acceleration: Any, direction: str) -> LimitCheck:
    """Table 1.1 acceleration of the structure [m/s^2]: 0.3 horizontal, 0.5 vertical.

    These are limits on the tunnel's own motion (Section 1.2.4), not on the carbody.
    """
    d = _direction(direction)
    limit = 0.3 if d == "horizontal" else 0.5
    return _limit_check(f"{d} acceleration", acceleration, limit, "m/s^2", "thesis Table 1.1")


#: Table 7.1 (Lwin): quantity -> (limit, units, loading condition).
_LWIN_LIMITS: dict[str, tuple[float | None, str, str]] = {
    "vehicular_vertical_deflection": (None, "m", "vehicular load, L/800 (L the span)"),
    "heave": (0.3, "m", "wave"),
    "sway": (0.3, "m", "wave"),
    "roll": (0.5, "deg", "wave"),
    "heave_acceleration": (0.5, "m/s^2", "wave"),
    "sway_acceleration": (0.5, "m/s^2", "wave"),
    "roll_acceleration": (0.05, "rad/s^2", "wave"),
}


def check_lwin(quantity: str, value: Any, *, span: float | None = None) -> LimitCheck:
    """One check of thesis Table 7.1 (Lwin, floating bridges, 1-year storm).

    ``quantity``: ``"vehicular_vertical_deflection"`` (limit ``span/800`` m, ``span``
    required), ``"heave"``/``"sway"`` (+-0.3 m), ``"roll"`` (+-0.5 deg),
    ``"heave_acceleration"``/``"sway_acceleration"`` (0.5 m/s^2), ``"roll_acceleration"``
    (0.05 rad/s^2).  ``value`` in those units, scalar or time history (largest magnitude).
    """
    _check_choice(quantity, tuple(_LWIN_LIMITS), "quantity")
    limit, units, condition = _LWIN_LIMITS[quantity]
    if limit is None:
        if span is None:
            raise ValueError("span: required for vehicular_vertical_deflection (limit span/800)")
        span = float(span)
        if not math.isfinite(span) or span <= 0.0:
            raise ValueError(f"span: must be a positive length in m, got {span!r}")
        limit = span / 800.0
    return _limit_check(f"{quantity} ({condition})", value, limit, units, "thesis Table 7.1 (Lwin)")


def lwin_checks(*, span: float | None = None, **values: Any) -> dict[str, LimitCheck]:
    """Table 7.1 checks for every quantity given as a keyword (see :func:`check_lwin`)."""
    return {q: check_lwin(q, v, span=span) for q, v in values.items()}
