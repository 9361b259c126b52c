# %% [markdown]
# # The linear operating range, verified
#
# Below resonance the proof mass's amplitude times $\omega_0^2$ reads the packaging's
# acceleration amplitude $\gamma^2F$.  The accelerometer is *linear* at $\gamma$ when the ratio
# $r = A\omega_0^2/(\gamma^2F)$ stays within $E$ of one.  The source report expands $r - 1$ in
# $\gamma$, keeps the $\gamma^2$ term, and obtains a bound $\gamma_{max}$.  Here the series is
# rederived, the exact first crossing of $|r - 1| = E$ is computed from the full amplitude
# (two quadratics in $\gamma^2$, cross-checked by an independent bracketing root-finder), and
# the two are compared.  The seed's claims about damping are tested against the exact result.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("linearity")

# %%
import csv

import numpy as np

from mems_accel import linearity
from mems_accel.figures import style
from mems_accel.derivation import linearity as derivation
from mems_accel.pipeline.results import fixed, sci, write_json

sa, p = params["single_axis"], params["linearity"]
seed_omega0 = [float(np.sqrt(k / sa["m"])) for k in sa["k"]]  # ω₀ = √(k/m) [rad/s]
seed_lam = sa["lam"]

# %% [markdown]
# ## The series, symbolically

# %%
equations = derivation.latex()
symbolic = derivation.checks()
for name, ok in symbolic.items():
    print(f"{'ok  ' if ok else 'FAIL'} {name}")
assert all(symbolic.values()), "symbolic linearity checks failed"

# %% [markdown]
# ## Verification: exact roots against an independent scan
# The build stops here if any exact root disagrees with the scan, if $|r(\gamma_{max}) - 1|$
# differs from $E$, or if the series bound does not converge to the exact one as $E\to 0$.

# %%
grids = {"seed": (seed_omega0, seed_lam), "wide": (p["omega0_wide"], p["lam_wide"])}
for name, (w, lam) in grids.items():
    linearity.verify(w, lam, p["E"], rtol=p["rtol"])
n_verified = sum(len(w) * len(lam) for w, lam in grids.values()) * len(p["E"])
print(f"{n_verified} cases verified to rtol = {p['rtol']:g}")

# %% [markdown]
# ## The seed's nine cases

# %%
rows = linearity.comparison_table(seed_omega0, seed_lam, p["E"])
wide = linearity.comparison_table(p["omega0_wide"], p["lam_wide"], p["E"])
with open(outputs["comparison"], "w", newline="") as fh:
    writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows + wide)


def percent(x):
    return "n/a" if not np.isfinite(x) else f"{100 * x:+.2f} %"


def series_cell(row):
    return f"{row['gamma_max_series']:.4g}" if row["series_applicable"] else "n/a"


header = ("| $\\omega_0$ | $\\lambda$ | $E$ | exact $\\gamma_{max}$ | side | series | error "
          "| $\\omega_0\\sqrt{E}$ | error |\n|---:|---:|---:|---:|:-:|---:|---:|---:|---:|")
body = "\n".join(
    f"| {r['omega0']:g} | {r['lam']:g} | {r['E']:g} | {r['gamma_max_exact']:.4g} | ${r['side']}$ "
    f"| {series_cell(r)} | {percent(r['rel_err_series'])} | {r['gamma_max_small_damping']:.4g} "
    f"| {percent(r['rel_err_small_damping'])} |" for r in rows)
print(header + "\n" + body)

# %% [markdown]
# ## Relative error of the approximations against damping
# For $\omega_0 = 1$ the error of each approximation depends on $\zeta = \lambda/\omega_0$ and
# $E$ alone.  The series bound does not exist where $2\zeta^2 \geq 1$.

# %%
zeta = np.linspace(p["zeta_max"] / p["n_zeta"], p["zeta_max"], p["n_zeta"])
fig, axes = style.figure(1, 2, figsize=(7.2, 3.0), sharex=True)
for color, E in zip(("C0", "C1", "C2", "C3"), p["E"]):
    exact = linearity.gamma_max_exact(1.0, zeta, E)
    axes[0].plot(zeta, exact, color=color, label=f"$E={E:g}$")
    axes[0].plot(zeta, linearity.gamma_max_series(1.0, zeta, E), color=color, ls="--", lw=0.8)
    axes[1].plot(zeta, linearity.gamma_max_series(1.0, zeta, E) / exact - 1, color=color)
    axes[1].plot(zeta, linearity.gamma_max_small_damping(1.0, E) / exact - 1, color=color, ls=":")
for ax in axes:
    ax.axvline(1 / np.sqrt(2), color="0.5", lw=0.7)
    ax.set_xlabel(r"$\zeta = \lambda/\omega_0$")
axes[0].set_ylabel(r"$\gamma_{max}/\omega_0$")
axes[1].set_ylabel("relative error of the approximation")
axes[1].set_ylim(-1, 2)
axes[0].legend()
fig.tight_layout()
style.savefig(fig, outputs["linearity_errors"])

# %% [markdown]
# ## Which damping gives the widest linear range?
# For each $E$ the widest range is reached at the damping $\zeta_{opt}$ whose resonance peak
# just touches $1 + E$: less damping and the response overshoots early, more and it falls
# short early.  The textbook's maximally flat $\zeta = 1/\sqrt2$ is the $E\to0$ limit.

# %%
E_map = np.linspace(p["E_map_max"] / p["n_E"], p["E_map_max"], p["n_E"])
grid = linearity.gamma_max_map(zeta, E_map)
fig, ax = style.figure(figsize=(5.6, 3.6))
mesh = ax.pcolormesh(zeta, E_map, grid["gamma_max_over_omega0"], shading="nearest", cmap="viridis",
                     rasterized=True)
fig.colorbar(mesh, ax=ax, label=r"$\gamma_{max}/\omega_0$")
ax.plot(grid["zeta_opt"], E_map, color="w", lw=1.2, label=r"$\zeta_{opt}(E)$")
ax.axvline(1 / np.sqrt(2), color="w", ls="--", lw=0.9, label=r"$\zeta = 1/\sqrt{2}$")
ax.set_xlabel(r"$\zeta = \lambda/\omega_0$")
ax.set_ylabel(r"$E$")
ax.grid(False)
ax.legend(loc="upper right")
fig.tight_layout()
style.savefig(fig, outputs["gamma_max_map"])

optimal = {E: linearity.optimal_damping_ratio(E) for E in p["E"]}
opt_rows = "\n".join(
    f"| {E:g} | {o.zeta:.4f} | {o.gamma_max_over_omega0:.4f} | {o.gamma_max_over_omega0_butterworth:.4f} "
    f"| {np.sqrt(E):.4f} |" for E, o in optimal.items())
opt_table = ("| $E$ | $\\zeta_{opt}$ | $\\gamma_{max}/\\omega_0$ at $\\zeta_{opt}$ "
             "| at $\\zeta = 1/\\sqrt2$ | $\\sqrt{E}$ |\n|---:|---:|---:|---:|---:|\n" + opt_rows)
print(opt_table)

# %% [markdown]
# ## The seed's claims about damping

# %%
E_mid = p["E"][len(p["E"]) // 2]
findings = linearity.damping_findings(E_mid)
for key, value in findings.items():
    print(f"{key:>40}: {value}")

# %%
series_errors = [abs(r["rel_err_series"]) for r in rows if r["series_applicable"]]
# The seed's stiffest case at the middle tolerance: how the exact γ_max moves with λ.
stiff = [r for r in rows if r["omega0"] == max(seed_omega0) and r["E"] == E_mid]
trend = ", ".join(f"{r['gamma_max_exact']:.3g}" for r in stiff)
trend_lams = ", ".join(f"{r['lam']:g}" for r in stiff)
no_series = sorted({(r["omega0"], r["lam"]) for r in rows if not r["series_applicable"]})
write_json(outputs["equations"], equations)
write_json(outputs["tables"], {"seed_cases": header + "\n" + body, "optimal_damping": opt_table})
write_json(outputs["numbers"], {
    "n_verified": str(n_verified),
    "trend_omega0": f"{max(seed_omega0):g}", "trend": trend, "trend_lams": trend_lams,
    "rtol": f"${sci(p['rtol'], 1)}$",
    "E_list": ", ".join(f"{E:g}" for E in p["E"]),
    "E_mid": f"{E_mid:g}",
    "zeta_opt_mid": fixed(optimal[E_mid].zeta, 3),
    "gain_mid": fixed(optimal[E_mid].gamma_max_over_omega0 / optimal[E_mid].gamma_max_over_omega0_butterworth, 2),
    "series_error_max": f"{100 * max(series_errors):.1f} %",
    "n_no_series": str(len(no_series)),
    "slope_large_zeta": fixed(findings["slope_at_largest_zeta"], 3),
    "butterworth": fixed(linearity.BUTTERWORTH_ZETA, 4),
})
