"""Plotting helpers shared by the notebooks; every figure uses :mod:`mems_accel.figures.style`."""

from matplotlib.colors import to_rgb
from matplotlib.lines import Line2D

from mems_accel.figures import style

CASE_COLORS = ("C0", "C1", "C2", "C3", "C4")


def case_label(case):
    """Legend text of a forcing-frequency case from the config: a ratio γ/ω₀ or 'resonance'."""
    if case == "resonance":
        return r"$\gamma=\gamma_3$ (resonance)"
    return rf"$\gamma={case:g}\,\omega_0$"


def grid(omega0s, lams, width=7.2, height=6.6):
    """A figure with one panel per (ω₀, λ): rows ω₀, columns λ."""
    fig, axes = style.figure(len(omega0s), len(lams), figsize=(width, height), squeeze=False)
    for i, w in enumerate(omega0s):
        for j, lam in enumerate(lams):
            axes[i, j].set_title(rf"$\omega_0={w:g}$ rad/s, $\lambda={lam:g}\,\mathrm{{s^{{-1}}}}$")
    for ax in axes.flat:
        ax.locator_params(axis="x", nbins=4)
    for ax in axes[-1]:
        ax.set_xlabel(r"$q_1$ [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$\dot q_1$ [m/s]")
    return fig, axes


def darker(color, factor=0.55):
    """`color` mixed with black: the same hue, dark enough to stand out on top of it."""
    return tuple(factor * c for c in to_rgb(color))


def style_key(solid="complete solution", dashed="steady state"):
    """Legend handles that explain the line styles, in black: solid, then dashed."""
    return [
        Line2D([], [], color="0.15", label=solid),
        Line2D([], [], color="0.15", ls="--", lw=1.3, label=dashed),
    ]


def note(ax, text):
    """Write `text` in a box in the panel's upper-left corner."""
    ax.text(
        0.03,
        0.97,
        text,
        transform=ax.transAxes,
        va="top",
        ha="left",
        fontsize=7,
        bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.6", "alpha": 0.9},
    )


COORDS = (
    (r"$q_1$ [m]", r"$\dot q_1$ [m/s]"),
    (r"$q_2$ [m]", r"$\dot q_2$ [m/s]"),
    (r"$q_3$ [rad]", r"$\dot q_3$ [rad/s]"),
)


def dual_axis_phase_portraits(result, width=7.2, height=2.6):
    """q₁, q₂, q₃ against their rates; the part after a breakdown is drawn grey, labelled."""
    fig, axes = style.figure(1, 3, figsize=(width, height))
    stop = (
        result.t.size
        if result.breakdown_time is None
        else int((result.t < result.breakdown_time).sum()) + 1
    )
    for i, (ax, (xl, yl)) in enumerate(zip(axes, COORDS)):
        ax.plot(result.q[i, :stop], result.qdot[i, :stop], color="C0", lw=0.9)
        if stop < result.t.size:
            ax.plot(
                result.q[i, stop - 1 :], result.qdot[i, stop - 1 :], color="0.6", lw=0.6, ls="--"
            )
        ax.plot(result.q[i, 0], result.qdot[i, 0], "k.", ms=4)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.locator_params(nbins=4)
    if result.breakdown_time is not None:
        note(axes[0], f"model breaks down at\nt = {result.breakdown_time:.3g} s (grey)")
    fig.tight_layout()
    return fig


def sweep_points(ax, physical, broken, below_scan, drives):
    """The sweep's grid points on the panel of γ_max/ω_t against ζ, one colour per drive:
    `drives` maps each drive F [m] to its legend text, in the legend's order.

    A point with γ_max is a dot (`physical`) or, where the model broke down, a cross
    (`broken`; those without γ_max have nothing to draw).  A point whose range ends below
    the scan (`below_scan`) is an open "▽" at the lowest scanned γ: an upper bound.  The
    legend explains the colours, and the cross and the "▽" where there are any.
    """
    colors = {F: f"C{i % 10}" for i, F in enumerate(drives)}
    broken_found = [point for point in broken if point["gamma_max_dual"] is not None]
    for group, marker, size in ((physical, "o", 4), (broken_found, "x", 6)):
        for point in group:
            ratio = point["gamma_max_dual"] / point["omega_t"]
            ax.plot(point["zeta"], ratio, marker, color=colors[point["F"]], ms=size)
    for F, label in drives.items():
        ax.plot([], [], "o", color=colors[F], ms=4, label=label)
    for point in below_scan:
        bound = point["gamma_max_upper_bound"] / point["omega_t"]
        ax.plot(point["zeta"], bound, "v", color=colors[point["F"]], ms=5, mfc="none")
    if broken:
        ax.plot([], [], "x", color="0.3", label="model broken down")
    if below_scan:
        ax.plot([], [], "v", color="0.3", mfc="none", label="below the scan (upper bound)")
