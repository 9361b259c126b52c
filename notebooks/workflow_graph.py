# %% [markdown]
# # The workflow's dependency graph
#
# In place of the source report's "recipe" (its figure 4): the rule graph Snakemake reports
# for this workflow, drawn without Graphviz.  An arrow runs from a step to a step that uses
# its outputs.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("workflow_graph")

# %%
from pathlib import Path

from mems_accel.figures import dag, style

nodes, edges = dag.parse(Path(inputs["rulegraph"]).read_text())
print(f"{len(nodes)} rules, {len(edges)} dependencies")
fig, ax = style.figure(figsize=(7.2, 3.6))
dag.draw(ax, nodes, edges, labels={name: name.replace("_", " ") for name in nodes.values()})
fig.tight_layout()
style.savefig(fig, outputs["workflow_graph"])
