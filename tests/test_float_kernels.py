"""The fixed floating-point kernels: the variables exist, and NumPy and OpenBLAS obey them."""

import json
import os
import platform
import subprocess
import sys

import pytest

from conftest import workflow
from mems_accel.pipeline import float_kernels, manifest

PROBE = """
import json
import numpy
from numpy._core._multiarray_umath import __cpu_features__ as features
import scipy.linalg
print(json.dumps({name: on for name, on in features.items() if name.startswith("X86_V")}))
"""


def test_one_blas_thread_everywhere_and_fixed_kernels_on_x86_only():
    for machine in ("x86_64", "aarch64"):
        env = float_kernels.environment(machine)
        assert env["OPENBLAS_NUM_THREADS"] == env["OMP_NUM_THREADS"] == "1"
    assert "OPENBLAS_CORETYPE" in float_kernels.environment("x86_64")
    assert not {"OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES"} & set(
        float_kernels.environment("aarch64")
    )


@pytest.mark.skipif(platform.machine() != "x86_64", reason="the fixed kernels are x86-64 ones")
def test_numpy_and_both_openblas_builds_run_the_fixed_kernels():
    env = {**os.environ, **float_kernels.environment(), "OPENBLAS_VERBOSE": "2"}
    proc = subprocess.run(
        [sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 0, proc.stderr
    levels = json.loads(proc.stdout.splitlines()[-1])
    assert levels["X86_V2"] and not any(on for name, on in levels.items() if name != "X86_V2")
    # NumPy's OpenBLAS and SciPy's each say which core they run.
    cores = [ln for ln in (proc.stdout + proc.stderr).splitlines() if ln.startswith("Core:")]
    assert cores == ["Core: Haswell"] * 2, cores


# Imported by every Python process started with it on the path: records what the process saw.
_PROBE = """
import json, os
names = {names!r}
with open("/proc/self/cmdline", "rb") as f:
    argv = [a.decode() for a in f.read().split(b"\\0") if a]
with open(os.path.join({folder!r}, f"env-{{os.getpid()}}.json"), "w") as f:
    json.dump({{"argv": argv, "env": {{n: os.environ.get(n) for n in names}}}}, f)
"""


@pytest.mark.slow
def test_a_workflow_job_runs_with_the_fixed_kernels_whatever_the_caller_set(tmp_path):
    """rules/common.smk sets the variables for every job: each Python process of a job (the
    rule graph's two, here started cold) sees them, over what the build's caller had set."""
    fixed = float_kernels.environment()
    probe = tmp_path / "probe"
    probe.mkdir()
    probe_code = _PROBE.format(names=sorted(fixed), folder=str(tmp_path))
    (probe / "sitecustomize.py").write_text(probe_code)
    build = tmp_path / "build"
    build.mkdir()
    caller = {"OPENBLAS_CORETYPE": "Prescott", "OPENBLAS_NUM_THREADS": "4"}
    env = manifest.env_for(build, PYTHONPATH=str(probe), **caller)
    proc = workflow(build, "results/workflow/rulegraph.dot", env=env, fresh=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    seen = [json.loads(p.read_text()) for p in tmp_path.glob("env-*.json")]
    jobs = [s for s in seen if "--rulegraph" in s["argv"] or "mems_accel.figures.dag" in s["argv"]]
    assert len(jobs) == 2, [s["argv"] for s in seen]
    for job in jobs:
        assert job["env"] == fixed, job
    (build_process,) = [s for s in seen if "results/workflow/rulegraph.dot" in s["argv"]]
    assert build_process["env"]["OPENBLAS_CORETYPE"] == caller["OPENBLAS_CORETYPE"]
