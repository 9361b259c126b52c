"""Every path the project uses, built from the project root.

The Snakefile, the notebooks and the tests import this module, so a file is named in one
place only.  ``NOTEBOOK_IO`` lists, for each notebook, the files it reads and writes; the rules
feed these to Snakemake, and a notebook opened by hand uses them as its defaults.
"""

import os
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(os.environ.get("MEMS_ACCEL_ROOT", Path(__file__).resolve().parents[2]))

CONFIG = ROOT / "config" / "config.yaml"
SCHEMA = ROOT / "config" / "config.schema.json"
NOTEBOOKS = ROOT / "notebooks"
FIGURES = ROOT / "figures"
PAPER = ROOT / "paper"
RESULTS = ROOT / "results"
LOGS = ROOT / "logs"
MATPLOTLIBRC = Path(__file__).with_name("matplotlibrc")
MANIFEST = FIGURES / "SHA256SUMS"
PACKAGE = Path(__file__).resolve().parent
# Modules every notebook step uses; a change to one reruns every notebook.  (paths.py is
# left out: Snakemake itself notices when a rule's files or parameters change.)
COMMON_CODE = ("notebook.py", "results.py", "style.py", "matplotlibrc")


def sweep_point(k, c):
    """Result file of the dual-axis sweep at spring constant `k` and damping `c`.

    Numbers are written with ``%g``; strings (Snakemake's ``"{k}"`` wildcards) pass as they are.
    """
    name = "k{}_c{}.json".format(*(x if isinstance(x, str) else f"{x:g}" for x in (k, c)))
    return RESULTS / "sweep" / "points" / name


def sweep_grid(spec):
    """The (k, c) points of the sweep section of the config: its default grid or its large one."""
    g = spec["large"] if spec["size"] == "large" else spec["default"]
    return [(float(k), float(c)) for k in g["k"] for c in g["c"]]


def rel(path):
    """`path` relative to the project root, as Snakemake wants it."""
    return str(Path(path).resolve().relative_to(ROOT.resolve()))


@dataclass(frozen=True)
class NotebookIO:
    """The files one notebook reads and writes, by role."""

    name: str
    config: tuple  # top-level config sections the notebook reads
    input: dict = field(default_factory=dict)
    output: dict = field(default_factory=dict)
    code: tuple = ()  # package modules (relative to src/mems_accel) the notebook relies on

    @property
    def source(self):
        return NOTEBOOKS / f"{self.name}.py"

    @property
    def executed(self):
        return RESULTS / "notebooks" / f"{self.name}.ipynb"

    @property
    def html(self):
        return RESULTS / "notebooks" / f"{self.name}.html"


def _results(name, *files):
    return {Path(f).stem: RESULTS / name / f for f in files}


def _figures(*files):
    return {Path(f).stem: FIGURES / f for f in files}


_SA = "single_axis_derivation"
NOTEBOOK_IO = {
    io.name: io
    for io in [
        NotebookIO(
            name=_SA,
            config=("single_axis",),
            output=_results(_SA, "equations.json", "numbers.json", "checks.json"),
            code=("derivation/single_axis.py",),
        ),
        NotebookIO(
            name="single_axis_sinusoidal",
            config=("single_axis",),
            output={
                **_results("single_axis_sinusoidal", "numbers.json", "errors.csv"),
                **_figures("phase_portraits_sinusoidal.png", "steady_state_amplitude.png"),
            },
            code=("single_axis.py", "forcing.py", "plotting.py"),
        ),
        NotebookIO(
            name="single_axis_polynomial",
            config=("single_axis",),
            output={
                **_results("single_axis_polynomial", "numbers.json", "equations.json"),
                **_figures("polynomial_forcing.png", "phase_portraits_polynomial.png"),
            },
            code=("single_axis.py", "forcing.py", "plotting.py"),
        ),
        NotebookIO(
            name="linearity",
            config=("single_axis", "linearity"),
            output={
                **_results("linearity", "numbers.json", "equations.json", "tables.json",
                           "comparison.csv", "errata.json"),
                **_figures("linearity_errors.png", "gamma_max_map.png"),
            },
            code=("linearity.py", "derivation/linearity.py"),
        ),
        NotebookIO(
            name="dual_axis_derivation",
            config=("dual_axis",),
            output=_results("dual_axis_derivation", "equations.json", "numbers.json", "errata.json",
                            "numeric.json"),
            code=("derivation/dual_axis.py", "dual_axis.py", "codegen.py"),
        ),
        NotebookIO(
            name="dual_axis_simulation",
            config=("dual_axis",),
            input={"numeric": RESULTS / "dual_axis_derivation" / "numeric.json"},
            output={
                **_results("dual_axis_simulation", "numbers.json", "runs.csv"),
                **_figures("dual_axis_stationary.png", "dual_axis_revolving.png",
                           "dual_axis_revolving_spinning_slow.png", "dual_axis_revolving_spinning_fast.png",
                           "dual_axis_damped.png"),
            },
            code=("dual_axis.py", "codegen.py", "plotting.py"),
        ),
        NotebookIO(
            name="dual_axis_animation",
            config=("dual_axis",),
            input={"numeric": RESULTS / "dual_axis_derivation" / "numeric.json"},
            output={
                **_results("dual_axis_animation", "numbers.json"),
                **_figures("dual_axis_snapshot.png", "dual_axis_animation.gif"),
            },
            code=("dual_axis.py", "codegen.py", "schematics.py"),
        ),
        NotebookIO(
            name="realistic",
            config=("realistic",),
            output={**_results("realistic", "numbers.json", "tables.json"),
                    **_figures("realistic_linear_range.png")},
            code=("linearity.py", "single_axis.py"),
        ),
        NotebookIO(
            name="errata",
            config=(),
            input={
                "single_axis": RESULTS / _SA / "checks.json",
                "sinusoidal": RESULTS / "single_axis_sinusoidal" / "numbers.json",
                "polynomial": RESULTS / "single_axis_polynomial" / "numbers.json",
                "dual_axis": RESULTS / "dual_axis_derivation" / "errata.json",
                "linearity": RESULTS / "linearity" / "errata.json",
                "comparison": RESULTS / "linearity" / "comparison.csv",
            },
            output=_results("errata", "tables.json", "numbers.json", "errata.json"),
            code=("errata.py",),
        ),
        NotebookIO(
            name="workflow_graph",
            config=(),
            input={"rulegraph": RESULTS / "workflow" / "rulegraph.dot"},
            output=_figures("workflow_graph.png"),
            code=("dag.py",),
        ),
        NotebookIO(
            name="sweep",
            config=("sweep",),
            input={"points": RESULTS / "sweep" / "points"},  # one file per grid point
            output={**_results("sweep", "numbers.json", "tables.json"),
                    **_figures("dual_axis_gamma_max.png")},
            code=("sweep.py", "linearity.py"),
        ),
        NotebookIO(
            name="schematics",
            config=("dual_axis",),
            output=_figures("single_axis_schematic.png", "dual_axis_schematic.png"),
            code=("schematics.py",),
        ),
    ]
}
