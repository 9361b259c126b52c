"""Warm starts: a job forked from the template behaves as the same job started cold."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mems_accel.pipeline import warm

# A job that reports what it sees, then exits with the code it is given.
PROBE = """
import json, os, sys
preloaded = "numpy" in sys.modules
import mems_accel
print(json.dumps({
    "cwd": os.getcwd(), "argv": sys.argv[1:], "marker": os.environ.get("PROBE_MARKER"),
    "preloaded": preloaded, "package": mems_accel.__file__, "path0": sys.path[0],
}))
print("to stderr", file=sys.stderr)
if sys.argv[1:2] == ["sleep"]:
    open(sys.argv[2], "w").write(str(os.getpid()))
    import time; time.sleep(60)
sys.exit(int(sys.argv[1]) if sys.argv[1:] and sys.argv[1].isdigit() else 0)
"""


@pytest.fixture
def job(tmp_path):
    """A folder to run in, the probe module, and the package as another checkout has it."""
    (tmp_path / "code").mkdir()
    (tmp_path / "code" / "probe.py").write_text(PROBE)
    other = tmp_path / "other" / "src" / "mems_accel"
    shutil.copytree(Path(warm.__file__).parents[1], other)
    work = tmp_path / "work"
    work.mkdir()
    pythonpath = os.pathsep.join([str(tmp_path / "code"), str(other.parent)])
    env = {**os.environ, "PYTHONPATH": pythonpath, "PROBE_MARKER": "from the job"}
    return work, env, other


@pytest.fixture(scope="module")
def template():
    t = warm.Template()
    yield t
    t.stop()


def _job(args, work, env, **kw):
    return subprocess.run(
        [sys.executable, "-m", "mems_accel.pipeline.warm", "probe", *args],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        **kw,
    )


def test_a_forked_job_gets_the_jobs_folder_environment_arguments_streams_and_code(job, template):
    work, env, other = job
    proc = _job(["3", "x y"], work, {**env, warm.VARIABLE: template.path})
    assert proc.returncode == 3, proc.stderr
    seen = json.loads(proc.stdout)
    assert seen["preloaded"], "the job did not start warm"
    assert seen["cwd"] == str(work) and seen["path0"] == str(work)
    assert seen["argv"] == ["3", "x y"] and seen["marker"] == "from the job"
    # The template imported this checkout's mems_accel; the job imports its own.
    assert seen["package"] == str(other / "__init__.py")
    assert proc.stderr.strip() == "to stderr"


def test_without_a_template_the_job_starts_cold_with_the_same_result(job, tmp_path):
    work, env, other = job
    for variable in ({}, {warm.VARIABLE: str(tmp_path / "no-such-socket")}):
        proc = _job(["3", "x y"], work, {**env, **variable})
        assert proc.returncode == 3, proc.stderr
        seen = json.loads(proc.stdout)
        assert not seen["preloaded"]
        assert seen["argv"] == ["3", "x y"] and seen["package"] == str(other / "__init__.py")


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as fh:  # a zombie waits only to be reaped
        return fh.read().split(") ")[-1][0] != "Z"


def _start_sleeper(job, template, tmp_path):
    work, env, _ = job
    pid_file = tmp_path / "pid"
    client = subprocess.Popen(
        [sys.executable, "-m", "mems_accel.pipeline.warm", "probe", "sleep", str(pid_file)],
        cwd=work,
        env={**env, warm.VARIABLE: template.path},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 60
    while not (pid_file.exists() and pid_file.read_text()):
        assert time.monotonic() < deadline and client.poll() is None, "the job did not start"
        time.sleep(0.05)
    return client, int(pid_file.read_text())


def _gone(pid, within=10.0):
    deadline = time.monotonic() + within
    while _alive(pid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_a_job_stopped_or_killed_takes_its_fork_with_it(job, template, tmp_path, sig):
    client, fork = _start_sleeper(job, template, tmp_path)
    assert fork != client.pid
    client.send_signal(sig)
    client.wait(timeout=30)
    assert client.returncode != 0
    assert _gone(fork), f"the fork {fork} outlived its job"


def test_the_template_ends_with_the_build_that_started_it(tmp_path):
    """A build that dies without stopping its template (SIGKILL, a crash) leaves nothing."""
    starter = subprocess.run(
        [
            sys.executable,
            "-c",
            "from mems_accel.pipeline import warm; t = warm.Template(); print(t.process.pid)",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    pid = int(starter.stdout)
    assert _gone(pid, within=30), "the template outlived its build"


def test_a_bare_call_says_how_to_use_it():
    proc = subprocess.run(
        [sys.executable, "-m", "mems_accel.pipeline.warm"], capture_output=True, text=True
    )
    assert proc.returncode == 2 and "MODULE" in proc.stderr


def test_the_template_never_preloads_this_package():
    assert not [m for m in warm.PRELOAD if m.split(".")[0] == "mems_accel"]
    text = Path(warm.__file__).read_text()
    assert "import mems_accel" not in text and "from mems_accel" not in text
