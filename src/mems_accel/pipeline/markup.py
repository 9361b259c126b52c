"""The markup of the report's source: its patterns, and the numbers of its items.

Equations, figures, tables and sections are numbered in order of appearance
(:func:`number_items`); nothing is numbered by hand.  The placeholders themselves are filled by
:mod:`mems_accel.pipeline.placeholders`.
"""

import re
from dataclasses import dataclass

from mems_accel.pipeline import pandoc
from mems_accel.pipeline.typeset import NBSP

PLACEHOLDER = re.compile(r"\{\{(eq|num|ref|tab):([A-Za-z0-9_]+)\.([A-Za-z0-9_-]+)\}\}")
FIGURE = re.compile(
    r"^!\[(?P<caption>.*)\]\((?P<path>[^)]+)\)"
    r"\{#(?P<id>fig-[A-Za-z0-9_-]+)(?P<attrs>[^}]*)\}\s*$"
)
EQUATION_LINE = re.compile(r"^\{\{eq:([A-Za-z0-9_]+)\.([A-Za-z0-9_]+)\}\}\s*$")
TABLE_CAPTION = re.compile(r"^: (?P<caption>.*?)\s*\{#(?P<id>tbl-[A-Za-z0-9_-]+)\}\s*$")
HEADING = re.compile(r"^(?P<level>#{1,6})\s+(?P<text>.*?)\s*(?:\{(?P<attrs>[^}]*)\})?\s*$")
LEFTOVER = re.compile(r"\{\{[^}]*\}\}")
# A word as subscript (max, opt, res, cm): set upright, as a label rather than a product.
WORD_SUBSCRIPT = re.compile(r"_\{([A-Za-z]{3,}|cm|eq)\}")
REF_KINDS = {"fig": "fig", "tab": "tbl", "sec": "sec"}  # {{ref:KIND.ID}} -> anchor prefix


class ReportError(pandoc.RenderError):
    """The report cannot be built as asked; the message says what is missing."""


@dataclass(frozen=True)
class Label:
    """A numbered item of the report: what a reference prints, and the anchor it links to."""

    text: str
    anchor: str

    def link(self):
        return f"[{self.text}](#{self.anchor})"


def _section_label(m, counters):
    """Count the heading `m` in `counters` (one per level); its label if it has a #sec- id."""
    attrs = (m["attrs"] or "").split()
    if ".unnumbered" in attrs or "-" in attrs:
        return None
    level = len(m["level"])
    del counters[level:]
    counters.extend([0] * (level - len(counters)))
    counters[level - 1] += 1
    ident = next((a[1:] for a in attrs if a.startswith("#sec-")), None)
    number = ".".join(map(str, counters))
    return (ident, Label(f"Section{NBSP}{number}", ident)) if ident else None


def number_items(lines):
    """Label every equation, figure, table and section in order of appearance."""
    labels, count, sections = {}, {"eq": 0, "fig": 0, "tbl": 0}, []
    in_yaml = bool(lines) and lines[0].strip() == "---"
    for i, line in enumerate(lines):
        if in_yaml:
            in_yaml = not (i > 0 and line.strip() in {"---", "..."})
            continue
        if m := EQUATION_LINE.match(line):
            count["eq"] += 1
            labels[f"{m[1]}.{m[2]}"] = Label(f"({count['eq']})", f"eq-{m[1]}-{m[2]}")
        elif m := FIGURE.match(line):
            count["fig"] += 1
            labels[m["id"]] = Label(f"Figure{NBSP}{count['fig']}", m["id"])
        elif m := TABLE_CAPTION.match(line):
            count["tbl"] += 1
            labels[m["id"]] = Label(f"Table{NBSP}{count['tbl']}", m["id"])
        elif (m := HEADING.match(line)) and (found := _section_label(m, sections)):
            labels[found[0]] = found[1]
    return labels
