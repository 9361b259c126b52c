"""Gather the errata found by the derivations into one table for the report.

Each derivation module lists the places where the source report prints something other than
what its derivation gives, with the check that shows it.  The rows come in slightly
different shapes; here they become one: where, what the source prints, the corrected form,
how the pipeline shows it, and whether that check passed in this build.
"""

import re

LATEX = re.compile(r"\\[A-Za-z]+")  # a control sequence: the field is LaTeX
TEXT = re.compile(r"\\text\{([^{}]*)\}")
SPACING = re.compile(r"^\s*(\\[ ,;:!]|\\q?quad)+|(\\[ ,;:!]|\\q?quad)+\s*$")  # spacing at a piece's ends
MARKDOWN = re.compile(r"([\\*_{}\[\]<>|$#^~])")  # backticks stay: code spans are wanted


def cell(text, math=True):
    """A table cell: LaTeX (when `math` allows) as inline math, else text with Markdown escaped."""
    text = " ".join(str(text).split())
    if math and LATEX.search(text):
        # Text inside math does not wrap in a table cell: let it out as ordinary text.
        pieces = TEXT.split(text)  # math, text, math, text, ...
        out = [f"${SPACING.sub('', p).strip()}$" if i % 2 == 0 else p.strip() for i, p in enumerate(pieces)]
        return " ".join(p for p in out if p not in ("", "$$"))
    parts = text.split("`")  # odd-numbered parts are code spans, left as they are
    return "`".join(p if i % 2 else MARKDOWN.sub(r"\\\1", p) for i, p in enumerate(parts))


def _row(source, e, passed, how):
    return {"source": source, "id": e["id"], "where": str(e["equation"]), "seed": e["seed"],
            "corrected": e["corrected"], "how": how, "passed": bool(passed)}


def single_axis_rows(checks):
    """Rows from the single-axis derivation; `checks` is its checks.json."""
    passed = {c["name"]: c["passed"] for c in checks["checks"]}
    claims = {c["name"]: c["claim"] for c in checks["checks"]}
    return [_row("single_axis_derivation", e, passed[e["check"]],
                 f"check `{e['check']}`: {claims[e['check']]}; {e['note']}") for e in checks["errata"]]


def listed_rows(source, errata):
    """Rows from a notebook whose errata carry their own check text and verdict."""
    return [_row(source, e, e["passed"], e["check"]) for e in errata["errata"]]


def table(rows):
    """The errata as a Markdown pipe table, numbered."""
    # The dashes set the relative column widths pandoc passes on to the PDF.
    head = ("| # | where | the source prints | corrected | how the pipeline shows it |\n"
            "|--:|----|----------|----------|--------------|")
    body = [f"| {i} | {cell(r['where'])} | {cell(r['seed'])} | {cell(r['corrected'])} | {cell(r['how'], math=False)} |"
            for i, r in enumerate(rows, start=1)]
    return "\n".join([head, *body])
