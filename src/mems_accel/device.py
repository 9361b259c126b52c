"""The dual-axis device: its default dimensions and the geometry that follows from them.

Everything that must change together when the device changes lives here: the source report's
defaults (k = 10 N/m, m = 1 kg, h = 1 m, d = 0.3 m), the corner angles, the spring rest length
h/√2 − d and the moment of inertia m d²/3.  The numerical model (:mod:`mems_accel.dual_axis`)
and the sweep (:mod:`mems_accel.sweep`) take their defaults and geometry from this module; the
SymPy derivation (:mod:`mems_accel.derivation.dual_axis`) keeps the same forms symbolically, and
a test checks that the two agree.
"""

import math
from dataclasses import dataclass

import numpy as np

from mems_accel import _validate

# The source report's dual-axis device (§2.3, §3.2).
K = 10.0  # spring constant of each of the four springs [N/m]
M = 1.0  # proof mass [kg]
H = 1.0  # packaging width [m]
D = 0.3  # distance from the proof mass's centre to each of its vertices [m]

PSI_QUARTERS = (-1, 1, 3, 5)  # vertex angles ψ_j in the body frames, in units of π/4
PSI = np.array(PSI_QUARTERS) * np.pi / 4  # the same angles [rad]


# Each public function below validates its arguments and calls the unchecked form beside it;
# the right-hand side of the equations of motion calls the unchecked forms with a parameter
# vector already validated, since checking at every evaluation would double its cost.


def corner_radius(h):
    """Distance h/√2 [m] from the packaging's centre to each corner β_j."""
    return _corner_radius(_validate.positive("h", h))


def _corner_radius(h):
    return h / math.sqrt(2)


def rest_length(h, d):
    """Rest length h/√2 − d [m] of every spring: each joins a vertex to the nearest corner."""
    return _rest_length(_validate.positive("h", h), _validate.positive("d", d))


def _rest_length(h, d):
    return _corner_radius(h) - d


def inertia(m, d):
    """Moment of inertia m d²/3 [kg m²] of the square proof mass about its centre."""
    return _inertia(_validate.positive("m", m), _validate.positive("d", d))


def _inertia(m, d):
    return m * d**2 / 3


def translational_frequency(k, m):
    """ω_t = √(2k/m) [rad/s]: two springs along each diagonal give the stiffness 2k per axis."""
    k, m = _validate.nonnegative("k", k), _validate.positive("m", m)
    return math.sqrt(2 * k / m)


def springs(k):
    """Spring constants as a tuple of four floats (a scalar means four equal springs)."""
    return _validate.springs("k", k, n=len(PSI))


def parameters(k=K, m=M, h=H, d=D, c=0.0):
    """Validated parameter vector p = [k1, k2, k3, k4, m, h, d, c], shape (8,).

    Parameterisation: the dual axis's physical constants k, m, c (package docstring).

    Units: N/m (×4), kg, m, m, N s/m.  Raises ValueError naming the offending argument.
    """
    k = springs(k)
    m, h, d = (_validate.positive(name, v) for name, v in (("m", m), ("h", h), ("d", d)))
    if rest_length(h, d) <= 0:
        # The proof mass must fit in the packaging with springs of positive length.
        raise ValueError(f"`d` must be less than h/√2 = {corner_radius(h):.6g}, got {d:g}")
    c = _validate.nonnegative("c", c)
    return np.array([*k, m, h, d, c])


@dataclass(frozen=True)
class DualAxisDevice:
    """The dual-axis device: its springs, proof mass, packaging and dampers.

    Parameterisation: the dual axis's physical constants k, m, c (package docstring).

    Attributes
    ----------
    k : float or tuple of 4 floats
        Spring constants [N/m], ≥ 0; one number means four equal springs.
    m : float
        Proof mass [kg], > 0.
    h : float
        Packaging width [m], > 0.
    d : float
        Distance from the proof mass's centre to each of its vertices [m], 0 < d < h/√2.
    c : float
        Damping coefficient of each spring [N s/m], ≥ 0.

    The defaults are the source report's device, undamped.  Checked when made, as
    :func:`parameters` checks its arguments (the error names the field).
    """

    k: float | tuple = K
    m: float = M
    h: float = H
    d: float = D
    c: float = 0.0

    def __post_init__(self):
        p = parameters(self.k, self.m, self.h, self.d, self.c)
        # One number stays one number: the record says what was asked for.
        k = tuple(p[:4].tolist()) if np.ndim(self.k) else float(p[0])
        for name, value in zip(("k", "m", "h", "d", "c"), (k, *p[4:].tolist())):
            object.__setattr__(self, name, value)

    @property
    def p(self):
        """The parameter vector [k1, k2, k3, k4, m, h, d, c] of :func:`parameters`, shape (8,)."""
        return parameters(self.k, self.m, self.h, self.d, self.c)


SOURCE_DEVICE = DualAxisDevice()  # the source report's device: the default where one is optional


def geometry(q, r, h, d):
    """Vertex offsets and spring vectors, vectorised over springs (axis 1) and states (axes 2…).

    Returns ``rho_a`` (α_j − r_cm), ``rho_b`` (β_j − packaging centre) and ``spring`` (β_j − α_j),
    each shape (2, 4) + shape(state).
    """
    q, r = _validate.real_array("q", q), _validate.real_array("r", r)
    return _geometry(q, r, _validate.positive("h", h), _validate.positive("d", d))


def _geometry(q, r, h, d):
    angle_a = np.add.outer(PSI, r[2] + q[2])
    angle_b = np.add.outer(PSI, r[2] + np.zeros_like(q[2]))  # θ broadcast to the states' shape
    rho_a = d * np.array([np.cos(angle_a), np.sin(angle_a)])
    rho_b = _corner_radius(h) * np.array([np.cos(angle_b), np.sin(angle_b)])
    spring = rho_b - rho_a - np.expand_dims(q[:2], 1)
    return rho_a, rho_b, spring


def diagnostics(q, r, h, d):
    """Spring lengths and breakdown flags along a trajectory; `q` (3, n), `r` (9, n).

    Returns the lengths ℓ_j, shape (4, n), and two flags, shape (n,): some proof-mass vertex lies
    outside the packaging square; some spring has collapsed (length ≤ 0, or turned inside out).
    """
    q, r = _validate.real_array("q", q), _validate.real_array("r", r)
    rho_a, rho_b, spring = geometry(q, r, h, d)
    lengths = np.hypot(spring[0], spring[1])
    # Vertices relative to the packaging centre, turned into the packaging frame (by −θ).
    vx, vy = rho_a[0] + q[0], rho_a[1] + q[1]
    cos_t, sin_t = np.cos(r[2]), np.sin(r[2])
    x_pkg, y_pkg = cos_t * vx + sin_t * vy, -sin_t * vx + cos_t * vy
    outside = np.any(np.maximum(np.abs(x_pkg), np.abs(y_pkg)) > h / 2, axis=0)
    # A spring that passed through zero length points from α_j outwards beyond β_j.
    along_diagonal = np.sum(spring * rho_b, axis=0)
    collapsed = np.any((lengths <= 0) | (along_diagonal <= 0), axis=0)
    return lengths, outside, collapsed


def vertices_at(q, packaging=(0.0, 0.0, 0.0), h=H, d=D):
    """Proof-mass and packaging vertices for coordinates `q` (shape (3,)) and packaging pose.

    Parameters
    ----------
    q : array_like, shape (3,)
        q₁, q₂ [m] and q₃ [rad].
    packaging : array_like, shape (3,)
        The packaging's centre f, g [m] and orientation θ [rad].

    Returns
    -------
    alpha, beta : ndarray, shape (2, 4)
        α_j and β_j of the source report's eqs (16)–(19) [m]; spring j joins alpha[:, j] to
        beta[:, j].
    """
    q = _validate.vector("q", q)
    f, g, theta = _validate.vector("packaging", packaging)
    r = np.zeros(9)
    r[2] = theta
    rho_a, rho_b, _ = geometry(q, r, h, d)
    centre = np.array([f, g])
    return (centre + q[:2])[:, None] + rho_a, centre[:, None] + rho_b
