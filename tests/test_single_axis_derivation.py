"""Symbolic checks of the single-axis derivation: every result substituted back."""

import numpy as np
import pytest
import sympy as sm

from mems_accel import single_axis
from mems_accel.derivation import single_axis as sa


@pytest.fixture(scope="module")
def checks():
    return {row["name"]: row for row in sa.checks()}


def test_every_check_passes(checks):
    failed = [name for name, row in checks.items() if not row["passed"]]
    assert not failed


def test_equation_of_motion_is_the_damped_oscillator():
    d = sa.derive()
    expected = sa.qdd + 2 * sa.lam * sa.qd + sa.omega0**2 * sa.q + sa.f.diff(sa.t, 2)
    assert sm.simplify(d.eom_normal - expected) == 0


def test_steady_state_solves_the_driven_equation():
    d = sa.derive()
    residual = sa.operator(d.q_p) - sa.gamma**2 * sa.F * sm.sin(sa.gamma * sa.t)
    assert sm.simplify(residual) == 0


def test_printed_underdamped_solution_is_wrong_and_corrected_one_is_right():
    d, printed = sa.derive(), sa.source_forms()
    assert sm.simplify(sa.operator(printed["q_h_eq25"])) != 0
    assert sm.simplify(sa.operator(d.q_h["underdamped"])) == 0


def test_critical_solution_needs_critical_damping():
    d = sa.derive()
    assert sm.simplify(sa.operator(d.q_h["critical"])) != 0
    assert sm.simplify(sa.operator(d.q_h["critical"]).subs(sa.omega0, sa.lam)) == 0


@pytest.mark.parametrize("regime", ["overdamped", "critical", "underdamped"])
def test_constants_start_the_solution_at_rest(regime):
    d = sa.derive()
    full = (d.q_h[regime] + d.q_p).subs(d.constants[regime])
    full = full.subs({sa.qp0: d.q_p.subs(sa.t, 0), sa.qpd0: d.q_p.diff(sa.t).subs(sa.t, 0)})
    assert sm.simplify(full.subs(sa.t, 0)) == 0
    assert sm.simplify(full.diff(sa.t).subs(sa.t, 0)) == 0


def test_stationary_points_are_zero_and_plus_minus_gamma3():
    d = sa.derive()
    values = {sa.omega0: 3, sa.lam: 1, sa.F: 1}
    dA = sm.lambdify(sa.gamma, d.dA_dgamma.subs(values))
    gamma3 = float(d.resonance.subs(values))
    assert gamma3 == pytest.approx(9 / np.sqrt(7))  # ω₀²/√(ω₀² − 2λ²) by hand
    assert abs(dA(gamma3)) < 1e-12
    assert dA(0.5 * gamma3) > 0 > dA(2 * gamma3)


def test_symbolic_amplitude_matches_numeric_module():
    d = sa.derive()
    A = sm.lambdify((sa.omega0, sa.lam, sa.gamma, sa.F), d.amplitude)
    rng = np.random.default_rng(1)
    for w, lam, g, F in rng.uniform(0.1, 10, size=(20, 4)):
        assert single_axis.amplitude(w, lam, g, F) == pytest.approx(A(w, lam, g, F), rel=1e-13)


def test_checks_of_the_printed_forms_ran(checks):
    # The comparisons with the source report's printed equations stay among the derivation's
    # own checks (the errata compute theirs independently, in mems_accel.checks).
    assert {
        "eom_without_fdot2",
        "q_h_eq25_as_printed",
        "lagrangian_has_U",
        "phase_range",
        "eom_free_of_h",
    } <= set(checks)
