# %% [markdown]
# # Model drawings
#
# The single-axis model (in place of the source report's figure 2), drawn from the
# derivation's own geometry: the spring runs from the packaging's left wall to the proof
# mass, so its length is $\ell = q_1 + h/2$ and its rest length $h/2$.  Then the dual-axis
# model (source figure 5), drawn from the vertex positions of the dual-axis model at an
# illustrative displaced state.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("schematics")

# %%
import numpy as np

from mems_accel import dual_axis
from mems_accel.figures import schematics, style

p = params["dual_axis"]
# An illustrative displaced state, a fraction of the packaging: q₁, q₂ [m], q₃ [rad].
q_shown = np.array([0.12, 0.06, 0.35]) * np.array([p["h"], p["h"], 1.0])

fig, ax = style.figure(figsize=(4.0, 2.4))
geometry = schematics.draw_single_axis(ax, h=p["h"], q1=q_shown[0])
print(geometry)
style.savefig(fig, outputs["single_axis_schematic"])

# %%
alpha, beta = dual_axis.vertices_at(q_shown, h=p["h"], d=p["d"])
fig, ax = style.figure(figsize=(3.6, 3.6))
schematics.draw_dual_axis(ax, alpha, beta, centre=(0.0, 0.0))
centre = alpha.mean(axis=1)
ax.plot(*centre, "o", color="C0", ms=3)
for j in range(4):
    ax.annotate(rf"$\alpha_{j + 1}$", alpha[:, j], textcoords="offset points", xytext=(3, 3), fontsize=8)
    ax.annotate(rf"$\beta_{j + 1}$", beta[:, j], textcoords="offset points", xytext=(3, 3), fontsize=8)
ax.annotate(r"$(q_1, q_2)$", centre, textcoords="offset points", xytext=(-8, -14), fontsize=8)
ax.annotate(r"$(f, g)$", (0, 0), textcoords="offset points", xytext=(-24, -12), fontsize=8)
ax.set_aspect("equal")
ax.axis("off")
style.savefig(fig, outputs["dual_axis_schematic"])
