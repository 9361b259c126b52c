"""How the resolved report is written so that both renderings set it well.

Numbers come from the notebooks as Python writes them, and the report's Markdown is typed by
hand; these rewrites give the PDF (pandoc, then Typst) and the HTML (pandoc, MathML) the same
typography: minus signs, spaces that no line breaks, symbols and their values in one piece of
math, and math that pandoc's Typst writer passes on as the HTML shows it.
"""

import re

NBSP = "\u00a0"  # "Table 8" and "0.54 rad" are each one name: no line may break inside
MINUS = "\u2212"
MATH = r"\$\$.*?\$\$|\$[^$]+\$"  # display or inline math of Markdown
INLINE_MATH = re.compile(r"(?<!\$)\$[^$\n]+\$(?!\$)")
# A hyphen-minus as a number's sign ("-2.46 %"), or math, which sets its own signs.
SIGN_OR_MATH = re.compile(rf"({MATH})|(?<![\w.\-–—])-(?=\.?\d)", re.S)
# The units the report writes after a number (the guard checks that none is split from it).
UNIT = r"(?:%|°|[mµnkM]?(?:m|s|g|Hz|rad)|N|kg|J|K|dB)(?!\w)"
# The space between a number (or math) and the unit after it, or math, left as it is.
UNIT_SPACE_OR_MATH = re.compile(rf"({MATH})|(?<=[\d$]) (?={UNIT})", re.S)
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


def as_math(value):
    """A value of the text written inside math: no dollars of its own, and TeX's minus."""
    return value.replace("$", "").replace(MINUS, "-")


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
        return f"${m[1]} = {as_math(m[2] if m[2] is not None else m[3])}$"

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

    return re.sub(MATH, written, text, flags=re.S)
