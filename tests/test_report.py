"""Report assembly: placeholders resolve from results, anything missing fails loudly."""

import json

import pytest

from conftest import ROOT
from mems_accel.pipeline import report


@pytest.fixture
def results(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # figures are named relative to the build folder
    nb = tmp_path / "results" / "nb"
    nb.mkdir(parents=True)
    (nb / "equations.json").write_text(json.dumps({"eom": r"\ddot q + q = 0", "bad": r"\notacommand{x}"}))
    (nb / "numbers.json").write_text(json.dumps({"err": "$3\\times10^{-9}$"}))
    (tmp_path / "fig.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    return report.Resolver(results=tmp_path / "results"), tmp_path


def test_only_declared_files_are_read(results):
    resolver, tmp = results
    strict = report.Resolver(results=tmp / "results", declared=frozenset({(tmp / "fig.png").resolve()}))
    with pytest.raises(report.ReportError, match="not a declared input"):
        report.resolve("{{num:nb.err}}", "typst", strict)
    assert "Figure 1" in report.resolve("![A figure](fig.png){#fig-one}", "typst", strict)


SOURCE = """Intro {{ref:nb.eom}} and {{ref:fig.one}}.

{{eq:nb.eom}}

Error {{num:nb.err}}.

![A figure]({fig}){#fig-one}
"""


def test_placeholders_resolve_and_items_are_numbered(results):
    resolver, tmp = results
    text = SOURCE.replace("{fig}", "fig.png")
    out = report.resolve(text, "typst", resolver)
    assert "Intro (1) and Figure 1." in out
    assert r"$$\ddot q + q = 0$$" in out
    assert "Error $3\\times10^{-9}$." in out
    assert "**Figure 1.** A figure" in out
    html = report.resolve(text, "html", resolver)
    assert '<span class="eqno">(1)</span>' in html


@pytest.mark.parametrize("text,message", [
    ("{{num:nb.missing}}", "no entry 'missing'"),
    ("{{num:other.err}}", "does not exist"),
    ("{{ref:nb.nothing}}", "names no equation or figure"),
    ("{{typo:nb.err}}", "unresolved placeholders"),
    ("![A figure](absent.png){#fig-x}", "does not exist"),
])
def test_missing_values_fail_with_a_clear_message(results, text, message):
    resolver, tmp = results
    with pytest.raises(report.ReportError, match=message):
        report.resolve(text, "typst", resolver)


def test_math_pandoc_cannot_convert_is_an_error(results):
    resolver, tmp = results
    text = report.resolve("{{eq:nb.bad}}", "typst", resolver)
    with pytest.raises(report.ReportError, match="Could not convert TeX math"):
        report.pandoc(["-f", "markdown", "-t", "typst"], text)


def test_html_that_would_load_from_the_network_is_refused(tmp_path):
    with pytest.raises(report.ReportError, match="network"):
        report.render_html('<script src="https://cdn.example/x.js"></script>\n', tmp_path / "x.html",
                           css=ROOT / "paper" / "report.css")
    assert not (tmp_path / "x.html").exists()
