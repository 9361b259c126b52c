"""Assemble the report: resolve placeholders, then render PDF (pandoc → Typst) and HTML.

The source ``paper/report.md`` is Markdown with placeholders that the pipeline fills:

``{{eq:NOTEBOOK.KEY}}``   alone on a line: a numbered display equation from
                          ``results/NOTEBOOK/equations.json`` (LaTeX printed by SymPy);
``{{num:NOTEBOOK.KEY}}``  a number or short text from ``results/NOTEBOOK/numbers.json``;
``{{tab:NOTEBOOK.KEY}}``  alone on a line: a Markdown table from ``results/NOTEBOOK/tables.json``;
``{{ref:NOTEBOOK.KEY}}``  the number of that equation, ``(n)``, or of a figure, ``Figure n``;
``![caption](path){#fig-id}`` a figure, numbered in order of appearance.

Any placeholder left unresolved, a missing figure or a math conversion warning fails the
build; the outputs are written only when everything resolved.

Command line::

    python -m mems_accel.pipeline.report paper/report.md --pdf paper/report.pdf --html paper/report.html
"""

import argparse
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from mems_accel.pipeline import paths
from mems_accel.pipeline.results import atomic_write, read_json

PLACEHOLDER = re.compile(r"\{\{(eq|num|ref|tab):([A-Za-z0-9_]+)\.([A-Za-z0-9_-]+)\}\}")
FIGURE = re.compile(r"^!\[(?P<caption>.*)\]\((?P<path>[^)]+)\)\{#(?P<id>fig-[A-Za-z0-9_-]+)[^}]*\}\s*$")
EQUATION_LINE = re.compile(r"^\{\{eq:([A-Za-z0-9_]+)\.([A-Za-z0-9_]+)\}\}\s*$")
LEFTOVER = re.compile(r"\{\{[^}]*\}\}")
# A script, style sheet or image fetched from elsewhere: the HTML must work offline.
REMOTE = re.compile(r"""<(?:script|link|img)[^>]+(?:src|href)=["']https?:[^"']*|!\[[^\]]*\]\(https?:[^)]*""")


class ReportError(RuntimeError):
    """The report cannot be built as asked; the message says what is missing."""


@dataclass
class Resolver:
    """Looks values up in the results folder and numbers equations and figures."""

    results: Path = paths.RESULTS
    declared: frozenset = None  # the files the report's rule declares; None: any file
    _cache: dict = field(default_factory=dict)
    numbers: dict = field(default_factory=dict)  # "nb.key" or "fig-id" -> its number

    def allowed(self, path):
        """Raise unless `path` is one of the declared inputs (when they are known)."""
        if self.declared is not None and Path(path).resolve() not in self.declared:
            raise ReportError(f"{path} is not a declared input of the report")

    def lookup(self, kind, notebook, key):
        table = {"eq": "equations", "num": "numbers", "tab": "tables"}[kind]
        path = self.results / notebook / f"{table}.json"
        if path not in self._cache:
            self.allowed(path)
            if not path.exists():
                raise ReportError(f"{path} does not exist (needed for {{{{{kind}:{notebook}.{key}}}}})")
            self._cache[path] = read_json(path)
        values = self._cache[path]
        if key not in values:
            raise ReportError(f"{path} has no entry {key!r} (needed for {{{{{kind}:{notebook}.{key}}}}})")
        return values[key]


def _number_items(lines):
    """Assign equation and figure numbers in order of appearance."""
    numbers, n_eq, n_fig = {}, 0, 0
    for line in lines:
        if m := EQUATION_LINE.match(line):
            n_eq += 1
            numbers[f"{m[1]}.{m[2]}"] = f"({n_eq})"
        elif m := FIGURE.match(line):
            n_fig += 1
            numbers[m["id"]] = f"Figure {n_fig}"
    return numbers


def _equation_block(latex, label, number, target):
    if target == "html":
        eqno = f'`<span class="eqno">{number}</span>`{{=html}}'
        return f"::: {{#eq-{label} .equation}}\n$${latex}$$ {eqno}\n:::"
    return f"$${latex}$$"  # Typst numbers display equations itself, in the same order


def _figure_line(m, numbers, resolver):
    path = Path(m["path"]).resolve()
    resolver.allowed(path)
    if not path.exists():
        raise ReportError(f"figure {m['path']} ({m['id']}) does not exist")
    return f"![**{numbers[m['id']]}.** {m['caption']}]({path}){{#{m['id']}}}"


def resolve(text, target, resolver=None):
    """Fill every placeholder of `text` for `target` ("typst" or "html")."""
    resolver = resolver or Resolver()
    lines = text.splitlines()
    numbers = _number_items(lines)
    out = []
    for line in lines:
        if m := EQUATION_LINE.match(line):
            latex = resolver.lookup("eq", m[1], m[2])
            out.append(_equation_block(latex, f"{m[1]}-{m[2]}", numbers[f"{m[1]}.{m[2]}"], target))
        else:
            line = PLACEHOLDER.sub(lambda p: _inline(p, numbers, resolver), line)
            m = FIGURE.match(line)
            out.append(_figure_line(m, numbers, resolver) if m else line)
    resolved = "\n".join(out) + "\n"
    if leftover := LEFTOVER.findall(resolved):
        raise ReportError(f"unresolved placeholders: {sorted(set(leftover))}")
    return resolved


def _inline(p, numbers, resolver):
    kind, notebook, key = p.groups()
    if kind == "ref":
        ident = f"{notebook}.{key}"
        if ident in numbers:
            return numbers[ident]
        fig = f"fig-{key}" if notebook == "fig" else None
        if fig in numbers:
            return numbers[fig]
        raise ReportError(f"{{{{ref:{ident}}}}} names no equation or figure of the report")
    if kind == "eq":
        return "$" + resolver.lookup("eq", notebook, key) + "$"
    return str(resolver.lookup(kind, notebook, key))


def pandoc(args, text, cwd=None):
    """Run the pinned pandoc on `text`; any warning (e.g. unconvertible math) is an error."""
    import pypandoc

    proc = subprocess.run([pypandoc.get_pandoc_path(), *args], input=text, capture_output=True,
                          text=True, cwd=cwd)
    if proc.returncode != 0 or proc.stderr.strip():
        raise ReportError(f"pandoc {' '.join(args[:2])} failed or warned:\n{proc.stderr.strip()}")
    return proc.stdout


def render_pdf(markdown, pdf, template):
    """Markdown → Typst (pandoc) → PDF (typst), with no system fonts and no date."""
    import typst

    source = pandoc(["-f", "markdown", "-t", "typst", "--standalone", f"--template={template}"], markdown)
    with tempfile.TemporaryDirectory() as tmp:
        typ = Path(tmp) / "report.typ"
        typ.write_text(source)
        data = typst.compile(str(typ), root="/", ignore_system_fonts=True)
    atomic_write(pdf, data)


def render_html(markdown, html, css, title="report", resource_dir=None):
    """Markdown → one self-contained HTML file: MathML for math, images embedded."""
    args = ["-f", "markdown", "-t", "html5", "--standalone", "--mathml", "--embed-resources",
            f"--css={Path(css).resolve()}", f"--metadata=pagetitle:{title}"]
    _offline(markdown, html)  # before pandoc, which would try to fetch it
    page = pandoc(args, markdown, cwd=resource_dir)
    _offline(page, html)
    atomic_write(html, page)


def _offline(text, html):
    if found := REMOTE.search(text):
        raise ReportError(f"{html} would load a resource from the network: {found[0]}")


def build(source, pdf, html, template, css, results=None, captions=()):
    """Resolve `source` for both targets and write `pdf`, `html` and the figure `captions`.

    `results` are the files the report may read (its rule's inputs); None allows any.
    """
    text = Path(source).read_text()
    declared = None if results is None else frozenset(Path(r).resolve() for r in results)
    resolver = Resolver(declared=declared)
    typst_md = resolve(text, "typst", resolver)
    html_md = resolve(text, "html", resolver)
    render_pdf(typst_md, pdf, template)
    render_html(html_md, html, css)
    write_captions(text, resolver, captions)


def write_captions(text, resolver, captions):
    """Each figure's caption as reStructuredText, for Snakemake's report (``--report``)."""
    found = {Path(m["path"]).stem: m["caption"] for m in map(FIGURE.match, text.splitlines()) if m}
    for path in map(Path, captions):
        caption = found.get(path.stem, "A figure of the workflow that the report does not show.")
        caption = PLACEHOLDER.sub(lambda p: _inline(p, {}, resolver) if p[1] != "ref" else "", caption)
        atomic_write(path, pandoc(["-f", "markdown", "-t", "rst"], caption))


def main(argv=None):
    parser = argparse.ArgumentParser(description="Build the report from paper/report.md.")
    parser.add_argument("source")
    parser.add_argument("--template", required=True, help="the Typst template of the PDF")
    parser.add_argument("--css", required=True, help="the style sheet of the HTML")
    parser.add_argument("--results", nargs="*", help="the files the report may read")
    parser.add_argument("--pdf", required=True)
    parser.add_argument("--html", required=True)
    parser.add_argument("--captions", nargs="*", default=[], help="figure captions to write (.rst)")
    args = parser.parse_args(argv)
    try:
        build(args.source, args.pdf, args.html, args.template, args.css, args.results, args.captions)
    except ReportError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
