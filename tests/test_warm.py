"""Warm starts: a job forked from the fork server behaves as the same job started cold."""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest

from conftest import ROOT, workflow
from mems_accel.pipeline import manifest, warm
from mems_accel.pipeline.steps import STEPS

# A job that reports what it sees, then exits with the code it is given.
PROBE = """
import gc, json, os, sys
preloaded, frozen = "numpy" in sys.modules, gc.get_freeze_count()
import mems_accel
print(json.dumps({
    "cwd": os.getcwd(), "argv": sys.argv[1:], "marker": os.environ.get("PROBE_MARKER"),
    "preloaded": preloaded, "frozen": frozen, "package": mems_accel.__file__,
    "path0": sys.path[0],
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
def fork_server():
    t = warm.ForkServer()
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


@pytest.mark.slow  # over a second: the full suite runs it
def test_a_forked_job_gets_the_jobs_folder_environment_arguments_streams_and_code(job, fork_server):
    work, env, other = job
    proc = _job(["3", "x y"], work, {**env, warm.VARIABLE: fork_server.path})
    assert proc.returncode == 3, proc.stderr
    seen = json.loads(proc.stdout)
    assert seen["preloaded"], "the job did not start warm"
    # What it inherits is out of its garbage collections (warm.serve).
    assert seen["frozen"] > 100_000, seen["frozen"]
    assert seen["cwd"] == str(work) and seen["path0"] == str(work)
    assert seen["argv"] == ["3", "x y"] and seen["marker"] == "from the job"
    # The fork server imported this checkout's mems_accel; the job imports its own.
    assert seen["package"] == str(other / "__init__.py")
    assert proc.stderr.strip() == "to stderr"


def _assert_cold(proc, why):
    """The probe ran cold to its normal end, after one line on stderr that says why."""
    assert proc.returncode == 3, proc.stderr
    seen = json.loads(proc.stdout)
    assert not seen["preloaded"] and seen["frozen"] == 0, "the job started warm"
    assert seen["argv"] == ["3", "x y"] and seen["marker"] == "from the job"
    said, *rest = proc.stderr.splitlines()
    assert said.startswith(f"probe {warm.COLD}: ") and why in said, said
    assert rest == ["to stderr"]


@pytest.fixture
def short_dir():
    """A folder with a short path: a socket's path has a length limit (108 bytes on Linux)."""
    folder = tempfile.mkdtemp(prefix="warm-test-")
    yield Path(folder)
    shutil.rmtree(folder)


def _stale_socket(path):
    """A socket file that nothing listens on any more, as a killed fork server leaves it."""
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.bind(str(path))
    sock.close()
    return path


@pytest.mark.parametrize(
    ("value", "why"),
    [
        (None, f"{warm.VARIABLE} unset"),  # a cluster node: the variable is not passed on
        ("off", "warm starts are off"),
        ("OFF", "warm starts are off"),
        ("missing", "No such file or directory"),  # a node where the variable is passed on
        ("file", "Connection refused"),
        ("stale", "Connection refused"),
    ],
)
def test_without_a_reachable_fork_server_the_job_starts_cold(job, short_dir, value, why):
    work, env, _ = job
    env = {k: v for k, v in env.items() if k != warm.VARIABLE}
    if value in ("missing", "file", "stale"):
        path = short_dir / value
        if value == "file":
            path.write_text("not a socket")
        elif value == "stale":
            _stale_socket(path)
        value = str(path)
    if value is not None:
        env[warm.VARIABLE] = value
    _assert_cold(_job(["3", "x y"], work, env), why)


def test_a_fork_server_that_starts_nothing_leaves_the_job_to_start_cold(job, short_dir):
    """One that takes the connection and closes it, as a fork server stopping at the build's end."""
    work, env, _ = job
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(str(short_dir / "socket"))
    listener.listen(1)

    def refuse():
        conn, _ = listener.accept()
        conn.close()

    thread = threading.Thread(target=refuse, daemon=True)
    thread.start()
    proc = _job(["3", "x y"], work, {**env, warm.VARIABLE: str(short_dir / "socket")})
    thread.join(timeout=10)
    listener.close()
    _assert_cold(proc, "the fork server did not start it")


@pytest.mark.slow  # the fork server's imports take seconds (as for every test that uses it)
def test_off_linux_the_job_starts_cold_even_with_a_fork_server(job, fork_server):
    work, env, _ = job
    off_linux = (
        "import sys; sys.platform = 'darwin'; from mems_accel.pipeline import warm; "
        "sys.exit(warm.main(sys.argv[1:]))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", off_linux, "probe", "3", "x y"],
        cwd=work,
        env={**env, warm.VARIABLE: fork_server.path},
        capture_output=True,
        text=True,
        timeout=120,
    )
    _assert_cold(proc, "warm starts need Linux, this is darwin")


@pytest.mark.parametrize(
    ("platform", "value", "why"),
    [("darwin", None, "need Linux, this is darwin"), ("linux", "off", "warm starts are off")],
)
def test_off_linux_or_switched_off_a_build_starts_no_fork_server(
    monkeypatch, capsys, platform, value, why
):
    monkeypatch.setattr(sys, "platform", platform)
    monkeypatch.setattr(warm, "ForkServer", lambda: pytest.fail("a fork server was started"))
    monkeypatch.delenv(warm.VARIABLE, raising=False)
    if value is not None:
        monkeypatch.setenv(warm.VARIABLE, value)
    assert warm.start_for_build() is None
    assert os.environ.get(warm.VARIABLE) == value  # the jobs see what the build saw
    said = capsys.readouterr().err.splitlines()
    assert len(said) == 1 and warm.COLD in said[0] and why in said[0], said


@pytest.mark.parametrize("jobs", [0, 1, warm.MIN_JOBS - 1])
def test_a_build_with_too_few_jobs_starts_no_fork_server(monkeypatch, capsys, jobs):
    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.setattr(warm, "ForkServer", lambda: pytest.fail("a fork server was started"))
    monkeypatch.setenv(warm.VARIABLE, "/an/enclosing/builds/socket")
    assert warm.start_for_build(jobs=jobs) is None
    assert warm.VARIABLE not in os.environ  # its jobs do not fork from another build's server
    said = capsys.readouterr().err.splitlines()
    assert len(said) == 1 and f"every job {warm.COLD}: this build runs {jobs} job" in said[0], said


def test_on_linux_a_build_starts_its_fork_server_and_names_its_socket(monkeypatch, capsys):
    class Started:
        path = "/where/the/socket/is"

    monkeypatch.setattr(sys, "platform", "linux")
    monkeypatch.setattr(warm, "ForkServer", Started)
    for jobs in (None, warm.MIN_JOBS, 10 * warm.MIN_JOBS):  # None: the count is not known
        monkeypatch.setenv(warm.VARIABLE, "/a/stale/socket")
        assert isinstance(warm.start_for_build(jobs=jobs), Started)
        assert os.environ[warm.VARIABLE] == Started.path
    assert capsys.readouterr().err == ""


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    with open(f"/proc/{pid}/stat") as fh:  # a zombie waits only to be reaped
        return fh.read().split(") ")[-1][0] != "Z"


def _start_sleeper(job, fork_server, tmp_path):
    work, env, _ = job
    pid_file = tmp_path / "pid"
    client = subprocess.Popen(
        [sys.executable, "-m", "mems_accel.pipeline.warm", "probe", "sleep", str(pid_file)],
        cwd=work,
        env={**env, warm.VARIABLE: fork_server.path},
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


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_a_job_stopped_or_killed_takes_its_fork_with_it(job, fork_server, tmp_path, sig):
    client, fork = _start_sleeper(job, fork_server, tmp_path)
    assert fork != client.pid
    client.send_signal(sig)
    client.wait(timeout=30)
    assert client.returncode != 0
    assert _gone(fork), f"the fork {fork} outlived its job"


@pytest.mark.slow  # over a second: the full suite runs it
def test_the_fork_server_ends_with_the_build_that_started_it(tmp_path):
    """A build that dies without stopping its fork_server (SIGKILL, a crash) leaves nothing."""
    starter = subprocess.run(
        [
            sys.executable,
            "-c",
            "from mems_accel.pipeline import warm; t = warm.ForkServer(); print(t.process.pid)",
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    pid = int(starter.stdout)
    assert _gone(pid, within=30), "the fork server outlived its build"


# A fork server whose socket is slow to listen: the gap between a bind and a listen, widened.
_SLOW_LISTEN = """
import socket, sys, time
listen = socket.socket.listen
socket.socket.listen = lambda self, n: (time.sleep(0.3), listen(self, n))[1]
from mems_accel.pipeline import warm
warm.serve(sys.argv[1], int(sys.argv[2]), ["json"])
"""


def test_a_client_that_finds_the_socket_can_connect(short_dir):
    """The socket's path appears only once it listens (ForkServer waits for the path alone):
    a connection then is never refused."""
    path = os.path.join(short_dir, "socket")
    server = subprocess.Popen([sys.executable, "-c", _SLOW_LISTEN, path, str(os.getpid())])
    try:
        deadline = time.monotonic() + 30
        while not os.path.exists(path):
            assert time.monotonic() < deadline and server.poll() is None, "no socket"
            time.sleep(0.005)
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as conn:
            conn.connect(path)  # ConnectionRefusedError if it is not listening yet
    finally:
        server.terminate()
        server.wait(timeout=10)


def test_a_bare_call_says_how_to_use_it():
    proc = subprocess.run(
        [sys.executable, "-m", "mems_accel.pipeline.warm"], capture_output=True, text=True
    )
    assert proc.returncode == 2 and "MODULE" in proc.stderr


# What only the fork server and the build use: a job's own process, which imports warm.py to
# ask for its fork, goes without them.
SERVER_MODULES = {"subprocess", "tempfile", "threading", "traceback", "runpy", "pathlib",
                  "contextlib"}  # fmt: skip


def test_a_jobs_process_imports_none_of_the_fork_servers_modules():
    probe = (
        "import sys; before = set(sys.modules); import mems_accel.pipeline.warm; "
        "print(' '.join(sorted(set(sys.modules) - before)))"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True
    )
    loaded = set(proc.stdout.split())
    assert "mems_accel.pipeline.warm" in loaded  # the probe saw the import
    assert not loaded & SERVER_MODULES, sorted(loaded & SERVER_MODULES)


def test_the_fork_server_never_preloads_this_package():
    assert not [m for m in warm.PRELOAD if m.split(".")[0] == "mems_accel"]
    text = Path(warm.__file__).read_text()
    assert "import mems_accel" not in text and "from mems_accel" not in text


_DRAW = """
import hashlib, io, sys
from mems_accel.pipeline import warm
from matplotlib.mathtext import MathTextParser
if sys.argv[1] == "warm":
    warm._compile_caches()
    assert MathTextParser._parser is not None, "no mathtext parser built"
from mems_accel.figures import style
fig, ax = style.figure(figsize=(3, 2))
ax.plot([1.0, 2.0, 5.0], [3.0, 1.0, 2.0], label=r"$\\dot q_1 / \\gamma^2$")
ax.set_xlabel(r"$\\lambda\\,\\omega_0$ [rad/s]")
ax.set_yscale("log")
ax.legend()
fig.tight_layout()
buffer = io.BytesIO()
fig.savefig(buffer, format="png")
print(hashlib.sha256(buffer.getvalue()).hexdigest())
"""


def test_the_fork_servers_figure_fills_matplotlibs_caches_and_changes_no_figure():
    """The fork server saves a figure of its own before its first fork (_compile_caches): a
    job's figure then has the bytes it has in a process that drew nothing before."""
    digests = {}
    for mode in ("warm", "fresh"):
        proc = subprocess.run(
            [sys.executable, "-c", _DRAW, mode],
            capture_output=True,
            text=True,
            env=manifest.env_for(ROOT),
        )
        assert proc.returncode == 0, proc.stderr[-2000:]
        digests[mode] = proc.stdout.strip()
    assert digests["warm"] == digests["fresh"]


@pytest.mark.slow
def test_with_warm_starts_off_a_step_writes_the_bytes_it_writes_warm(tiny_build, tmp_path):
    """One notebook step with a figure, built cold on its own, against the tiny build's run.

    The whole tiny build twice would double the suite's longest build; this step runs the
    path every notebook step takes (the runner, IPython's shell, Matplotlib's inline backend),
    and tests/test_cluster.py compares the sweep points, which run a plain module, cold.
    """
    step = STEPS["realistic"]
    assert not step.input  # it builds in an empty folder
    log = Path("logs", "notebooks", f"{step.name}.log")  # rules/notebooks.smk
    assert warm.COLD not in tiny_build.output + (tiny_build.root / log).read_text()
    build = tmp_path / "build"
    build.mkdir()
    targets = [str(p) for p in step.output.values()]
    proc = workflow(build, *targets, env=manifest.env_for(build, **{warm.VARIABLE: warm.OFF}))
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert f"every job {warm.COLD}: warm starts are off" in proc.stderr
    said = (build / log).read_text().splitlines()[0]
    assert said.startswith(f"mems_accel.pipeline.notebook {warm.COLD}: warm starts are off"), said
    assert step.figures()
    for target in targets:
        assert (build / target).read_bytes() == (tiny_build.root / target).read_bytes(), target
    # The README: a warm job's benchmark counts only its own small process, not its fork.
    bench = Path("benchmarks", f"{step.name}.tsv")  # rules/notebooks.smk
    cold, forked = (_benchmark(root / bench) for root in (build, tiny_build.root))
    assert forked["cpu_time"] < cold["cpu_time"] / 10, (cold, forked)
    assert forked["max_rss"] < cold["max_rss"] / 3, (cold, forked)


def _benchmark(path):
    """The columns of a one-run Snakemake benchmark file, as numbers."""
    header, row = path.read_text().splitlines()
    return {k: float(v) for k, v in zip(header.split("\t"), row.split("\t")) if k != "h:m:s"}


@pytest.mark.slow
def test_the_rule_graph_job_logs_why_it_starts_cold_and_writes_the_bytes_it_writes_warm(
    tiny_build, tmp_path
):
    """The rule graph's job is a pipe (Snakemake's graph into the drawer's parser): the line
    the parser's cold start says is in the job's log too, as for every other job."""
    target, log = Path("results", "workflow", "rulegraph.dot"), Path("logs", "rulegraph.log")
    build = tmp_path / "build"
    build.mkdir()
    proc = workflow(build, str(target))  # one job: no fork server (warm.MIN_JOBS)
    assert proc.returncode == 0, proc.stderr[-3000:]
    said = (build / log).read_text().splitlines()
    assert f"mems_accel.figures.dag {warm.COLD}: no fork server" in "\n".join(said), said
    assert (build / target).read_bytes() == (tiny_build.root / target).read_bytes()
