"""The sweep through Snakemake's generic cluster executor, with a local submit command."""

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from conftest import ROOT, TINY, job_counts, sweep_folder, workflow
from mems_accel.pipeline import paths, warm

NOT_PASSED_ON = f"no fork server ({warm.VARIABLE} unset: the build started none, or a cluster node)"


@pytest.mark.slow
def test_sweep_points_run_through_the_cluster_executor_one_submission_each(tiny_build, tmp_path):
    """With the profile as the README gives it, into a build folder of its own (--directory).
    The rule graph and a copy into `figures/` run beside the points, and stay local."""
    build = sweep_folder(tiny_build, tmp_path / "build")
    targets = sorted(
        p.relative_to(tiny_build.root).as_posix()
        for p in (tiny_build.root / "results/sweep/points").glob("*.json")
    )
    assert len(targets) >= 2  # otherwise a grouping of points would not show
    figure = Path("figures", "single_axis_schematic.png")
    (build / paths.staged(figure)).parent.mkdir(parents=True)
    shutil.copy2(tiny_build.root / paths.staged(figure), build / paths.staged(figure))
    local = [figure.as_posix(), "results/workflow/rulegraph.dot"]
    # As a user types it in the checkout: the profile by its relative path, the build elsewhere.
    profile = "profiles/cluster-local"
    proc = workflow(build, "--profile", profile, *targets, *local, timeout=300, cwd=ROOT)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert job_counts(proc) == {"sweep_point": len(targets), "publish_figure": 1, "rulegraph": 1}
    # Of the jobs that start through the fork server, only the rule graph's runs here.
    assert f"every job {warm.COLD}: this build runs 1 job here" in proc.stderr, proc.stderr[-3000:]
    submissions = (build / "logs" / "cluster" / "submissions.log").read_text().splitlines()
    # Ungrouped (rules/sweep.smk): one scheduler job per point, each running that point; the
    # rule graph and the copy ran here.
    assert len(submissions) == len(targets)
    assert all("sweep_point" in line for line in submissions)
    assert (build / figure).read_bytes() == (tiny_build.root / figure).read_bytes()
    assert "digraph" in (build / local[1]).read_text()
    for target in targets:  # the same bytes as the local run, whose jobs started warm
        assert (build / target).read_bytes() == (tiny_build.root / target).read_bytes()
        log = Path("logs", "sweep", f"{Path(target).stem}.log")  # rules/sweep.smk
        assert warm.COLD not in (tiny_build.root / log).read_text()
        # A compute node cannot reach the fork server's socket: its jobs start cold.
        said = (build / log).read_text().splitlines()[0]
        assert said == f"mems_accel.pipeline.sweep_point {warm.COLD}: {NOT_PASSED_ON}", said


@pytest.mark.slow
def test_a_failing_point_leaves_the_other_points_outputs(tiny_build, tmp_path):
    """A point that fails on the cluster takes no other point's output with it.

    The drive F = 1e307 m overflows the orbit's arithmetic, a failure of that point alone,
    injected through the config; the other point must finish and keep its file, whichever
    points the scheduler would have run together.
    """
    build = sweep_folder(tiny_build, tmp_path / "build")
    good, bad = 0.01, 1e307
    grid = tmp_path / "grid.yaml"
    # YAML reads "1e+307" as text: the mantissa needs its point.
    grid.write_text(f"sweep:\n  default: {{k: [10.0], c: [3.0], F: [{good:.1e}, {bad:.1e}]}}\n")
    targets = [paths.sweep_point(10.0, 3.0, F).as_posix() for F in (good, bad)]
    proc = workflow(
        build,
        "--profile",
        "profiles/cluster-local",
        "--keep-going",
        *targets,
        config=[TINY, grid],
        timeout=300,
        cwd=ROOT,
    )
    assert proc.returncode != 0, "the overflowing point did not fail"
    assert "OverflowError" in (build / "logs" / "sweep" / "k10_c3_F1e+307.log").read_text()
    assert not (build / targets[1]).exists()
    kept = build / targets[0]
    assert kept.read_bytes() == (tiny_build.root / targets[0]).read_bytes()
    # The same command again reruns the failed point alone.
    again = workflow(build, "--dry-run", *targets, config=[TINY, grid], cwd=ROOT)
    assert again.returncode == 0, again.stderr[-3000:]
    assert job_counts(again) == {"sweep_point": 1}, again.stdout[-3000:]
    assert f"output: {targets[1]}" in again.stdout, again.stdout[-3000:]


def test_the_submit_script_starts_the_job_without_the_fork_servers_socket(tmp_path):
    """submit.sh drops the variable that names the fork server's socket, as a scheduler must:
    the job starts as on a compute node, which cannot reach the socket.  (A cluster build
    itself starts no fork server, since its jobs are not local, so the test above cannot see
    this.)"""
    jobscript = tmp_path / "job.sh"
    seen = tmp_path / "seen"
    jobscript.write_text(f'env > "{seen}.tmp" && mv "{seen}.tmp" "{seen}"\n')
    env = {**os.environ, warm.VARIABLE: str(tmp_path / "fork-server.sock"), "KEPT": "yes"}
    submit = ROOT / "profiles" / "cluster-local" / "submit.sh"
    proc = subprocess.run(
        ["bash", str(submit), str(jobscript)], cwd=tmp_path, env=env, capture_output=True, text=True
    )
    assert proc.returncode == 0 and proc.stdout.strip().isdigit(), proc.stderr  # a job id
    for _ in range(200):  # the job runs in the background
        if seen.exists():
            break
        time.sleep(0.05)
    names = {line.split("=", 1)[0] for line in seen.read_text().splitlines()}
    assert "KEPT" in names and warm.VARIABLE not in names
