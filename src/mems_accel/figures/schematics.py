"""Model drawings made from the model's own geometry (in place of the source report's sketches)."""

import numpy as np
from matplotlib.patches import Circle, Polygon, Rectangle


def zigzag(x0, x1, y, turns=6, amplitude=0.06):
    """Points of a spring drawn from (x0, y) to (x1, y)."""
    s = np.linspace(0.0, 1.0, 2 * turns + 3)
    offsets = np.zeros_like(s)
    offsets[2:-2] = amplitude * np.where(np.arange(2 * turns - 1) % 2 == 0, 1.0, -1.0)
    return x0 + (x1 - x0) * s, y + offsets


def draw_single_axis(ax, h=1.0, f=0.0, q1=0.15):
    """Packaging of width `h` centred at `f`, proof mass at f + `q1`, spring and damper."""
    from mems_accel.derivation import single_axis as sa  # SymPy only for this drawing

    length = float(sa.SPRING_LENGTH.subs({sa.h: h, sa.q: q1}))  # ℓ = q₁ + h/2
    wall = f - h / 2
    mass_x = wall + length
    ax.add_patch(Rectangle((wall, -0.3), h, 0.6, fill=False, lw=1.4, ec="0.3"))
    ax.plot(*zigzag(wall, mass_x - 0.05, 0.0), color="C0", lw=1.2)
    ax.plot([wall, mass_x - 0.18], [-0.18, -0.18], color="C3", lw=1.2)  # damper rod
    ax.plot([mass_x - 0.16, mass_x, mass_x], [-0.18, -0.18, -0.05], color="C3", lw=1.2)
    ax.add_patch(Rectangle((mass_x - 0.3, -0.23), 0.14, 0.1, fill=False, ec="C3", lw=1.2))
    ax.add_patch(Circle((mass_x, 0.0), 0.05, color="C1", zorder=3))
    _dimension(ax, f, mass_x, -0.42, r"$q_1$")
    _dimension(ax, wall, wall + h, 0.42, r"$h$")
    ax.axvline(f, color="0.5", ls=":", lw=0.8)
    ax.annotate(r"$f(t)$", (f, -0.62), ha="center", fontsize=9)
    ax.annotate(r"$m$", (mass_x, 0.09), ha="center", fontsize=9)
    ax.annotate(r"$k$", (0.5 * (wall + mass_x), 0.1), ha="center", fontsize=9, color="C0")
    ax.annotate(r"$c$", (mass_x - 0.23, -0.3), ha="center", fontsize=9, color="C3")
    ax.annotate(
        "",
        (f + 0.75 * h, -0.62),
        (f + 0.55 * h, -0.62),
        arrowprops={"arrowstyle": "->", "color": "0.2"},
    )
    ax.annotate(r"$x$", (f + 0.77 * h, -0.64), fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(f - 0.65 * h, f + 0.85 * h)
    ax.set_ylim(-0.72, 0.6)
    ax.axis("off")
    return {"spring_length": length, "rest_length": float(sa.SPRING_REST_LENGTH.subs(sa.h, h))}


def _dimension(ax, x0, x1, y, label):
    ax.annotate("", (x1, y), (x0, y), arrowprops={"arrowstyle": "<->", "color": "0.2", "lw": 0.8})
    ax.annotate(label, (0.5 * (x0 + x1), y + 0.04), ha="center", fontsize=9)


def spring_path(a, b, turns=5, amplitude=0.025):
    """Zig-zag from point `a` to point `b` (each shape (2,)), for drawing a spring."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = np.hypot(*(b - a))
    if length == 0:
        return np.array([a[0], b[0]]), np.array([a[1], b[1]])
    xs, ys = zigzag(0.0, length, 0.0, turns=turns, amplitude=amplitude)
    direction = (b - a) / length
    normal = np.array([-direction[1], direction[0]])
    points = a[:, None] + direction[:, None] * xs + normal[:, None] * ys
    return points[0], points[1]


class DualAxisDrawing:
    """Packaging (square through β_j), proof mass (square through α_j) and the four springs.

    Drawn once, then moved with :meth:`update`, so that an animation redraws no axes.
    `alpha`, `beta` are shape (2, 4), from :func:`mems_accel.dual_axis.vertices`; a `broken`
    state (proof mass outside, spring inverted) is drawn in red.
    """

    def __init__(self, ax, alpha, beta, centre=None, broken=False):
        self.packaging = Polygon(beta.T, closed=True, facecolor="0.92", edgecolor="0.35", lw=1.2)
        self.mass = Polygon(alpha.T, closed=True, alpha=0.55, lw=1.0)
        ax.add_patch(self.packaging)
        ax.add_patch(self.mass)
        self.springs = [ax.plot([], [], color="C2", lw=0.8)[0] for _ in range(4)]
        self.centre = ax.plot([], [], "k+", ms=6)[0]
        self.update(alpha, beta, centre, broken)

    def update(self, alpha, beta, centre=None, broken=False):
        self.packaging.set_xy(beta.T)
        self.mass.set_xy(alpha.T)
        color = "C3" if broken else "C0"
        self.mass.set_facecolor(color)
        self.mass.set_edgecolor(color)
        for j, line in enumerate(self.springs):
            line.set_data(*spring_path(alpha[:, j], beta[:, j]))
        if centre is not None:
            self.centre.set_data([centre[0]], [centre[1]])
        return [self.packaging, self.mass, *self.springs, self.centre]


def draw_dual_axis(ax, alpha, beta, centre=None, broken=False):
    """Draw the dual-axis model once; see :class:`DualAxisDrawing`."""
    return DualAxisDrawing(ax, alpha, beta, centre, broken)


def annotate_dual_axis(ax, alpha, beta, packaging_centre):
    """Name the vertices, both centres and the inertial axes of a dual-axis drawing.

    `alpha`, `beta` (shape (2, 4), [m]) as for :class:`DualAxisDrawing`; the packaging's
    centre is (f, g) and the proof mass's centre, the mean of the α_j, is (f + q₁, g + q₂):
    q₁, q₂ are measured from the packaging's centre, not from the origin O.
    """
    fg = np.asarray(packaging_centre, float)
    for j in range(4):
        for name, points in (("alpha", alpha), ("beta", beta)):
            ax.annotate(
                rf"$\{name}_{j + 1}$",
                points[:, j],
                textcoords="offset points",
                xytext=(3, 3),
                fontsize=8,
            )
    _mark_centres(ax, alpha.mean(axis=1), fg)
    size = np.ptp(beta, axis=1).max()
    origin = beta.min(axis=1) - size * np.array([0.45, 0.3])  # O below, left of the packaging
    _inertial_axes(ax, origin, size, fg)
    ax.set_xlim(origin[0] - 0.08 * size, beta[0].max() + 0.12 * size)
    ax.set_ylim(origin[1] - 0.1 * size, beta[1].max() + 0.1 * size)
    ax.set_aspect("equal")
    ax.axis("off")


def _mark_centres(ax, centre, fg):
    """The proof mass's centre, the arrow to it from the packaging's centre `fg`, both named."""
    ax.plot(*centre, "o", color="C0", ms=3, zorder=4)
    ax.annotate("", centre, fg, arrowprops={"arrowstyle": "->", "color": "C0", "lw": 0.9})
    label_box = {
        "boxstyle": "round,pad=0.15",
        "facecolor": "white",
        "edgecolor": "none",
        "alpha": 0.8,
    }
    ax.annotate(
        r"$(f + q_1,\ g + q_2)$",
        centre,
        textcoords="offset points",
        xytext=(-34, 8),
        fontsize=8,
        color="C0",
        bbox=label_box,
    )
    ax.annotate(
        r"$(f, g)$", fg, textcoords="offset points", xytext=(-32, 4), fontsize=8, bbox=label_box
    )


def _inertial_axes(ax, origin, size, fg):
    """The x and y axes at the origin O (arrows a quarter of `size` long), and O to (f, g)."""
    for tip, name in ((origin + (0.25 * size, 0), "$x$"), (origin + (0, 0.25 * size), "$y$")):
        ax.annotate("", tip, origin, arrowprops={"arrowstyle": "->", "color": "0.2", "lw": 0.8})
        ax.annotate(name, tip, textcoords="offset points", xytext=(2, 2), fontsize=9)
    ax.annotate(
        "",
        fg,
        origin,
        arrowprops={
            "arrowstyle": "->",
            "color": "0.5",
            "lw": 0.7,
            "ls": "--",
            "shrinkA": 0,
            "shrinkB": 3,
        },
    )
    ax.annotate("$O$", origin, textcoords="offset points", xytext=(-10, -10), fontsize=9)
