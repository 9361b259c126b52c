"""Symbolic checks of the dual-axis derivation (mems_accel.derivation.dual_axis)."""

import math

import numpy as np
import pytest
import sympy as sm

from mems_accel.checks import claims_dual_axis
from mems_accel.derivation import comoving
from mems_accel.derivation import dual_axis as da

REST_LENGTH = sm.Symbol("ell0", positive=True)


def _at_rest(expr):
    """`expr` (plain symbols) at q = q̇ = q̈ = 0 with the packaging at rest in the origin.

    h is written √2 (d + ℓ0) with ℓ0 > 0 so that SymPy knows the rest length is positive.
    """
    zero = dict.fromkeys(da.Q + da.QDOT + da.UDOT + da.R, 0)
    return da.to_plain(expr).xreplace(zero).subs(da.h, sm.sqrt(2) * (da.d + REST_LENGTH))


def test_derivation_is_cached():
    assert da.derive() is da.derive()
    assert da.generate_numeric() is da.generate_numeric()


def test_equations_vanish_at_rest_with_stationary_packaging():
    eqs = _at_rest(da.derive().equations)
    assert eqs.applyfunc(sm.cancel) == sm.zeros(3, 1)


def test_mass_matrix_is_diag_m_m_inertia():
    M = da.derive().mass_matrix
    expected = sm.diag(da.m, da.m, da.m * da.d**2 / 3)
    assert (M - expected).applyfunc(sm.simplify) == sm.zeros(3, 3)
    # The coordinates are inertial-axis translations, so M depends on no state or motion.
    assert not M.has(*da.q, *da.u, da.f, da.g, da.theta)


def test_forcing_is_free_of_accelerations():
    der = da.derive()
    assert not der.forcing.has(*da.udot)
    # equations = M q̈ − forcing, term by term.
    rebuilt = der.mass_matrix * sm.Matrix(da.udot) - der.forcing
    diff = da.to_plain(der.equations - rebuilt)
    assert diff.applyfunc(sm.expand) == sm.zeros(3, 1)


def test_vertices_lie_at_d_and_h_over_sqrt2():
    der = da.derive()
    centre = sm.Matrix([da.f, da.g])
    for a, b in zip(der.alpha, der.beta):
        assert sm.fu(da.to_plain((a - der.r_cm).dot(a - der.r_cm))) == da.d**2
        assert sm.fu(da.to_plain((b - centre).dot(b - centre))) == da.h**2 / 2


def test_spring_lengths_at_rest_equal_rest_length():
    for ell in da.derive().ell:
        assert sm.cancel(_at_rest(ell) - REST_LENGTH) == 0


def test_stiffness_at_rest_matches_hand_calculation():
    # By hand: Σ k_j e_j e_jᵀ with e_j = (cos ψ_j, sin ψ_j), ψ = −π/4, π/4, 3π/4, 5π/4, so
    # e_x² = e_y² = ½ and e_x e_y = −½, ½, −½, ½; nothing in rotation (radial, unstressed springs).
    k1, k2, k3, k4 = da.k
    total, skew = (k1 + k2 + k3 + k4) / 2, (-k1 + k2 - k3 + k4) / 2
    expected = sm.Matrix([[total, skew, 0], [skew, total, 0], [0, 0, 0]])
    assert (da.stiffness_at_rest() - expected).applyfunc(sm.simplify) == sm.zeros(3, 3)


def test_rotation_potential_is_quartic():
    # By hand: with q1 = q2 = 0 and R = h/√2, ℓ² = R² + d² − 2Rd cos q3 = ℓ0² + 2Rd(1 − cos q3),
    # so ℓ − ℓ0 ≈ R d q3²/(2ℓ0) and U ≈ Σk/2 (R d/(2ℓ0))² q3⁴: no quadratic (linear-force) term.
    # Exact rationals (d = 3/10, ℓ0 = 2/5, k = 1..4) keep the derivatives cheap.
    phi = sm.Symbol("phi")
    d, ell0, ks = sm.Rational(3, 10), sm.Rational(2, 5), (1, 2, 3, 4)
    values = {**dict(zip(da.k, ks)), da.d: d, REST_LENGTH: ell0}
    U = sm.fu(_at_rest(da.derive().U.subs(da.q[2], phi)).subs(values))  # collapses to cos(phi)
    derivatives = [U.diff(phi, n).subs(phi, 0) for n in range(1, 5)]
    assert derivatives[:3] == [0, 0, 0]
    R = d + ell0
    assert derivatives[3] == 24 * sum(ks) / sm.Integer(2) * (R * d / (2 * ell0)) ** 2


def test_source_vertex_forms_equal_derived_vertices():
    # The source report's printed eqs. (16)–(19), relative to r_cm and to the packaging centre.
    src_alpha, src_beta = claims_dual_axis.source_vertices()
    to_derivation = {claims_dual_axis.theta: da.theta, claims_dual_axis.Q[2]: da.q[2]}
    der = da.derive()
    centre = sm.Matrix([da.f, da.g])
    pairs = [(der.r_cm + a.subs(to_derivation), x) for a, x in zip(src_alpha, der.alpha)]
    pairs += [(centre + b.subs(to_derivation), y) for b, y in zip(src_beta, der.beta)]
    for x, y in pairs:
        assert sm.expand(sm.expand_trig(x - y)) == sm.zeros(2, 1)


def test_lagrange_matches_newton_euler_on_random_states():
    assert da.check_newton_euler(n_states=30, seed=1) <= 1e-12


def test_dissipation_is_quadratic_in_length_rates():
    # 𝓕 = Σ c/2 ℓ̇_j²: for the stationary packaging and q = 0, moving only q̇1 = v gives
    # ℓ̇_j = ∂ℓ_j/∂q1 v = ∓v/√2 for every spring (each diagonal at 45°),
    # so 𝓕 = 4 · c/2 · v²/2 = c v².
    v = sm.Symbol("v")
    state = {**dict.fromkeys(da.Q + da.R + da.UDOT, 0), da.QDOT[0]: v, da.QDOT[1]: 0, da.QDOT[2]: 0}
    rayleigh = da.to_plain(da.derive().Rayleigh).xreplace(state)
    rayleigh = rayleigh.subs(da.h, sm.sqrt(2) * (da.d + REST_LENGTH))
    assert sm.simplify(rayleigh - da.c * v**2) == 0


@pytest.mark.slow  # over a second: the full suite runs it
def test_moving_with_the_packaging_nothing_acts_and_the_turn_rate_only_couples():
    acc, coupling = comoving.comoving()
    # By hand: at q = q̇ = 0 the mass moves rigidly with the packaging (ℓ_j = ℓ0, ℓ̇_j = 0)
    assert acc == -sm.Matrix(da.R[6:])
    # By hand: the dampers resist the velocity relative to the turning packaging,
    # q̇ − θ̇ ẑ × q, with 2c per translation (four dampers at 45°, c/2 each), so the θ̇ terms of
    # m(q̈₁, q̈₂) are 2c θ̇ (−q₂, q₁) and the rotation q₃ does not enter them.
    assert coupling == 2 * da.c / da.m * sm.Matrix([[0, -1, 0], [1, 0, 0]])
    # The Newton–Euler route agrees: its residuals vanish there at random states.
    ne = sm.lambdify([da.Q, da.QDOT, da.UDOT, da.R, da.P], da.to_plain(da.newton_euler()))
    rng = np.random.default_rng(3)
    for _ in range(5):
        r = rng.normal(size=9)
        p = [*rng.uniform(1, 20, 4), 1.3, 1.0, 0.3, rng.uniform(0, 2)]
        residual = ne([0, 0, 0], [0, 0, 0], -r[6:], r, p)
        assert np.max(np.abs(np.ravel(residual))) <= 1e-12


def test_square_inertia_by_integration():
    # Homogeneous square of side a about its centre: m a²/6; half-diagonal d means a = √2 d.
    inertia = claims_dual_axis.square_inertia(claims_dual_axis.d)
    side = sm.sqrt(2) * claims_dual_axis.d
    assert sm.simplify(inertia - claims_dual_axis.m * side**2 / 6) == 0
    # ... and it is the inertia the derivation uses.
    same_symbols = {claims_dual_axis.m: da.m, claims_dual_axis.d: da.d}
    assert sm.simplify(inertia.subs(same_symbols) - da.INERTIA) == 0


def test_generated_energy_and_lengths_at_rest():
    num = da.generate_numeric()
    p = [10.0, 10.0, 10.0, 10.0, 1.0, 1.0, 0.3, 0.0]
    assert num.energy([0.0] * 3, [0.0] * 3, p) == pytest.approx(0.0, abs=1e-15)
    # Kinetic energy alone: ½ m v² + ½ (m d²/3) ω².
    kinetic = 0.5 * 1.0 * (1.0 + 4.0) + 0.5 * (0.3**2 / 3) * 9.0
    assert num.energy([0.0] * 3, [1.0, 2.0, 3.0], p) == pytest.approx(kinetic, rel=1e-14)
    lengths = num.lengths([0.0] * 3, [0.0] * 9, p)
    np.testing.assert_allclose(lengths, 1 / math.sqrt(2) - 0.3, rtol=1e-14)


# --- the derivation's steps, as the notebook shows them ---------------------------------------


def test_each_euler_lagrange_term_with_U_and_F_unspecified():
    U, F = da.unspecified_energies()
    terms = da.euler_lagrange_terms(da.derive().T, U, F)
    # By hand: T = ½m((ḟ + q̇1)² + (ġ + q̇2)²) + ½(md²/3)(θ̇ + q̇3)², and U, F as given.
    inertia = (da.m, da.m, da.m * da.d**2 / 3)
    speeds = (da.f.diff(da.t), da.g.diff(da.t), da.theta.diff(da.t))
    for term, qi, ui, mass, s in zip(terms, da.q, da.u, inertia, speeds):
        assert sm.expand(term.momentum - mass * (s + ui)) == 0
        assert sm.expand(term.momentum_rate - mass * (s + ui).diff(da.t)) == 0
        assert term.force == -U.diff(qi)
        assert term.dissipation == F.diff(ui)


@pytest.mark.slow  # over a second: the full suite runs it
def test_the_terms_with_the_springs_put_in_are_the_equations_of_motion():
    der = da.derive()
    U, F = da.unspecified_energies()
    general = da.euler_lagrange_terms(der.T, U, F)
    springs = {U: der.U, F: der.Rayleigh}
    put_in = sm.Matrix([term.residual.subs(springs).doit() for term in general])
    assert (put_in - der.equations).applyfunc(sm.expand) == sm.zeros(3, 1)
    assert sm.Matrix([term.residual for term in der.terms]) == der.equations


@pytest.mark.slow  # over a second: the full suite runs it
def test_spring_and_damper_forces_through_the_lengths():
    # With ℓ_j, ∂ℓ_j/∂q_i and ℓ̇_j put back, the chain-rule forms are −∂L/∂q_i and ∂F/∂q̇_i of
    # derive(), at random states (the square roots do not simplify cheaply).
    der = da.derive()
    rng = np.random.default_rng(3)
    state = [
        rng.uniform(-0.2, 0.2, 3),
        rng.normal(size=3),
        rng.normal(size=9),
        [*rng.uniform(1, 20, 4), 1.0, 1.0, 0.3, 0.5],
    ]
    for i, (dU, dF) in enumerate(map(da.through_lengths, range(3))):
        back = {}
        for j, ell in enumerate(der.ell, 1):
            back[sm.Symbol(rf"\dot{{\ell}}_{j}")] = ell.diff(da.t)
            back[sm.Symbol(rf"\frac{{\partial \ell_{j}}}{{\partial q_{i + 1}}}")] = ell.diff(
                da.q[i]
            )
            back[sm.Symbol(rf"\ell_{j}")] = ell
        pairs = [(dU, -der.terms[i].force), (dF, der.terms[i].dissipation)]
        for through, derived in pairs:
            difference = da.to_plain(through.xreplace(back) - derived)
            value = sm.lambdify([da.Q, da.QDOT, da.R, da.P], difference)(*state)
            scale = sm.lambdify([da.Q, da.QDOT, da.R, da.P], da.to_plain(derived))(*state)
            assert abs(value) <= 1e-12 * abs(scale)


def test_the_pythagorean_reduction_is_exact_and_leaves_what_it_cannot_reduce():
    x, y, a = sm.symbols("x y a", positive=True)
    one = sm.sqrt(a**2 * sm.sin(x) ** 2 + a**2 * sm.cos(x) ** 2) / a
    assert comoving.pythagoras(one * sm.sin(x + y) ** 2 + sm.cos(x + y) ** 2) == 1
    # a ratio whose numerator and denominator each need the identity
    ratio = (sm.sin(x) ** 2 + sm.cos(x) ** 2 + a) / (a * sm.sin(y) ** 2 + a * sm.cos(y) ** 2)
    assert sm.simplify(comoving.pythagoras(ratio) - (1 + a) / a) == 0
    assert comoving.pythagoras(sm.sin(x) + sm.cos(x)) == sm.sin(x) + sm.cos(x)
