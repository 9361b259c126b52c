"""Behaviour under faults: a killed build, a failing notebook, a bad config, a failed
integration, no network.  Each leaves either the right result or a clear error, and never a
half-written file."""

import hashlib
import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import jupytext
import numpy as np
import pytest
import yaml

from conftest import ROOT, SNAKEMAKE
from mems_accel import paths
from test_figures import check_against, env_for, project_copy, run, shared_build

TEMPORARY = ".*.tmp*"  # what style.savefig, results.write_json and report._atomic_write leave if killed


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return shared_build(tmp_path_factory)


def leftovers(root):
    return sorted(str(p.relative_to(root)) for d in ("figures", "paper", "results")
                  for p in (Path(root) / d).rglob(TEMPORARY))


def snapshot(root, exclude=()):
    """(mtime, sha256) of every built file: figures, paper/report.*, results."""
    root = Path(root)
    files = [*(root / "figures").rglob("*"), *(root / "paper").glob("report.*"), *(root / "results").rglob("*")]
    return {str(p.relative_to(root)): (p.stat().st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
            for p in files if p.is_file() and str(p.relative_to(root)) not in exclude}


def processes_of(root):
    """Processes (kernels included) running with `root` as their project root."""
    marker = f"MEMS_ACCEL_ROOT={root}".encode()
    found = []
    for d in Path("/proc").glob("[0-9]*"):
        try:
            if marker in (d / "environ").read_bytes().split(b"\0"):
                found.append(int(d.name))
        except OSError:
            continue
    return found


# --- a build killed halfway ------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="needs /proc to find the kernels")
def test_killed_build_is_finished_by_the_build_command(tmp_path):
    root = project_copy(tmp_path / "project")
    env = env_for(root)
    log = (tmp_path / "killed.log").open("w")
    build = subprocess.Popen([*SNAKEMAKE, "--cores", "2"], cwd=root, env=env, stdout=log,
                             stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while not list((root / "results").rglob("*.json")):  # a job is writing its results
            assert build.poll() is None, (tmp_path / "killed.log").read_text()
            assert time.monotonic() < deadline, "no job started within 300 s"
            time.sleep(0.1)
        assert build.poll() is None, "the build finished before it could be killed"
    finally:
        try:
            os.killpg(build.pid, signal.SIGKILL)
        except ProcessLookupError:  # already gone: the assertion above says why
            pass
        build.wait()
        log.close()
    # The notebook kernels run in sessions of their own; they notice the dead runner and exit.
    deadline = time.monotonic() + 30
    while (alive := processes_of(root)) and time.monotonic() < deadline:
        time.sleep(0.2)
    for pid in alive:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    print("left by the kill:", leftovers(root))
    assert not alive, f"processes {alive} outlived the killed build"
    incomplete = list((root / ".snakemake" / "incomplete").glob("*"))
    assert incomplete, "no job was running when the build was killed"
    assert not (root / "paper" / "report.pdf").exists()

    proc = run([*SNAKEMAKE, "--cores", "all"], root, env)  # the README's build command
    if proc.returncode != 0 and "cannot be locked" in proc.stdout + proc.stderr:
        readme = (ROOT / "README.md").read_text()
        assert "--unlock" in readme, (
            "a killed Snakemake leaves its lock behind, so the README's build command refuses "
            "to run; the README ('Interrupted build') must say to run "
            "`.venv/bin/snakemake --unlock` first")
        assert run([*SNAKEMAKE, "--unlock"], root, env).returncode == 0
        proc = run([*SNAKEMAKE, "--cores", "all"], root, env)
    assert proc.returncode == 0, proc.stderr[-4000:]
    assert not leftovers(root), leftovers(root)
    proc = check_against(root)
    assert proc.returncode == 0, proc.stdout + proc.stderr


# --- a notebook that raises ------------------------------------------------------------------

def _notebook_with_figures():
    return next(name for name, io in paths.NOTEBOOK_IO.items()
                if any(Path(p).resolve().is_relative_to(paths.FIGURES.resolve()) for p in io.output.values()))


@pytest.mark.slow
def test_failing_notebook_names_the_cell_and_leaves_no_output(built, tmp_path):
    root = tmp_path / "project"
    shutil.copytree(built.root, root, symlinks=True)
    name = _notebook_with_figures()
    io = paths.NOTEBOOK_IO[name]
    source = root / paths.rel(io.source)
    source.write_text(source.read_text() + '\n# %%\nraise RuntimeError("injected failure")\n')
    cell = sum(c.cell_type == "code" for c in jupytext.read(source).cells)
    line = source.read_text().splitlines().index('raise RuntimeError("injected failure")') + 1
    own = [paths.rel(p) for p in (*io.output.values(), io.executed, io.html)]
    others = snapshot(root, exclude=own)

    proc = run([*SNAKEMAKE, "--cores", "1", paths.rel(io.html)], root, env_for(root))
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"notebooks/{name}.py: code cell {cell} (line {line}) raised RuntimeError: injected failure" in out, out
    for rel in own:
        assert not (root / rel).exists(), f"{rel} was left behind by the failed job"
    assert snapshot(root, exclude=own) == others, "other rules' outputs changed"
    assert not leftovers(root), leftovers(root)
    assert (root / "logs" / "notebooks" / f"{name}.failed.ipynb").is_file()


# --- a bad configuration -----------------------------------------------------------------------

@pytest.mark.slow
def test_bad_config_fails_before_any_job_and_touches_nothing(built, tmp_path):
    cfg = yaml.safe_load((built.root / "config" / "config.yaml").read_text())
    cfg["single_axis"]["m"] = -1.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    before = snapshot(built.root)
    proc = run([*SNAKEMAKE, "--cores", "1", "--config", f"config={bad}"], built.root, built.env)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "`single_axis.m`" in out, out
    assert "Job stats" not in out and not re.search(r"^\s*(local)?rule \w+:", out, re.M), out
    assert snapshot(built.root) == before


# --- a failed integration ------------------------------------------------------------------------

class _Failed:
    success, message, nfev = False, "Required step size is less than spacing between numbers.", 0

    def __init__(self, rows, n):
        self.y = np.zeros((rows, n))


class _Truncated(_Failed):
    success, message = True, "The solver successfully reached the end of the integration interval."


@pytest.mark.parametrize("result", [_Failed, _Truncated], ids=["failed", "truncated"])
def test_single_axis_integrator_failure_names_the_case(monkeypatch, result):
    from mems_accel import forcing, single_axis

    t = np.linspace(0.0, 1.0, 11)
    monkeypatch.setattr(single_axis, "solve_ivp", lambda *a, **k: result(2, 5))
    with pytest.raises(RuntimeError, match=r"omega0=2, lam=0\.5, forcing=.*"):
        single_axis.simulate(omega0=2.0, lam=0.5, forcing=forcing.polynomial(A=1.0), t=t)


@pytest.mark.parametrize("result", [_Failed, _Truncated], ids=["failed", "truncated"])
def test_dual_axis_integrator_failure_names_the_motion(monkeypatch, result):
    dual_axis = pytest.importorskip("mems_accel.dual_axis")
    t = np.linspace(0.0, 1.0, 11)
    monkeypatch.setattr(dual_axis, "solve_ivp", lambda *a, **k: result(6, 5))
    with pytest.raises(RuntimeError, match="revolving_spinning"):
        dual_axis.simulate("revolving_spinning", t, gamma=5.0)


# --- no network ----------------------------------------------------------------------------------

REMOTE = re.compile(r"""<(?:script|img|iframe|source)\b[^>]*\bsrc\s*=\s*["']?(?:https?:)?//"""
                    r"""|<link\b[^>]*\bhref\s*=\s*["']?(?:https?:)?//"""
                    r"""|url\(\s*["']?(?:https?:)?//|@import\s+["']?(?:https?:)?//"""
                    r"""|fonts\.googleapis|cdn\.jsdelivr|cdnjs\.|unpkg\.com""", re.IGNORECASE)


def _remote_resources(pages):
    return {str(p): m[0] for p in pages if (m := REMOTE.search(Path(p).read_text()))}


def test_committed_report_html_loads_nothing_from_the_network():
    assert not _remote_resources([ROOT / "paper" / "report.html"])


@pytest.mark.slow
def test_build_needs_no_network(built):
    """The shared build ran with a loopback proxy (and, where allowed, no network at all)."""
    print(f"offline build: {built.isolation}, {built.seconds:.0f} s")
    pages = [built.root / "paper" / "report.html", *(built.root / "results" / "notebooks").glob("*.html")]
    assert len(pages) == 1 + len(paths.NOTEBOOK_IO)
    assert not _remote_resources(pages)
    assert not leftovers(built.root), leftovers(built.root)
