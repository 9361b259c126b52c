# %% [markdown]
# # Single-axis accelerometer under sinusoidal packaging motion
#
# The packaging moves as $f_1 = F\sin\gamma t$ and the proof mass starts at rest at the
# centroid.  For every $(\omega_0, \lambda)$ of the configuration and every forcing frequency
# (twice $\omega_0$, the resonance $\gamma_3$ where it exists, half $\omega_0$), the analytic
# complete solution is compared with a numerical integration of eq. (7), and both are drawn
# as phase portraits with the steady state.  Then the steady-state amplitude is drawn
# against $\gamma$, resonance marked.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

in_workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("single_axis_sinusoidal")

# %%

import numpy as np

from mems_accel import forcing, single_axis
from mems_accel.figures import plotting, style
from mems_accel.pipeline.device_spec import Device
from mems_accel.pipeline.results import plain, sci, write_csv, write_json
from mems_accel.require import at_most

cfg = params["single_axis"]
dev = Device.from_config(params["device"])
m, ks, omega0s, lams = dev.single_axis_grid(cfg)  # ω₀ = √(k/m) [rad/s]
T, L = dev.time, dev.length  # windows in units of 1/ω₀, amplitudes in units of h
t = np.linspace(0.0, cfg["t_end_over_pi"] * np.pi * T, cfg["n_t"])
F = cfg["F"] * L


def forcing_frequency(case, omega0, lam):
    """γ [rad/s] of a config case, or None where the case is resonance and there is none."""
    return single_axis.resonance(omega0, lam) if case == "resonance" else case * omega0


# %% [markdown]
# ## Analytic against numerical solution

# %%
cases = [
    (omega0, lam, case, forcing_frequency(case, omega0, lam))
    for omega0 in omega0s
    for lam in lams
    for case in cfg["gamma_cases"]
]
cases = [c for c in cases if c[3] is not None]  # no resonance: nothing to drive at
numerical = single_axis.simulate_many(
    omega0=[c[0] for c in cases],
    lam=[c[1] for c in cases],
    t=t,
    rtol=cfg["rtol"],
    atol=cfg["atol"] * L,
    forcing=[forcing.sinusoidal(F=F, gamma=c[3]) for c in cases],
)
rows = []
for (omega0, lam, case, gamma), (qn, qdn) in zip(cases, numerical):
    q, qd = single_axis.response(omega0=omega0, lam=lam, gamma=gamma, t=t, F=F)
    rows.append(
        {
            "omega0": omega0,
            "lam": lam,
            "case": str(case),
            "gamma": gamma,
            "error_q": float(np.max(np.abs(q - qn))) / L,  # relative to h, and to h ω₀
            "error_qdot": float(np.max(np.abs(qd - qdn))) / (L * dev.omega0),
        }
    )
max_error = max(max(r["error_q"], r["error_qdot"]) for r in rows)
print(f"{len(rows)} cases, largest |analytic - numerical| = {max_error:.2e}")
at_most(
    max_error,
    "single_axis.error_target",
    cfg["error_target"],
    "the analytic and numerical solutions differ by",
)

write_csv(outputs["errors"], rows)

# %% [markdown]
# ## Phase portraits (source figure 6)
# Solid, pale: the complete solution from rest; dashed, dark, drawn on top: the steady state
# it tends to.  A panel without a resonance says so instead of drawing another frequency in
# its place.

# %%
fig, axes = plotting.grid(omega0s, lams)
no_resonance = []
for i, omega0 in enumerate(omega0s):
    for j, lam in enumerate(lams):
        ax = axes[i, j]
        for color, case in zip(plotting.CASE_COLORS, cfg["gamma_cases"]):
            gamma = forcing_frequency(case, omega0, lam)
            if gamma is None:
                no_resonance.append((omega0, lam))
                plotting.note(ax, "no resonance:\n" + r"$\omega_0^2 \leq 2\lambda^2$")
                continue
            q, qd = single_axis.response(omega0=omega0, lam=lam, gamma=gamma, t=t, F=F)
            qp, qdp = single_axis.steady_state(omega0, lam, gamma, t, F)
            ax.plot(q, qd, color=color, lw=0.9, alpha=0.6, label=plotting.case_label(case))
            # on top, darker and dashed: otherwise the solution that tends to it hides it
            ax.plot(qp, qdp, color=plotting.darker(color), ls="--", lw=1.3, zorder=3)
handles, labels = axes[0, 0].get_legend_handles_labels()
handles += plotting.style_key()
fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False)
fig.tight_layout(rect=(0, 0.07, 1, 1))
style.savefig(fig, outputs["phase_portraits_sinusoidal"])

# %% [markdown]
# ## Steady-state amplitude (source figure 7)
# On logarithmic axes: below resonance $A \approx \gamma^2F/\omega_0^2$ falls by decades, and
# the peak at $\gamma_3$ is narrow when $\lambda \ll \omega_0$.  The frequency grid is
# logarithmic, with points added across each peak (width of order $\lambda$) so that it is
# resolved at any grid size.


# %%
def amplitude_grid(omega0, lam):
    """γ [rad/s], logarithmic from ω₀/100, refined around the resonance γ₃ (or None)."""
    top = cfg["gamma_plot_max_over_omega0"] * omega0
    gamma = np.geomspace(1e-2 * omega0, top, cfg["n_gamma"])
    g3 = single_axis.resonance(omega0, lam)
    if g3 is not None:  # the peak's half width is about λ: 8 half widths either side
        peak = g3 + lam * np.linspace(-8.0, 8.0, 81)
        gamma = np.union1d(gamma, peak[(peak > gamma[0]) & (peak < top)])
    return gamma, g3


fig, axes = style.figure(1, len(omega0s), figsize=(7.2, 2.9), squeeze=False)
for ax, omega0 in zip(axes[0], omega0s):
    for color, lam in zip(plotting.CASE_COLORS, lams):
        gamma, g3 = amplitude_grid(omega0, lam)
        ax.loglog(
            gamma,
            single_axis.amplitude(omega0, lam, gamma, F=F),
            color=color,
            label=rf"$\lambda={lam:g}\,\mathrm{{s^{{-1}}}}$",
        )
        if g3 is not None and g3 <= gamma[-1]:
            peak = single_axis.amplitude(omega0, lam, g3, F=F)
            ax.plot([g3], [peak], "o", color=color, ms=4)
    ax.axhline(F, color="0.4", lw=0.7, ls=":", label=r"$F$ (limit $\gamma \to \infty$)")
    ax.set_title(rf"$\omega_0={omega0:g}$ rad/s")
    ax.set_xlabel(r"$\gamma$ [rad/s]")
axes[0, 0].set_ylabel(r"$A(\omega_0,\lambda;\gamma)$ [m]")
handles, labels = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False)
fig.tight_layout(rect=(0, 0.08, 1, 1))
style.savefig(fig, outputs["steady_state_amplitude"])


# %%
def resonance_note(n_pairs, n_none):
    """The caption's sentence on the pairs without a resonance, in the number they have."""
    if n_pairs == 1:
        return f"The one pair has {'no resonance and is marked so' if n_none else 'a resonance'}."
    if n_none == 0:
        return f"All {n_pairs} pairs have a resonance."
    verbs = ("has", "is") if n_none == 1 else ("have", "are")
    return f"Of the {n_pairs} pairs, {n_none} {verbs[0]} no resonance and {verbs[1]} marked so."


def device_resonance(dev):
    """Whether the device's amplitude peaks (ω₀² > 2λ²), and where, as a clause."""
    g3 = single_axis.resonance(dev.omega0, dev.lam)
    if g3 is None:
        return f"{dev.name} has no such peak"
    return f"{dev.name} has one, at $\\gamma_3$ = {dev.number(g3)} rad/s"


# the pair's name once: "(ω₀, λ) = (1, 2.5), (1, 5), (5, 5)"
pairs = [f"({w:g}, {lam:g})" for w, lam in no_resonance]
named = [rf"$(\omega_0, \lambda) = {pairs[0]}$", *(f"${p}$" for p in pairs[1:])] if pairs else []
combos = ", ".join(named)
write_json(
    outputs["numbers"],
    {
        "max_error": f"${sci(max_error)}$",
        "error_target": f"${sci(cfg['error_target'], 1)}$",
        "n_cases": str(len(rows)),
        "k_list": ", ".join(f"{k:g}" for k in ks),
        "lam_list": ", ".join(f"{v:g}" for v in lams),
        "omega0_list": ", ".join(f"{w:g}" for w in omega0s),
        "m": plain(m),
        "t_span": f"$t \\in [0, {cfg['t_end_over_pi']:g}\\pi]$",
        "t_span_s": dev.time_span(f"{cfg['t_end_over_pi']:g}\\pi", t[-1]),
        "source_grid": dev.source,  # the source report's grid of models, or one device
        "device_name": dev.name,
        "n_combinations": str(len(omega0s) * len(lams)),
        "n_no_resonance": str(len(no_resonance)),
        "no_resonance": combos or "none",
        "resonance_note": resonance_note(len(omega0s) * len(lams), len(no_resonance)),
        "device_resonance": device_resonance(dev),
        "rtol": f"${sci(cfg['rtol'], 1)}$",
        "atol": f"${sci(cfg['atol'], 1)}$",
    },
)
