# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Model drawings
#
# The single-axis model (in place of the seed's figure 2), drawn from the derivation's own
# geometry: the spring runs from the packaging's left wall to the proof mass, so its length
# is $\ell = q_1 + h/2$ and its rest length $h/2$.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow a cell injected below replaces them.
from mems_accel.notebook import defaults

params, inputs, outputs = defaults("schematics")

# %%
from mems_accel import schematics, style

fig, ax = style.figure(figsize=(4.0, 2.4))
geometry = schematics.single_axis(ax, h=1.0, q1=0.15)
print(geometry)
style.savefig(fig, outputs["single_axis_schematic"])
