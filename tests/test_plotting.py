"""The sweep's panel of γ_max/ω_t against ζ: each kind of grid point drawn as its caption says."""

import pytest

from mems_accel.figures import plotting, style


def _point(zeta, F, gamma_max=None, bound=None, omega_t=4.0):
    return {
        "zeta": zeta,
        "F": F,
        "omega_t": omega_t,
        "gamma_max_dual": gamma_max,
        "gamma_max_upper_bound": bound,
    }


@pytest.fixture
def ax():
    fig, ax = style.figure()
    yield ax
    style.plt.close(fig)


def _drawn(ax):
    """(marker, size, x, y, open) of each drawn point, and the legend's labels."""
    points = [
        (
            line.get_marker(),
            line.get_markersize(),
            *line.get_xydata()[0],
            line.get_markerfacecolor() == "none",
        )
        for line in ax.get_lines()
        if len(line.get_xdata())
    ]
    labels = [line.get_label() for line in ax.get_lines() if not line.get_label().startswith("_")]
    return points, labels


def test_found_broken_and_below_scan_points_each_have_their_marker_and_legend_entry(ax):
    drives = {1e-6: "$F/h = 0.001$", 1e-5: "$F/h = 0.01$"}
    physical = [_point(0.5, 1e-6, gamma_max=2.0)]
    broken = [_point(0.7, 1e-5, gamma_max=3.0), _point(0.9, 1e-5)]  # the second: no γ_max
    below = [_point(3.0, 1e-6, bound=0.4)]
    plotting.sweep_points(ax, physical, broken, below, drives)
    points, labels = _drawn(ax)
    # γ_max/ω_t = 2/4 and 3/4; the bound 0.4/4, open: an upper bound, not a value
    assert points == [
        ("o", 4, 0.5, 0.5, False),
        ("x", 6, 0.7, 0.75, False),
        ("v", 5, 3.0, 0.1, True),
    ]
    assert labels == [
        "$F/h = 0.001$",
        "$F/h = 0.01$",
        "model broken down",
        "below the scan (upper bound)",
    ]
    # the colour is the drive's, in every kind of point
    colors = [line.get_color() for line in ax.get_lines()]
    assert colors[:5] == ["C0", "C1", "C0", "C1", "C0"]  # dot, cross, the two drives, bound
    # the legend's cross and "▽" are grey, the "▽" open as drawn
    cross, bound = ax.get_lines()[-2:]
    assert (cross.get_marker(), cross.get_color()) == ("x", "0.3")
    assert (bound.get_marker(), bound.get_color(), bound.get_markerfacecolor()) == (
        "v",
        "0.3",
        "none",
    )


def test_without_such_points_there_is_no_cross_or_bound_in_the_legend(ax):
    plotting.sweep_points(ax, [_point(0.5, 1e-6, gamma_max=2.0)], [], [], {1e-6: "$F/h = 0.001$"})
    points, labels = _drawn(ax)
    assert points == [("o", 4, 0.5, 0.5, False)]
    assert labels == ["$F/h = 0.001$"]
