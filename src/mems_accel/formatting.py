"""Numbers and tables as the report prints them, for the checks and the notebooks alike.

:func:`sci` and :func:`fixed` format one number as LaTeX.  Tables are built one way: a
notebook (or the errata) describes each column once (:class:`Column`) and passes its rows;
:func:`markdown_table` writes the pipe table that ``{{tab:...}}`` places in the report.  Units
go in the header in brackets and never break across lines; every cell of a column is
formatted by the same function, so a column keeps one number of significant figures.
"""

import math
from dataclasses import dataclass
from typing import Callable

NO_VALUE = "–"  # a cell with no value (None or NaN)
NO_BREAK = {" ": "\u00a0", "/": "/\u2060"}  # keeps a unit on one line (no-break space, joiner)

PLAIN_EXPONENTS = range(-2, 4)  # 0.01 to 9999 read better without a power of ten


def sci(x, digits=2):
    """`x` with `digits` significant figures, as LaTeX: plain for moderate magnitudes
    (6.96e1 -> ``69.6``), scientific otherwise (3e-9 -> ``3.0\\times10^{-9}``)."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    exponent = math.floor(math.log10(abs(x)))
    mantissa = round(x / 10**exponent, digits - 1)
    if abs(mantissa) >= 10:
        mantissa, exponent = mantissa / 10, exponent + 1
    if exponent in PLAIN_EXPONENTS:
        return f"{mantissa * 10**exponent:.{max(digits - 1 - exponent, 0)}f}"
    return f"{mantissa:.{digits - 1}f}\\times10^{{{exponent}}}"


def plain(x, digits=3):
    """`x` as ``{:g}`` prints it where that is short (1, 0.3, 75398.2), else as :func:`sci`
    LaTeX with `digits` figures (2e-9 -> ``$2.00\\times10^{-9}$``)."""
    return f"{x:g}" if 1e-3 <= abs(x) < 1e6 or x == 0 else f"${sci(x, digits)}$"


def counted(n, noun, plural=None):
    """`n` with its noun in the number it takes: "1 drive", "4 drives" (`plural`: noun + s)."""
    return f"{n} {noun if n == 1 else plural or noun + 's'}"


def fixed(x, digits=3):
    """`x` with `digits` decimals."""
    return f"{x:.{digits}f}"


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
    """A formatter: a fraction as a percentage with `digits` decimals, e.g. +1.25.

    A value that rounds to zero is written without a sign: at that resolution it has none."""

    def fmt(x):
        if x is None or not math.isfinite(x):
            return NO_VALUE
        if round(100 * x, digits) == 0:
            return f"{0:.{digits}f}"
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
