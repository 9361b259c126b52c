"""The built report: complete, resolved, offline, and every erratum tied to a check that ran."""

import json
import re

import pytest

from conftest import ROOT

SECTIONS = ["Introduction", "Method", "Results: the single-axis accelerometer",
            "Results: the dual-axis accelerometer", "The linear operating range",
            "A commercial-grade device", "Discussion", "Conclusion", "Errata", "References"]


pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def html(tiny_build):
    return (tiny_build.root / "paper" / "report.html").read_text()


@pytest.fixture(scope="module")
def results(tiny_build):
    return tiny_build.root / "results"


def test_every_section_is_there(html):
    headings = [" ".join(h.split()) for h in re.findall(r'<h1 id="[^"]*">(.*?)</h1>', html, re.S)]
    assert headings == SECTIONS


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


def test_every_figure_is_embedded_and_numbered(html):
    figures = re.findall(r"<figure[^>]*>.*?</figure>", html, re.S)
    source = (ROOT / "paper" / "report.md").read_text()
    assert len(figures) == len(re.findall(r"^!\[.*\]\(figures/.*\)\{#fig-", source, re.M)) >= 16
    for n, fig in enumerate(figures, start=1):
        assert 'src="data:image/png;base64,' in fig
        assert f"Figure {n}." in fig
        assert "notebooks/" in fig  # each caption names the notebook that drew it


def test_equations_are_numbered_in_order(html):
    numbers = [int(n) for n in re.findall(r'<span class="eqno">\((\d+)\)</span>', html)]
    assert numbers == list(range(1, len(numbers) + 1)) and len(numbers) > 40


def test_errata_rows_each_tie_to_a_check_that_passed(html, results):
    errata = json.loads((results / "errata" / "errata.json").read_text())["errata"]
    assert len(errata) > 10
    assert all(row["passed"] and row["check"].strip() for row in errata)
    table = html[html.index('id="errata"'):]
    assert len(re.findall(r"<tr", table.split("</table>")[0])) == len(errata) + 1  # + header
