"""What a section builder gets (:class:`Context`) and returns (:class:`Section`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class Context:
    """What a section builder gets: the study folder, where to put figures, the cases."""

    folder: Path
    figdir: Path
    cases: list[Any]              # sft_harness.cases.CaseData, in the study's order
    study: Any                    # sft_harness.study.Study
    report: dict[str, Any]        # the study's [report] table
    t_from: float = 0.0           # steady state from (s)

    def setting(self, name: str, default: Any = None) -> Any:
        """A setting of the study's [report] table, else `default`."""
        return self.report.get(name, default)

    @property
    def ok(self) -> list[Any]:
        return [c for c in self.cases if c.ok]


@dataclass
class Section:
    """A study's part of the report."""

    title: str
    intro: str = ""
    figures: list[tuple[Path, str]] = field(default_factory=list)        # (PNG, caption)
    tables: list[tuple[str, list[str], list[list[str]]]] = field(default_factory=list)  # (title, header, rows)
    #: rows of the comparison with the thesis: [quantity, thesis, this project, difference, explanation]
    comparison: list[list[str]] = field(default_factory=list)
    answers: list[str] = field(default_factory=list)                      # paragraphs
    #: key numbers by name, for the suite report's answers (JSON-able)
    findings: dict[str, Any] = field(default_factory=dict)

    def figure(self, path: Path | None, caption: str) -> None:
        if path is not None:
            self.figures.append((path, caption))
