"""A report as a document of blocks, rendered to Markdown and to HTML.

A section or a report builds a :class:`Doc` (headings, paragraphs, lists, tables,
figures, folded details); :func:`to_markdown` and :func:`to_html` render the same blocks,
so ``report.md`` and ``report.html`` always say the same. Inline Markdown (```code```,
``**bold**``, ``[text](link)``) is rendered in the HTML as well.
"""

from __future__ import annotations

import base64
import html
import os
import re
from pathlib import Path
from typing import Any


class Doc:
    def __init__(self):
        self.blocks: list[tuple] = []

    def h(self, level: int, text: str):
        self.blocks.append(("h", level, text))

    def p(self, text: str):
        self.blocks.append(("p", text))

    def ul(self, items: list[str]):
        self.blocks.append(("ul", items))

    def table(self, header: list[str], rows: list[list[Any]]):
        self.blocks.append(("table", header, [[str(x) for x in r] for r in rows]))

    def fig(self, rel: str, caption: str):
        self.blocks.append(("fig", rel, caption))

    def details(self, summary: str, doc: "Doc"):
        self.blocks.append(("details", summary, doc))


def _md_cell(s: str) -> str:
    return s.replace("|", "\\|").replace("\n", " ")


def to_markdown(doc: Doc) -> str:
    out = []
    for b in doc.blocks:
        if b[0] == "h":
            out.append("#" * b[1] + " " + b[2])
        elif b[0] == "p":
            out.append(b[1])
        elif b[0] == "ul":
            out.append("\n".join(f"- {x}" for x in b[1]))
        elif b[0] == "table":
            out.append("| " + " | ".join(_md_cell(h) for h in b[1]) + " |\n|" + "---|" * len(b[1]) + "\n"
                       + "\n".join("| " + " | ".join(_md_cell(c) for c in r) + " |" for r in b[2]))
        elif b[0] == "fig":
            out.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*")
        elif b[0] == "details":
            out.append(f"**{b[1]}**\n\n" + to_markdown(b[2]))
    return "\n\n".join(out) + "\n"


def _inline(s: str) -> str:
    s = html.escape(s, quote=False)
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", s)
    s = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r'<a href="\2">\1</a>', s)
    return s


def _cell_class(s: str) -> str:
    if s.startswith("pass") or s.startswith("agrees") or s == "yes":
        return ' class="pass"'
    if s.startswith("FAIL") or s.startswith("differs") or s.startswith("failed"):
        return ' class="fail"'
    return ""


#: A cell longer than this is an explanation: only its leading verdict is coloured
_SHORT_CELL = 40
_VERDICT = re.compile(r"^(?P<head>[^.:;]{1,60}?)(?P<rest>[.:;](\s.*)?)$", re.S)


def _td(c: str) -> str:
    """A table cell: a verdict cell coloured pass/fail; of a long explanation that opens with
    its verdict ("agrees within ...: ...") only the verdict, not the paragraph."""
    cls = _cell_class(c)
    m = _VERDICT.match(c) if cls and len(c) > _SHORT_CELL else None
    if m is None:
        return f"<td{cls}>{_inline(c)}</td>"
    return f'<td><span{cls}>{_inline(m.group("head"))}</span>{_inline(m.group("rest"))}</td>'


def to_html(doc: Doc, title: str, folder: Path, embed: bool) -> str:
    def img(rel: str) -> str:
        if embed and (folder / rel).exists():
            return "data:image/png;base64," + base64.b64encode((folder / rel).read_bytes()).decode()
        return html.escape(rel)

    def render(d: Doc) -> list[str]:
        out = []
        for b in d.blocks:
            if b[0] == "h":
                level = min(6, b[1])
                anchor = heading_anchor(b[2])
                out.append(f'<h{level} id="{anchor}">{_inline(b[2])}</h{level}>')
            elif b[0] == "p":
                out.append(f"<p>{_inline(b[1])}</p>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{_inline(x)}</li>" for x in b[1]) + "</ul>")
            elif b[0] == "table":
                head = "".join(f"<th>{_inline(h)}</th>" for h in b[1])
                body = "".join("<tr>" + "".join(_td(c) for c in r) + "</tr>" for r in b[2])
                out.append(f'<div class="tw"><table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>')
            elif b[0] == "fig":
                out.append(f'<figure><a href="{html.escape(b[1])}"><img src="{img(b[1])}" alt="{html.escape(b[2])}">'
                           f"</a><figcaption>{_inline(b[2])}</figcaption></figure>")
            elif b[0] == "details":
                out.append(f"<details><summary>{_inline(b[1])}</summary>" + "\n".join(render(b[2])) + "</details>")
        return out

    css = """body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1250px;margin:2em auto;
padding:0 1em;line-height:1.45;color:#222}h1,h2,h3{line-height:1.2}h2{border-bottom:1px solid #ddd;padding-bottom:.2em;
margin-top:2em}table{border-collapse:collapse;font-size:.82em;margin:.5em 0}th,td{border:1px solid #ccc;padding:.25em .45em;
vertical-align:top}th{background:#f3f3f3}tr:nth-child(even) td{background:#fafafa}td.pass{color:#1a7f37;font-weight:600}
td.fail{color:#b3261e;font-weight:600}span.pass{color:#1a7f37;font-weight:600}span.fail{color:#b3261e;font-weight:600}.tw{overflow-x:auto}figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}
figcaption{font-size:.85em;color:#555}code{background:#f4f4f4;padding:0 .2em;border-radius:3px}details{margin:.4em 0}
summary{cursor:pointer;font-weight:600}"""
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><style>{css}</style></head><body>\n"
            + "\n".join(render(doc)) + "\n</body></html>\n")


def heading_anchor(text: str) -> str:
    """The id of a heading in the HTML (and its link target: ``[text](#anchor)``)."""
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def rel(p: Path, folder: Path) -> str:
    """A figure's or a page's path relative to the folder of the document that links it."""
    return os.path.relpath(p, folder).replace("\\", "/")
