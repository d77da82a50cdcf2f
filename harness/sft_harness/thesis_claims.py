"""The thesis' numbers the report checks, read from ``thesis_claims.toml``.

One data file holds every number of the thesis a section compares against (its value,
unit, where in the thesis, and the tolerance the section calls "agrees"), so that all
the thesis' claims the project checks are in one place; the sections hold the logic.
``CLAIMS.value("load_cases.static_heave")`` is a number (or list, or table); an unknown
key is an error that names the nearest known ones.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

#: The data file, shipped beside this module.
PATH = Path(__file__).with_name("thesis_claims.toml")
_TOLERANCE_KINDS = ("relative", "absolute", "ratio")


@dataclass(frozen=True)
class Claim:
    """One number (or table of numbers) of the thesis."""

    key: str
    value: Any
    unit: str
    where: str
    note: str = ""
    tolerance: float | None = None
    tolerance_kind: str | None = None

    def agrees(self, difference: float) -> bool:
        """Whether a difference (in the claim's tolerance kind) is within the tolerance."""
        if self.tolerance is None:
            raise ValueError(f"thesis claim {self.key!r} has no tolerance (thesis_claims.toml)")
        return abs(difference) < self.tolerance


class Claims:
    """The claims of the data file, by dotted key (``section.name``)."""

    def __init__(self, data: dict[str, Any], source: str):
        self.source = source
        thesis = data.get("thesis") or {}
        self.title: str = thesis.get("title", "")
        self.kind: str = thesis.get("kind", "")
        self._claims: dict[str, Claim] = {}
        for group, table in data.items():
            if group == "thesis":
                continue
            for name, d in table.items():
                self._claims[f"{group}.{name}"] = _claim(f"{group}.{name}", d, source)

    def __getitem__(self, key: str) -> Claim:
        try:
            return self._claims[key]
        except KeyError:
            from .config import nearest
            raise KeyError(f"thesis claim {key!r} is not in {self.source}{nearest(key, list(self._claims))}") from None

    def __iter__(self) -> Iterator[Claim]:
        return iter(self._claims.values())

    def __contains__(self, key: str) -> bool:
        return key in self._claims

    def value(self, key: str) -> Any:
        return self[key].value

    def citation(self) -> str:
        """The thesis as the report cites it."""
        return f'the thesis ("{self.title}", {self.kind})'


def _claim(key: str, d: Any, source: str) -> Claim:
    if not isinstance(d, dict) or "value" not in d:
        raise ValueError(f"{source}: [{key}] must be a table with value, unit and where")
    missing = [k for k in ("unit", "where") if not str(d.get(k, "")).strip()]
    if missing:
        raise ValueError(f"{source}: [{key}] has no {' and no '.join(missing)}")
    unknown = set(d) - {"value", "unit", "where", "note", "tolerance", "tolerance_kind"}
    if unknown:
        raise ValueError(f"{source}: [{key}] has unknown keys {sorted(unknown)}")
    kind = d.get("tolerance_kind")
    if ("tolerance" in d) != (kind is not None) or (kind is not None and kind not in _TOLERANCE_KINDS):
        raise ValueError(f"{source}: [{key}] needs tolerance and tolerance_kind together"
                         f" (tolerance_kind one of {', '.join(_TOLERANCE_KINDS)})")
    return Claim(key=key, value=d["value"], unit=d["unit"], where=d["where"], note=d.get("note", ""),
                 tolerance=d.get("tolerance"), tolerance_kind=kind)


def load(path: Path = PATH) -> Claims:
    with open(path, "rb") as f:
        return Claims(tomllib.load(f), path.name)


CLAIMS = load()
