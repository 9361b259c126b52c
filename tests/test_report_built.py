"""The built report: complete, resolved, offline, and every erratum tied to a check that ran."""

import json
import re

import pytest

from conftest import ROOT
from mems_accel.pipeline.steps import STEPS

SECTIONS = [
    "Introduction",
    "Method",
    "Results: the single-axis accelerometer",
    "Results: the dual-axis accelerometer",
    "The linear operating range",
    "A commercial-grade device",
    "Discussion",
    "Conclusion",
    "Errata",
    "Appendix: reproducibility",
    "References",
]


pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def html(tiny_build):
    return (tiny_build.root / "paper" / "report.html").read_text()


@pytest.fixture(scope="module")
def results(tiny_build):
    return tiny_build.root / "results"


def test_every_section_is_there_numbered_as_in_the_pdf(html):
    found = re.findall(r"<h1([^>]*)>(.*?)</h1>", html, re.S)[1:]  # after the title
    headings = [" ".join(re.sub(r"<span[^>]*>\d+</span>", "", h).split()) for _, h in found]
    assert headings == SECTIONS
    numbers = [re.search(r'data-number="(\d+)"', a) for a, _ in found]
    assert [int(n[1]) for n in numbers[:-1]] == list(range(1, len(SECTIONS)))
    assert numbers[-1] is None  # the references are not numbered


def test_the_page_has_a_title_a_language_and_contents(html):
    assert re.search(r'<html[^>]* lang="en"', html)
    assert (
        "<title>Mechanical models of planar single- and dual-axis MEMS accelerometers</title>"
        in html
    )
    assert '<nav id="TOC"' in html and 'name="viewport"' in html
    assert "prefers-color-scheme: dark" in html


def test_every_figure_has_alt_text_and_every_table_a_caption(html):
    for img in re.findall(r"<img[^>]*>", html):
        alt = re.search(r'alt="([^"]{20,})"', img)
        assert alt and "\\" not in alt[1] and "$" not in alt[1], img[:200]
    tables = re.findall(r"<table[^>]*>(.*?)</table>", html, re.S)
    assert tables and all(
        re.match(r"\s*<caption><strong>Table\xa0\d+\.</strong>", t) for t in tables
    )


def test_references_are_links_to_their_targets(html):
    label = r"(Figure\xa0\d+|Table\xa0\d+|\(\d+\)|Section\xa0[\d.]+)"  # a no-break space
    links = re.findall(r'<a href="#((?:fig|tbl|eq|sec)-[^"]+)">' + label + "</a>", html)
    kinds = {target.split("-")[0] for target, _ in links}
    assert {"fig", "tbl", "eq"} <= kinds
    for target, _ in links:
        assert f'id="{target}"' in html, target
    assert re.search(r'role="doc-biblioref"', html) and 'id="ref-landau1976"' in html


def test_no_placeholder_survives(html, tiny_build, monkeypatch):
    assert not re.search(r"\{\{\s*(eq|num|ref|tab):", html)
    from mems_accel.pipeline import report

    monkeypatch.chdir(tiny_build.root)
    for target in ("typst", "html"):  # what the PDF and the HTML were made from
        resolved = report.resolve((ROOT / "paper" / "report.md").read_text(), target)
        assert "{{" not in resolved


def test_html_loads_nothing_from_the_network(html):
    assert not re.search(r"""<(script|link|img)[^>]+(src|href)=["']https?:""", html)
    assert "<math" in html  # MathML, rendered by the browser itself


def test_no_line_breaks_between_inline_math_and_its_punctuation(html):
    assert not re.findall(r'(?<!nowrap">)[(\[]<math display="inline"', html)
    assert 'white-space: nowrap">(<math display="inline"' in html


def test_every_figure_is_embedded_and_numbered(html):
    figures = re.findall(r"<figure[^>]*>.*?</figure>", html, re.S)
    source = (ROOT / "paper" / "report.md").read_text()
    assert len(figures) == len(re.findall(r"^!\[.*\]\(figures/.*\)\{#fig-", source, re.M)) >= 16
    for n, fig in enumerate(figures, start=1):
        assert 'src="data:image/png;base64,' in fig
        assert f"Figure\u00a0{n}." in fig
        # each caption names the notebook that drew it, linked to its executed HTML
        assert re.search(r'<a href="\.\./results/notebooks/\w+\.html"><code>notebooks/', fig)


def test_the_only_files_the_page_links_are_the_animation_and_the_executed_notebooks(html):
    """The README: the page holds everything else itself."""
    local = set(re.findall(r'(?:href|src)="(?!#|https?:|data:|mailto:)([^"]+)"', html))
    drawing = {f"../results/notebooks/{name}.html" for name, s in STEPS.items() if s.figures()}
    assert local - drawing == {"../figures/dual_axis_animation.gif"}, local - drawing
    assert drawing <= local  # each step that draws a figure is linked from its caption


def test_equations_are_numbered_in_order(html):
    numbers = [int(n) for n in re.findall(r'<span class="eqno">\((\d+)\)</span>', html)]
    assert numbers == list(range(1, len(numbers) + 1)) and len(numbers) > 40


def test_errata_rows_each_tie_to_a_check_that_passed_or_say_it_was_not_checked(html, results):
    errata = json.loads((results / "errata" / "errata.json").read_text())["errata"]
    assert len(errata) > 10
    assert all(
        row["status"] in ("passed", "not checked") and row["check"].strip() for row in errata
    )
    table = html[html.index('id="tbl-errata"') :].split("</table>")[0]
    assert len(re.findall(r"<tr", table)) == len(errata) + 1  # + header
    not_checked = sum(row["status"] == "not checked" for row in errata)
    assert table.count("<em>Not checked in the build.</em>") == not_checked >= 1
