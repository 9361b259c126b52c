# %% [markdown]
# # The dual-axis linear operating range over a design grid
#
# Each grid point $(k, c)$ was computed by its own workflow job: the revolving packaging
# drives the proof mass around a steady orbit, and $\gamma_{max}$ is the first forcing
# frequency at which the orbit's radius times $\omega_t^2/(\gamma^2F)$ leaves $1 \pm E$.  The
# linearised dual axis is the single axis with $\omega_0 = \omega_t = \sqrt{2k/m}$ and
# $\lambda = c/m$; the difference from that prediction is the effect of the large, nonlinear
# excursions of the proof mass.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("sweep")

# %%
import numpy as np

from mems_accel import linearity
from mems_accel.pipeline import paths
from mems_accel.figures import style
from mems_accel.pipeline.results import fixed, read_json, write_json
from mems_accel.pipeline.tables import Column, decimals, markdown_table, percent, significant

spec = params["sweep"]
points = [read_json(path) for path in inputs["points"]]  # one file per grid point
for p in points:
    print(p)

# %%
fig, ax = style.figure(figsize=(5.4, 3.4))
zeta = np.linspace(0.01, 1.2, 400)
ax.plot(zeta, linearity.gamma_max_exact(1.0, zeta, spec["E"]), color="0.4", lw=1.0,
        label=f"single axis, exact ($E = {spec['E']:g}$)")
for color, k in zip(("C0", "C1", "C2", "C3", "C4", "C5"), sorted({p["k"] for p in points})):
    here = [p for p in points if p["k"] == k and p["gamma_max_dual"] is not None]
    ax.plot([p["zeta"] for p in here], [p["gamma_max_dual"] / p["omega_t"] for p in here], "o",
            color=color, ms=5, label=f"dual axis, $k = {k:g}$ N/m")
ax.set_xlabel(r"$\zeta = c/(m\,\omega_t)$ [1]")
ax.set_ylabel(r"$\gamma_\mathrm{max}/\omega_t$ [1]")
ax.legend(fontsize=7)
fig.tight_layout()
style.savefig(fig, outputs["dual_axis_gamma_max"])


# %%
grid_table = markdown_table(
    [Column("$k$", "N/m", significant(3)), Column("$c$", "N s/m", significant(3)),
     Column("$\\zeta$", "", decimals(3)),
     Column("dual-axis $\\gamma_{max}$", "rad/s", significant(3)),
     Column("single-axis $\\gamma_{max}$", "rad/s", significant(3)),
     Column("difference", "%", percent(1))],
    [(p["k"], p["c"], p["zeta"], p["gamma_max_dual"], p["gamma_max_single"],
      p["relative_difference"]) for p in points])
diffs = [abs(p["relative_difference"]) for p in points if p["relative_difference"] is not None]
write_json(outputs["tables"], {"grid": grid_table})
write_json(outputs["numbers"], {
    "n_points": str(len(points)), "E": f"{spec['E']:g}",
    "max_difference": f"{100 * max(diffs):.1f} %", "min_difference": f"{100 * min(diffs):.1f} %",
    "size": spec["size"],
})
