"""Single-axis accelerometer: the numerical model (seed §2.2, §3.1).

The equation of motion is eq (7), q̈ + 2λq̇ + ω₀²q = −f̈, derived in
:mod:`mems_accel.derivation.single_axis`.  These functions are written in NumPy on their own;
the tests compare them with the SymPy derivation and with each other.
"""

import numpy as np
from scipy.integrate import solve_ivp

from mems_accel._validate import nonnegative, positive, times

RTOL = 1e-11  # default relative tolerance of solve_ivp [1]
ATOL = 1e-12  # default absolute tolerance [m, m/s]


def amplitude(omega0, lam, gamma, F=1.0):
    """Steady-state amplitude A(ω₀, λ; γ) of eq (27) [m], vectorised over `gamma` [rad/s]."""
    omega0, lam = positive("omega0", omega0), nonnegative("lam", lam)
    F = nonnegative("F", F)
    gamma = np.asarray(gamma, dtype=float)
    return gamma**2 * F / np.hypot(omega0**2 - gamma**2, 2 * lam * gamma)


def phase(omega0, lam, gamma):
    """Phase lag φ = arg((ω₀² − γ²) + 2iλγ) of eq (28) [rad], in [0, π] for λ ≥ 0."""
    omega0, lam = positive("omega0", omega0), nonnegative("lam", lam)
    gamma = np.asarray(gamma, dtype=float)
    return np.arctan2(2 * lam * gamma, omega0**2 - gamma**2)


def resonance(omega0, lam):
    """γ₃ = ω₀²/√(ω₀² − 2λ²) of eq (37) [rad/s], or None where ω₀² ≤ 2λ² (no peak)."""
    omega0, lam = positive("omega0", omega0), nonnegative("lam", lam)
    margin = omega0**2 - 2 * lam**2
    return omega0**2 / np.sqrt(margin) if margin > 0 else None


def steady_state(omega0, lam, gamma, t, F=1.0):
    """q_p = A sin(γt − φ) of eq (26) and its derivative, as arrays shaped like `t`."""
    A, phi = amplitude(omega0, lam, gamma, F), phase(omega0, lam, gamma)
    arg = gamma * np.asarray(t, dtype=float) - phi
    return A * np.sin(arg), A * gamma * np.cos(arg)


def _free_response(omega0, lam, t):
    """C(t), S(t) and their derivatives: e^{λt}·solutions of the homogeneous eq (7).

    C(0) = 1, Ċ(0) = 0, S(0) = 0, Ṡ(0) = 1 with C̈ = −Ω²C, Ω² = ω₀² − λ².  One form covers
    the three regimes of eq (23)–(25): cos/sin for Ω² > 0, cosh/sinh for Ω² < 0, 1 and t at
    critical damping, and sin(Ωt)/Ω loses no precision as Ω → 0.
    """
    w2 = omega0**2 - lam**2
    if w2 > 0:
        w = np.sqrt(w2)
        return np.cos(w * t), np.sin(w * t) / w, -w * np.sin(w * t), np.cos(w * t)
    if w2 < 0:
        s = np.sqrt(-w2)
        return np.cosh(s * t), np.sinh(s * t) / s, s * np.sinh(s * t), np.cosh(s * t)
    return np.ones_like(t), t, np.zeros_like(t), np.ones_like(t)


def response(omega0, lam, gamma, t, F=1.0):
    """Analytic complete solution for f₁ = F sin γt, from rest at the centroid.

    Parameters
    ----------
    omega0, lam : float
        Natural frequency ω₀ [rad/s] and damping coefficient λ [1/s].
    gamma : float
        Forcing frequency γ [rad/s].
    t : array_like, shape(n,)
        Increasing times [s], starting anywhere ≥ 0 (the solution starts at t = 0).
    F : float
        Amplitude of the packaging motion [m].

    Returns
    -------
    q, qdot : ndarray, shape(n,)
        Displacement q₁ [m] and velocity q̇₁ [m/s] of the proof mass.
    """
    gamma = positive("gamma", gamma)
    t = times("t", t)
    q_p, qd_p = steady_state(omega0, lam, gamma, t, F)
    q_p0, qd_p0 = steady_state(omega0, lam, gamma, 0.0, F)
    a, b = -q_p0, -qd_p0  # q_h(0) and q̇_h(0) that cancel the steady state at t = 0
    C, S, Cd, Sd = _free_response(omega0, lam, t)
    decay = np.exp(-lam * t)
    u = a * C + (b + lam * a) * S
    ud = a * Cd + (b + lam * a) * Sd
    return q_p + decay * u, qd_p + decay * (ud - lam * u)


def simulate(omega0, lam, forcing, t, rtol=RTOL, atol=ATOL):
    """Numerical solution of eq (7) from rest, for a :class:`mems_accel.forcing.Forcing`.

    Returns ``(q, qdot)``, arrays shaped like `t`.  Raises RuntimeError naming the case if
    the integrator fails: a truncated trajectory is never returned.
    """
    (q, qdot), = simulate_many([omega0], [lam], [forcing], t, rtol=rtol, atol=atol)
    return q, qdot


def simulate_many(omega0, lam, forcing, t, rtol=RTOL, atol=ATOL):
    """Several cases of eq (7) from rest, integrated together as one system.

    One integration of all cases takes about as many steps as the hardest case alone, so a
    figure's worth of cases costs little more than one.  The step-size control sees every
    case, so each is integrated at least as accurately as it would be by itself.

    Parameters
    ----------
    omega0, lam : sequence of float, length n
        Natural frequency [rad/s] and damping coefficient [1/s] of each case.
    forcing : sequence of Forcing, length n
    t : array_like, shape(m,)

    Returns
    -------
    list of (q, qdot)
        One pair of arrays, shape(m,), per case.
    """
    omega0 = np.array([positive("omega0", w) for w in omega0])
    lam = np.array([nonnegative("lam", v) for v in lam])
    rtol, atol = positive("rtol", rtol), positive("atol", atol)
    t = times("t", t)
    n = omega0.size
    if not (lam.size == n == len(forcing)):
        raise ValueError("`omega0`, `lam` and `forcing` must have the same length")
    accelerations = [f.fddot_scalar for f in forcing]

    def rhs(time, x):
        q, qd = x[:n], x[n:]
        base = np.array([a(time) for a in accelerations])
        return np.concatenate([qd, -2 * lam * qd - omega0**2 * q - base])

    sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(2 * n), method="DOP853", t_eval=t, rtol=rtol, atol=atol)
    if not sol.success or sol.y.shape[1] != t.size:
        cases = "; ".join(f"omega0={w:g}, lam={v:g}, forcing={f.label}" for w, v, f in zip(omega0, lam, forcing))
        raise RuntimeError(f"single-axis integration failed for {cases}: {sol.message}")
    return [(sol.y[i], sol.y[n + i]) for i in range(n)]
