"""Shared test helpers and fixtures: the checkout, workflow runs, and the shared builds.

* ``tiny_build``: the tiny configuration (``.test/config.yaml``) built with this checkout's
  Snakefile into a folder of its own (``--directory``), as a user builds their own config.
* ``device_build``: a copy of the tiny build built again with a MEMS device laid over it.
* ``full_build``: a clean copy of the project built offline with the real configuration;
  its figures and PDF must match the committed checksum manifest byte for byte.
* ``edited_each``: what ``tests/edit_each.py`` found editing each package file in turn and
  dry-running the tiny build: the rules each edit scheduled, and those that were not expected.

The Snakemake runs of ``workflow`` and ``run_snakemake`` are forks of a fork server that has
imported Snakemake, one per process, unless the session turns warm starts off or a test asks
for a fresh process.

Each build is made once per session, only when a collected test asks for it, in the background
from the start (the tiny build first; the others once it is there), while the tests that need
none of them run.  With pytest-xdist (``-n auto``) one worker makes each build and the others
wait for it when they need it (tests/shared_build.py).
"""

import atexit
import contextlib
import functools
import gc
import json
import os
import re
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from mems_accel.pipeline import manifest, paths, warm
from shared_build import Shared

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
TINY = ROOT / paths.TEST_CONFIG
LOOPBACK_PROXY = "http://127.0.0.1:9"  # the discard port: nothing listens, nothing leaves


def readme_blocks(language):
    """The README's code blocks in `language` ("python", "sh"), each as its text."""
    return re.findall(rf"```{language}\n(.*?)```", (ROOT / "README.md").read_text(), re.S)


def run(cmd, cwd=ROOT, env=None, timeout=600):
    """Run `cmd` in `env` (default: this process's environment); return it with text output."""
    return subprocess.run(
        cmd,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=os.environ if env is None else env,
    )


def workflow(
    folder,
    *args,
    snakefile=ROOT / "Snakefile",
    config=TINY,
    env=None,
    timeout=600,
    cwd=None,
    fresh=False,
):
    """Snakemake with `snakefile` on the build folder `folder` and the configuration `config`,
    started in `cwd` (default: `folder`), through :func:`run_snakemake`; `fresh`: as a
    process of its own, for a test that watches the process start."""
    args = [*args, "-s", str(snakefile), "--directory", str(folder), "--cores", "2"]
    if config is not None:  # last: --configfile takes every word after it
        args += ["--configfile", *map(str, config if isinstance(config, list) else [config])]
    env = env or manifest.env_for(folder)
    if fresh:
        return run([*SNAKEMAKE, *args], cwd or folder, env, timeout)
    return run_snakemake(args, cwd or folder, env, timeout)


# Snakemake's modules, in an order that imports them (snakemake.storage needs snakemake.cli
# first), its argument parser with its plugins, and the library the rules' parse imports.
SNAKEMAKE_MODULES = ("snakemake.cli:get_argument_parser", "snakemake.storage", "smart_open",
                     "jsonschema")  # fmt: skip
# Where warm starts are off (MEMS_ACCEL_WARM=off for the session) or impossible, why.
FRESH = warm.unavailable(os.environ.get(warm.VARIABLE, ""))
_FORK_SERVER = []  # this process's fork server of Snakemake, once asked for
_FORK_SERVER_LOCK = threading.Lock()


def run_snakemake(args, cwd, env, timeout=600):
    """``snakemake ARGS`` in the folder `cwd` with the environment `env`, as :func:`run`
    returns it: a fork of this process's fork server of Snakemake (warm.py's, given
    :data:`SNAKEMAKE_MODULES` to load).  A run then costs its parse, its DAG and its jobs, not
    Python's start and Snakemake's import, about three quarters of a dry run.  (Its log's
    header names the fork server's folder as the run directory, which Snakemake reads once, on
    import, and uses for nothing else.)  Where warm starts are off or impossible
    (:data:`FRESH`), a fresh process, as a user starts it."""
    cmd = [*SNAKEMAKE, *args]
    if FRESH:
        return run(cmd, cwd, env, timeout)
    with _FORK_SERVER_LOCK:
        if not _FORK_SERVER:
            _FORK_SERVER.append(warm.ForkServer(SNAKEMAKE_MODULES))
            atexit.register(_FORK_SERVER[0].stop)
    with contextlib.ExitStack() as stack:
        stdin = stack.enter_context(open(os.devnull))
        out, err = (stack.enter_context(tempfile.TemporaryFile("w+")) for _ in range(2))
        conn = stack.enter_context(socket.socket(socket.AF_UNIX, socket.SOCK_STREAM))
        conn.connect(_FORK_SERVER[0].path)
        streams = (stdin.fileno(), out.fileno(), err.fileno())
        job = {"module": "snakemake", "argv": args, "cwd": str(cwd), "env": dict(env)}
        started = warm.request(conn, job, streams)
        assert started is not None, f"the fork server of Snakemake did not start {cmd}"
        conn.settimeout(timeout)
        try:
            code = warm.exit_code(conn)
        except TimeoutError:
            os.kill(started["pid"], signal.SIGKILL)
            raise subprocess.TimeoutExpired(cmd, timeout) from None
        out.seek(0)
        err.seek(0)
        return subprocess.CompletedProcess(cmd, 1 if code is None else code, out.read(), err.read())


def scheduled(proc):
    """The rules a (dry) run schedules, from its job table; empty when there is nothing to do.

    `proc` is a finished process or the text it printed.  A dry run prints the table on
    stdout, a build with its log on stderr.
    """
    return set(job_counts(proc))


def job_counts(proc):
    """How many jobs of each rule a (dry) run schedules, from its job table, as
    :func:`scheduled` reads it."""
    out = proc if isinstance(proc, str) else proc.stdout + proc.stderr
    if "Job stats:" not in out:
        return {}
    table = out.split("Job stats:")[1].split("total")[0]
    rows = [line.split() for line in table.splitlines()]
    return {row[0]: int(row[1]) for row in rows if row and not row[0].startswith(("job", "-"))}


class ForkedSnakemake:
    """Snakemake runs that share one import of Snakemake: each is a fork of this process.

    A run costs its parse and its DAG, not Python's start and Snakemake's import; for many
    dry runs in a row that halves the time.  The child's output goes to a file.
    """

    def __init__(self, folder):
        # Once, before the forks: Snakemake, its argument parser with its plugins, and the
        # modules a parse imports (Snakemake opens the Snakefile through smart_open, which
        # brings requests; the rules import the workflow's modules): a quarter of a dry run.
        warm.load(SNAKEMAKE_MODULES)
        import mems_accel.pipeline.config  # noqa: F401
        import mems_accel.pipeline.deps  # noqa: F401
        import mems_accel.pipeline.notebook  # noqa: F401
        import mems_accel.pipeline.steps  # noqa: F401
        import mems_accel.pipeline.warm  # noqa: F401

        self.folder = Path(folder)
        self._parsed = {}

    def _parse(self, args):
        """Snakemake's parse of the command line `args`, made once for each: a fifth of a dry
        run goes to reading its arguments.  Made in the build folder, where the run looks for
        its profile."""
        if args not in self._parsed:
            import snakemake.cli

            with contextlib.chdir(self.folder):
                self._parsed[args] = snakemake.cli.parse_args(list(args))
        return self._parsed[args]

    def __call__(self, *args):
        out = self.folder.parent / "forked-snakemake.out"
        parser, parsed = self._parse(args)
        pid = os.fork()
        if pid == 0:  # the child: run Snakemake and leave without any cleanup of the parent's
            code = 1
            try:
                fd = os.open(out, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
                os.dup2(fd, 1)
                os.dup2(fd, 2)
                # pytest's capture replaced sys.stdout and sys.stderr: write to the file instead.
                sys.stdout = open(1, "w", closefd=False)
                sys.stderr = open(2, "w", closefd=False)
                os.chdir(self.folder)
                import snakemake.cli

                code = 0 if snakemake.cli.args_to_api(parsed, parser) else 1
            except SystemExit as exit_:
                code = exit_.code if isinstance(exit_.code, int) else 1
            except Exception as error:  # as snakemake.cli.main reports it
                snakemake.cli.print_exception(error)
            finally:
                sys.stdout.flush()
                sys.stderr.flush()
                os._exit(code)
        _, status = os.waitpid(pid, 0)
        return os.waitstatus_to_exitcode(status), out.read_text()


def offline(cmd, env):
    """`cmd` and `env` so that no network is reachable: a loopback proxy, and, where the
    system allows it, an empty network namespace (``unshare -rn``)."""
    proxies = {
        k: LOOPBACK_PROXY
        for k in (
            "http_proxy",
            "https_proxy",
            "all_proxy",
            "HTTP_PROXY",
            "HTTPS_PROXY",
            "ALL_PROXY",
        )
    }
    env = {**env, **proxies, "no_proxy": "", "NO_PROXY": ""}
    unshare = shutil.which("unshare")
    if unshare and subprocess.run([unshare, "-rn", "true"], capture_output=True).returncode == 0:
        return [unshare, "-rn", *cmd], env, "empty network namespace and loopback proxy"
    return cmd, env, "loopback proxy only (no unprivileged network namespace here)"


def stand_in(env, folder, name, script):
    """`env` with the shell `script` as the command `name`, kept in `folder`, first on PATH."""
    folder.mkdir(parents=True, exist_ok=True)
    command = folder / name
    command.write_text(f"#!/bin/sh\n{script}")
    command.chmod(0o755)
    return {**env, "PATH": f"{folder}{os.pathsep}{env.get('PATH', os.defpath)}"}


def without_graphviz(env, folder):
    """`env` with a ``dot`` of `folder` first on its PATH, which fails as a missing command does
    (exit 127) and appends each call to ``folder/calls``: a process that runs Graphviz fails
    and leaves the record, whether or not the system has Graphviz."""
    return stand_in(env, folder, "dot", f'echo "dot $*" >> "{folder / "calls"}"\nexit 127\n')


def quick_sweep_spec(**changes):
    """The sweep's settings, small enough for a quick solve, with `changes`."""
    spec = {"E": 0.05, "rtol": 1e-6, "atol": 1e-9, "n_t": 201, "settle_periods": 1.0,
            "settle_decay": 1.0, "scan_min": 0.1, "scan_max": 0.2, "n_scan": 2, "xtol": 1e-3,
            "window_delays": 1}  # fmt: skip
    return {**spec, **changes}


def sweep_folder(tiny_build, folder):
    """A build folder holding only the sweep's one input, the generated dual-axis code."""
    numeric = Path("results", "dual_axis_derivation", "numeric.json")
    (folder / numeric).parent.mkdir(parents=True)
    shutil.copy2(tiny_build.root / numeric, folder / numeric)
    return folder


def check_against(tree):
    """``manifest check --against tree`` with this checkout's code and manifest."""
    cli = [sys.executable, "-m", "mems_accel.pipeline.manifest", "check", "--against", str(tree)]
    return run(cli, ROOT, manifest.env_for(ROOT))


@dataclass
class Build:
    root: Path
    proc: subprocess.CompletedProcess
    isolation: str
    seconds: float
    checkout_before: dict = None  # checkout_state() before and after the build
    checkout_after: dict = None
    env: dict = None  # the environment it ran in, where that is not manifest.env_for(root)

    @property
    def output(self):
        return self.proc.stdout + self.proc.stderr


_NOT_STATE = {".git", ".venv", "__pycache__", ".pytest_cache"}


def checkout_state(root=ROOT):
    """{path: (size, mtime)} of every file of the checkout but git's, the venv's and caches."""
    state = {}
    for path in Path(root).rglob("*"):
        rel = path.relative_to(root)
        if not _NOT_STATE & set(rel.parts) and path.is_file():
            stat = path.stat()
            state[rel.as_posix()] = (stat.st_size, stat.st_mtime_ns)
    return state


BUILD_FIXTURES = ("tiny_build", "device_build", "full_build", "edited_each")
# What each builds on, or waits for before it starts: one build at a time beside the tests
# at first, the tiny one, which the others need or copy.
_AFTER = {"device_build": "tiny_build", "full_build": "tiny_build", "edited_each": "tiny_build"}

# The device of tests/test_device_build.py: a MEMS element of 2 µg resonating at 12 kHz with
# Q = 3 in a 500 µm packaging, given as a user gives one, in the `device` section.
DEVICE = {"device": {"name": "CAP-12K", "m": 2e-9, "f0": 12e3, "Q": 3.0, "h": 500e-6, "d": 150e-6}}


def _tiny(base):
    """The tiny configuration built into a folder of its own with this checkout's Snakefile."""
    folder = base / "tiny"
    folder.mkdir()
    before = checkout_state()
    start = time.monotonic()
    # Warm, whatever the caller's switch: tests/test_warm.py compares a cold job with it.  And
    # without Graphviz, as the README says the workflow's graph is drawn.
    env = without_graphviz(manifest.env_for(folder, **{warm.VARIABLE: ""}), base / "no-graphviz")
    proc = workflow(folder, env=env)
    return Build(folder, proc, "none", time.monotonic() - start, before, checkout_state(), env)


def _device(base):
    """The tiny build's folder, copied, and built again with :data:`DEVICE` laid over the tiny
    configuration, as a user changes the device of a build: what reads the device runs again."""
    folder = base / "device"
    shutil.copytree(_shared("tiny_build").root, folder, symlinks=True)
    layer = base / "my.yaml"
    layer.write_text(yaml.safe_dump(DEVICE))  # 2e-9 written 2.0e-09
    start = time.monotonic()
    proc = workflow(folder, config=[TINY, layer], timeout=1800)
    return Build(folder, proc, "none", time.monotonic() - start)


def _full(base):
    """A clean copy of the project built offline with the real configuration, in place.

    The first build is killed halfway (SIGKILL to its whole process group); the README's build
    command then finishes it, so the bytes compared with the manifest are those of a resumed
    build.  ``build.kill`` tells what the kill left behind.
    """
    root = manifest.project_copy(base / "rebuilt" / "project", ROOT)
    cmd, env, isolation = offline([*SNAKEMAKE, "--cores", "all"], manifest.env_for(root))
    start = time.monotonic()
    killed = kill_midway(cmd, root, env)
    proc = run(cmd, root, env, timeout=900)
    build = Build(root, proc, isolation, time.monotonic() - start)
    build.kill = killed
    return build


def _edited_each(base):
    """tests/edit_each.py on the tiny build, in a process of its own; what it found."""
    result = base / "edited-each.json"
    proc = run([sys.executable, str(Path(__file__).with_name("edit_each.py")),
                str(_shared("tiny_build").root), str(base), str(result)])  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-4000:]
    return json.loads(result.read_text())


_MAKERS = {
    "tiny_build": _tiny,
    "device_build": _device,
    "full_build": _full,
    "edited_each": _edited_each,
}


_SESSION = {}  # the folder the session's processes share, and the builds its tests need
_STARTED = []  # the threads that ask for the builds in the background


def _shared_folder(config):
    base = config._tmp_path_factory.getbasetemp()
    # A pytest-xdist worker's temporary folder lies in the controller's, beside the others'.
    return (base.parent if hasattr(config, "workerinput") else base) / "shared-builds"


def pytest_configure(config):
    """Let Python cache bytecode (``__pycache__/``, ignored by Git) even where the environment
    forbids it (PYTHONDONTWRITEBYTECODE, as some containers set): without the cache each
    pytest-xdist worker rewrites the asserts of every test module again, half of its
    collection, and each process of a build compiles the package again.  The processes the
    tests start inherit it."""
    sys.dont_write_bytecode = False
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)


def needs(item):
    """The shared builds a test needs, with those they are made from."""
    wanted = {f for f in BUILD_FIXTURES if f in getattr(item, "fixturenames", ())}
    return wanted | {_AFTER[f] for f in wanted if f in _AFTER}


def unmarked_build_tests(items):
    """The ids of the tests that need a shared build and lack the slow marker."""
    return [item.nodeid for item in items if needs(item) and not item.get_closest_marker("slow")]


@pytest.hookimpl(trylast=True)  # after `-m` and `-k` have deselected what will not run
def pytest_collection_modifyitems(session, config, items):
    """Run the tests that need no shared build first, and start the builds that are needed.

    Every process (each pytest-xdist worker, or the one process without it) starts the builds
    its tests need in the background at once; one process makes each, while the tests that
    need none run.  The tests that need one come last, those needing only the tiny build first.
    A session that runs no test (``--collect-only``, as an editor's test discovery does, or
    ``--setup-plan``) starts none.
    """
    if unmarked := unmarked_build_tests(items):  # the quick suite would make its builds
        raise pytest.UsageError(f"tests that need a shared build lack the slow marker: {unmarked}")
    items.sort(key=lambda item: (bool(needs(item)), bool(needs(item) - {"tiny_build"})))
    if config.option.collectonly or config.option.setupplan:
        return
    wanted = [f for f in BUILD_FIXTURES if any(f in needs(item) for item in items)]
    folder = _shared_folder(config)
    folder.mkdir(parents=True, exist_ok=True)
    _SESSION.update(folder=folder)
    for name in wanted:
        steps = [n for n in (_AFTER.get(name), name) if n]
        thread = threading.Thread(target=lambda steps=steps: [_made(n) for n in steps], daemon=True)
        thread.start()
        _STARTED.append(thread)


def pytest_sessionfinish(session):
    """A process leaves only once the builds it makes are made: another may be waiting."""
    for thread in _STARTED:
        thread.join()


@functools.cache  # per process; threads asking at once may both ask Shared, whose lock builds once
def _made(name):
    return Shared(name, _SESSION["folder"], _MAKERS[name]).get()


def _waited(name):
    kind, made = _made(name)
    if kind == "error":
        raise RuntimeError(f"the shared build {name} failed:\n{made}")
    return made


def _shared(name):
    build = _waited(name)
    assert build.proc.returncode == 0, f"the build in {build.root} failed:\n{build.output[-4000:]}"
    return build


@pytest.fixture(scope="session")
def tiny_build():
    return _shared("tiny_build")


@pytest.fixture(scope="session")
def device_build():
    return _shared("device_build")


@pytest.fixture(scope="session")
def full_build():
    return _shared("full_build")


@pytest.fixture(scope="session")
def edited_each():
    return _waited("edited_each")


@dataclass
class Kill:
    """What a build killed halfway left behind."""

    alive: list  # processes still running in the build folder after the kill
    incomplete: list  # Snakemake's markers of the jobs that were running
    report_existed: bool
    log: str


def processes_in(root):
    """Processes (the fork server and its forks included) whose working directory is `root`."""
    found = []
    for d in Path("/proc").glob("[0-9]*"):
        try:
            if Path(os.readlink(d / "cwd")) == Path(root):
                found.append(int(d.name))
        except OSError:
            continue
    return found


def kill_midway(cmd, root, env):
    """Start the build `cmd` in `root`, kill it with SIGKILL once a job writes results."""
    log_path = Path(root).parent / "killed.log"
    with log_path.open("w") as log:
        build = subprocess.Popen(
            cmd, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )
        try:
            deadline = time.monotonic() + 300
            while not list((Path(root) / "results").rglob("*.json")) and build.poll() is None:
                assert time.monotonic() < deadline, "no job started within 300 s"
                time.sleep(0.1)
        finally:
            try:
                os.killpg(build.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            build.wait()
    # Anything that outlived the kill (it should not) is killed too, and reported.
    deadline = time.monotonic() + 30
    while (
        alive := [p for p in processes_in(root) if p != os.getpid()]
    ) and time.monotonic() < deadline:
        time.sleep(0.2)
    for pid in alive:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return Kill(
        alive,
        list((Path(root) / ".snakemake" / "incomplete").glob("*")),
        (Path(root) / paths.REPORT_PDF).exists(),
        log_path.read_text(),
    )


def png_chunks(path):
    """Chunk types of a PNG file, in order."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    chunks, pos = [], 8
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos : pos + 8])
        body = data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        assert zlib.crc32(kind + body) == crc, f"{path}: bad CRC in chunk {kind!r}"
        chunks.append(kind.decode("ascii"))
        pos += 12 + length
    return chunks


PDF_DATES = re.compile(
    rb"/(CreationDate|ModDate)\b|xmp:(CreateDate|ModifyDate|MetadataDate)|D:\d{8}"
)


def assert_no_run_specific_data(root, forbidden=()):
    """No text chunks or dates in the PNGs, no dates in the PDF, no absolute paths anywhere."""
    for name in manifest.expected_files():
        path = Path(root) / name
        data = path.read_bytes()
        for text in forbidden:
            assert str(text).encode() not in data, f"{name} contains the path {text}"
        if path.suffix == ".png":
            chunks = png_chunks(path)
            assert not {"tEXt", "zTXt", "iTXt", "tIME"} & set(chunks), (
                f"{name} has metadata: {chunks}"
            )
        elif path.suffix == ".pdf":
            assert not (m := PDF_DATES.search(data)), f"{name} has a date: {m[0] if m else ''}"


TEMPORARY = ".*.tmp*"  # what an atomic write leaves if killed mid-write


def leftovers(root):
    return sorted(
        str(p.relative_to(root))
        for d in ("figures", "paper", "results")
        for p in (Path(root) / d).rglob(TEMPORARY)
    )


def pytest_collection_finish(session):
    """Leave what collection loaded (NumPy, SciPy, SymPy, Matplotlib, the package) out of the
    garbage collections of the tests that follow, which would walk it again each time.  What
    a test module makes as it is imported is then never collected, nor warned about."""
    gc.collect()
    gc.freeze()
