"""The sweep through Snakemake's generic cluster executor, with a local submit command."""

import shutil
import subprocess

import pytest

from conftest import ROOT, SNAKEMAKE, run


@pytest.mark.slow
def test_sweep_points_run_through_the_cluster_executor(tmp_path):
    numeric = ROOT / "results" / "dual_axis_derivation" / "numeric.json"
    if not numeric.exists():
        pytest.fail("build the workflow first with the README's setup command")
    tracked = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, check=True,
                             capture_output=True, text=True).stdout.split()
    copy = tmp_path / "project"
    for name in tracked:
        if (ROOT / name).is_file():
            (copy / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, copy / name)
    (copy / numeric.relative_to(ROOT)).parent.mkdir(parents=True)
    shutil.copy2(numeric, copy / numeric.relative_to(ROOT))
    env = {"MEMS_ACCEL_ROOT": str(copy), "PYTHONPATH": str(copy / "src")}
    targets = ["results/sweep/points/k10_c1.json", "results/sweep/points/k40_c3.json"]
    proc = run([*SNAKEMAKE, "--profile", "profiles/cluster-local", *targets], cwd=copy, env=env, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    submissions = (copy / "logs" / "cluster" / "submissions.log").read_text().splitlines()
    assert len(submissions) == len(targets)
    for target in targets:
        assert (copy / target).read_bytes() == (ROOT / target).read_bytes()  # same as the local run
