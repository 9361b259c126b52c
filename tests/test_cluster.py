"""The sweep through Snakemake's generic cluster executor, with a local submit command."""

import shutil

import pytest

from conftest import ROOT, SNAKEMAKE, run
from mems_accel import manifest


@pytest.mark.slow
def test_sweep_points_run_through_the_cluster_executor(tmp_path):
    numeric = ROOT / "results" / "dual_axis_derivation" / "numeric.json"
    if not numeric.exists():
        pytest.fail("build the workflow first with the README's setup command")
    copy = manifest.project_copy(tmp_path / "project")
    (copy / numeric.relative_to(ROOT)).parent.mkdir(parents=True)
    shutil.copy2(numeric, copy / numeric.relative_to(ROOT))  # the sweep's only input
    env = manifest.env_for(copy)
    targets = ["results/sweep/points/k10_c1.json", "results/sweep/points/k40_c3.json"]
    proc = run([*SNAKEMAKE, "--profile", "profiles/cluster-local", *targets], cwd=copy, env=env, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    submissions = (copy / "logs" / "cluster" / "submissions.log").read_text().splitlines()
    assert len(submissions) == len(targets)
    for target in targets:
        assert (copy / target).read_bytes() == (ROOT / target).read_bytes()  # same as the local run
