"""The markup of the report's source: its patterns, and the numbers of its items.

Equations, figures, tables and sections are numbered in order of appearance
(:func:`number_items`); nothing is numbered by hand.  The placeholders themselves are filled by
:mod:`mems_accel.pipeline.placeholders`.
"""

import re
from dataclasses import dataclass

from mems_accel.pipeline import pandoc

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
NBSP = "\u00a0"  # "Table 8" is one name: no line may break inside it
# A hyphen-minus as a number's sign ("-2.46 %"), or inline math, which sets its own signs.
SIGN_OR_MATH = re.compile(r"(\$[^$]*\$)|(?<![\w.\-–—])-(?=\.?\d)")
MINUS = "\u2212"
INLINE_MATH = re.compile(r"(?<!\$)\$[^$\n]+\$(?!\$)")
INLINE_OR_DISPLAY_MATH = re.compile(r"\$\$.*?\$\$|\$[^$]+\$", re.S)
# The space between a number (or math) and the unit after it, or math, left as it is.
_UNIT = r"(?:%|°|[mµnkM]?(?:m|s|g|Hz|rad)|N|kg|J|K|dB)(?!\w)"
UNIT_SPACE_OR_MATH = re.compile(r"(\$\$.*?\$\$|\$[^$]+\$)|(?<=[\d$]) (?=" + _UNIT + ")", re.S)
# "$x$ = 0.5" or "$x$ = $10^{-9}$": a symbol, an equals sign in the text and one value (not
# the first of a list of three or more, "$k$ = 10, 13, 8").
EQUALITY = re.compile(
    r"(?<!\$)\$([^$\n]+)\$ =[ \n]"
    r"(?:\$([^$\n]+)\$|([\u2212+-]?\d+(?:\.\d+)?)(?!\.?\d|(?:, ?[\d.]+){2}))"
)
# A pair of bars, |x| or \lvert x\rvert, that is not \left|x\right| already (nor a norm's \|).
_BAR = r"(?<!\\left)(?<!\\right)(?:(?<!\\)\||\\[lr]?vert\b\s*)"
BAR_PAIR = re.compile(_BAR + r"([^|$]+?)" + _BAR)
SANS_LETTERS = re.compile(r"\\mathsf\{([A-Za-z]+)\}")


class ReportError(pandoc.RenderError):
    """The report cannot be built as asked; the message says what is missing."""


def minus_signs(text):
    """`text` with every sign of a number outside math set as a minus sign, not a hyphen.

    Typst makes most of them minus signs itself, but not one that pandoc escapes as the start
    of a line, and the HTML would keep them all as hyphens: the values are written with
    Python's ``-`` (the ``:+`` formats of the notebooks)."""
    return SIGN_OR_MATH.sub(lambda m: m[1] or MINUS, text)


def joined_equalities(text):
    """`text` with each "$x$ = 0.5" written as one piece of math, "$x = 0.5$": the equals sign
    and the number are then set in the math's font, as in the equations, not in the text's."""

    def joined(m):
        value = m[2] if m[2] is not None else m[3].replace(MINUS, "-")
        return f"${m[1]} = {value}$"

    return EQUALITY.sub(joined, text)


def unit_spaces(text):
    """`text` with the space between a number and its unit ("0.54 rad", "48.8 %") made one
    that no line breaks."""
    return UNIT_SPACE_OR_MATH.sub(lambda m: m[1] or NBSP, text)


def typst_math(text):
    """`text` with its math written for pandoc's Typst writer, to be set as the HTML sets it.

    Each bar pair |x| (or \\lvert x\\rvert) becomes \\left|x\\right|: pandoc hands a lone bar
    to Typst as the symbol ``\\|``, which Typst spaces as a relation ("| q₃ |"), while a pair
    of fences, ``lr(|q₃|)``, is set tight as an absolute value.  A sans-serif letter, the
    transpose's T, is made upright too: Typst would slant it, as it does any letter in math."""

    def written(m):
        return SANS_LETTERS.sub(r"\\mathsf{\\mathrm{\1}}", BAR_PAIR.sub(r"\\left|\1\\right|", m[0]))

    return INLINE_OR_DISPLAY_MATH.sub(written, text)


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
