"""The interactive explorer draws what the exact linear range says, and stays out of builds."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from conftest import ROOT
from mems_accel import linearity
from mems_accel.figures import explorer


@pytest.mark.parametrize("zeta,E", [(0.1, 0.05), (0.6, 0.01), (1.2, 0.1)])
def test_the_marked_end_of_the_range_is_where_the_error_leaves_the_band(zeta, E):
    fig, g_max = explorer.draw(omega0=2.0, zeta=zeta, E=E)
    marked = fig.axes[1].lines[-1].get_xdata()[0]
    assert marked == pytest.approx(g_max / 2.0)
    r = linearity.response_ratio(np.array([0.999, 1.001]) * g_max, 2.0, zeta * 2.0) - 1
    assert abs(r[0]) <= E < abs(r[1])  # inside just below, outside just above


def test_the_notebook_runs_the_explorer_only_by_hand():
    text = (ROOT / "notebooks" / "linearity.py").read_text()
    assert "if not in_workflow:\n    from mems_accel.figures import explorer" in text


@pytest.mark.parametrize("omega0", [1.0, 2 * np.pi * 12e3])
def test_the_frequency_slider_spans_the_device(omega0):
    value, low, high = explorer.slider_range(omega0)
    assert 10**low < omega0 < 10**high and 10**value == pytest.approx(omega0)
    # "a tenth to a thousand times its ω₀" (README)
    assert (10**low, 10**high) == pytest.approx((omega0 / 10, omega0 * 1000), rel=1e-12)


def test_the_sliders_start_at_the_device_and_span_what_the_readme_says():
    """The README: the sliders "start at the device's ω₀ and ζ and span a tenth to a thousand
    times its ω₀"."""
    omega0, zeta = 2 * np.pi * 12e3, 1 / 6  # the README's CAP-12K
    sliders = {c.description: c for c in explorer.explore(omega0, zeta).widget.children[:3]}
    frequency, damping = sliders["ω₀ [rad/s]"], sliders["ζ"]
    assert frequency.value == pytest.approx(omega0, rel=1e-12) and damping.value == zeta
    assert (frequency.base**frequency.min, frequency.base**frequency.max) == pytest.approx(
        (omega0 / 10, omega0 * 1000), rel=1e-12
    )
    plt.close("all")
