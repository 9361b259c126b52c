"""Dual-axis accelerometer (seed §2.3): Lagrangian derivation, errata and code generation.

The model: a homogeneous square proof mass (mass ``m``, centre-to-vertex distance ``d``) joined
corner to corner by four linear spring-dampers (stiffness ``k_j``, damping ``c``, rest length
``h/√2 − d``) to a square packaging of width ``h``.  The packaging's centre follows the prescribed
``[f(t), g(t)]`` and it is turned by ``θ(t)``.  The coordinates are

* ``q1, q2`` – position of the proof mass centre relative to the packaging centre, *in the
  inertial axes*, so ``r_cm = [f + q1, g + q2]`` (seed eq 10);
* ``q3`` – rotation of the proof mass relative to the packaging.

:func:`derive` builds, in order, the vertices α_j, β_j (seed eqs 16–19), the spring lengths ℓ_j,
the potential energy U (eq 15), the kinetic energy T (eq 9 in full), the Lagrangian, the Rayleigh
dissipation function ``Σ c/2 ℓ̇_j²`` and the Euler–Lagrange equations with dissipation (eq 22,
with partial derivatives), for general prescribed ``f, g, θ`` and ``k1..k4, c``.
:func:`newton_euler` is an independent route to the same equations, :func:`seed_errata` checks
what the seed prints against the derivation, and :func:`generate_numeric` turns the equations
into NumPy/``math`` functions.  Everything expensive is cached: it runs once per process.
"""

import functools
import math
from dataclasses import dataclass

import numpy as np
import sympy as sm

t = sm.Symbol("t")  # time [s]
# proof mass [kg], packaging width [m], proof-mass centre-to-vertex distance [m]
m, h, d = sm.symbols("m h d", positive=True)
c = sm.Symbol("c", nonnegative=True)  # damping coefficient of each spring [N s/m]
k = sm.symbols("k1:5", nonnegative=True)  # spring constants k_j [N/m]
f, g, theta = (sm.Function(name)(t) for name in ("f", "g", "theta"))  # prescribed packaging motion
q = sm.Matrix([sm.Function(f"q{i}")(t) for i in (1, 2, 3)])  # generalized coordinates [m, m, rad]
u = q.diff(t)  # generalized speeds
udot = u.diff(t)  # generalized accelerations

PSI = (-sm.pi / 4, sm.pi / 4, 3 * sm.pi / 4, 5 * sm.pi / 4)  # vertex angles ψ_j in the body frames
ELL0 = h / sm.sqrt(2) - d  # rest length of every spring [m]
INERTIA = m * d**2 / 3  # I_zz of the proof mass about its centre (seed eq 12) [kg m²]

# Plain symbols that replace the dynamic ones, for code generation and for printing: sympy.latex
# renders "qdot1" as \dot{q}_{1}, "thetaddot" as \ddot{\theta}, and so on.
Q = sm.symbols("q1:4")
U_ = sm.symbols("qdot1:4")
UDOT = sm.symbols("qddot1:4")
R = sm.symbols("f g theta fdot gdot thetadot fddot gddot thetaddot")  # prescribed kinematics r
P = (*k, m, h, d, c)  # parameter vector p
_PRESCRIBED = (f, g, theta)


def _plain_map():
    """Map every dynamic symbol (and its derivatives) to the plain symbol replacing it."""
    mapping = {}
    for i, fn in enumerate(_PRESCRIBED):
        mapping[fn.diff(t, 2)] = R[6 + i]
        mapping[fn.diff(t)] = R[3 + i]
        mapping[fn] = R[i]
    for qi, ui, ai, s0, s1, s2 in zip(q, u, udot, Q, U_, UDOT):
        mapping.update({ai: s2, ui: s1, qi: s0})
    return mapping


PLAIN = _plain_map()


def to_plain(expr):
    """Replace dynamic symbols by plain ones.

    ``xreplace`` matches a whole derivative before it visits the function inside it.
    """
    return expr.xreplace(PLAIN)


def latex(expr):
    """LaTeX of `expr` in the report's notation (dots for time derivatives, no ``(t)``)."""
    return sm.latex(to_plain(expr))


def _unit(angle):
    """Unit vector at `angle` from the x-axis, shape (2, 1)."""
    return sm.Matrix([sm.cos(angle), sm.sin(angle)])


def _cross(a, b):
    """z-component of the cross product of two planar vectors."""
    return a[0] * b[1] - a[1] * b[0]


def _perp(a):
    """`a` turned by +90° (ẑ × a)."""
    return sm.Matrix([-a[1], a[0]])


# ---------------------------------------------------------------------------------------------
# Lagrangian route
# ---------------------------------------------------------------------------------------------


def position_of_centre():
    """r_cm = [f + q1, g + q2] (seed eq 10), shape (2, 1)."""
    return sm.Matrix([f + q[0], g + q[1]])


def vertices():
    """Vertices α_j of the proof mass and β_j of the packaging (seed eqs 16–19), j = 1..4.

    α_j sits at distance d from r_cm at angle θ + q3 + ψ_j, β_j at distance h/√2 from the
    packaging centre at angle θ + ψ_j; spring j joins α_j to β_j.  (:func:`seed_errata` checks
    that the seed's four printed forms equal these.)
    """
    centre = sm.Matrix([f, g])
    alpha = tuple(position_of_centre() + d * _unit(theta + q[2] + psi) for psi in PSI)
    beta = tuple(centre + h / sm.sqrt(2) * _unit(theta + psi) for psi in PSI)
    return alpha, beta


def spring_lengths(alpha, beta):
    """ℓ_j = ‖α_j − β_j‖."""
    return tuple(sm.sqrt((a - b).dot(a - b)) for a, b in zip(alpha, beta))


def potential_energy(ell):
    """U = ½ Σ k_j (ℓ_j − (h/√2 − d))² (seed eq 15)."""
    return sum(kj * (lj - ELL0) ** 2 for kj, lj in zip(k, ell)) / 2


def kinetic_energy():
    """T = ½ m |ṙ_cm|² + ½ I (θ̇ + q̇3)², in full.

    The seed (eqs 11, 13, 14) drops ḟ² + ġ² and θ̇², which do not involve q̇ and so add nothing
    to the equations of motion; it also writes θ̇q̇ where θ̇q̇3 is meant.
    """
    v = position_of_centre().diff(t)
    return m * v.dot(v) / 2 + INERTIA * (theta.diff(t) + u[2]) ** 2 / 2


def rayleigh_dissipation(ell):
    """F = Σ c/2 ℓ̇_j² (the seed's eq 21 has ℓ_j², which dissipates nothing)."""
    return sum(c * lj.diff(t) ** 2 for lj in ell) / 2


def euler_lagrange(T, U, F):
    """Residuals d/dt ∂L/∂q̇_i − ∂L/∂q_i + ∂F/∂q̇_i (seed eq 22 with partials), shape (3, 1).

    U depends on q only and T on q̇ only (q enters T nowhere), so ∂L/∂q̇ = ∂T/∂q̇ and
    ∂L/∂q = −∂U/∂q; splitting L this way saves differentiating the square roots twice.
    """
    return sm.Matrix([T.diff(ui).diff(t) - (T - U).diff(qi) + F.diff(ui) for qi, ui in zip(q, u)])


@dataclass(frozen=True)
class DualAxisDerivation:
    """The symbolic objects of the dual-axis model (all dynamic symbols are functions of t).

    ``equations`` are residuals, zero along a motion; ``mass_matrix @ udot = forcing`` is the
    same system solved for the accelerations.
    """

    r_cm: sm.ImmutableMatrix  # shape (2, 1)
    alpha: tuple  # 4 × shape (2, 1)
    beta: tuple  # 4 × shape (2, 1)
    ell: tuple  # 4 spring lengths
    U: sm.Expr
    T: sm.Expr
    L: sm.Expr
    F: sm.Expr  # Rayleigh dissipation function
    equations: sm.ImmutableMatrix  # shape (3, 1)
    mass_matrix: sm.ImmutableMatrix  # shape (3, 3)
    forcing: sm.ImmutableMatrix  # shape (3, 1)


@functools.lru_cache(maxsize=None)
def derive():
    """Derive the dual-axis equations of motion once per process.

    Returns
    -------
    DualAxisDerivation
    """
    alpha, beta = vertices()
    ell = spring_lengths(alpha, beta)
    U = potential_energy(ell)
    T = kinetic_energy()
    F = rayleigh_dissipation(ell)
    eqs = euler_lagrange(T, U, F)
    # The equations are linear in the accelerations: M is their Jacobian, the forcing the rest.
    mass = eqs.jacobian(udot)
    forcing = -eqs.xreplace(dict.fromkeys(udot, 0))
    return DualAxisDerivation(
        r_cm=sm.ImmutableMatrix(position_of_centre()),
        alpha=tuple(sm.ImmutableMatrix(a) for a in alpha),
        beta=tuple(sm.ImmutableMatrix(b) for b in beta),
        ell=ell,
        U=U,
        T=T,
        L=T - U,
        F=F,
        equations=sm.ImmutableMatrix(eqs),
        mass_matrix=sm.ImmutableMatrix(mass),
        forcing=sm.ImmutableMatrix(forcing),
    )


@functools.lru_cache(maxsize=None)
def stiffness_at_rest():
    """Hessian of U at q = 0 with the packaging at rest in the origin (f = g = θ = 0), shape (3, 3).

    By hand: at rest every spring lies along a diagonal, direction e_j = (cos ψ_j, sin ψ_j), and is
    unstretched (ℓ_j = h/√2 − d).  An unstressed spring has no geometric stiffness, so its
    Hessian is k_j e_j e_jᵀ in the translations.  Σ_j k_j e_j e_jᵀ = ½ [[Σk, s], [s, Σk]] with
    s = −k1 + k2 − k3 + k4 (e_x e_y = ½ sin 2ψ_j = ∓½), i.e. 2k·1 for equal springs.
    A rotation q3 moves α_j perpendicular to the spring, so ∂ℓ_j/∂q3 = 0 at rest;
    ℓ_j² = R² + d² − 2Rd cos q3 (R = h/√2) gives ℓ_j − ℓ0 = O(q3²) and U = O(q3⁴): no linear
    torsional stiffness, the restoring torque is cubic.
    """
    rest_length = sm.Symbol("ell0", positive=True)
    # Writing h = √2 (d + ℓ0) with ℓ0 > 0 tells SymPy that h/√2 − d > 0, so the square roots of
    # squares at rest simplify; the packaging is put at rest before differentiating.
    U = to_plain(derive().U).xreplace(dict.fromkeys(R[:3], 0))
    U = U.subs(h, sm.sqrt(2) * (d + rest_length))
    grad = sm.Matrix([U.diff(qi) for qi in Q])
    # At rest the entries are rational in k, d, ℓ0 and √2: cancel is enough (simplify is 6× slower).
    K = grad.jacobian(Q).xreplace(dict.fromkeys(Q, 0)).applyfunc(sm.cancel)
    return sm.ImmutableMatrix(K.subs(rest_length, ELL0))


# ---------------------------------------------------------------------------------------------
# Newton–Euler route (independent cross-check)
# ---------------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=None)
def newton_euler():
    """Residuals of m r̈_cm = Σ F_j and I (θ̈ + q̈3) = Σ (α_j − r_cm) × F_j, shape (3, 1).

    F_j is the spring-damper force on α_j, along the unit vector from α_j to β_j, with magnitude
    k_j (ℓ_j − ℓ0) + c ℓ̇_j.  Vertex velocities come from rigid-body kinematics (ṙ + ω ẑ × ρ), not
    from differentiating the Lagrangian's expressions, so the two routes share only α_j, β_j.
    """
    alpha, beta = vertices()
    r = position_of_centre()
    centre = sm.Matrix([f, g])
    omega = theta.diff(t) + u[2]  # angular velocity of the proof mass
    force, torque = sm.zeros(2, 1), 0
    for kj, a, b in zip(k, alpha, beta):
        a_dot = r.diff(t) + omega * _perp(a - r)
        b_dot = centre.diff(t) + theta.diff(t) * _perp(b - centre)
        ell = sm.sqrt((b - a).dot(b - a))
        e = (b - a) / ell  # unit vector from α_j to β_j
        ell_dot = e.dot(b_dot - a_dot)
        fj = (kj * (ell - ELL0) + c * ell_dot) * e
        force += fj
        torque += _cross(a - r, fj)
    acc = r.diff(t, 2)
    spin = INERTIA * (theta.diff(t, 2) + udot[2])
    return sm.ImmutableMatrix([m * acc[0] - force[0], m * acc[1] - force[1], spin - torque])


def check_newton_euler(n_states=20, seed=0):
    """Largest relative difference between the Lagrange and Newton–Euler residuals.

    Both are evaluated at `n_states` random states (q, q̇, q̈), prescribed kinematics and
    parameters (damping and moving, spinning packaging included).

    Returns
    -------
    float
        max over states of ‖EL − NE‖∞ / ‖NE‖∞.
    """
    args = [Q, U_, UDOT, R, P]
    el = sm.lambdify(args, to_plain(derive().equations), cse=True)
    ne = sm.lambdify(args, to_plain(newton_euler()), cse=True)
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n_states):
        # p = [k1..k4, m, h, d, c] with d < h/√2; states near rest, any motion and accelerations.
        p = [*rng.uniform(1, 20, 4), rng.uniform(0.5, 2), 1.0, rng.uniform(0.1, 0.6),
             rng.uniform(0, 2)]
        vals = [rng.uniform(-0.2, 0.2, 3), rng.normal(size=3), rng.normal(size=3),
                rng.normal(size=9), p]
        a, b = np.ravel(el(*vals)), np.ravel(ne(*vals))
        worst = max(worst, np.max(np.abs(a - b)) / np.max(np.abs(b)))
    return worst


# ---------------------------------------------------------------------------------------------
# Code generation
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class NumericModel:
    """Generated numeric functions; `q`, `qdot` shape (3,), `r` shape (9,), `p` shape (8,).

    r = [f, g, θ, ḟ, ġ, θ̇, f̈, g̈, θ̈] is the prescribed motion at one instant and
    p = [k1, k2, k3, k4, m, h, d, c].

    * ``mass_matrix(q, p)`` → ndarray, shape (3, 3)
    * ``forcing(q, qdot, r, p)`` → list of 3 floats (``math`` module: fast on scalars)
    * ``lengths(q, r, p)`` → list of 4 spring lengths (NumPy; arrays broadcast)
    * ``energy(q, qdot, p)`` → T + U with the packaging at rest (NumPy; arrays broadcast)
    """

    mass_matrix: object
    forcing: object
    lengths: object
    energy: object


@functools.lru_cache(maxsize=None)
def generate_numeric():
    """Lambdify the mass matrix, forcing, spring lengths and energy once per process.

    Returns
    -------
    NumericModel
    """
    der = derive()
    at_rest = dict.fromkeys(R, 0)  # stationary packaging: f = g = θ = 0 and all their derivatives
    ell = [to_plain(lj) for lj in der.ell]
    return NumericModel(
        mass_matrix=sm.lambdify([Q, P], to_plain(der.mass_matrix), cse=True),
        forcing=sm.lambdify([Q, U_, R, P], list(to_plain(der.forcing)), cse=True, modules="math"),
        lengths=sm.lambdify([Q, R, P], ell, cse=True),
        energy=sm.lambdify([Q, U_, P], to_plain(der.T + der.U).xreplace(at_rest), cse=True),
    )


# The namespaces generate_numeric() lambdifies each function for (see codegen.save).
NUMERIC_NAMESPACES = {"mass_matrix": "numpy", "forcing": "math", "lengths": "numpy", "energy": "numpy"}


# ---------------------------------------------------------------------------------------------
# Errata of the seed
# ---------------------------------------------------------------------------------------------

# What the seed prints, verbatim (LaTeX) where it matters.
_SEED = {
    "eq20-d3": r"\frac{1}{2}\left(\dot{q}_3^2 + 2\dot{\theta}\dot{q}\right)\frac{m}{3}d^3",
    "eq20-square": r"\frac{1}{2}\sum_{j=1}^4 k_j\left(\ell_j"
    r" - \left(\frac{h}{\sqrt{2}} - d\right)\right)",
    "eq21": r"\mathscr{F}_j = \frac{c}{2} \ell_j^2",
    "eq13-14": r"\Omega_z^2 \to \dot{q}_3^2 + 2\dot{\theta}\dot{q}",
    "eq22": r"\sum_{j=1}^4 \frac{d\mathcal{F}_j}{d\dot{q}_i}",
    "eq17": r"\underline{\alpha}_{2} = \underline{r}_{cm} + d \begin{bmatrix}"
    r" \cos(\pi/4 + (\theta + q_{3})) \\ \sin(\pi/4 + (\theta + q_{3})) \end{bmatrix}"
    r" \text{ (printed twice, as (17) and (17))}",
    "fig5": r"\text{a rigid, homogeneous square of diagonal length } d",
    "omega0": r"\omega_0 = \sqrt{10}\ \text{Hz}",
    "theta": r"\theta(t) = t/2\pi",
}


def _square_inertia(half_diagonal):
    """I_zz about the centre of a homogeneous square of mass m, by integration over its area."""
    x, y = sm.symbols("x y", real=True)
    side = sm.sqrt(2) * half_diagonal
    density = m / side**2
    half = side / 2
    return sm.integrate(density * (x**2 + y**2), (x, -half, half), (y, -half, half))


def _el_of(T, U):
    """Euler–Lagrange residuals of L = T − U (no dissipation), shape (3,)."""
    return [T.diff(ui).diff(t) - (T - U).diff(qi) for qi, ui in zip(q, u)]


def _erratum_inertia():
    I_true = _square_inertia(d)
    T_seed = (u[2] ** 2 + 2 * theta.diff(t) * u[2]) * m * d**3 / 3 / 2
    T_ours = INERTIA * (theta.diff(t) + u[2]) ** 2 / 2
    ok = sm.cancel(I_true - INERTIA) == 0 and sm.cancel(I_true - m * d**3 / 3) != 0
    # With d³ the q3-equation would carry I = m d³/3: the two kinetic energies differ in ∂T/∂q̇3.
    differs = sm.cancel(to_plain(T_seed.diff(u[2]) - T_ours.diff(u[2]))) != 0
    return dict(
        id="eq20-d3",
        equation="(20)",
        seed=_SEED["eq20-d3"],
        corrected=latex(T_ours),
        check=f"∫ over the square of half-diagonal d gives I = {I_true} (eq 12, eq 14), "
        "not m d³/3 (which has units kg m³); eq 20 contradicts eq 14",
        passed=bool(ok and differs),
    )


def _erratum_square():
    der = derive()
    j = sm.Symbol("j")
    U_seed = sum(kj * (lj - ELL0) for kj, lj in zip(k, der.ell)) / 2
    # The q1-equations of eq 15 and eq 20 differ only in ∂U/∂q1 (T is the same): compare that
    # generalized spring force at q1 = 0.1 m, packaging at rest, seed parameters.
    point = dict(zip(P, (10, 10, 10, 10, 1, 1, sm.Rational(3, 10), 0)))
    point.update({Q[0]: sm.Rational(1, 10), Q[1]: 0, Q[2]: 0, **dict.fromkeys(R, 0)})
    ours, seeds = (float(to_plain(U.diff(q[0])).xreplace(point)) for U in (der.U, U_seed))
    return dict(
        id="eq20-square",
        equation="(20)",
        seed=_SEED["eq20-square"],
        corrected=latex(sm.Sum(sm.Indexed("k", j) * (sm.Indexed("ell", j) - ELL0) ** 2, (j, 1, 4))
                        / 2),
        check=f"eq 15 is right, eq 20 drops its square (a constant-tension potential). "
        f"Spring term ∂U/∂q1 of the q1-equation at q1 = 0.1 m (k = 10, h = 1, d = 0.3, at rest): "
        f"{ours:.6g} N from eq 15 vs {seeds:.6g} from eq 20 as printed",
        passed=bool(abs(ours - seeds) > 1e-3 * abs(ours)),
    )


def _erratum_dissipation():
    der = derive()
    seed_F = [c * lj**2 / 2 for lj in der.ell]
    ours_F = [c * lj.diff(t) ** 2 / 2 for lj in der.ell]
    seed_zero = all(Fj.diff(ui) == 0 for Fj in seed_F for ui in u)
    ours_nonzero = any(Fj.diff(ui) != 0 for Fj in ours_F for ui in u)
    return dict(
        id="eq21",
        equation="(21)",
        seed=_SEED["eq21"],
        corrected=r"\mathcal{F}_j = " + sm.latex(c * sm.Symbol("elldot_j") ** 2 / 2),
        check="∂(c/2 ℓ_j²)/∂q̇_i = 0 for every i, j (ℓ_j depends on q only): the seed's "
        "choice adds no damping at all; with ℓ̇_j² the damping force is c ℓ̇_j ∂ℓ_j/∂q_i "
        "(harmless in the seed's runs, which use λ = 0)",
        passed=bool(seed_zero and ours_nonzero),
    )


def _erratum_theta_dot_q():
    der = derive()
    thd = theta.diff(t)
    diff_rot = sm.expand((thd + u[2]) ** 2 - (u[2] ** 2 + 2 * thd * u[2]))
    v2_seed = 2 * f.diff(t) * u[0] + u[0] ** 2 + 2 * g.diff(t) * u[1] + u[1] ** 2  # eq 11
    T_seed = m * v2_seed / 2 + INERTIA * (u[2] ** 2 + 2 * thd * u[2]) / 2  # eq 14 with q̇ → q̇3
    same = all(sm.expand(a - b) == 0 for a, b in zip(_el_of(der.T, 0), _el_of(T_seed, 0)))
    return dict(
        id="eq13-14",
        equation="(13), (14)",
        seed=_SEED["eq13-14"],
        corrected=latex((thd + u[2]) ** 2),
        check="(θ̇ + q̇3)² − (q̇3² + 2θ̇q̇3) = θ̇², and eq 11 drops ḟ² + ġ²; "
        "these do not involve q̇, so T of eq 14 (reading q̇ as q̇3) gives the same "
        "Euler–Lagrange equations as the full T",
        passed=bool(diff_rot == thd**2 and same),
    )


def _erratum_partial():
    der = derive()
    # For any ℓ(q, t): ℓ̇ = Σ ∂ℓ/∂q_i q̇_i + ∂ℓ/∂t, so ∂(c/2 ℓ̇²)/∂q̇_i = c ℓ̇ ∂ℓ/∂q_i ...
    ell = sm.Function("ell")(*q, t)
    F_general = c * ell.diff(t) ** 2 / 2
    general = all(
        sm.expand(F_general.diff(ui) - c * ell.diff(t) * ell.diff(qi)) == 0 for qi, ui in zip(q, u)
    )
    # ... and for the derived spring lengths ∂ℓ̇_j/∂q̇_i = ∂ℓ_j/∂q_i holds term by term.
    # (On plain symbols: differentiating with respect to q_i(t) is 3× slower.)
    pairs = [(to_plain(lj), to_plain(lj.diff(t))) for lj in der.ell]
    dots = all(ld.diff(ui) - lj.diff(qi) == 0 for lj, ld in pairs for qi, ui in zip(Q, U_))
    ok = general and dots
    j = sm.Symbol("j")
    Fj = sm.Function(r"\mathcal{F}_j")(sm.Symbol("q_i"), sm.Symbol("qdot_i"))
    return dict(
        id="eq22",
        equation="(22)",
        seed=_SEED["eq22"],
        corrected=sm.latex(sm.Sum(sm.Derivative(Fj, sm.Symbol("qdot_i")), (j, 1, 4))),
        check="F_j depends on q and q̇: the operation is the partial ∂/∂q̇_i at fixed q, which "
        "gives c ℓ̇_j ∂ℓ_j/∂q_i (since ∂ℓ̇_j/∂q̇_i = ∂ℓ_j/∂q_i), the damper force projected "
        "on q_i",
        passed=bool(ok),
    )


def _seed_vertex_forms():
    """Seed eqs 16–19 as printed (one copy of eq 17), α_j and β_j, j = 1..4."""
    r = position_of_centre()
    centre = sm.Matrix([f, g])
    a, s = sm.pi / 4, theta + q[2]
    R2 = h / sm.sqrt(2)
    alpha = (
        r + d * sm.Matrix([sm.cos(a - s), -sm.sin(a - s)]),
        r + d * sm.Matrix([sm.cos(a + s), sm.sin(a + s)]),
        r + d * sm.Matrix([-sm.sin(a + s), sm.cos(a + s)]),
        r - d * sm.Matrix([sm.sin(a - s), sm.cos(a - s)]),
    )
    beta = (
        centre + R2 * sm.Matrix([sm.cos(a - theta), -sm.sin(a - theta)]),
        centre + R2 * sm.Matrix([sm.cos(a + theta), sm.sin(a + theta)]),
        centre + R2 * sm.Matrix([-sm.sin(a + theta), sm.cos(a + theta)]),
        centre - R2 * sm.Matrix([sm.cos(a + theta), sm.sin(a + theta)]),
    )
    return alpha, beta


def _erratum_eq17():
    der = derive()
    seed_alpha, seed_beta = _seed_vertex_forms()
    pairs = list(zip(seed_alpha + seed_beta, der.alpha + der.beta))
    ok = all(sm.expand(sm.expand_trig(x - y)) == sm.zeros(2, 1) for x, y in pairs)
    return dict(
        id="eq17",
        equation="(17)",
        seed="eq. (17), the vertices alpha_2 and beta_2, printed twice",
        corrected="printed once; the four vertex pairs as printed are all correct",
        check="eq 17 is printed twice, identically; eqs 16–19 as printed equal "
        "α_j = r_cm + d (cos, sin)(θ + q3 + ψ_j), β_j = [f, g] + h/√2 (cos, sin)(θ + ψ_j), "
        "ψ_j = −π/4, π/4, 3π/4, 5π/4, so no vertex is missing",
        passed=bool(ok),
    )


def _erratum_diagonal():
    der = derive()
    # fu (Fu's trigonometric simplification) settles cos² + sin² at a tenth of simplify's cost.
    radii_d = all(sm.fu(to_plain((a - der.r_cm).dot(a - der.r_cm))) == d**2 for a in der.alpha)
    I_if_diagonal = _square_inertia(d / 2)
    return dict(
        id="fig5",
        equation="figure 5 caption",
        seed=_SEED["fig5"],
        corrected=sm.latex(sm.Eq(sm.Symbol("I_zz"), INERTIA))
        + r",\ d = \text{centre-to-vertex distance}",
        check=f"eqs 16–19 put every vertex at distance d from r_cm, and I = m d²/3 (eq 12) is the "
        f"inertia of a square of half-diagonal d; were d the diagonal, I = {I_if_diagonal}",
        passed=bool(radii_d and sm.cancel(I_if_diagonal - m * d**2 / 12) == 0),
    )


def _erratum_omega0():
    K = stiffness_at_rest().subs(dict(zip(k, [sm.Symbol("k", positive=True)] * 4)))
    M = to_plain(derive().mass_matrix)
    lam = sm.Symbol("omega2")  # ω²
    roots = sm.roots(sm.Poly(sm.factor((K - lam * M).det()), lam))
    kk = sm.Symbol("k", positive=True)
    expected = {2 * kk / m: 2, sm.S.Zero: 1}
    omegas = sorted((sm.sqrt(r) for r, n in roots.items() for _ in range(n)), key=lambda e: e != 0)
    at_seed = math.sqrt(2 * 10 / 1)
    return dict(
        id="omega0",
        equation="§2.3.1",
        seed=_SEED["omega0"],
        corrected=r"\omega = " + sm.latex(tuple(omegas)) + r"\ \mathrm{rad/s}",
        check=f"linearised at rest: det(K − ω²M) = 0 gives ω² = 2k/m (twice, translation) and 0 "
        f"(rotation: radial unstressed springs, cubic restoring torque); at k = 10 N/m, m = 1 kg "
        f"ω = √20 = {at_seed:.4f} rad/s = {at_seed / (2 * math.pi):.4f} Hz, not √10 Hz",
        passed=bool(roots == expected),
    )


def _erratum_theta():
    left_to_right = sm.parse_expr("t/2*pi")
    ours = t / (2 * sm.pi)
    return dict(
        id="theta",
        equation="§2.3.1",
        seed=_SEED["theta"],
        corrected=r"\theta(t) = " + sm.latex(ours),
        check=f"read left to right, t/2π is {left_to_right} (spin period 4 s); we read it as "
        f"t/(2π) (θ̇ = 1/(2π) rad/s, period 4π² ≈ {4 * math.pi**2:.1f} s). The same sentence "
        "then repeats 'g(t) = g0 sin(γt), θ(t) = 0 for all t', a copy slip: θ = 0 would make "
        "the case 'revolving'",
        passed=bool(sm.simplify(left_to_right - ours) != 0),
    )


def seed_errata():
    """Errata of the seed's §2.3, each checked with SymPy now.

    Returns
    -------
    list of dict
        Keys ``id``, ``equation``, ``seed`` (LaTeX as printed), ``corrected`` (LaTeX from
        ``sympy.latex`` of the derived form), ``check`` (what was verified), ``passed`` (bool).
    """
    return [
        _erratum_inertia(),
        _erratum_square(),
        _erratum_dissipation(),
        _erratum_theta_dot_q(),
        _erratum_partial(),
        _erratum_eq17(),
        _erratum_diagonal(),
        _erratum_omega0(),
        _erratum_theta(),
    ]


def _ell_lines(delta):
    """The spring length over aligned lines (one line overflows the page): ``ℓ_j`` as the
    norm of the components of `delta` (2×1, α_j − β_j), each on a line of its own."""
    dx, dy = sm.symbols(r"\Delta{}x_j \Delta{}y_j")
    return [r"\ell_j &= \left\| \underline{\alpha}_j - \underline{\beta}_j \right\| = "
            + sm.latex(sm.sqrt(dx ** 2 + dy ** 2)) + ",",
            latex(dx) + " &= " + latex(delta[0]) + ",",
            latex(dy) + " &= " + latex(delta[1])]


def report_equations():
    """LaTeX of the dual-axis equations the report prints, keyed by name.

    The spring lengths make the full equations of motion pages long, so they are printed with
    U and ℱ kept as functions: the Euler–Lagrange step on the full T, with U and ℱ given above.
    """
    d_ = derive()
    j, psi = sm.symbols("j psi_j")
    centre = sm.Matrix([f, g])
    alpha_j = position_of_centre() + d * _unit(theta + q[2] + psi)
    beta_j = centre + h / sm.sqrt(2) * _unit(theta + psi)
    ell_j = sm.Function(r"\ell_j")(t)
    k_j = sm.Symbol("k_j")
    U_f = sm.Function("U")(*q)
    F_f = sm.Function(r"\mathcal{F}")(*u)
    eqs = euler_lagrange(d_.T, U_f, F_f)
    K = stiffness_at_rest()
    M = d_.mass_matrix
    equal = {kj: sm.Symbol("k", positive=True) for kj in k}
    omega2 = sorted(set((M.inv() * K).subs(equal).eigenvals()), key=sm.default_sort_key)
    return {
        "r_cm": r"\underline{r}_{cm} = " + latex(position_of_centre()),
        "alpha": r"\underline{\alpha}_j = " + latex(alpha_j),
        "beta": r"\underline{\beta}_j = " + latex(beta_j),
        "psi": r"\psi_j \in \left\{" + ", ".join(sm.latex(p) for p in PSI) + r"\right\}",
        "ell": _ell_lines(alpha_j - beta_j),
        "kinetic": "T = " + latex(sm.expand(d_.T)),
        "potential": r"U = \frac{1}{2}\sum_{j=1}^{4} " + sm.latex(k_j * (ell_j.func(sm.Symbol("")) - ELL0) ** 2)
        .replace(r"{\left( \right)}", ""),
        "dissipation": r"\mathcal{F} = \sum_{j=1}^{4} " + sm.latex(c / 2 * sm.Symbol(r"\dot{\ell}_j") ** 2),
        **{f"eom_{i + 1}": latex(sm.expand(eqs[i])) + " = 0" for i in range(3)},
        "mass_matrix": "M = " + sm.latex(M),
        "stiffness": r"K = \left.\frac{\partial^2 U}{\partial q_i \partial q_k}\right|_{q=0} = " + sm.latex(K),
        "omega_squared": r"\omega^2 \in \left\{" + ", ".join(sm.latex(w) for w in omega2) + r"\right\}",
    }
