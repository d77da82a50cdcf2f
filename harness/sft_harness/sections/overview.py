"""The one-screen summary that opens every report: per section the question it answers,
the verdict, the key figure and a link to the section, then how many of the thesis'
numbers it checks agree. Built from what the sections already say (their answers, whose
bold lead is the question, and their comparison rows), so it cannot drift from them."""

from __future__ import annotations

import re

from .base import Section

HEADER = ["section", "question", "verdict", "key figure", "beside the thesis"]
#: Words that open an agreeing / a differing comparison row (its difference or explanation);
#: a row with neither is a difference the section explains
_AGREE = ("agrees", "consistent", "close", "same", "the same", "met", "yes", "confirmed", "in line")
_DIFFER = ("differs", "not confirmed", "larger here", "smaller here")
_LEAD = re.compile(r"^\*\*(?P<q>[^*]+)\*\*\s*(?P<body>.*)$", re.S)
_BOLD = re.compile(r"\*\*([^*]+)\*\*")
#: Bold phrases that are labels, not verdicts ("**100 m/s**", "**LC8**" stays: it is the answer)
_LABEL = re.compile(r"^\d+(\.\d+)? m/s$")


def _plain(s: str) -> str:
    return _BOLD.sub(r"\1", s).replace("`", "")


def _short(s: str, n: int) -> str:
    s = " ".join(s.split())
    return s if len(s) <= n else s[: n - 1].rstrip(" ,;:") + "…"


#: Abbreviations whose full stop does not end a sentence
_ABBREV = re.compile(r"(?:Figs?|Tables?|eqs?|Sections?|e\.g|i\.e|vs|approx|No)$")


def _first_sentence(body: str) -> str:
    for m in re.finditer(r"\.(\s|$)", body):
        head = body[: m.start()]
        if not _ABBREV.search(head) and not re.search(r"(?:^|\s)[A-Z0-9]$", head):
            return body[: m.start() + 1]
    return body


def verdict_and_figure(body: str) -> tuple[str, str]:
    """The verdict of an answer (its Yes/No, else its bold phrases) and its key figure (its
    first sentence)."""
    first = _first_sentence(body.strip())
    word = re.match(r"^(Yes|No)\b", _plain(first)) or re.search(r"(?:^|\.\s)(Yes|No)\b", _plain(body))
    bold = [b for b in _BOLD.findall(body) if not _LABEL.match(b.strip())]
    verdict = word.group(1) if word else "; ".join(dict.fromkeys(b.strip(" .") for b in bold)) or "see the section"
    figure = _plain(first)
    if word and figure.startswith(word.group(1)):
        figure = figure[len(word.group(1)):].lstrip(":,. ")
    return _short(verdict, 60), _short(figure, 150)


def _verdicts(sec: Section) -> tuple[list[str], list[str], list[str]]:
    """The quantities of a section's comparison rows that agree, differ, or are explained."""
    agree, differ, other = [], [], []
    for row in sec.comparison:
        cells = [c.lower() for c in row[-2:]]
        if any(c.startswith(_DIFFER) for c in cells):
            differ.append(row[0])
        elif any(c.startswith(_AGREE) for c in cells):
            agree.append(row[0])
        else:
            other.append(row[0])
    return agree, differ, other


def _agreement(sec: Section) -> str:
    """How the section's numbers stand beside the thesis' ("10 compared: 8 agree, 2 differ")."""
    if not sec.comparison:
        return "-"
    agree, differ, other = _verdicts(sec)
    parts = [f"{len(x)} {word}" for x, word in ((agree, "agree"), (differ, "differ"), (other, "explained")) if x]
    return f"{len(sec.comparison)} compared: " + ", ".join(parts)


def _comparison_row(name: str, sec: Section) -> list[str]:
    """The summary row of a section that answers no question of its own: its comparison."""
    agree, differ, other = _verdicts(sec)
    verdict = "every number agrees" if not (differ or other) else f"{len(differ)} differ" if differ else "explained"
    shown = [f"differs: {q}" for q in differ[:2]] or [f"explained: {q}" for q in other[:2]]
    return [name, "How does it compare with the thesis?", verdict, _short("; ".join(shown) or "-", 150),
            _agreement(sec)]


def rows(secs: list[Section], link: "callable") -> list[list[str]]:
    """The summary rows of a report's sections; `link(sec)` is the section's link target."""
    out = []
    for sec in secs:
        name = f"[{_short(sec.title.split(' (')[0], 40)}]({link(sec)})"
        answers = [m for m in (_LEAD.match(a) for a in sec.answers) if m]
        agreement = _agreement(sec)
        if not answers:
            out.append(_comparison_row(name, sec) if sec.comparison else [name, "-", "-", "-", "-"])
        for i, m in enumerate(answers):
            verdict, figure = verdict_and_figure(m.group("body"))
            out.append([name if i == 0 else "", _short(m.group("q").strip(), 70), verdict, figure,
                        agreement if i == 0 else ""])
    return out
