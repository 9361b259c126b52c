# %% [markdown]
# # Single-axis accelerometer under polynomial packaging motion
#
# The packaging starts from rest and moves towards $x = A$ along
# $f_2 = A t^4/(t^4+1)$ (seed eq. 8), a model of a car that speeds up and slows down.  Its
# velocity and acceleration are differentiated symbolically.  Eq. (7) is integrated
# numerically from rest and checked against an independent solution: the Duhamel
# (convolution) integral of the impulse response with $-\ddot f_2$, evaluated by quadrature.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("single_axis_polynomial")

# %%
import numpy as np
import sympy as sm
from scipy.integrate import quad

from mems_accel import forcing, single_axis
from mems_accel.figures import plotting, style
from mems_accel.derivation.single_axis import t as t_sym
from mems_accel.pipeline.results import sci, write_json

p = params["single_axis"]
omega0s = [float(np.sqrt(k / p["m"])) for k in p["k"]]  # ω₀ = √(k/m) [rad/s]
lams = p["lam"]
t = np.linspace(0.0, p["t_end_over_pi"] * np.pi, p["n_t"])
f2 = forcing.polynomial(A=p["A"])

# %% [markdown]
# ## The motion and its derivatives (seed figure 3)

# %%
names = (r"f_2", r"\dot f_2", r"\ddot f_2")
exprs = [forcing.POLYNOMIAL.diff(t_sym, n) for n in range(3)]
equations = {key: rf"{name}(t) = " + sm.latex(sm.factor(e))
             for key, name, e in zip(("f2", "f2_dot", "f2_ddot"), names, exprs)}
for eq in equations.values():
    print(eq)

# One panel per derivative: each has its own unit, so none can share another's y-axis.
units = ("m", "m/s", r"m/s$^2$")
fig, axes = style.figure(3, 1, figsize=(6.0, 4.6), sharex=True)
for ax, color, values, name, unit in zip(axes, ("C0", "C1", "C2"),
                                         (f2.f(t), f2.fdot(t), f2.fddot(t)), names, units):
    ax.plot(t, values, color=color)
    ax.set_ylabel(f"${name}(t)$ [{unit}]")
    ax.locator_params(axis="y", nbins=4)
axes[-1].set_xlim(0, 6)
axes[-1].set_xlabel(r"$t$ [s]")
fig.align_ylabels(axes)
fig.tight_layout()
style.savefig(fig, outputs["polynomial_forcing"])

# %% [markdown]
# ## Numerical solution against the Duhamel integral
# With $h(t)$ the response to a unit impulse, $q_1(t) = -\int_0^t h(t-s)\,\ddot f_2(s)\,ds$
# for a start from rest.  The quadrature shares nothing with the integrator.

# %%
def duhamel(omega0, lam, times):
    def impulse(s):
        _, S, _, _ = single_axis._free_response(omega0, lam, np.asarray(s))
        return np.exp(-lam * s) * S

    return np.array([-quad(lambda s: impulse(tk - s) * f2.fddot(s), 0.0, tk,
                           epsabs=1e-13, epsrel=1e-12, limit=400)[0] for tk in times])


check_idx = np.linspace(0, t.size - 1, 13).astype(int)[1:]
pairs = [(omega0, lam) for omega0 in omega0s for lam in lams]
runs = single_axis.simulate_many(omega0=[w for w, _ in pairs], lam=[v for _, v in pairs],
                                 forcing=[f2] * len(pairs), t=t, rtol=p["rtol"], atol=p["atol"])
solutions = dict(zip(pairs, runs))
errors = [float(np.max(np.abs(q[check_idx] - duhamel(w, lam, t[check_idx]))))
          for (w, lam), (q, _) in solutions.items()]
max_error = max(errors)
print(f"largest |solve_ivp - Duhamel| over {len(errors)} cases: {max_error:.2e}")
assert max_error <= p["error_target"], f"numerical and Duhamel solutions differ by {max_error:.2e}"

# %% [markdown]
# ## Phase portraits (seed figure 8)

# %%
fig, axes = plotting.grid(omega0s, lams)
for i, omega0 in enumerate(omega0s):
    for j, lam in enumerate(lams):
        q, qd = solutions[omega0, lam]
        axes[i, j].plot(q, qd, color="C0")
        axes[i, j].plot([0], [0], "k.", ms=4)
fig.tight_layout()
style.savefig(fig, outputs["phase_portraits_polynomial"])

# %%
peak = max(float(np.max(np.abs(q))) for q, _ in solutions.values())
write_json(outputs["equations"], equations)
write_json(outputs["numbers"], {
    "A": f"{p['A']:g}",
    "max_error_duhamel": f"${sci(max_error)}$",
    "n_check_times": str(check_idx.size),
    "peak_displacement": f"${sci(peak, 3)}$",
})
