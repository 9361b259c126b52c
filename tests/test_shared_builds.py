"""The shared builds of conftest.py (tests/shared_build.py): made once for all of a session's
processes.

Several processes (pytest-xdist's workers) ask for the same build at once; one makes it, the
others wait and read what it made.  A maker that fails is reported to every asker, and a
maker that dies leaves the build to the next asker.
"""

import os
import subprocess
import sys
import textwrap
from types import SimpleNamespace

import pytest

from conftest import ROOT, needs, unmarked_build_tests

# One asker: a process that registers a maker counting its calls, then asks for the build.
ASKER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    sys.path.insert(0, {tests!r})
    from shared_build import Shared

    base, how = Path(sys.argv[1]), sys.argv[2]

    def make(folder):
        with open(base / "calls", "a") as calls:
            calls.write("x")
        time.sleep(0.3)  # long enough for the other askers to be waiting
        if how == "fail":
            raise ValueError("the maker failed")
        if how == "die":
            import os
            os._exit(3)
        return f"made in {{folder.name}}"

    kind, made = Shared("probe", base, make).get()
    print(kind, made.splitlines()[-1] if kind == "error" else made)
    """
).format(tests=str(ROOT / "tests"))


def ask(base, how, n):
    """`n` processes asking for the build `probe` in `base` at once; their outputs."""
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", ASKER, str(base), how], stdout=subprocess.PIPE, text=True
        )
        for _ in range(n)
    ]
    return [(p.communicate(timeout=60)[0].strip(), p.returncode) for p in procs]


def calls(base):
    return len((base / "calls").read_text())


def test_three_askers_at_once_get_one_build(tmp_path):
    assert ask(tmp_path, "ok", 3) == [("build made in probe", 0)] * 3
    assert calls(tmp_path) == 1
    assert ask(tmp_path, "ok", 1) == [("build made in probe", 0)]  # already made: only read
    assert calls(tmp_path) == 1


def test_a_failed_build_is_reported_to_every_asker(tmp_path):
    assert ask(tmp_path, "fail", 2) == [("error ValueError: the maker failed", 0)] * 2
    assert calls(tmp_path) == 1


def test_a_maker_that_dies_leaves_the_build_to_the_next_asker(tmp_path):
    died = ask(tmp_path, "die", 1)
    assert died == [("", 3)] and calls(tmp_path) == 1
    assert ask(tmp_path, "ok", 1) == [("build made in probe", 0)]
    assert calls(tmp_path) == 2


@pytest.mark.slow  # two runs of pytest, over a second
def test_collecting_the_tests_starts_no_build(tmp_path):
    """``--collect-only`` (an editor's test discovery) and ``--setup-plan`` run no test, so
    they make none of the builds that the collected tests need."""
    for option in ("--collect-only", "--setup-plan"):
        base = tmp_path / option.strip("-")
        cmd = [sys.executable, "-m", "pytest", option, "-q", "-p", "no:cacheprovider",
               "--basetemp", str(base), str(ROOT / "tests" / "test_faults.py")]  # fmt: skip
        proc = subprocess.run(
            cmd,
            capture_output=True,
            text=True,
            cwd=ROOT,
            timeout=120,
        )
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
        # It did collect a test that needs the tiny build.
        assert "test_bad_config_fails_before_any_job_and_touches_nothing" in proc.stdout
        assert not (base / "shared-builds").exists(), sorted((base / "shared-builds").iterdir())


def pytest_with_conftest(test_file, *options, **environment):
    """pytest run on `test_file` alone, in its folder, with this suite's conftest as a plugin
    and `environment` added to this process's."""
    folder = test_file.parent
    cmd = [sys.executable, "-m", "pytest", "-q", *options, "-p", "conftest", "-p",
           "no:cacheprovider", "--rootdir", str(folder), "--basetemp", str(folder / "base"),
           str(test_file)]  # fmt: skip
    path = os.pathsep.join([str(ROOT / "tests"), str(ROOT / "src")])
    env = {**os.environ, "PYTHONPATH": path, **environment}
    return subprocess.run(cmd, capture_output=True, text=True, cwd=folder, env=env, timeout=120)


@pytest.mark.slow  # a run of pytest
def test_a_session_holding_an_unmarked_test_that_needs_a_shared_build_stops(tmp_path):
    """The quick suite (``-m "not slow"``) makes no shared build: conftest, loaded as a plugin
    for a test file of its own, stops the session at collection, naming the test."""
    (tmp_path / "test_unmarked.py").write_text(
        "import pytest\n\n\ndef test_quick_but_built(tiny_build):\n    pass\n\n\n"
        "@pytest.mark.slow\ndef test_slow_and_built(tiny_build):\n    pass\n"
    )
    proc = pytest_with_conftest(tmp_path / "test_unmarked.py", "--collect-only")
    out = proc.stdout + proc.stderr
    assert proc.returncode == pytest.ExitCode.USAGE_ERROR, out[-2000:]
    assert "lack the slow marker" in out and "test_quick_but_built" in out, out[-2000:]
    assert "test_slow_and_built" not in out.partition("lack the slow marker")[2], out[-2000:]


@pytest.mark.slow  # a run of pytest
def test_the_suite_caches_bytecode_where_the_environment_forbids_it(tmp_path):
    """With PYTHONDONTWRITEBYTECODE set, conftest, loaded as a plugin for a test file of its
    own, lets the worker that runs the file write its rewritten bytecode, and a process that
    the test starts may write its own."""
    (tmp_path / "test_probe.py").write_text(
        "import subprocess, sys\n\n\ndef test_probe():\n"
        "    assert not sys.dont_write_bytecode\n"
        "    child = [sys.executable, '-c', 'import sys; print(sys.dont_write_bytecode)']\n"
        "    assert subprocess.run(child, capture_output=True, text=True).stdout == 'False\\n'\n"
    )
    proc = pytest_with_conftest(tmp_path / "test_probe.py", "-n", "1", PYTHONDONTWRITEBYTECODE="1")
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-2000:]
    assert list((tmp_path / "__pycache__").glob("test_probe.*-pytest-*.pyc"))


def test_a_test_that_needs_a_shared_build_without_the_slow_marker_is_named():
    """The check behind the test above, on stand-ins for pytest's items."""

    def item(nodeid, fixtures, slow):
        marker = object() if slow else None
        return SimpleNamespace(
            nodeid=nodeid, fixturenames=fixtures, get_closest_marker=lambda _: marker
        )

    items = [
        item("a", ["tmp_path"], slow=False),
        item("b", ["device_build"], slow=True),
        item("c", ["edited_each"], slow=False),
    ]
    assert unmarked_build_tests(items) == ["c"]
    assert needs(items[2]) == {"edited_each", "tiny_build"}
