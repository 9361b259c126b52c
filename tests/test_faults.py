"""Behaviour under faults: a killed build, a failing notebook, a bad config, no network.
Each leaves either the right result or a clear error, and never a half-written file.  A failed
integration is tested with each model (test_single_axis.py, test_dual_axis.py)."""

import hashlib
import re
from pathlib import Path

import jupytext
import pytest
import yaml

from conftest import ROOT, TINY, check_against, leftovers, workflow
from mems_accel.pipeline import manifest
from mems_accel.pipeline.steps import STEPS


def snapshot(root, exclude=()):
    """(mtime, sha256) of every built file: figures, paper/report.*, results."""
    root = Path(root)
    files = [
        *(root / "figures").rglob("*"),
        *(root / "paper").glob("report.*"),
        *(root / "results").rglob("*"),
    ]
    return {
        str(p.relative_to(root)): (p.stat().st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
        for p in files
        if p.is_file() and str(p.relative_to(root)) not in exclude
    }


# --- a build killed halfway ------------------------------------------------------------------


@pytest.mark.slow
def test_killed_build_is_finished_by_the_build_command(full_build):
    """full_build was killed with SIGKILL halfway, then finished by the README's command."""
    kill = full_build.kill
    assert not kill.alive, f"processes {kill.alive} outlived the killed build"
    assert kill.incomplete, "no job was running when the build was killed:\n" + kill.log[-2000:]
    assert not kill.report_existed
    assert not leftovers(full_build.root), leftovers(full_build.root)
    proc = check_against(full_build.root)  # the resumed build is byte-identical
    assert proc.returncode == 0, proc.stdout + proc.stderr


# --- a notebook that raises ------------------------------------------------------------------


@pytest.mark.slow
def test_failing_notebook_names_the_cell_and_leaves_no_output(tmp_path):
    root = manifest.project_copy(tmp_path / "project", ROOT)
    name = "schematics"  # a step with no inputs: nothing else has to run first
    step = STEPS[name]
    source = root / step.notebook
    source.write_text(source.read_text() + '\n# %%\nraise RuntimeError("injected failure")\n')
    cell = sum(c.cell_type == "code" for c in jupytext.read(source).cells)
    line = source.read_text().splitlines().index('raise RuntimeError("injected failure")') + 1
    own = [str(p) for p in (*step.output.values(), step.executed, step.html)]
    proc = workflow(root, str(step.html), snakefile=root / "Snakefile")
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert (
        f"notebooks/{name}.py: code cell {cell} (line {line}) raised RuntimeError: injected failure"
        in out
    ), out
    for rel in own:
        assert not (root / rel).exists(), f"{rel} was left behind by the failed job"
    assert not leftovers(root), leftovers(root)
    assert (root / "logs" / "notebooks" / f"{name}.failed.ipynb").is_file()


# --- a bad configuration -----------------------------------------------------------------------


@pytest.mark.slow
def test_bad_config_fails_before_any_job_and_touches_nothing(tiny_build, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"single_axis": {"m": -1.0}}))
    before = snapshot(tiny_build.root)
    proc = workflow(tiny_build.root, config=[TINY, bad])
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"`single_axis.m` ({bad}, line 2): must be > 0, got -1.0" in out, out
    assert "Job stats" not in out and not re.search(r"^\s*(local)?rule \w+:", out, re.M), out
    assert snapshot(tiny_build.root) == before


# --- no network ----------------------------------------------------------------------------------

REMOTE = re.compile(
    r"""<(?:script|img|iframe|source)\b[^>]*\bsrc\s*=\s*["']?(?:https?:)?//"""
    r"""|<link\b[^>]*\bhref\s*=\s*["']?(?:https?:)?//"""
    r"""|url\(\s*["']?(?:https?:)?//|@import\s+["']?(?:https?:)?//"""
    r"""|fonts\.googleapis|cdn\.jsdelivr|cdnjs\.|unpkg\.com""",
    re.IGNORECASE,
)


def _remote_resources(pages):
    return {str(p): m[0] for p in pages if (m := REMOTE.search(Path(p).read_text()))}


def test_committed_report_html_loads_nothing_from_the_network():
    assert not _remote_resources([ROOT / "paper" / "report.html"])


@pytest.mark.slow
def test_build_needs_no_network(full_build):
    """The shared build ran with a loopback proxy (and, where allowed, no network at all)."""
    print(f"offline build: {full_build.isolation}, {full_build.seconds:.0f} s")
    pages = [
        full_build.root / "paper" / "report.html",
        *(full_build.root / "results" / "notebooks").glob("*.html"),
    ]
    assert len(pages) == 1 + len(STEPS)
    assert not _remote_resources(pages)
