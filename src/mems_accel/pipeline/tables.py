"""Markdown tables for the report, built one way: columns with a header, a unit and a format.

A notebook describes each column once (:class:`Column`) and passes its rows;
:func:`markdown_table` writes the pipe table that ``{{tab:...}}`` places in the report.  Units
go in the header in brackets and never break across lines; every cell of a column is
formatted by the same function, so a column keeps one number of significant figures.
"""

import math
from dataclasses import dataclass
from typing import Callable

from mems_accel.pipeline.results import sci

NO_VALUE = "–"  # a cell with no value (None or NaN)
NO_BREAK = {" ": "\u00a0", "/": "/\u2060"}  # keeps a unit on one line (no-break space, joiner)


def significant(digits=3):
    """A formatter: `digits` significant figures, trailing zeros kept (0.500, 12.0, 1250)."""

    def fmt(x):
        if x is None or not math.isfinite(x):
            return NO_VALUE
        if x == 0:
            return "0"
        exponent = math.floor(math.log10(abs(float(f"{x:.{digits - 1}e}"))))
        if not -3 <= exponent < 6:
            return f"${sci(x, digits)}$"
        places = digits - 1 - exponent
        return f"{round(x, places):.{max(places, 0)}f}"

    return fmt


def decimals(places):
    """A formatter: a fixed number of decimal places (for quantities of one scale)."""

    def fmt(x):
        return NO_VALUE if x is None or not math.isfinite(x) else f"{x:.{places}f}"

    return fmt


def percent(digits=2, signed=True):
    """A formatter: a fraction as a percentage with `digits` decimals, e.g. +1.25."""

    def fmt(x):
        if x is None or not math.isfinite(x):
            return NO_VALUE
        return f"{100 * x:{'+' if signed else ''}.{digits}f}".replace("-", "−")

    return fmt


def text(x):
    """A formatter for cells that are already text (or math)."""
    return NO_VALUE if x is None else str(x)


@dataclass(frozen=True)
class Column:
    """One column: its `header` (Markdown, math allowed), `unit` (plain text, "" for none),
    `format` (value -> cell text), alignment ("right", "left" or "center") and relative width."""

    header: str
    unit: str = ""
    format: Callable = significant(3)
    align: str = "right"
    width: int = 3

    def head(self):
        if not self.unit:
            return self.header
        unit = "".join(NO_BREAK.get(ch, ch) for ch in self.unit)
        return f"{self.header} [{unit}]"  # may break before the unit, never inside it

    def rule(self):
        dashes = "-" * max(self.width, 3)
        return {"right": f"{dashes}:", "left": f":{dashes}", "center": f":{dashes}:"}[self.align]


def markdown_table(columns, rows):
    """A pipe table of `rows` (sequences of values, one per column) under `columns`.

    Parameters
    ----------
    columns : sequence of Column, length n
    rows : iterable of sequences, each of length n

    Returns
    -------
    str
        The table in pandoc's pipe-table Markdown; its caption line is written in the report.
    """
    lines = [
        "| " + " | ".join(c.head() for c in columns) + " |",
        "|" + "|".join(c.rule() for c in columns) + "|",
    ]
    for row in rows:
        if len(row) != len(columns):
            raise ValueError(f"`rows`: a row has {len(row)} values for {len(columns)} columns")
        cells = (c.format(v).replace("|", "\\|") for c, v in zip(columns, row))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)
