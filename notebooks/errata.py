# %% [markdown]
# # Errata of the source report
#
# Every discrepancy between what the source report prints and what the derivations give,
# gathered from the notebooks that found them.  Each row names the check that shows it; a
# row whose check did not pass stops the build here.  Three rows come from computations in
# this notebook: the figure-6 claim of a resonance for every pair, the series bound called an
# upper bound, and the polynomial motion that "stops" at $x = A$.

# %% tags=["parameters"]
# Defaults for working by hand; under the workflow an injected cell takes this one's place.
from mems_accel.pipeline.notebook import defaults

workflow = False  # the workflow's injected cell sets True
params, inputs, outputs = defaults("errata")

# %%
import csv

import sympy as sm

from mems_accel.checks import errata
from mems_accel import forcing
from mems_accel.derivation.single_axis import A_f, t
from mems_accel.pipeline.results import read_json, write_json

rows = errata.single_axis_rows(read_json(inputs["single_axis"]))
rows += errata.listed_rows("dual_axis_derivation", read_json(inputs["dual_axis"]))
rows += errata.listed_rows("linearity", read_json(inputs["linearity"]))

# %% [markdown]
# ## Claims checked here

# %%
sinusoidal = read_json(inputs["sinusoidal"])
n_none = int(sinusoidal["n_no_resonance"])
rows.append({"source": "single_axis_sinusoidal", "id": "fig6-resonance", "where": "figure 6 caption",
             "seed": "each combination is driven at resonance",
             "corrected": f"{n_none} of {sinusoidal['n_combinations']} pairs have no resonance "
                          "(omega_0^2 <= 2 lambda^2); their panels say so",
             "how": "single_axis.resonance() is None for " + sinusoidal["no_resonance"].replace("$", ""),
             "passed": n_none > 0})

with open(inputs["comparison"]) as fh:
    table = [r for r in csv.DictReader(fh) if r["series_applicable"] == "True"]
above = [r for r in table if float(r["gamma_max_series"]) > float(r["gamma_max_exact"])]
below = len(table) - len(above)
rows.append({"source": "linearity", "id": "eq45-upper-bound", "where": "after (45)",
             "seed": "the positive root gives an upper bound of gamma",
             "corrected": "an estimate: it lies above the exact gamma_max in "
                          f"{len(above)} and below it in {below} of {len(table)} verified cases",
             "how": "exact roots of |r - 1| = E against the series, linearity notebook table",
             "passed": 0 < len(above) < len(table)})

f2 = forcing.POLYNOMIAL
reaches = sm.solve(sm.Eq(f2, A_f), t)
moving = sm.solve(sm.Eq(f2.diff(t), 0), t)
rows.append({"source": "errata", "id": "f2-stop", "where": "Sec. 2.2.1",
             "seed": "decelerates to a stop at x = 1",
             "corrected": r"f_2 < A \text{ for all } t;\ f_2 \to A,\ \dot f_2 \to 0 \text{ only as } t \to \infty",
             "how": f"SymPy: f_2 = A has solutions {reaches}, and f_2' = 0 only at t = {moving}",
             "passed": reaches == [] and moving == [0]})

# %%
failed = [r["id"] for r in rows if not r["passed"]]
assert not failed, f"errata whose checks did not pass: {failed}"
print(f"{len(rows)} errata, every check passed")
write_json(outputs["errata"], {"errata": rows})
write_json(outputs["tables"], {"errata": errata.table(rows)})
write_json(outputs["numbers"], {"n_errata": str(len(rows))})
