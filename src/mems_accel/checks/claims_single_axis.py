"""Computations behind the errata of the source report's single-axis model (its §2.2, §3.1).

Each function re-derives, with its own few lines of SymPy or NumPy, what one erratum needs:
it does not call the derivation or the numerical model that the report uses, so that an
error there cannot hide an error in the source report.  What the source report prints is
quoted once, in :mod:`mems_accel.checks.source_forms`.  Each returns a dict of already
formatted values (LaTeX without dollars, inline forms with fractions on the line, or numbers
as text) for the erratum's sentences,
and ``passed``: True when the computation confirms the correction.
"""

import numpy as np
import sympy as sm

from mems_accel.checks import source_forms

# The printer only: the forms below are written in the order a physicist writes them and
# proved equal to what each function computes before they are printed.
from mems_accel.derivation.printing import HALF, add, checked, inline, mul, neg, over, sq

t = sm.Symbol("t", positive=True)  # time [s]
m, k, A, F = sm.symbols("m k A F", positive=True)
omega0 = sm.Symbol("omega_0", positive=True)
lam = sm.Symbol("lambda", positive=True)
gamma = sm.Symbol("gamma", positive=True)
# Velocities and the coordinate as plain symbols: the checks below need no functions of t.
f_dot, q_dot, q1 = sm.symbols(r"\dot{f} \dot{q}_{1} q_{1}", real=True)
# The source's homogeneous constants, printed A and B as there; C_ in Python, since A (the
# amplitude) is another symbol of the same printed name.
C_A, C_B = sm.symbols("A B")
# The polynomial motion's end position: the source's A, the report's f_∞ (Table 1).
f_inf = sm.Symbol(r"f_\infty", positive=True)


def amplitude():
    """Steady-state amplitude of q̈ + 2λq̇ + ω₀²q = γ²F sin γt, from |γ²F / (ω₀² − γ² + 2iλγ)|."""
    return gamma**2 * F / sm.sqrt((omega0**2 - gamma**2) ** 2 + (2 * lam * gamma) ** 2)


def _operator(x):
    """ẍ + 2λẋ + ω₀²x for an expression in t."""
    return x.diff(t, 2) + 2 * lam * x.diff(t) + omega0**2 * x


def kinetic_energy():
    """Source eq. (3): ½m(d(f + q₁)/dt)² against the printed ½m(2ḟq̇₁ + q̇₁²)."""
    full = m * (f_dot + q_dot) ** 2 / 2
    printed = source_forms.kinetic_eq3(f_dot, q_dot)
    gap = sm.expand(full - printed)
    free = all(gap.diff(s) == 0 for s in (q_dot, q1))
    return {
        "T": checked(mul(HALF, m, sq(add(f_dot, q_dot))), full, inline),
        "gap": checked(mul(HALF, m, sq(f_dot)), gap, inline),
        "passed": bool(free and sm.simplify(gap - m * f_dot**2 / 2) == 0),
    }


def lagrangian():
    """Source eq. (4): its middle member equals T; L = T − U differs from it by −½kq₁²."""
    T = m * (f_dot + q_dot) ** 2 / 2
    U = k * q1**2 / 2
    middle = source_forms.kinetic_eq3(f_dot, q_dot)
    missing = sm.expand((T - U) - middle - m * f_dot**2 / 2)
    L = add(mul(HALF, m, sq(add(f_dot, q_dot))), neg(mul(HALF, k, sq(q1))))
    return {
        "L": checked(L, T - U, inline),
        "missing": checked(neg(mul(HALF, k, sq(q1))), missing, inline),
        "passed": bool(missing != 0 and sm.simplify(missing + U) == 0),
    }


def underdamped_solution():
    """Source eq. (25) as printed (sine and cosine of a constant) against the form with t."""
    w = sm.sqrt(omega0**2 - lam**2)
    printed = source_forms.underdamped_eq25(t, C_A, C_B)
    right = sm.exp(-lam * t) * (C_A * sm.sin(w * t) + C_B * sm.cos(w * t))
    factor = sm.simplify(_operator(printed) / printed)
    w_t = mul(t, sm.sqrt(add(sq(omega0), neg(sq(lam)))))
    # A sum of two terms, so that a narrow column can break between them.
    form = add(mul(C_A, sm.exp(-lam * t), sm.sin(w_t)), mul(C_B, sm.exp(-lam * t), sm.cos(w_t)))
    return {
        "q_h": checked(form, right, inline),
        "factor": checked(add(sq(omega0), neg(sq(lam))), factor, inline),
        "passed": bool(
            sm.simplify(_operator(right)) == 0 and sm.simplify(factor - (omega0**2 - lam**2)) == 0
        ),
    }


def phase_range():
    """Source eq. (28): Im((ω₀² − γ²) + 2iλγ) = 2λγ > 0, and nothing in it depends on t."""
    z = omega0**2 - gamma**2 + 2 * sm.I * lam * gamma
    im = sm.im(z)
    return {
        "im": checked(mul(2, lam, gamma), im, inline),
        "passed": bool(im.is_positive and not z.has(t)),
    }


def stationary_points(pair=(1.0, 2.5)):
    """Roots of dA/dγ: γ = 0 and γ² = ω₀⁴/(ω₀² − 2λ²), real only when ω₀² > 2λ².

    Parameters
    ----------
    pair : tuple of float
        (ω₀ [rad/s], λ [1/s]) with ω₀² < 2λ², at which the roots are evaluated.
    """
    numer = sm.factor(sm.numer(sm.together(amplitude().diff(gamma))))
    x = sm.Symbol("x")
    bracket = sm.cancel(numer / (2 * F * gamma))
    (x_root,) = sm.solve(bracket.subs(gamma**2, x), x)
    poly = sm.Poly(numer.subs({omega0: pair[0], lam: pair[1], F: 1}), gamma)
    roots = np.roots([float(a) for a in poly.all_coeffs()])
    n_real = int(np.sum(np.abs(roots.imag) < 1e-12 * max(1.0, np.max(np.abs(roots)))))
    imag = float(np.max(np.abs(roots.imag)))
    form = over(sq(omega0) ** 2, add(sq(omega0), neg(mul(2, sq(lam)))))
    return {
        "gamma_sq": checked(form, x_root, inline),
        "omega0": f"{pair[0]:g}",
        "lam": f"{pair[1]:g}",
        "imag": f"{imag:.3f}",
        "n_real": str(n_real),
        "passed": bool(
            pair[0] ** 2 < 2 * pair[1] ** 2
            and n_real == 1
            and sm.simplify(x_root - omega0**4 / (omega0**2 - 2 * lam**2)) == 0
        ),
    }


def stiff_limit():
    """Source eq. (39): lim A as ω₀ → ∞ is 0; ω₀²A/γ² tends to F."""
    a = amplitude()
    lim_a = sm.limit(a, omega0, sm.oo)
    lim_scaled = sm.limit(a * omega0**2 / gamma**2, omega0, sm.oo)
    return {
        "lim_A": inline(lim_a),
        "lim_scaled": inline(lim_scaled),
        "passed": bool(lim_a == 0 and lim_scaled == F),
    }


def resonance_pairs(k_values, lam_values, mass):
    """How many of the source's (ω₀, λ) pairs have no resonance peak: ω₀² ≤ 2λ².

    Parameters
    ----------
    k_values, lam_values : sequence of float
        Spring constants [N/m] and damping coefficients [1/s], combined as a product.
    mass : float
        Proof mass [kg]; ω₀ = √(k/m).
    """
    pairs = [(float(np.sqrt(kk / mass)), float(ll)) for kk in k_values for ll in lam_values]
    none = [(w, ll) for w, ll in pairs if w**2 <= 2 * ll**2]
    listed = ", ".join(f"({w:g}, {ll:g})" for w, ll in none)
    return {
        "n_none": str(len(none)),
        "n": str(len(pairs)),
        "pairs": listed,
        "passed": bool(0 < len(none) < len(pairs)),
    }


def polynomial_stop():
    """Source §2.2.1: f₂ = f∞t⁴/(t⁴ + 1) never reaches f∞ and never stops for t > 0."""
    f2 = f_inf * t**4 / (t**4 + 1)
    reaches = sm.solve(sm.Eq(f2, f_inf), t)
    stops = sm.solve(sm.Eq(f2.diff(t), 0), t)  # t > 0 by the symbol's assumption
    return {
        "limit": inline(sm.limit(f2, t, sm.oo)),
        "passed": bool(reaches == [] and stops == [] and sm.limit(f2, t, sm.oo) == f_inf),
    }


def polynomial_split():
    """Source §3.1.2: the drive −f̈₂ is rational in t and dies out as t⁻⁶, no sinusoid."""
    f2_dd = (f_inf * t**4 / (t**4 + 1)).diff(t, 2)
    tail = sm.limit(f2_dd * t**6, t, sm.oo)
    form = over(
        mul(-4, f_inf, sq(t), add(mul(5, t**4), -3)), sm.Pow(add(t**4, 1), 3, evaluate=False)
    )
    return {
        "f2_dd": checked(form, f2_dd, inline),
        "tail": inline(tail),
        "passed": bool(f2_dd.is_rational_function(t) and tail == -20 * f_inf),
    }


def h_cancels():
    """Remark on source §2.2.1: h cancels from U = ½k(ℓ − ℓ₀)² with ℓ = q₁ + h/2, ℓ₀ = h/2."""
    h = sm.Symbol("h", positive=True)
    U = k * ((q1 + h / 2) - h / 2) ** 2 / 2
    return {"U": checked(mul(HALF, k, sq(q1)), U, inline), "passed": bool(not sm.expand(U).has(h))}


def slowest_returns(k_values, lam_values, mass):
    """Source Fig. 8: the return to rest is slowest, not most abrupt, for the heaviest damping.

    The free motion decays at the slower rate of its two poles: λ up to critical damping,
    λ − √(λ² − ω₀²) beyond it, which falls as λ grows.
    """
    pairs = [(float(np.sqrt(kk / mass)), float(ll)) for kk in k_values for ll in lam_values]
    rates = {(w, ll): ll - np.sqrt(max(ll**2 - w**2, 0.0)) for w, ll in pairs}
    heaviest = max(pairs, key=lambda p: p[1] / p[0])
    fastest = max(rates, key=rates.get)
    return {
        "heaviest": f"({heaviest[0]:g}, {heaviest[1]:g})",
        "zeta": f"{heaviest[1] / heaviest[0]:g}",
        "rate": f"{rates[heaviest]:.3f}",
        "fastest": f"({fastest[0]:g}, {fastest[1]:g})",
        "fastest_rate": f"{rates[fastest]:.3f}",
        "passed": bool(rates[heaviest] < rates[fastest]),
    }


def mechanical_energy():
    """Source §2.1: damping removes mechanical energy T + U at the rate 2𝓕 = c q̇₁² (as heat)."""
    c, q = sm.Symbol("c", positive=True), sm.Function("q")(t)
    energy = m * q.diff(t) ** 2 / 2 + k * q**2 / 2
    motion = {q.diff(t, 2): -(k * q + c * q.diff(t)) / m}  # packaging at rest
    rate = sm.expand(energy.diff(t).subs(motion))
    loss = c * q.diff(t) ** 2
    return {
        "rate": inline(-loss.subs(q.diff(t), q_dot)),
        "passed": bool(sm.simplify(rate + loss) == 0),
    }


def heavy_mass():
    """Source §3.1.1: a large ω₀ = √(k/m) means stiff springs or a light proof mass."""
    omega = sm.sqrt(k / m)
    slope = sm.diff(omega, m)
    return {"slope": inline(slope), "passed": bool(slope.is_negative)}
