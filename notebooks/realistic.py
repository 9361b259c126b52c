# %% [markdown]
# # A commercial-grade accelerometer in SI units
#
# The single-axis results with the resonance of a real sensing element, taken from a public
# datasheet, and an assumed proof mass: the stiffness this implies, the static displacement
# per $g$, and the linear operating range for a few bands $E$ and damping ratios.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("realistic")

# %%
import numpy as np

from mems_accel import linearity
from mems_accel.figures import style
from mems_accel.pipeline.results import fixed, sci, write_json
from mems_accel.pipeline.tables import Column, decimals, markdown_table, significant, text

p = params["realistic"]
omega0 = 2 * np.pi * p["f_res_hz"]  # ω₀ [rad/s]
k = p["m_kg"] * omega0**2  # k = m ω₀² [N/m]
per_g = p["g"] / omega0**2  # static displacement per g: m g = k x [m]
print(f"omega0 = {omega0:.4g} rad/s, k = {k:.4g} N/m, displacement per g = {per_g:.4g} m")

# %%
rows = []
for zeta in p["zeta"]:
    for E in p["E"]:
        gmax, side = linearity.gamma_max_exact(omega0, zeta * omega0, E, return_side=True)
        rows.append((zeta, E, gmax / (2 * np.pi), linearity.SIDE_LABELS[side]))
linear_range = markdown_table(
    [Column("$\\zeta$", "", significant(2)), Column("$E$", "", significant(1)),
     Column("linear up to", "kHz", significant(3)),
     Column("fraction of $f_{res}$", "", decimals(3)),
     Column("side", "", text, align="center")],
    [(z, E, f / 1e3, f / p["f_res_hz"], f"${s}$") for z, E, f, s in rows])
print(linear_range)

# %%
f = np.linspace(1.0, 1.5 * p["f_res_hz"], 3000)
fig, ax = style.figure(figsize=(5.6, 3.0))
for color, zeta in zip(("C0", "C1", "C2", "C3"), p["zeta"]):
    r = linearity.response_ratio(2 * np.pi * f, omega0, zeta * omega0)
    ax.plot(f / 1e3, 100 * (r - 1), color=color, label=rf"$\zeta = {zeta:g}$")
for E in p["E"]:
    ax.axhspan(-100 * E, 100 * E, color="0.5", alpha=0.08)
ax.axvline(p["bandwidth_hz"] / 1e3, color="0.3", ls=":", lw=0.9, label="datasheet 3 dB bandwidth")
ax.set_ylim(-50, 50)
ax.set_xlabel("forcing frequency [kHz]")
ax.set_ylabel(r"$A\omega_0^2/(\gamma^2 F) - 1$ [%]")
ax.legend(fontsize=7, loc="lower left")
fig.tight_layout()
style.savefig(fig, outputs["realistic_linear_range"])

# %%
best = max(rows, key=lambda r: r[2] if r[1] == p["E"][0] else 0)
write_json(outputs["tables"], {"linear_range": linear_range})
write_json(outputs["numbers"], {
    "device": p["device"], "source": p["source"],
    "f_res_khz": f"{p['f_res_hz'] / 1e3:g}", "bandwidth_khz": f"{p['bandwidth_hz'] / 1e3:g}",
    "m_ug": f"{p['m_kg'] * 1e9:g}",
    "k": f"${sci(k, 3)}$", "omega0": f"${sci(omega0, 3)}$",
    "per_g_pm": fixed(per_g * 1e12, 1),
    "E_small": f"{p['E'][0]:g}", "E_small_percent": f"{100 * p['E'][0]:g} %", "n_zeta": str(len(p["zeta"])), "best_zeta": f"{best[0]:g}", "best_khz": f"{best[2] / 1e3:.1f}",
})
