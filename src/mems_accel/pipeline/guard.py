"""What a reader must never see in the report: leaked markup, code, and broken layout.

The report build runs :func:`check` on the PDF and the HTML before writing either, and fails
on any finding.  Text checks read what a reader reads: the PDF's glyphs in reading order and
the HTML's text outside typeset math.  Layout checks read the glyphs of every PDF page
(PDFium, through pypdfium2): no glyph may lie outside the text block (an equation or a table
that overflows the margins) and no two glyphs may be printed over each other (overlapping
cells, an equation number over its equation).
"""

import ctypes
import html as htmlmod
import re
from dataclasses import dataclass
from html.parser import HTMLParser

from mems_accel.pipeline.typeset import UNIT

CM = 72 / 2.54  # PDF points per centimetre
# The page of paper/template.typ: A4 with these margins (a test keeps the two in step).
PAGE_MARGINS_CM = (2.2, 2.4)  # (x, y)
TOLERANCE_PT = 1.0  # slack for glyph boxes that touch the margin
GREEK = (
    "alpha",
    "beta",
    "gamma",
    "delta",
    "epsilon",
    "zeta",
    "theta",
    "iota",
    "kappa",
    "lambda",
    "sigma",
    "upsilon",
    "omega",
    "varphi",
    "vartheta",
    "rho",
    "tau",
    "phi",
    "psi",
    "chi",
    "Gamma",
    "Delta",
    "Theta",
    "Lambda",
    "Sigma",
    "Omega",
    "Phi",
    "Psi",
)
# File names and web addresses may contain anything below; they are removed before the checks.
FILE_NAME = re.compile(
    r"(?:https?://|doi:)\S+|[\w.-]*(?:/[\w.-]+)*\.(?:py|png|gif|json|csv|md"
    r"|html|lock|yaml|pdf|bib|typ|css|tsv|ipynb|dot|rst)\b"
)
TEXT_RULES = {
    "dollar sign": re.compile(r"\$"),
    "backslash command": re.compile(r"\\[A-Za-z]+"),
    "Markdown emphasis": re.compile(r"\*\*|__|(?<![\w*])\*\w(?:[^*\n]{0,40}?\w)?\*(?![\w*])"),
    "caret": re.compile(r"\^"),
    "TeX subscript": re.compile(r"_\{"),
    "ASCII arrow": re.compile(r"->|<-|=>"),
    "ASCII comparison": re.compile(r"<=|>=|!="),
    # ASCII after the parenthesis: typeset math sets its variables in math italic.
    "code function": re.compile(r"\b(?:sqrt|exp|log|ln|sin|cos|tan|Im|Re|lim|d)\((?=[A-Za-z(])"),
    "spelled-out Greek letter": re.compile(r"\b(?:%s)(?:_?\d+)?\b" % "|".join(GREEK)),
    "code identifier": re.compile(r"\b[A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+\b"),
    "dotted code path": re.compile(r"\b[a-z_][a-z0-9_]*\.[a-z_][a-z0-9_]*(?:\(|\.[a-z_])"),
    # A number's sign is a minus sign (U+2212), as typeset math sets it.
    "hyphen as minus sign": re.compile(r"(?:^|(?<=[\s(\[=,;:/]))-(?=\.?\d)", re.M),
    # Absolute-value bars spaced apart from what they enclose, as relations are: "| q |".
    "bars set as relations": re.compile(r"\|\s\S[^|\n]{0,30}?\s\|"),
}
# Rules that read across the end of a line, on the whole text.
BREAK_RULES = {
    # "Table" at the end of one line and its number at the start of the next.
    "reference broken across lines": re.compile(r"\b(?:Table|Figure|Section) ?\n\d"),
    # A file name cut at a slash: "notebooks/" ending one line.
    "file name broken across lines": re.compile(r"\w/ ?\n[\w.-]+\.(?:py|png|gif|json|html)\b"),
    # A number at the end of one line and its unit at the start of the next.
    "unit broken from its number": re.compile(rf"(?:^|(?<=\s))[\d.]*\d ?\n{UNIT}", re.M),
}
# Marks placed over or beside a base glyph by design (accents, primes).
ACCENTS = set("˙¨ˆ˜¯´`'′″‴^~.·\u0307\u0308\u0302\u0303\u0304\u20d7→")


OVERHANG = set("-\xad–—,.;:’”'\")")
RISING = ACCENTS | {"√"}
PUNCTUATION = set(",.;:’”‘“'\"()")


class GuardError(RuntimeError):
    """The report shows the reader something it must not; the message lists every finding."""


@dataclass(frozen=True)
class Finding:
    """One defect: where (e.g. "PDF page 3"), what kind, and the text around it."""

    where: str
    kind: str
    excerpt: str

    def __str__(self):
        return f"{self.where}: {self.kind}: {self.excerpt!r}"


@dataclass(frozen=True)
class Glyph:
    """One printed glyph and the text it stands for, in points from the page's lower left.

    Its box (x0, y0, x1, y1) runs from the pen's position to the end of the glyph, and from
    the font's descent to its ascent: the lines of text are read from these.  `ink` is the
    box of what the glyph paints: the layout checks read that.
    """

    page: int
    char: str
    x0: float
    y0: float
    x1: float
    y1: float
    ink: tuple = None  # (x0, y0, x1, y1); None: the box

    def box(self):
        return self.x0, self.y0, self.x1, self.y1

    def core(self):
        """The middle of the ink's box: two glyphs whose cores meet print over each other,
        while neighbours that kerning or an italic's overhang brings close do not."""
        x0, y0, x1, y1 = self.ink or self.box()
        dx, dy = 0.2 * (x1 - x0), 0.3 * (y1 - y0)
        return x0 + dx, y0 + dy, x1 - dx, y1 - dy


def text_findings(text, where):
    """Findings of :data:`TEXT_RULES` and :data:`BREAK_RULES` in `text` (file names and
    addresses excepted)."""
    found = []
    for line in text.splitlines():
        found += _matches(FILE_NAME.sub(" ", line), TEXT_RULES, where)
    return found + _matches(text, BREAK_RULES, where)


def _matches(text, rules, where):
    return [
        Finding(where, kind, text[max(0, m.start() - 30) : m.end() + 30])
        for kind, rule in rules.items()
        for m in rule.finditer(text)
    ]


class _Text(HTMLParser):
    """The text a reader of the HTML sees, with alt texts; typeset math, styles, scripts skipped."""

    SKIP = {"math", "style", "script"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.parts, self.depth = [], 0

    def handle_starttag(self, tag, attrs):
        if tag in self.SKIP:
            self.depth += 1
        alt = dict(attrs).get("alt")
        if alt and not self.depth:
            self.parts.append(f"\n{alt}\n")
        if tag in {"p", "div", "tr", "li", "h1", "h2", "h3", "figcaption", "caption", "br"}:
            self.parts.append("\n")

    def handle_endtag(self, tag):
        if tag in self.SKIP:
            self.depth = max(0, self.depth - 1)

    def handle_data(self, data):
        if not self.depth:
            self.parts.append(data)


def html_text(page):
    """The reader's text of the HTML `page` (a string)."""
    parser = _Text()
    parser.feed(page)
    return htmlmod.unescape("".join(parser.parts))


def glyphs(pdf):
    """Every glyph of the PDF (bytes), page by page in content order; and the page sizes.

    Read with PDFium (pypdfium2), which keeps one character for each UTF-16 code unit: the
    two halves of a character beyond U+FFFF (math italic) are joined here, and so are the
    characters that one glyph prints (a ligature such as "fi", a letter and its variation
    selector), which share its box and its ink.  PDFium writes a hyphen that ends a line,
    hard or soft, as U+0002; it is read as a soft hyphen, which :func:`page_text` prints as a
    hyphen.  PDFium drops a character or a run of text that repeats the one just before it
    at almost the same place (fake bold): text printed twice over itself is not seen.
    """
    import pypdfium2 as pdfium
    import pypdfium2.raw as raw

    document = pdfium.PdfDocument(pdf)
    found, sizes = [], []
    try:
        for n, page in enumerate(document, start=1):
            x0, y0, x1, y1 = page.get_mediabox()
            sizes.append((x1 - x0, y1 - y0))
            textpage = page.get_textpage()
            found += _page_glyphs(raw, textpage.raw, textpage.count_chars(), n)
    finally:
        document.close()  # with its pages and text pages
    return found, sizes


def _page_glyphs(raw, textpage, count, n):
    """The glyphs of page `n` from its PDFium text page (the raw handle) of `count` units."""
    loose, (left, right, bottom, top) = raw.FS_RECTF(), (ctypes.c_double() for _ in range(4))
    out, i = [], 0
    while i < count:
        code, width = raw.FPDFText_GetUnicode(textpage, i), 1
        high = 0xD800 <= code < 0xDC00 and i + 1 < count
        low = raw.FPDFText_GetUnicode(textpage, i + 1) if high else 0
        if 0xDC00 <= low < 0xE000:  # one character in two units
            code, width = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00), 2
        if not raw.FPDFText_IsGenerated(textpage, i):  # not a space or newline PDFium adds
            if not (
                raw.FPDFText_GetLooseCharBox(textpage, i, loose)
                and raw.FPDFText_GetCharBox(textpage, i, left, right, bottom, top)
            ):
                raise GuardError(f"PDF page {n}: PDFium gives no box for character {i}")
            char = "\xad" if code == 2 else chr(code)
            box = (loose.left, loose.bottom, loose.right, loose.top)
            ink = (left.value, bottom.value, right.value, top.value)
            last = out[-1] if out else None
            if last is not None and (last.box(), last.ink) == (box, ink):  # the same glyph
                out[-1] = Glyph(n, last.char + char, *box, ink=ink)
            else:
                out.append(Glyph(n, char, *box, ink=ink))
        i += width
    return out


def page_text(page_glyphs):
    """Glyphs of one page joined in content order: a space at a gap, a newline at a new line."""
    out, last = [], None
    for g in page_glyphs:
        if last is not None:
            size = max(last.y1 - last.y0, 1.0)
            if abs(g.y0 - last.y0) > 0.6 * size or g.x0 < last.x0 - size:
                out.append("\n")
            elif g.x0 - last.x1 > 0.15 * size and " " not in (g.char, last.char):
                out.append(" ")
        out.append("-" if g.char == "\xad" else g.char)
        last = g
    return "".join(out)


def outside_block(all_glyphs, sizes, margins_cm=PAGE_MARGINS_CM):
    """Glyphs outside the text block, except the page number and punctuation overhang."""
    mx, my = (m * CM - TOLERANCE_PT for m in margins_cm)
    found = []
    for g in all_glyphs:
        if not g.char.strip():
            continue  # Typst keeps the space at the end of a justified line
        width, height = sizes[g.page - 1]
        # Typst hangs punctuation a little into the margin, and radicals and accents rise
        # above their line, by design.
        slack = 0.5 * (g.y1 - g.y0) if g.char in OVERHANG | RISING else 0.0
        x0, y0, x1, y1 = g.core()
        inside = (
            mx - slack <= x0
            and x1 <= width - mx + slack
            and my - slack <= y0
            and y1 <= height - my + slack
        )
        folio = g.char.isdigit() and g.y1 < my  # the page number, set in the footer
        if not (inside or folio):
            line = page_text([h for h in all_glyphs if h.page == g.page and abs(h.y0 - g.y0) < 2])
            found.append(Finding(f"PDF page {g.page}", "glyph outside the text block", line))
    return _unique(found)


def overprinted(all_glyphs, cell=12.0):
    """Pairs of glyphs whose cores intersect: text printed over other text."""
    grid, found, cores = {}, [], [g.core() for g in all_glyphs]
    for i, g in enumerate(all_glyphs):
        if g.char in ACCENTS or not g.char.strip():
            continue
        x0, y0, x1, y1 = cores[i]
        for key in {(g.page, int(x // cell), int(y // cell)) for x in (x0, x1) for y in (y0, y1)}:
            for j in grid.get(key, ()):
                if g.char in PUNCTUATION and all_glyphs[j].char in PUNCTUATION:
                    continue  # a comma kerned under a closing quote is how type is set
                if j != i and _intersect(cores[i], cores[j]):
                    h = all_glyphs[j]
                    found.append(
                        Finding(
                            f"PDF page {g.page}",
                            "glyphs printed over each other",
                            f"{h.char} over {g.char} at ({g.x0:.0f}, {g.y0:.0f}) pt",
                        )
                    )
            grid.setdefault(key, []).append(i)
    return _unique(found)


def _intersect(a, b):
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _unique(findings):
    return list(dict.fromkeys(findings))


def check_pdf(pdf, margins_cm=PAGE_MARGINS_CM):
    """Every finding in the PDF (bytes): its text, then its layout."""
    all_glyphs, sizes = glyphs(pdf)
    pages = {n: [] for n in range(1, len(sizes) + 1)}
    for g in all_glyphs:
        pages[g.page].append(g)
    found = []
    for n, page_glyphs in pages.items():
        found += text_findings(page_text(page_glyphs), f"PDF page {n}")
    return found + outside_block(all_glyphs, sizes, margins_cm) + overprinted(all_glyphs)


def findings(pdf=None, html=None):
    """Every finding in the PDF (bytes) and the HTML (text)."""
    found = []
    if pdf is not None:
        found += check_pdf(pdf)
    if html is not None:
        found += text_findings(html_text(html), "HTML")
    return found


def check(pdf=None, html=None):
    """Raise :class:`GuardError` listing every finding in the PDF (bytes) and HTML (text)."""
    raise_if(findings(pdf, html))


def raise_if(found):
    """Raise :class:`GuardError` listing `found`, if it holds any finding."""
    if found:
        shown = "\n".join(f"  {f}" for f in found[:60])
        more = f"\n  ... and {len(found) - 60} more" if len(found) > 60 else ""
        raise GuardError(f"the report shows {len(found)} defect(s):\n{shown}{more}")
