"""Maximum linear operating frequency of the dual-axis accelerometer, estimated numerically.

Defined as for the single axis: with the packaging revolving, f = F cos γt, g = F sin γt,
the proof mass's steady orbit has radius R(γ), and the device reads acceleration linearly at
γ while |R ω_t²/(γ²F) − 1| ≤ E, with ω_t = √(2k/m) the translational natural frequency of
the linearised model.  γ_max is the first γ where that fails.  Linearised, the dual axis is
the single axis with ω₀ = ω_t and λ = c/m (four dampers along the diagonals), so as F → 0
γ_max tends to the single axis's value; at finite F/h the excursions are nonlinear.

A grid point is a device, :class:`mems_accel.device.DualAxisDevice` (its k and c the point's,
its m, h, d the configured device's), revolving at the amplitude F.  As before the device was a
record, the point may also be given as ``(k, c, F, spec)`` positionally, ``m``, ``h``, ``d``
following them or by name.

Every solve records whether the model stayed physical (no proof-mass vertex outside the
packaging, no spring through zero length): a γ_max found on a broken-down orbit is not a
device result.  Each grid point (k, c, F) is one workflow job, run through
:mod:`mems_accel.pipeline.sweep_point`.
"""

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from mems_accel import _validate, dual_axis, linearity, records, single_axis
from mems_accel.device import SOURCE_DEVICE, DualAxisDevice, translational_frequency
from mems_accel.dual_axis import InitialState
from mems_accel.packaging import PackagingMotion

# What each function reads from `spec`, and the check each value must pass.  The values are
# checked, not replaced: a count stays an int, a float the same float.
_SPEC = {
    "settle_periods": _validate.nonnegative,
    "settle_decay": _validate.nonnegative,
    "n_t": lambda name, value: _validate.count(name, value, minimum=2),
    "rtol": _validate.positive,
    "atol": _validate.positive,
    "E": _validate.fraction,
    "scan_min": _validate.positive,
    "scan_max": _validate.positive,
    "n_scan": lambda name, value: _validate.count(name, value, minimum=2),
    "xtol": _validate.positive,
    "window_delays": lambda name, value: _validate.count(name, value, minimum=0),
}
_ORBIT_KEYS = ("settle_periods", "settle_decay", "n_t", "rtol", "atol")
_SCAN_KEYS = (*_ORBIT_KEYS, "E", "scan_min", "scan_max", "n_scan", "xtol")
_POINT_KEYS = (*_SCAN_KEYS, "window_delays")


def _check_spec(spec, needs):
    """Check that `spec` has the keys `needs` and that each value is a valid number."""
    _validate.keys("spec", spec, needs)
    for key in needs:
        _SPEC[key](f"spec['{key}']", spec[key])
    if "scan_max" in needs and not spec["scan_max"] > spec["scan_min"]:
        raise ValueError("`spec['scan_max']` must exceed `spec['scan_min']`")
    return spec


# The sweep's functions before the device was a record: their point, in its old order.
_OLD_ORDER = ("k", "c", "F", "spec", "m", "h", "d")


def _point(where, args, keywords):
    """The grid point (device, F, spec) of a call, its positional `args` being (device, F,
    spec, *old) in the new form, the old form's (k, c, F, spec, m, h, d) otherwise."""
    device, F, spec, *old = args
    if not old and (device is None or isinstance(device, DualAxisDevice)):
        (device,) = records.bind(where, keywords, device=(device, SOURCE_DEVICE))
    else:  # the old positional form: (k, c, F, spec, m, h, d) arrived as (device, F, spec, …)
        named = records.positional(where, _OLD_ORDER, (device, F, spec, *old), keywords)
        F, spec = named.pop("F", None), named.pop("spec", None)
        (device,) = records.bind(where, named, device=(None, SOURCE_DEVICE))
    _check_point(device, F)
    return device, F, spec


def _check_point(device, F):
    """Check the design point: k, F > 0 and c > 0 (the settling wait is 1/λ); one spring
    constant for all four springs."""
    for name, value in (("k", device.k), ("c", device.c), ("F", F)):
        _validate.positive(name, value)


def _linear_orbit(omega_t, lam, gamma, F):
    """State on the linear steady orbit at t = 0: from there only nonlinear transients remain."""
    A = single_axis.amplitude(omega_t, lam, gamma, F=F)
    phi = single_axis.phase(omega_t, lam, gamma)
    q0 = (A * math.cos(phi), -A * math.sin(phi), 0.0)
    return q0, (A * gamma * math.sin(phi), A * gamma * math.cos(phi), 0.0)


class OrbitSolve(NamedTuple):
    """One steady-orbit solve: ratio R ω_t²/(γ²F) [1], breakdown flag, largest |q₃| [rad],
    and the change of q₃ over the measured period [rad]."""

    ratio: float
    broken_down: bool
    max_rotation: float
    rotation_drift: float


def orbit_ratio(gamma, device=None, F=None, spec=None, *old, **keywords):
    """R ω_t²/(γ²F) of the steady orbit at forcing frequency `gamma` [rad/s].

    Parameterisation: the dual axis's k, m, c; ω_t = √(2k/m), λ = c/m, ζ = λ/ω_t.

    The run starts on the linearised steady orbit (:func:`_linear_orbit`), waits ``settle``,
    the longer of ``settle_periods`` periods and ``settle_decay`` decay times 1/λ, and takes
    R as the RMS distance from the packaging's centre over the one period after it.

    Parameters
    ----------
    gamma : float
        Forcing frequency [rad/s].
    device : DualAxisDevice
        The device at the grid point: one spring constant k [N/m] and damping c > 0 of each
        spring [N s/m].  Or, the old way, k, then c, F and spec (module docstring).
    F : float
        Revolution amplitude [m].
    spec : dict
        The sweep section of the config (``settle_periods``, ``settle_decay``, ``n_t``,
        ``rtol``, ``atol``).

    Returns
    -------
    OrbitSolve
        ``ratio`` (1 means perfectly linear), ``broken_down`` (the model left its physical
        range somewhere along the run), ``max_rotation``, the largest |q₃| [rad] over the run,
        and ``rotation_drift``, |q₃(settle + period) − q₃(settle)| [rad]: zero on a periodic
        orbit, so it is what the rotation has not settled.  The rotation has no linear
        stiffness or damping, so even a small drive turns the mass and nothing makes it stop.
    """
    device, F, spec = _point("orbit_ratio", (device, F, spec, *old), keywords)
    _validate.positive("gamma", gamma)
    _check_spec(spec, _ORBIT_KEYS)
    return _orbit(gamma, device, F, spec, 0)


def _run(gamma, device, F, spec, periods):
    """The run of :func:`orbit_ratio` at `gamma`, on to `periods` periods after its settling
    time and sampled as finely; the run, the settling time, the period."""
    omega_t, lam = translational_frequency(device.k, device.m), device.c / device.m
    period = 2 * math.pi / gamma
    settle = max(spec["settle_periods"] * period, spec["settle_decay"] / lam)
    n_t = round((spec["n_t"] - 1) * (settle + periods * period) / (settle + period)) + 1
    run = dual_axis.simulate(
        PackagingMotion("revolving", gamma, F),
        np.linspace(0.0, settle + periods * period, n_t),
        InitialState(*_linear_orbit(omega_t, lam, gamma, F)),
        device=device,
        # atol in proportion to F: the orbit's size scales with the drive.
        tolerances=records.Tolerances(spec["rtol"], spec["atol"] * F),
    )
    return run, settle, period


def _ratio(run, window, gamma, device, F):
    """R ω_t²/(γ²F), R the RMS distance from the packaging's centre over the times `window`,
    (start, end)."""
    window = (run.t >= window[0]) & (run.t <= window[1])
    radius = float(np.sqrt(np.mean(run.q[0, window] ** 2 + run.q[1, window] ** 2)))
    return radius * translational_frequency(device.k, device.m) ** 2 / (gamma**2 * F)


def _orbit(gamma, device, F, spec, delay):
    """The :class:`OrbitSolve` of :func:`orbit_ratio`, measured `delay` periods later than
    it (delay 0 is the sweep's own measurement)."""
    run, settle, period = _run(gamma, device, F, spec, delay + 1)
    start = settle + delay * period
    ratio = _ratio(run, (start, start + period), gamma, device, F)
    # start falls between samples: q₃ there by interpolation (q₃ is smooth on that scale)
    drift = abs(float(run.q[2, -1] - np.interp(start, run.t, run.q[2])))
    return OrbitSolve(ratio, run.broken_down, float(np.max(np.abs(run.q[2]))), drift)


def _later(found, device, F, spec):
    """γ_max as the search would find it with every orbit measured 1, …, ``window_delays``
    periods later, to first order: one run at γ_max measured over each later period, each
    window's change of |ratio − 1| moved onto γ along the secant of |ratio − 1| through the
    solves nearest γ_max on either side.  A search per window would cost as much as the
    sweep itself, each time; tests/test_sweep.py checks the two against each other."""
    n = spec["window_delays"]
    if found.gamma_max is None or n == 0:
        return [None] * n
    g0 = found.gamma_max
    run, settle, period = _run(g0, device, F, spec, n + 1)
    excess = [
        abs(_ratio(run, (settle + j * period, settle + (j + 1) * period), g0, device, F) - 1)
        for j in range(n + 1)
    ]
    (g_lo, lo), (g_hi, hi) = (
        max((g, s) for g, s in found.solves if g < g0),
        min((g, s) for g, s in found.solves if g > g0),
    )
    slope = (abs(hi.ratio - 1) - abs(lo.ratio - 1)) / (g_hi - g_lo)
    return [g0 - (e - excess[0]) / slope for e in excess[1:]]


@dataclass(frozen=True)
class GammaMax:
    """γ_max of one grid point and the record of every solve that found it.

    Attributes
    ----------
    gamma_max : float or None
        [rad/s]; None if the orbit stayed within E over the whole scan, or if it was already
        outside E at the lowest scanned frequency.
    physical : bool
        No solve at γ ≤ γ_max broke down, the one at γ_max included (below the scan: the
        solve at `upper_bound` did not break down).
    solves : tuple of (float, OrbitSolve)
        (γ [rad/s], its solve) for each solve, in order.
    upper_bound : float or None
        Where the orbit was already outside E at the lowest scanned frequency, that frequency
        [rad/s]: γ_max lies below it (the ratio tends to 1 as γ → 0, so the band is left
        somewhere beneath).  A result of the design, e.g. of heavy damping, not a failure.
    """

    gamma_max: float | None
    physical: bool
    solves: tuple
    upper_bound: float | None = None

    @property
    def outside_at_scan_min(self):
        """The orbit left E below the scanned range: only :attr:`upper_bound` is known."""
        return self.upper_bound is not None


def gamma_max(device=None, F=None, spec=None, *old, **keywords):
    """First γ with |ratio − 1| = E: a scan in γ/ω_t, then Brent's method on the bracket.

    Parameterisation: the dual axis's k, m, c; ω_t = √(2k/m), λ = c/m, ζ = λ/ω_t.

    `device` and `F` are the grid point, as for :func:`orbit_ratio`; `spec` the sweep section
    of the config (``E``, ``scan_min``, ``scan_max``, ``n_scan``, ``xtol`` and those of
    :func:`orbit_ratio`).  Returns a :class:`GammaMax`.
    """
    device, F, spec = _point("gamma_max", (device, F, spec, *old), keywords)
    _check_spec(spec, _SCAN_KEYS)
    return _search(device, F, spec, 0)


def _search(device, F, spec, delay):
    """The :class:`GammaMax` of :func:`gamma_max`, each orbit measured `delay` periods later."""
    omega_t, E = translational_frequency(device.k, device.m), spec["E"]
    solved = {}  # γ → its solve, in the order solved

    def excess(gamma):
        # Brent's method starts from the bracket's ends, which the scan has solved already.
        gamma = float(gamma)
        if gamma not in solved:
            solved[gamma] = _orbit(gamma, device, F, spec, delay)
        return abs(solved[gamma].ratio - 1) - E

    scan = omega_t * np.linspace(spec["scan_min"], spec["scan_max"], spec["n_scan"])
    previous = None
    for gamma in scan:
        if excess(gamma) > 0:
            if previous is None:  # γ_max is below the scan: a bound, not a bracket
                physical = not solved[float(gamma)].broken_down
                return GammaMax(None, physical, tuple(solved.items()), upper_bound=float(gamma))
            root = brentq(excess, previous, gamma, xtol=spec["xtol"] * omega_t)
            excess(root)  # the breakdown flag at γ_max itself
            physical = not any(s.broken_down for g, s in solved.items() if g <= root)
            return GammaMax(float(root), physical, tuple(solved.items()))
        previous = gamma
    return GammaMax(None, not any(s.broken_down for s in solved.values()), tuple(solved.items()))


def _at_gamma_max(found):
    """The solve at γ_max itself (Brent's last), or None where γ_max was not found."""
    if found.gamma_max is None:
        return None
    return next(s for g, s in found.solves if g == found.gamma_max)


def run_point(device=None, F=None, spec=None, *old, **keywords):
    """Everything the sweep records for one grid point: the device (its k [N/m] and c [N s/m]
    the point's) revolving at the amplitude `F` [m], as for :func:`orbit_ratio`.

    Parameterisation: the dual axis's k, m, c; ω_t = √(2k/m), λ = c/m, ζ = λ/ω_t.

    Beside γ_max: the rotation at γ_max (``rotation_at_gamma_max``, its largest |q₃| [rad],
    and ``rotation_drift_at_gamma_max``, see :class:`OrbitSolve`), and ``gamma_max_later``,
    γ_max [rad/s] as the search would find it with every orbit measured 1, 2, …,
    ``spec['window_delays']`` periods later (:func:`_later`; None where not found): on a
    settled orbit they are γ_max again, so their spread is what γ_max owes to when the radius
    is measured.
    """
    device, F, spec = _point("run_point", (device, F, spec, *old), keywords)
    _check_spec(spec, _POINT_KEYS)
    k, c, h = device.k, device.c, device.h
    omega_t, lam = translational_frequency(k, device.m), c / device.m
    found = _search(device, F, spec, 0)
    later = _later(found, device, F, spec)
    g_dual, g_single = found.gamma_max, float(linearity.gamma_max_exact(omega_t, lam, spec["E"]))
    at_max = _at_gamma_max(found)
    return {
        "k": k,
        "c": c,
        "F": F,
        "F_over_h": F / h,
        "E": spec["E"],
        "omega_t": omega_t,
        "lam": lam,
        "zeta": lam / omega_t,
        "gamma_max_dual": g_dual,
        "gamma_max_single": g_single,
        "relative_difference": None if g_dual is None else (g_dual - g_single) / g_single,
        "outside_at_scan_min": found.outside_at_scan_min,
        "gamma_max_upper_bound": found.upper_bound,
        "physical": found.physical,
        "max_rotation": max(s.max_rotation for g, s in found.solves if g <= (g_dual or math.inf)),
        "rotation_at_gamma_max": None if at_max is None else at_max.max_rotation,
        "rotation_drift_at_gamma_max": None if at_max is None else at_max.rotation_drift,
        "gamma_max_later": later,
        # the orbit's radius relative to the packaging at γ_max, R/h = ratio·(γ/ω_t)²·F/h
        "swing_over_h": None if at_max is None else at_max.ratio * (g_dual / omega_t) ** 2 * F / h,
        "solves": [{"gamma": g, **s._asdict()} for g, s in found.solves],
    }
