"""The workflow as a user runs it: on a folder of its own, with a configuration of its own.

Builds use the tiny configuration (``.test/config.yaml``) through the shared ``tiny_build``
fixture; the real configuration is built once, by ``full_build`` (test_figures.py).
"""

import os
import re
import shutil
from pathlib import Path

import pytest

from conftest import ROOT, TINY, ForkedSnakemake, scheduled, workflow
from mems_accel.pipeline import deps, manifest, paths
from mems_accel.pipeline.steps import STEPS

NOTEBOOK_RUNNER = ROOT / paths.PACKAGE / "pipeline" / "notebook.py"


@pytest.mark.slow
def test_lint_finds_nothing_but_the_missing_conda_environments(tmp_path):
    """The one lint left is by design: the project installs with pip, not conda."""
    proc = workflow(tmp_path, "--lint")  # in a folder of its own, as the --dag below
    text = proc.stdout + proc.stderr
    found = {line.strip() for line in text.splitlines() if line.startswith("    * ")}
    assert found <= {"* Specify a conda environment or container for each rule.:"}, found


@pytest.mark.slow
def test_dag_is_rendered_without_graphviz(tmp_path):
    # In a folder of its own: Snakemake logs even a --dag, and the checkout must stay as it is
    # while the shared builds run.
    proc = workflow(tmp_path, "--dag")
    assert proc.returncode == 0 and "digraph" in proc.stdout


# --- the tiny build in a folder of its own ------------------------------------------------------


@pytest.mark.slow
def test_a_build_in_its_own_folder_writes_nothing_into_the_checkout(tiny_build):
    for name in manifest.outputs_to_rebuild():
        assert (tiny_build.root / name).is_file(), f"the build did not write {name}"
    before, after = tiny_build.checkout_before, tiny_build.checkout_after
    changed = sorted(k for k in before.keys() | after.keys() if before.get(k) != after.get(k))
    assert not changed, changed


@pytest.mark.slow
def test_a_built_folder_has_nothing_to_do_even_after_it_moves(tiny_build, tmp_path):
    assert scheduled(workflow(tiny_build.root, "--dry-run")) == set()
    moved = tmp_path / "moved"
    shutil.copytree(tiny_build.root, moved, symlinks=True)
    proc = workflow(moved, "--dry-run")
    assert proc.returncode == 0, proc.stderr
    assert scheduled(proc) == set(), proc.stdout[-3000:]


@pytest.mark.slow
def test_changing_one_parameter_reruns_only_what_depends_on_it(tiny_build):
    proc = workflow(tiny_build.root, "--dry-run", "--config", "linearity={rtol: 2.0e-9}")
    assert proc.returncode == 0, proc.stderr
    assert scheduled(proc) == {"linearity", "errata", "report", "all"}


@pytest.mark.slow
def test_a_list_on_the_command_line_is_typed_like_the_file(tiny_build):
    proc = workflow(tiny_build.root, "--dry-run", "--config", "single_axis={k: [1, 4]}")
    assert proc.returncode == 0, proc.stderr + proc.stdout
    assert {"single_axis_sinusoidal", "single_axis_polynomial", "linearity"} <= scheduled(proc)
    assert "dual_axis_simulation" not in scheduled(proc)


@pytest.mark.slow
def test_executed_notebooks_show_their_figures(tiny_build):
    import nbformat

    for name, step in STEPS.items():
        if not step.figures():
            continue
        nb = nbformat.read(tiny_build.root / step.executed, as_version=4)
        images = [
            o
            for c in nb.cells
            if c.cell_type == "code"
            for o in c.get("outputs", [])
            if "image/png" in o.get("data", {})
        ]
        stills = [f for f in step.figures().values() if f.suffix == ".png"]
        assert len(images) >= len(stills), f"{name}: {len(images)} images for {len(stills)} figures"
        html = (tiny_build.root / step.html).read_text()
        assert len(re.findall(r'<img [^>]*src="data:image/png;base64,', html)) >= len(stills), name


@pytest.mark.slow
def test_snakemake_report_bundles_every_figure_with_its_caption(tiny_build):
    proc = workflow(tiny_build.root, "--report", "report.zip")
    assert proc.returncode == 0, proc.stderr[-3000:]
    import zipfile

    with zipfile.ZipFile(tiny_build.root / "report.zip") as bundle:
        names = bundle.namelist()
    for figure in manifest.expected_files():
        if figure.startswith("figures/"):
            assert any(n.endswith(figure.split("/")[-1]) for n in names), figure
    caption = (
        tiny_build.root / "results/report/captions/phase_portraits_sinusoidal.rst"
    ).read_text()
    assert "Phase portraits" in caption and "{{" not in caption


# --- dependencies computed from the imports ---------------------------------------------------


def _package_files():
    return sorted(
        p for p in (ROOT / paths.PACKAGE).rglob("*") if p.is_file() and "__pycache__" not in p.parts
    )


def _expected_steps(module):
    """The notebook steps (and other rules) whose code closure holds `module`."""
    src = ROOT / "src"
    runner = deps.closure([NOTEBOOK_RUNNER], src)
    steps = {
        name
        for name, step in STEPS.items()
        if module in deps.closure([ROOT / step.notebook, NOTEBOOK_RUNNER], src)
    }
    rules = {
        "report": deps.closure([ROOT / paths.PACKAGE / "pipeline" / "report.py"], src),
        "sweep_point": deps.closure([ROOT / paths.PACKAGE / "pipeline" / "sweep_point.py"], src),
        "rulegraph": deps.closure(
            [
                ROOT / "Snakefile",
                *(ROOT / "rules").glob("*.smk"),
                ROOT / paths.PACKAGE / "figures" / "dag.py",
            ],
            src,
        ),
    }
    assert set(runner) <= set(rules["report"]) | set(runner)
    return steps | {rule for rule, files in rules.items() if module in files}


def test_hand_written_import_edges():
    """A few edges written out by hand, so the computed graph does not only agree with itself."""
    src, pkg = ROOT / "src", ROOT / paths.PACKAGE

    def closure_of(step):
        return {
            p.relative_to(pkg).as_posix() for p in deps.closure([ROOT / STEPS[step].notebook], src)
        }

    assert {"single_axis.py", "forcing.py", "_validate.py"} <= closure_of("single_axis_sinusoidal")
    assert "forcing.py" in closure_of("single_axis_polynomial")  # once missed by a hand-kept list
    # The errata's data file sits beside their module; their computations are imported by name.
    assert {
        "checks/errata.py",
        "checks/errata.yaml",
        "checks/claims_single_axis.py",
        "checks/claims_dual_axis.py",
        "checks/claims_linearity.py",
    } <= closure_of("errata")
    assert "dual_axis.py" in closure_of("schematics")  # likewise
    assert "figures/matplotlibrc" in closure_of("schematics")  # a data file beside style.py
    assert "pipeline/report.py" in {
        p.relative_to(pkg).as_posix() for p in deps.closure([NOTEBOOK_RUNNER], src)
    }
    sweep = {
        p.relative_to(pkg).as_posix()
        for p in deps.closure([pkg / "pipeline" / "sweep_point.py"], src)
    }
    assert {"single_axis.py", "dual_axis.py", "linearity.py", "sweep.py"} <= sweep
    assert "derivation/single_axis.py" not in closure_of("realistic")


@pytest.mark.slow
def test_the_build_recorded_every_file_of_each_steps_import_graph(tiny_build):
    """Snakemake's own record of what each job read holds the files of its import graph."""
    proc = workflow(tiny_build.root, "--detailed-summary")
    assert proc.returncode == 0, proc.stderr[-3000:]
    for name, step in STEPS.items():
        row = next(line for line in proc.stdout.splitlines() if line.startswith(f"{step.html}\t"))
        recorded = {Path(p) for p in row.split("\t")[4].split(",") if p}
        closure = set(deps.closure([ROOT / step.notebook, NOTEBOOK_RUNNER], ROOT / "src"))
        assert closure <= recorded, (name, sorted(closure - recorded))
        assert {p for p in recorded if ROOT / "src" in p.parents} == closure, name


def _downstream(rules, dot):
    """`rules` and every rule that uses their outputs, from the rule graph."""
    from mems_accel.figures import dag

    nodes, edges = dag.parse(dot)
    found = set(rules)
    for _ in nodes:
        found |= {nodes[b] for a, b in edges if nodes[a] in found}
    return found


def _edit_each(modules, base, tiny):
    """Edit each of `modules` in turn in a copy of the checkout; the rules wrongly scheduled."""
    checkout = manifest.project_copy(base / "checkout", ROOT)
    build = base / "build"
    shutil.copytree(tiny, build, symlinks=True)
    snakemake = ForkedSnakemake(build)
    # mtime only: the copy's source paths differ from those the tiny build recorded.
    args = ["-s", str(checkout / "Snakefile"), "--configfile", str(TINY), "--cores", "1",
            "--rerun-triggers", "mtime"]  # fmt: skip
    assert snakemake("--touch", *args)[0] == 0
    code, dot = snakemake("--rulegraph", *args)
    dot = dot[dot.index("digraph") :]
    wrong = {}
    for module in modules:
        copy = checkout / module.relative_to(ROOT)
        original, stat = copy.read_bytes(), copy.stat()
        edit = b"\n/* edited */\n" if copy.suffix == ".css" else b"\n# edited\n"
        copy.write_bytes(original + edit)
        try:
            code, out = snakemake("--dry-run", *args)
        finally:  # as it was, mtime included, so it does not count as edited next time
            copy.write_bytes(original)
            os.utime(copy, ns=(stat.st_atime_ns, stat.st_mtime_ns))
        assert code == 0, out[-3000:]
        want = _downstream(_expected_steps(module), dot)
        if (got := scheduled(out) - {"all"}) != want - {"all"}:
            wrong[module.relative_to(ROOT).as_posix()] = {"want": sorted(want), "got": sorted(got)}
    return wrong


@pytest.mark.slow
def test_editing_each_package_file_reruns_exactly_the_steps_that_import_it(tiny_build, tmp_path):
    """Each file of the package, edited in turn, reruns the steps that import it and what uses
    their results, nothing else.  Two copies share the files, one per core."""
    from concurrent.futures import ThreadPoolExecutor

    files = _package_files()
    halves = [files[0::2], files[1::2]]
    with ThreadPoolExecutor(2) as pool:
        results = pool.map(lambda i: _edit_each(halves[i], tmp_path / f"copy{i}", tiny_build.root),
                           range(2))  # fmt: skip
        wrong = {k: v for result in results for k, v in result.items()}
    assert not wrong, wrong
