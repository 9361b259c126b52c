"""The sweep through Snakemake's generic cluster executor, with a local submit command."""

import math
import shutil

import pytest

from conftest import ROOT, workflow

BATCH = 2  # group-components of the sweep group in profiles/cluster-local


@pytest.mark.slow
def test_sweep_points_run_in_batches_through_the_cluster_executor(tiny_build, tmp_path):
    build = tmp_path / "build"
    numeric = "results/dual_axis_derivation/numeric.json"
    (build / numeric).parent.mkdir(parents=True)
    shutil.copy2(tiny_build.root / numeric, build / numeric)  # the sweep's only input
    targets = sorted(
        p.relative_to(tiny_build.root).as_posix()
        for p in (tiny_build.root / "results/sweep/points").glob("*.json")
    )
    assert len(targets) >= BATCH  # otherwise batching would not show
    profile = ROOT / "profiles" / "cluster-local"
    proc = workflow(build, "--profile", str(profile), *targets, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    submissions = (build / "logs" / "cluster" / "submissions.log").read_text().splitlines()
    # N points in groups of BATCH: fewer scheduler jobs than points.
    assert len(submissions) == math.ceil(len(targets) / BATCH) < len(targets)
    for target in targets:  # the same bytes as the local run
        assert (build / target).read_bytes() == (tiny_build.root / target).read_bytes()
