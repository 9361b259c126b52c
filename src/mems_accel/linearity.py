"""Maximum linear operating frequency of the single-axis accelerometer, exactly.

The accelerometer reads the packaging acceleration through A ω0² ≈ γ² F (seed eq 41).  With

    r(γ) = A ω0² / (γ² F) = ω0² / √D,   D = (ω0² − γ²)² + (2λγ)²,

it operates linearly at γ when |r(γ) − 1| ≤ E (seed eq 42).  ``γ_max`` here is the end of the
first linear interval: the smallest γ > 0 beyond which |r − 1| exceeds E.  In the dimensionless
variables ζ = λ/ω0, y = (γ/ω0)²,

    D/ω0⁴ = y² + β y + 1,   β = 4ζ² − 2,

so r = 1 ± E is the quadratic y² + β y + 1 − (1 ± E)⁻² = 0, solved in closed form here; the
seed's series (eq 45–46) and an independent bracketing root-finder are provided for comparison.

Two facts organise everything below:

* r rises from 1 to its peak r_max = 1/(2ζ√(1 − ζ²)) at y = 1 − 2ζ² (only when 2ζ² < 1), then
  falls to 0.  The 1 − E crossing therefore always exists and is unique; the 1 + E crossings
  exist only when r_max > 1 + E, and then come first.
* The binding side is +E (response overshoots) for ζ < ζ_opt and −E (falls short) for
  ζ ≥ ζ_opt, where r_max(ζ_opt) = 1 + E.  γ_max grows with ζ below ζ_opt, jumps up at ζ_opt and
  falls above it, so ζ_opt maximises γ_max — contrary to the seed's "more damping lowers γ_max".

A peak that touches 1 + E (tangent) does not end the linear interval: |r − 1| ≤ E still holds
there.  Peaks within ``PEAK_RTOL`` of 1 + E count as touching, so rounding cannot flip the result.
"""

from itertools import product
from typing import NamedTuple

import numpy as np
from scipy import optimize

# A resonance peak must exceed 1 + E by more than this relative amount to end the linear
# interval.  It sits well above rounding of D (~1e-16) and far below any physical tolerance.
PEAK_RTOL = 1e-12
BUTTERWORTH_ZETA = float(1 / np.sqrt(2))  # ζ of the maximally flat response, r = 1/√(1 + (γ/ω0)⁴)
SIDE_LABELS = {1: "+E", -1: "-E"}  # +E: response overshoots 1 + E; −E: falls below 1 − E


# --- validation ---------------------------------------------------------------------------


def _first_bad(value, ok):
    """The first entry of `value` where `ok` is False, as a Python scalar."""
    return np.asarray(value)[~np.asarray(ok)].flat[0].item()


def _check(name, value, ok, requirement):
    """Raise ValueError naming `name` unless `ok` holds everywhere."""
    if not np.all(ok):
        raise ValueError(f"`{name}` {requirement}, got {_first_bad(value, ok)}")


def validate(omega0=1.0, lam=0.0, E=0.5):
    """Check ω0 > 0, λ ≥ 0 and 0 < E < 1 (all finite); return them as float arrays.

    Parameters
    ----------
    omega0, lam, E : array_like
        Natural frequency (rad/s), damping coefficient λ = c/(2m) (1/s), tolerance (1).

    Returns
    -------
    tuple of ndarray
        The three arguments as float arrays, not yet broadcast.
    """
    omega0, lam, E = (np.asarray(v, dtype=float) for v in (omega0, lam, E))
    _check("omega0", omega0, np.isfinite(omega0) & (omega0 > 0), "must be positive and finite")
    _check("lam", lam, np.isfinite(lam) & (lam >= 0), "must be non-negative and finite")
    # E = 0 leaves no linear range; E ≥ 1 makes the 1 − E side unreachable (r > 0 always).
    _check("E", E, (E > 0) & (E < 1), "must lie in (0, 1)")
    return omega0, lam, E


def _scalar_or_array(x):
    """Return 0-d results as Python floats, others unchanged."""
    return x.item() if np.ndim(x) == 0 else x


# --- the response ratio -------------------------------------------------------------------


def response_ratio(gamma, omega0, lam):
    """r(γ) = A ω0² / (γ² F), from the full amplitude (seed eq 27).

    Parameters
    ----------
    gamma, omega0, lam : array_like
        Forcing frequency, natural frequency, damping coefficient; broadcast together.

    Returns
    -------
    float or ndarray
        r, broadcast shape of the inputs; r − 1 is the signed relative error of eq 41.
    """
    gamma, omega0, lam = (np.asarray(v, dtype=float) for v in (gamma, omega0, lam))
    d = (omega0**2 - gamma**2) ** 2 + (2 * lam * gamma) ** 2
    with np.errstate(divide="ignore"):  # r = inf at undamped resonance, as it should be
        return _scalar_or_array(omega0**2 / np.sqrt(d))


def peak_ratio(zeta):
    """r_max = 1/(2ζ√(1 − ζ²)) for 2ζ² < 1; 1 (the value at γ = 0) otherwise.

    Parameters
    ----------
    zeta : array_like
        Damping ratio λ/ω0.

    Returns
    -------
    float or ndarray
        Peak of r over γ > 0 (inf at ζ = 0), same shape as `zeta`.
    """
    zeta = np.asarray(zeta, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = 1 / (2 * zeta * np.sqrt(1 - zeta**2))
    return _scalar_or_array(np.where(2 * zeta**2 < 1, r, 1.0))


# --- exact γ_max from the two quadratics --------------------------------------------------


def _overshoot_root(beta, E):
    """Smaller root y of y² + βy + C₊ = 0, C₊ = 1 − (1+E)⁻² > 0; nan without a real excursion.

    The excursion above 1 + E lies between the two positive roots, which exist only for β < 0.
    Their discriminant is 4(c₊ − D_min), c₊ = (1+E)⁻², so the PEAK_RTOL test compares it with
    8 c₊ PEAK_RTOL (r_max/(1+E) − 1 ≈ (c₊ − D_min)/(2c₊)).
    """
    c = E * (2 + E) / (1 + E) ** 2  # C₊ without the cancellation of 1 − (1+E)⁻²
    disc = beta**2 - 4 * c
    real = (beta < 0) & (disc > 8 * PEAK_RTOL / (1 + E) ** 2)
    with np.errstate(invalid="ignore"):
        y = 2 * c / (-beta + np.sqrt(disc))  # = (−β − √disc)/2, without cancellation
    return np.where(real, y, np.nan)


def _shortfall_root(beta, E):
    """The one positive root y of y² + βy + C₋ = 0, C₋ = 1 − (1−E)⁻² < 0."""
    c = -E * (2 - E) / (1 - E) ** 2
    s = np.sqrt(beta**2 - 4 * c)
    # (−β + s)/2 cancels for β > 0; the conjugate form −2C₋/(β + s) cancels for β < 0.
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(beta >= 0, -2 * c / (beta + s), (-beta + s) / 2)


def _g_max(zeta, E):
    """γ_max/ω0 and binding side (+1 or −1) for damping ratio `zeta`, tolerance `E`."""
    beta = 4 * zeta**2 - 2
    y_over = _overshoot_root(beta, E)
    over = np.isfinite(y_over)  # the overshoot roots precede the shortfall root when present
    y = np.where(over, y_over, _shortfall_root(beta, E))
    return np.sqrt(y), np.where(over, 1, -1)


def gamma_max_exact(omega0, lam, E, *, return_side=False):
    """First γ > 0 at which the response leaves |r(γ) − 1| ≤ E, from the full amplitude.

    Solved exactly: r = 1 ± E ⇔ D(γ²) = ω0⁴/(1 ± E)², a quadratic in γ²; the smallest positive
    root over both sides is taken, a tangent peak not counting as leaving (see module notes).

    Parameters
    ----------
    omega0, lam, E : array_like
        Natural frequency (> 0), damping coefficient (≥ 0), tolerance in (0, 1); broadcast.
    return_side : bool, optional
        Also return which side binds.

    Returns
    -------
    gamma_max : float or ndarray
        Broadcast shape of the inputs, same unit as `omega0`.
    side : int or ndarray of int, optional
        +1 where the response first overshoots 1 + E, −1 where it first falls below 1 − E.
    """
    omega0, lam, E = np.broadcast_arrays(*validate(omega0, lam, E))
    g, side = _g_max(lam / omega0, E)
    gamma = _scalar_or_array(omega0 * g)
    return (gamma, _scalar_or_array(side)) if return_side else gamma


def binding_side(omega0, lam, E):
    """+1 where the response overshoots first (ζ < ζ_opt), −1 where it falls short first.

    Parameters and broadcasting as for :func:`gamma_max_exact`.
    """
    return gamma_max_exact(omega0, lam, E, return_side=True)[1]


# --- independent check: bracketing root-finder --------------------------------------------


def _scan_grid(omega0, zeta, E, n, refine_peak):
    """Log-spaced γ grid that surely starts inside and ends outside the linear band.

    At γ/ω0 ≥ √(2 + 1/(1−E)) one has D ≥ (γ² − ω0²)² ≥ ω0⁴/(1−E)², hence r ≤ 1 − E.
    """
    g_lo = 1e-6 * min(1.0, 1 / zeta) if zeta > 0 else 1e-6
    grid = np.geomspace(g_lo, 1.01 * np.sqrt(2 + 1 / (1 - E)), n)
    if refine_peak and 2 * zeta**2 < 1:
        # r peaks at y = 1 − 2ζ² (the minimum of D; not eq 37's amplitude peak).  The peak
        # itself is on the grid, so any excursion above 1 + E, however narrow, is sampled.
        g_peak = np.sqrt(1 - 2 * zeta**2)
        grid = np.union1d(grid, g_peak * (1 + np.linspace(-1e-3, 1e-3, 201)))
    return omega0 * grid


def gamma_max_scan(omega0, lam, E, *, n=4000, refine_peak=True, xtol=1e-14):
    """γ_max by a dense scan of |r − 1| − E and `scipy.optimize.brentq`, for cross-checks.

    Independent of the quadratics: it evaluates seed eq 27 directly and brackets the first
    sample where |r − 1| > E.

    Parameters
    ----------
    omega0, lam, E : float
        Scalars, as for :func:`gamma_max_exact`.
    n : int, optional
        Number of log-spaced samples of γ/ω0 in (1e-6, ≈1.8].
    refine_peak : bool, optional
        Add the peak of r and 201 samples within ±0.1 % of it (disable to see what is missed).
    xtol : float, optional
        Absolute tolerance passed to `brentq` (scaled by ω0).

    Returns
    -------
    gamma_max : float
    side : int
        +1 if r − 1 > 0 at the crossing, else −1.
    """
    omega0, lam, E = (float(v) for v in validate(omega0, lam, E))

    def excess(g):
        return abs(response_ratio(g, omega0, lam) - 1) - E

    grid = _scan_grid(omega0, lam / omega0, E, n, refine_peak)
    f = np.abs(response_ratio(grid, omega0, lam) - 1) - E
    if f[0] > 0:
        raise RuntimeError("scan starts outside the linear band; lower the grid's start")
    k = np.argmax(f > 0)  # first sample outside; one exists since r(grid[-1]) ≤ 1 − E
    root = optimize.brentq(excess, grid[k - 1], grid[k], xtol=xtol * omega0, rtol=1e-15)
    return root, int(np.sign(response_ratio(root, omega0, lam) - 1))


# --- approximations -----------------------------------------------------------------------


def gamma_max_series(omega0, lam, E):
    """Seed eq 45 bound (E for the misprinted N): ω0² √(E/(ω0² − 2λ²)).

    Parameters
    ----------
    omega0, lam, E : array_like
        As for :func:`gamma_max_exact`; broadcast.

    Returns
    -------
    float or ndarray
        nan where ω0² ≤ 2λ² (the γ² coefficient of the series is not positive there).
    """
    omega0, lam, E = np.broadcast_arrays(*validate(omega0, lam, E))
    a = omega0**2 - 2 * lam**2
    with np.errstate(divide="ignore", invalid="ignore"):
        g = omega0**2 * np.sqrt(E / a)
    return _scalar_or_array(np.where(a > 0, g, np.nan))


def gamma_max_small_damping(omega0, E):
    """Seed eq 46 (E for N): ω0 √E, the λ ≪ ω0 limit of :func:`gamma_max_series`."""
    omega0, _, E = np.broadcast_arrays(*validate(omega0, 0.0, E))
    return _scalar_or_array(omega0 * np.sqrt(E))


# --- optimal damping ----------------------------------------------------------------------


class OptimalDamping(NamedTuple):
    """Result of :func:`optimal_damping_ratio`; frequencies are in units of ω0."""

    E: float
    zeta: float  # ζ_opt: r_max(ζ_opt) = 1 + E
    gamma_max_over_omega0: float  # γ_max/ω0 at ζ_opt, the maximum over ζ
    zeta_butterworth: float  # 1/√2
    gamma_max_over_omega0_butterworth: float  # ((1 − E)⁻² − 1)^(1/4)


def optimal_damping_ratio_closed_form(E):
    """ζ_opt solving 2ζ√(1 − ζ²) = 1/(1 + E) with ζ < 1/√2: ζ² = (1 − √(1 − (1+E)⁻²))/2."""
    E = validate(E=E)[2]
    return _scalar_or_array(np.sqrt((1 - np.sqrt(1 - (1 + E) ** -2)) / 2))


def optimal_damping_ratio(E, *, xtol=1e-15):
    """Damping ratio ζ = λ/ω0 that maximises γ_max/ω0 for tolerance `E`, found numerically.

    γ_max/ω0 increases with ζ while the overshoot side binds, jumps up where the binding side
    switches to −E, and decreases after.  So ζ_opt is the switch, found by bisecting the binding
    side of :func:`gamma_max_exact` (not the closed form).  Because a tangent peak does not end
    the linear interval, γ_max is continuous from above at ζ_opt and the maximum is attained
    there; just below ζ_opt γ_max drops to the peak location √(1 − 2ζ²) ω0.

    Parameters
    ----------
    E : float
        Tolerance in (0, 1).
    xtol : float, optional
        Width of the final bisection bracket in ζ.

    Returns
    -------
    OptimalDamping
        ζ_opt (upper end of the bracket, on the −E side) and γ_max/ω0 there, with the
        Butterworth ζ = 1/√2 and its γ_max/ω0 for comparison.
    """
    E = float(validate(E=E)[2])
    lo, hi = 0.0, BUTTERWORTH_ZETA  # side is +1 at ζ = 0 and −1 at ζ = 1/√2 (no peak)
    while hi - lo > xtol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if binding_side(1.0, mid, E) == 1 else (lo, mid)
    return OptimalDamping(
        E=E,
        zeta=float(hi),
        gamma_max_over_omega0=gamma_max_exact(1.0, hi, E),
        zeta_butterworth=BUTTERWORTH_ZETA,
        gamma_max_over_omega0_butterworth=gamma_max_exact(1.0, BUTTERWORTH_ZETA, E),
    )


# --- sensitivity to damping ---------------------------------------------------------------


def log_slope_damping(zeta, E):
    """d ln γ_max / d ln λ at fixed ω0 and E (equal to d ln(γ_max/ω0) / d ln ζ).

    Differentiating y² + βy + C = 0 (β = 4ζ² − 2) gives dy/dζ = −8ζy/(2y + β), hence
    −4ζ²/(2y + β); 2y + β = −√disc on the +E side (slope > 0) and +√disc on the −E side
    (slope < 0, → −1 as ζ → ∞, i.e. γ_max ∝ 1/λ only for heavy over-damping).

    Parameters
    ----------
    zeta, E : array_like
        Damping ratio (≥ 0) and tolerance in (0, 1); broadcast.

    Returns
    -------
    float or ndarray
        Broadcast shape; infinite at ζ_opt from below, where γ_max jumps.
    """
    zeta = np.asarray(zeta, dtype=float)
    _check("zeta", zeta, np.isfinite(zeta) & (zeta >= 0), "must be non-negative and finite")
    zeta, E = np.broadcast_arrays(zeta, validate(E=E)[2])
    g, _ = _g_max(zeta, E)
    with np.errstate(divide="ignore"):
        return _scalar_or_array(-4 * zeta**2 / (2 * g**2 + 4 * zeta**2 - 2))


def damping_findings(E, zeta=None):
    """The seed's damping claims tested against the exact γ_max, as data.

    Parameters
    ----------
    E : float
        Tolerance in (0, 1).
    zeta : array_like, shape(n,), optional
        Damping ratios to sample; default 400 log-spaced in [1e-3, 1e3].

    Returns
    -------
    dict
        ``zeta_opt``; the range of d ln γ_max/d ln λ below and above ζ_opt
        (``slope_below``, ``slope_above``, each ``(min, max)``); ``increases_below_zeta_opt``
        and ``decreases_above_zeta_opt`` (bools); ``slope_at_largest_zeta`` (→ −1);
        ``more_damping_lowers_gamma_max`` and ``gamma_max_proportional_to_inverse_lambda``,
        each True only if it holds at every sampled ζ; and ``omega0_slope_below``, the range of
        d ln γ_max/d ln ω0 = 1 − slope at fixed λ (the seed's §5 "raising ω0 raises γ_max").
    """
    zeta = np.geomspace(1e-3, 1e3, 400) if zeta is None else np.asarray(zeta, dtype=float)
    opt = optimal_damping_ratio(E)
    s = log_slope_damping(zeta, E)
    below, above = s[zeta < opt.zeta], s[zeta >= opt.zeta]
    return {
        "E": float(E),
        "zeta_opt": opt.zeta,
        "gamma_max_over_omega0_at_zeta_opt": opt.gamma_max_over_omega0,
        "slope_below": (float(below.min()), float(below.max())),
        "slope_above": (float(above.min()), float(above.max())),
        "increases_below_zeta_opt": bool(np.all(below > 0)),
        "decreases_above_zeta_opt": bool(np.all(above < 0)),
        "slope_at_largest_zeta": float(s[-1]),
        "more_damping_lowers_gamma_max": bool(np.all(s < 0)),
        "gamma_max_proportional_to_inverse_lambda": bool(np.allclose(s, -1, atol=1e-2)),
        "omega0_slope_below": (float(1 - below.max()), float(1 - below.min())),
    }


# --- tables and maps for the report -------------------------------------------------------


def _relative_error(approx, exact):
    """(approx − exact)/exact; nan propagates where the approximation does not apply."""
    return (approx - exact) / exact


def comparison_table(omega0, lam, E):
    """Exact γ_max against the seed's two approximations, one row per (ω0, λ, E).

    Parameters
    ----------
    omega0, lam, E : sequence of float
        Values combined as a Cartesian product, in that nesting order.

    Returns
    -------
    list of dict
        Keys ``omega0``, ``lam``, ``E``, ``zeta``, ``gamma_max_exact``, ``gamma_max_series``,
        ``gamma_max_small_damping``, ``rel_err_series``, ``rel_err_small_damping``, ``side``
        ("+E" or "-E") and ``series_applicable``; series entries are nan where ω0² ≤ 2λ².
    """
    rows = []
    for w, l, e in product(omega0, lam, E):
        exact, side = gamma_max_exact(w, l, e, return_side=True)
        series, small = gamma_max_series(w, l, e), gamma_max_small_damping(w, e)
        rows.append({
            "omega0": float(w), "lam": float(l), "E": float(e), "zeta": l / w,
            "gamma_max_exact": exact,
            "gamma_max_series": series,
            "gamma_max_small_damping": small,
            "rel_err_series": _relative_error(series, exact),
            "rel_err_small_damping": _relative_error(small, exact),
            "side": SIDE_LABELS[side],
            "series_applicable": bool(w**2 > 2 * l**2),
        })  # fmt: skip
    return rows


def gamma_max_map(zeta, E):
    """γ_max/ω0 and the binding side over a (E, ζ) grid.

    Parameters
    ----------
    zeta : array_like, shape(n,)
        Damping ratios λ/ω0 (≥ 0).
    E : array_like, shape(m,)
        Tolerances in (0, 1).

    Returns
    -------
    dict
        ``zeta`` shape(n,), ``E`` shape(m,), ``gamma_max_over_omega0`` shape(m, n), ``side``
        shape(m, n) (+1/−1), ``series_over_omega0`` shape(m, n) (nan for 2ζ² ≥ 1) and
        ``zeta_opt`` shape(m,) from the closed form.
    """
    zeta, E = np.asarray(zeta, dtype=float), np.asarray(E, dtype=float)
    g, side = gamma_max_exact(1.0, zeta[None, :], E[:, None], return_side=True)
    return {
        "zeta": zeta,
        "E": E,
        "gamma_max_over_omega0": g,
        "side": side,
        "series_over_omega0": gamma_max_series(1.0, zeta[None, :], E[:, None]),
        "zeta_opt": optimal_damping_ratio_closed_form(E),
    }


# --- verification used by the workflow ----------------------------------------------------


def _series_order_coefficient(zeta):
    """Limit of (series − exact)/exact / E as E → 0: a2/(2 a1²), a1 = 1 − 2ζ², a2 = 6ζ⁴ − 6ζ² + 1.

    From a1 y + a2 y² = E ⇒ y = E/a1 − a2 E²/a1³ + …, while the series keeps y = E/a1.
    """
    a1, a2 = 1 - 2 * zeta**2, 6 * zeta**4 - 6 * zeta**2 + 1
    return a2 / (2 * a1**2)


def _verify_case(w, l, e, rtol):
    """Failures (strings) for one (ω0, λ, E): exact vs scan, and |r(γ_max) − 1| = E."""
    out = []
    exact, side = gamma_max_exact(w, l, e, return_side=True)
    scan, scan_side = gamma_max_scan(w, l, e)
    tag = f"omega0={w:g}, lam={l:g}, E={e:g}"
    if not abs(exact - scan) <= rtol * exact:
        out.append(f"{tag}: quadratic root {exact!r} vs scan {scan!r} (rtol {rtol:g})")
    if side != scan_side:
        out.append(f"{tag}: binding side {side:+d} vs scan {scan_side:+d}")
    residual = abs(response_ratio(exact, w, l) - 1) - e
    if not abs(residual) <= rtol * max(e, 1.0):
        out.append(f"{tag}: |r(gamma_max) - 1| - E = {residual:.3g} (rtol {rtol:g})")
    return out


def _verify_series_limit(zeta, tol=0.02):
    """Failures if the series' relative error does not fall like c E, c = a2/(2 a1²), as E → 0.

    E is taken well below r_max − 1, so that the overshoot side binds, as the limit assumes.
    """
    E_values = min(1e-3, (peak_ratio(zeta) - 1) / 10) * np.logspace(0, -3, 4)
    err = np.abs(_relative_error(gamma_max_series(1.0, zeta, E_values),
                                 gamma_max_exact(1.0, zeta, E_values)))  # fmt: skip
    c = abs(_series_order_coefficient(zeta))
    out = []
    if not np.all(np.diff(err) < 0):
        out.append(f"zeta={zeta:g}: series error does not decrease as E -> 0: {err}")
    ratio = err[-1] / E_values[-1]
    if not abs(ratio - c) <= tol * c + 1e-3:
        out.append(f"zeta={zeta:g}: series error/E -> {ratio:.4g}, expected {c:.4g}")
    return out


def verify(omega0, lam, E, *, rtol=1e-9, raise_on_failure=True):
    """Cross-check the exact γ_max; raise AssertionError (or return the failures) if it fails.

    Checks, for every (ω0, λ, E) in the Cartesian product: the quadratic root against
    :func:`gamma_max_scan` (relative `rtol`), the binding sides against each other, and
    |r(γ_max) − 1| = E (to `rtol`); for every ζ = λ/ω0 with 2ζ² < 1 (and ζ = 0), that the series
    bound's relative error vanishes like a2/(2a1²) E as E → 0; and that every symbolic check of
    :mod:`mems_accel.derivation.linearity` holds.

    Parameters
    ----------
    omega0, lam, E : sequence of float
    rtol : float, optional
    raise_on_failure : bool, optional
        If False, return the failures instead of raising.

    Returns
    -------
    list of str
        Failure messages; empty when all checks pass.
    """
    from mems_accel.derivation import linearity as derivation

    failures = []
    for w, l, e in product(omega0, lam, E):
        failures += _verify_case(w, l, e, rtol)
    zetas = {0.0} | {l / w for w, l in product(omega0, lam) if 2 * (l / w) ** 2 < 1}
    for z in sorted(zetas):
        failures += _verify_series_limit(z)
    failures += [f"symbolic check failed: {k}" for k, ok in derivation.checks().items() if not ok]
    if failures and raise_on_failure:
        raise AssertionError("linearity verification failed:\n  " + "\n  ".join(failures))
    return failures
