"""Maximum linear operating frequency of the dual-axis accelerometer, estimated numerically.

Defined as for the single axis: with the packaging revolving, f = F cos γt, g = F sin γt,
the proof mass's steady orbit has radius R(γ), and the device reads acceleration linearly at
γ while |R ω_t²/(γ²F) − 1| ≤ E, with ω_t = √(2k/m) the translational natural frequency of
the linearised model.  γ_max is the first γ where that fails.  Each grid point (k, c) is one
workflow job; linearised, the dual axis is the single axis with ω₀ = ω_t and λ = c/m (four
dampers along the diagonals), which gives the comparison.

The workflow runs each point through :mod:`mems_accel.pipeline.sweep_point`.
"""

import math

import numpy as np
from scipy.optimize import brentq

from mems_accel import dual_axis, linearity, single_axis

F = dual_axis.REVOLUTION_X  # amplitude of the revolving packaging motion [m]


def _linear_orbit(omega_t, lam, gamma):
    """State on the linear steady orbit at t = 0: starting there leaves only nonlinear transients."""
    A = single_axis.amplitude(omega_t, lam, gamma, F=F)
    phi = single_axis.phase(omega_t, lam, gamma)
    return (A * math.cos(phi), -A * math.sin(phi), 0.0), (A * gamma * math.sin(phi), A * gamma * math.cos(phi), 0.0)


def orbit_ratio(gamma, k, c, spec, m=1.0, h=1.0, d=0.3):
    """R ω_t²/(γ²F) of the steady orbit at forcing frequency `gamma`: 1 means perfectly linear."""
    omega_t, lam = math.sqrt(2 * k / m), c / m
    period = 2 * math.pi / gamma
    settle = max(spec["settle_periods"] * period, spec["settle_decay"] / lam)
    t = np.linspace(0.0, settle + period, spec["n_t"])
    q0, qdot0 = _linear_orbit(omega_t, lam, gamma)
    run = dual_axis.simulate("revolving", t, q0=q0, qdot0=qdot0, gamma=gamma, k=k, m=m, h=h, d=d, c=c,
                             rtol=spec["rtol"], atol=spec["atol"])
    last = run.t >= settle
    radius = float(np.sqrt(np.mean(run.q[0, last] ** 2 + run.q[1, last] ** 2)))
    return radius * omega_t**2 / (gamma**2 * F), run.broken_down


def gamma_max(k, c, spec, m=1.0, h=1.0, d=0.3):
    """First γ with |ratio − 1| = E: a scan in γ/ω_t, then Brent's method on the bracket."""
    omega_t, E = math.sqrt(2 * k / m), spec["E"]
    solves = 0

    def excess(gamma):
        nonlocal solves
        solves += 1
        return abs(orbit_ratio(gamma, k, c, spec, m, h, d)[0] - 1) - E

    scan = omega_t * np.linspace(spec["scan_min"], spec["scan_max"], spec["n_scan"])
    previous = None
    for gamma in scan:
        value = excess(gamma)
        if value > 0:
            if previous is None:
                raise RuntimeError(f"k={k:g}, c={c:g}: already outside E at the lowest scanned frequency")
            root = brentq(excess, previous, gamma, xtol=spec["xtol"] * omega_t)
            return root, solves
        previous = gamma
    return None, solves  # linear over the whole scanned range


def run_point(k, c, spec):
    """Everything the sweep records for one grid point."""
    m = spec["m"]
    omega_t, lam = math.sqrt(2 * k / m), c / m
    g_dual, solves = gamma_max(k, c, spec, m=m, h=spec["h"], d=spec["d"])
    g_single = float(linearity.gamma_max_exact(omega_t, lam, spec["E"]))
    return {
        "k": k, "c": c, "E": spec["E"], "omega_t": omega_t, "lam": lam, "zeta": lam / omega_t,
        "gamma_max_dual": g_dual, "gamma_max_single": g_single,
        "relative_difference": None if g_dual is None else (g_dual - g_single) / g_single,
        "solves": solves,
    }
