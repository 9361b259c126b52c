"""Errata table cells: LaTeX stays math, text stays text, and nothing breaks pandoc."""

import pytest

from mems_accel.checks import errata
from mems_accel.pipeline import report


@pytest.mark.parametrize("raw,cell", [
    (r"\frac{1}{2}", r"$\frac{1}{2}$"),
    (r"\omega_0 = \sqrt{10}\ \text{Hz}", r"$\omega_0 = \sqrt{10}$ Hz"),
    (r"\text{neither } h \text{ nor } d", "neither $h$ nor $d$"),
    ("omega_0^2 <= 2 lambda^2", r"omega\_0\^2 \<= 2 lambda\^2"),
    ("check `eom_x`: a|b", r"check `eom_x`: a\|b"),
])
def test_cells(raw, cell):
    assert errata.cell(raw) == cell


def test_a_whole_table_converts_without_a_warning():
    rows = [{"where": "Eq. (3)", "seed": r"\omega_0 = \sqrt{10}\ \text{Hz}", "corrected": "a_b | c",
             "how": "check `x_y`: 2 < 3"}]
    report.pandoc(["-f", "markdown", "-t", "typst"], errata.table(rows))  # raises on any warning
