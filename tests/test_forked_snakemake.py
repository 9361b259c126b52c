"""The tests' own Snakemake runs (conftest.run_snakemake): forks of a fork server that has
imported Snakemake, each the run that a fresh process makes.

(The dry runs of tests/edit_each.py and tests/edit_keys.py fork Snakemake too, from a process
of their own, ``conftest.ForkedSnakemake``, which reads each command line once: edit_keys.py
lays every changed key over the tiny configuration from one file path, so a parse that held
the file's content would schedule the first key's readers for every key.)
"""

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import conftest
from conftest import TINY, job_counts, run_snakemake, workflow
from mems_accel.pipeline import manifest, warm

# What a rule's job sees, started by the Snakemake process with its folder and environment;
# and the processes it runs under.
PROBE = textwrap.dedent(
    """
    rule seen:
        output: "seen.json"
        run:
            import json, os
            ancestors, pid = [], os.getpid()
            while pid > 1:
                pid = int(open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[1])
                ancestors.append(pid)
            with open(output[0], "w") as f:
                json.dump({"cwd": os.getcwd(), "probe": os.environ.get("PROBE"),
                           "socket": os.environ.get("MEMS_ACCEL_WARM"), "ancestors": ancestors}, f)

    rule fails:
        output: "never"
        shell: "echo the rule failed >&2; exit 3"
    """
)


@pytest.mark.slow
def test_a_forked_run_has_the_folder_environment_and_exit_code_it_is_given(tmp_path):
    snakefile = tmp_path / "Snakefile"
    snakefile.write_text(PROBE)
    folder = tmp_path / "work"
    folder.mkdir()
    env = {**manifest.env_for(folder), "PROBE": "given"}
    args = ["-s", str(snakefile), "--cores", "1"]
    proc = run_snakemake([*args, "seen.json"], folder, env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    seen = json.loads((folder / "seen.json").read_text())
    ancestors = seen.pop("ancestors")
    # Forked, unless the session starts its runs fresh (MEMS_ACCEL_WARM=off).
    assert conftest.FRESH or conftest._FORK_SERVER[0].process.pid in ancestors
    # No socket of the tests' fork server reaches the run: only what the caller gave.
    assert seen == {"cwd": str(folder), "probe": "given", "socket": env.get(warm.VARIABLE)}
    failed = run_snakemake([*args, "never"], folder, env)
    assert failed.returncode == 1 and "the rule failed" in failed.stderr, failed.stderr[-3000:]
    dry = run_snakemake([*args, "--dry-run", "--forceall", "seen.json"], folder, env)
    # A dry run's table on standard output, a job's error on standard error, as a fresh
    # process has them.
    assert "Job stats:" in dry.stdout and "Job stats:" not in dry.stderr


# The probe's run in a process of its own, with the session's switch set as given.
SWITCHED = textwrap.dedent(
    """
    import json, os, sys
    from pathlib import Path
    import conftest
    folder = Path(sys.argv[1])
    args = ["-s", sys.argv[2], "--cores", "1", "seen.json"]
    proc = conftest.run_snakemake(args, folder, conftest.manifest.env_for(folder))
    assert proc.returncode == 0, proc.stderr[-3000:]
    ancestors = json.loads((folder / "seen.json").read_text())["ancestors"]
    print(json.dumps({"fresh": bool(conftest.FRESH), "fork_server": bool(conftest._FORK_SERVER),
                      "under_caller": os.getpid() in ancestors}))
    """
)


@pytest.mark.slow
def test_with_warm_starts_off_for_the_session_a_run_is_a_fresh_process(tmp_path):
    """The README: with MEMS_ACCEL_WARM=off set for the session every run of the tests' own
    Snakemake is a fresh process under the test's, and no fork server starts."""
    snakefile = tmp_path / "Snakefile"
    snakefile.write_text(PROBE)
    folder = tmp_path / "work"
    folder.mkdir()
    env = {**manifest.env_for(folder), warm.VARIABLE: warm.OFF}
    env["PYTHONPATH"] = os.pathsep.join([str(Path(__file__).parent), env.get("PYTHONPATH", "")])
    cmd = [sys.executable, "-c", SWITCHED, str(folder), str(snakefile)]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    said = json.loads(proc.stdout.splitlines()[-1])
    assert said == {"fresh": True, "fork_server": False, "under_caller": True}


@pytest.mark.slow
def test_a_forked_run_schedules_and_fails_as_a_fresh_process_does(tiny_build, tmp_path):
    folder = tiny_build.root
    dry = ("--dry-run", "--forceall")
    want = job_counts(workflow(folder, *dry, fresh=True))
    assert want and job_counts(workflow(folder, *dry)) == want
    bad = tmp_path / "bad.yaml"
    bad.write_text("single_axis: {m: -1.0}\n")
    said = f"`single_axis.m` ({bad}, line 1): must be > 0, got -1.0"
    config = [TINY, bad]
    for proc in (workflow(folder, config=config, fresh=True), workflow(folder, config=config)):
        assert proc.returncode == 1 and said in proc.stdout + proc.stderr, proc.stderr[-3000:]
