"""The numerical single-axis model against exact solutions and its own derivation."""

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from mems_accel import forcing, single_axis

T = np.linspace(0.0, 6 * np.pi, 2001)
CASES = [(1.0, 0.5, 2.0), (1.0, 2.5, 0.5), (5.0, 5.0, 10.0), (10.0, 0.5, 10.025), (10.0, 5.0, 5.0)]


@pytest.mark.parametrize("omega0,lam,gamma", CASES)
def test_analytic_and_numerical_solutions_agree(omega0, lam, gamma):
    q, qd = single_axis.response(omega0=omega0, lam=lam, gamma=gamma, t=T)
    qn, qdn = single_axis.simulate(omega0=omega0, lam=lam, forcing=forcing.sinusoidal(F=1.0, gamma=gamma), t=T)
    assert np.max(np.abs(q - qn)) < 1e-8
    assert np.max(np.abs(qd - qdn)) < 1e-8


@pytest.mark.parametrize("omega0,lam", [(2.0, 0.3), (2.0, 2.0), (2.0, 3.5)])
def test_response_solves_the_equation_and_starts_at_rest(omega0, lam):
    gamma, t = 1.7, np.linspace(0, 5, 20001)
    q, qd = single_axis.response(omega0=omega0, lam=lam, gamma=gamma, t=t)
    assert q[0] == pytest.approx(0, abs=1e-15) and qd[0] == pytest.approx(0, abs=1e-15)
    qdd = np.gradient(qd, t)
    residual = qdd + 2 * lam * qd + omega0**2 * q - gamma**2 * np.sin(gamma * t)
    assert np.max(np.abs(residual[5:-5])) < 1e-5  # finite-difference accuracy, dt = 2.5e-4
    assert np.allclose(np.gradient(q, t)[5:-5], qd[5:-5], atol=1e-6)


def test_response_is_continuous_through_critical_damping():
    t = np.linspace(0, 10, 500)
    q_crit, _ = single_axis.response(omega0=3.0, lam=3.0, gamma=1.0, t=t)
    for lam in (3.0 - 1e-7, 3.0 + 1e-7):
        q, _ = single_axis.response(omega0=3.0, lam=lam, gamma=1.0, t=t)
        assert np.max(np.abs(q - q_crit)) < 1e-6


def test_steady_state_amplitude_by_hand():
    # ω₀ = 1, λ = 0.5, γ = 1: A = 1/√(0 + 1) = 1, and the lag is exactly π/2.
    assert single_axis.amplitude(1.0, 0.5, 1.0) == pytest.approx(1.0)
    assert single_axis.phase(1.0, 0.5, 1.0) == pytest.approx(np.pi / 2)
    assert single_axis.amplitude(1.0, 0.5, 1e6) == pytest.approx(1.0, rel=1e-9)  # eq (38)
    assert single_axis.amplitude(1e3, 0.5, 1.0) * 1e6 == pytest.approx(1.0, rel=1e-5)  # eq (39)


@pytest.mark.parametrize("omega0,lam", [(1.0, 0.5), (5.0, 2.5), (10.0, 5.0), (10.0, 0.5)])
def test_resonance_is_the_amplitude_maximum(omega0, lam):
    g3 = single_axis.resonance(omega0, lam)
    best = minimize_scalar(lambda g: -single_axis.amplitude(omega0, lam, g), bounds=(1e-3, 10 * g3),
                           method="bounded", options={"xatol": 1e-10})
    assert g3 == pytest.approx(best.x, rel=1e-6)


@pytest.mark.parametrize("omega0,lam", [(1.0, 2.5), (1.0, 5.0), (5.0, 5.0), (2.0, np.sqrt(2.0))])
def test_no_resonance_where_omega0_squared_at_most_two_lambda_squared(omega0, lam):
    assert single_axis.resonance(omega0, lam) is None
    gamma = np.linspace(0.01, 100, 5000)
    assert np.all(np.diff(single_axis.amplitude(omega0, lam, gamma)) > 0)  # monotone, no peak


def test_phase_lies_between_zero_and_pi():
    phi = single_axis.phase(2.0, 0.1, np.linspace(0.01, 50, 1000))
    assert np.all((phi > 0) & (phi < np.pi))
    assert np.all(np.diff(phi) > 0)


@pytest.mark.parametrize("call,name", [
    (lambda: single_axis.amplitude(omega0=-1.0, lam=0.5, gamma=1.0), "omega0"),
    (lambda: single_axis.amplitude(omega0=1.0, lam=-0.5, gamma=1.0), "lam"),
    (lambda: single_axis.response(omega0=1.0, lam=0.5, gamma=0.0, t=T), "gamma"),
    (lambda: single_axis.response(omega0=1.0, lam=0.5, gamma=1.0, t=T[::-1]), "t"),
    (lambda: single_axis.resonance(omega0="fast", lam=0.5), "omega0"),
    (lambda: forcing.sinusoidal(F=-1.0, gamma=1.0), "F"),
    (lambda: forcing.polynomial(A=0.0), "A"),
    (lambda: single_axis.simulate(omega0=1.0, lam=0.5, forcing=forcing.polynomial(A=1.0), t=T, rtol=0), "rtol"),
])
def test_bad_arguments_name_the_argument(call, name):
    with pytest.raises(ValueError, match=f"`{name}`"):
        call()


def test_integrator_failure_raises_with_the_case_named(monkeypatch):
    import mems_accel.single_axis as module

    class Failed:
        success, message, y = False, "step size became too small", np.zeros((2, 3))

    monkeypatch.setattr(module, "solve_ivp", lambda *a, **k: Failed())
    with pytest.raises(RuntimeError, match=r"omega0=2, lam=0\.5, forcing=polynomial\(A=1\)"):
        module.simulate(omega0=2.0, lam=0.5, forcing=forcing.polynomial(A=1.0), t=T)


def test_cases_integrated_together_match_the_analytic_solutions():
    cases = [(1.0, 0.5, 2.0), (5.0, 5.0, 2.5), (10.0, 0.5, 10.025)]
    runs = single_axis.simulate_many(omega0=[c[0] for c in cases], lam=[c[1] for c in cases], t=T,
                                     forcing=[forcing.sinusoidal(F=1.0, gamma=c[2]) for c in cases])
    for (w, lam, g), (qn, qdn) in zip(cases, runs):
        q, qd = single_axis.response(omega0=w, lam=lam, gamma=g, t=T)
        assert max(np.max(np.abs(q - qn)), np.max(np.abs(qd - qdn))) < 1e-8


def test_cases_of_different_lengths_are_refused():
    with pytest.raises(ValueError, match="same length"):
        single_axis.simulate_many(omega0=[1.0, 2.0], lam=[0.5], forcing=[forcing.polynomial(A=1.0)], t=T)
