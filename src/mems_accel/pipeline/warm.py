"""Warm starts: workflow jobs forked from a process that has already imported the libraries.

Every job of a build is a fresh Python process that imports NumPy, SciPy, SymPy, Matplotlib
and Jupyter's libraries before it computes anything (what that costs: the history in
``paper/benchmarks.md``).  For the length of a build, the workflow keeps
one *fork server*, a process that has imported those (third-party code only, never this package)
and forks it for each job, so a job starts with them in memory.  The fork is a process of its
own, as a cold start is: it takes the job's working directory, environment, arguments and
standard streams, imports this package afresh from the job's path, runs the module as
``__main__`` and exits with its exit code.

A job runs its module through this one::

    python -m mems_accel.pipeline.warm MODULE [ARGS...]

With ``MEMS_ACCEL_WARM`` naming the fork server's socket it asks the fork server for a fork and
waits for it, passing on SIGINT, SIGTERM and SIGHUP; a fork whose job dies exits too.  Without
a fork server it runs ``python -m MODULE ARGS`` itself (a cold start), after one line on standard
error that says why: warm starts are off (``MEMS_ACCEL_WARM=off``, set before the build), this
is not Linux, the variable is unset (a cluster node), or its socket cannot be reached.  Only
the standard library is imported here, so the job's own process stays small.

Warm starts are for Linux only: forking a process that has loaded native libraries is what
macOS warns against (its system frameworks are not fork-safe), and Windows has no fork.

A fork server can be told to load other modules than the jobs' libraries (:func:`serve`):
the tests keep one that has imported Snakemake, for their own Snakemake runs
(``tests/conftest.py``, ``run_snakemake``).
"""

import json
import os
import signal
import socket
import struct
import sys

# The fork server's and the build's own modules are imported in their functions: every job's
# process imports this module only to ask for its fork, and starts without them in about half
# the time (paper/benchmarks.md, "History").

VARIABLE = "MEMS_ACCEL_WARM"  # the fork server's socket, set for the jobs of a build
OFF = "off"  # the value of VARIABLE that turns warm starts off
COLD = "starts cold"  # in the one line a job logs when it runs without the fork server
# What every job imports anyway; nothing of this package (a job imports its checkout's own).
PRELOAD = (
    "numpy",
    "scipy.integrate",
    "scipy.interpolate",
    "scipy.linalg",
    "scipy.optimize",
    "scipy.signal",
    "scipy.special",
    "sympy",
    "sympy.physics.units",  # what SymPy's simplify imports on its first call
    "matplotlib.pyplot",
    "matplotlib_inline.backend_inline",
    "PIL.Image",
    "grandalf.layouts",
    "yaml",
    "jsonschema",
    "nbformat",
    "jupytext",
    "IPython.core.interactiveshell",
    "IPython.display",
    "pypandoc",
    "typst",
    "pypdfium2",
    "concurrent.futures.process",
)
# The fork server imports all of PRELOAD (about 3.5 CPU-seconds) before its first fork, while a
# job started cold imports only its own libraries: for one or two jobs, as an edit of one
# config key or one notebook runs, cold is the faster (paper/benchmarks.md, "History").
MIN_JOBS = 4
_HEADER = struct.Struct("!I")
_STREAMS = (0, 1, 2)


def _send(conn, obj, fds=()):
    data = json.dumps(obj).encode()
    socket.send_fds(conn, [_HEADER.pack(len(data)) + data], list(fds))


def _recv(conn):
    """One message and the file descriptors sent with it; ``None`` when the peer is gone."""
    head, fds, _, _ = socket.recv_fds(conn, _HEADER.size, len(_STREAMS))
    if len(head) < _HEADER.size:
        return None, fds
    (size,) = _HEADER.unpack(head)
    data = b""
    while len(data) < size:
        chunk = conn.recv(size - len(data))
        if not chunk:
            return None, fds
        data += chunk
    return json.loads(data), fds


# --- the job's side ----------------------------------------------------------------------------


def run(module, args):
    """Run `module` with `args` forked from the fork server, or cold without one; its exit code."""
    conn, why = _connect(os.environ.get(VARIABLE, ""))
    if conn is not None:
        with conn:
            job = {"module": module, "argv": args, "cwd": os.getcwd(), "env": dict(os.environ)}
            started = request(conn, job)
            if started is not None:
                return _wait(conn, started["pid"], module)
        why = "the fork server did not start it"
    print(f"{module} {COLD}: {why}", file=sys.stderr, flush=True)
    os.execv(sys.executable, [sys.executable, "-m", module, *args])


def unavailable(value):
    """Why no job can start warm here whatever the socket (`value` of VARIABLE), or None."""
    if value.strip().lower() == OFF:
        return f"warm starts are off ({VARIABLE}={value})"
    if sys.platform != "linux":
        return f"warm starts need Linux, this is {sys.platform}"
    return None


def _connect(value):
    """A connection to the fork server named by `value`, or None and why there is none."""
    why = unavailable(value)
    if why is not None:
        return None, why
    if not value:
        return None, f"no fork server ({VARIABLE} unset: the build started none, or a cluster node)"
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        conn.connect(value)
    except (OSError, ValueError) as err:  # absent, stale, not a socket, no permission
        conn.close()
        return None, f"the fork server at {value} cannot be reached ({err})"
    return conn, None


def request(conn, job, streams=_STREAMS):
    """Ask for a fork to run `job`, ``{"module": ..., "argv": [...], "cwd": ..., "env": {...}}``,
    with the file descriptors `streams` (standard input, output and error), by default this
    process's own; its first message, or None when no fork took the job.  Its exit code comes
    next on `conn` (:func:`exit_code`)."""
    try:
        _send(conn, job, streams)
        started, _ = _recv(conn)
    except OSError:  # the fork server went away after accepting
        return None
    # A fork that could not become the job reports an exit code before it has run anything.
    return started if started is not None and "pid" in started else None


def _wait(conn, pid, module):
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, lambda signum, _frame: _kill(pid, signum))
    code = exit_code(conn)
    if code is None:
        print(f"error: {module} ended without an exit code (killed?)", file=sys.stderr)
        return 1
    return code


def exit_code(conn):
    """The exit code of the fork that :func:`request` started on `conn`; None if it ended
    without one (killed)."""
    done, _ = _recv(conn)
    return None if done is None else done["code"]


def _kill(pid, signum):
    try:
        os.kill(pid, signum)
    except ProcessLookupError:  # the fork has ended
        pass


# --- the fork server's side ---------------------------------------------------------------


def _compile_caches():
    """Fill the caches every notebook job would fill again: nbformat compiles its JSON schema
    validator on the first cell it makes, pypandoc asks pandoc its version, and Matplotlib
    reads the backends' entry points when the inline backend is chosen (together about a
    tenth of an empty notebook's run).  Matplotlib also builds its mathtext parser and loads
    its fonts and PNG writer for the first figure it saves: about a quarter of a second of
    each job that draws (paper/benchmarks.md, "History")."""
    import importlib

    importlib.import_module("nbformat.v4").new_code_cell()
    importlib.import_module("pypandoc").get_pandoc_version()
    backends = importlib.import_module("matplotlib.backends")
    backends.backend_registry.is_valid_backend("module://matplotlib_inline.backend_inline")
    _draw_a_figure()


def _draw_a_figure():
    """Save a small figure with a mathtext label and a log axis, without pyplot (whose backend
    each job chooses), with the server's settings (it applies no style); its bytes go
    nowhere."""
    import io

    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.subplots()
    ax.set_xlabel(r"$\omega_0$")
    ax.set_yscale("log")
    ax.plot([1.0, 10.0], [1.0, 100.0])
    fig.savefig(io.BytesIO(), format="png")


def load(modules):
    """Import each of `modules` in turn: ``module``, or ``module:function``, a function of it
    then called once."""
    import importlib

    for name in modules:
        module, _, function = name.partition(":")
        loaded = importlib.import_module(module)
        if function:
            getattr(loaded, function)()


def serve(path, parent, modules=()):
    """Listen on `path` (bound before the imports, so early jobs queue), fork per request.

    Loads PRELOAD and fills the jobs' caches, or, given `modules`, loads those instead (each
    ``module`` or ``module:function``, a function to call once): a fork server for other
    forks than jobs, as the tests keep one of Snakemake itself.  Exits when process `parent`
    (the build) is gone.
    """
    import gc

    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    # Renamed to `path` once listening: between a bind and a listen, a client is refused.
    listener.bind(f"{path}.new")
    listener.listen(64)
    os.rename(f"{path}.new", path)
    load(modules or PRELOAD)
    if not modules:
        _compile_caches()
    # The objects every fork inherits are left out of its garbage collections, which would
    # otherwise walk all of the preloaded libraries again in every job (touching, and so
    # copying, their memory).  The imports' own garbage is collected first: no job keeps it.
    gc.collect()
    gc.freeze()
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # forks report to their job, not to us
    listener.settimeout(1.0)
    while os.getppid() == parent:
        try:
            conn, _ = listener.accept()
        except TimeoutError:
            continue
        conn.settimeout(None)
        request, fds = _recv(conn)
        if request is not None and os.fork() == 0:
            listener.close()
            _child(conn, request, fds)  # never returns
        for fd in fds:
            os.close(fd)
        conn.close()


def _child(conn, request, fds):
    import atexit
    import contextlib
    import threading
    import traceback

    code = 1
    try:
        _become_job(request, fds)
        _send(conn, {"pid": os.getpid()})
        # A job killed outright (SIGKILL) cannot pass the signal on: its socket closing can.
        threading.Thread(target=_exit_when_closed, args=(conn,), daemon=True).start()
        code = _run_module(request["module"], request["argv"])
    except BaseException:
        traceback.print_exc()
    finally:
        with contextlib.suppress(Exception):
            atexit._run_exitfuncs()
            sys.stdout.flush()
            sys.stderr.flush()
        with contextlib.suppress(OSError):
            _send(conn, {"code": code})
        os._exit(code)


def _become_job(request, fds):
    """Take the job's streams, folder, environment and path, as a cold start would have them."""
    for sig in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    for target, fd in zip(_STREAMS, fds):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    job_path = [p for p in request["env"].get("PYTHONPATH", "").split(os.pathsep) if p]
    sys.path[:] = [request["cwd"], *job_path, *(p for p in sys.path[1:] if p not in job_path)]
    for name in [m for m in sys.modules if m == "mems_accel" or m.startswith("mems_accel.")]:
        del sys.modules[name]  # this module's own package: the job imports its checkout's


def _exit_when_closed(conn):
    try:
        while conn.recv(1):
            pass
    except OSError:
        pass
    os._exit(1)


def _run_module(module, argv):
    import runpy

    sys.argv = [module, *argv]
    try:
        runpy.run_module(module, run_name="__main__", alter_sys=True)
    except SystemExit as done:
        if done.code is None or isinstance(done.code, int):
            return done.code or 0
        print(done.code, file=sys.stderr)
        return 1
    return 0


# --- the build's side --------------------------------------------------------------------------


def start_for_build(jobs=None):
    """The fork server of a build that runs `jobs` jobs through this module (None: unknown),
    its socket named in VARIABLE for the jobs; None (said in one line on standard error) when
    they are to start cold."""
    why = unavailable(os.environ.get(VARIABLE, ""))
    if why is None and jobs is not None and jobs < MIN_JOBS:
        plural = "" if jobs == 1 else "s"
        why = f"this build runs {jobs} job{plural} here, fewer than the {MIN_JOBS} that repay it"
        # A socket inherited from an enclosing build is not this build's: its jobs start cold.
        os.environ.pop(VARIABLE, None)
    if why is not None:
        print(f"every job {COLD}: {why}", file=sys.stderr, flush=True)
        return None
    fork_server = ForkServer()
    os.environ[VARIABLE] = fork_server.path
    return fork_server


class ForkServer:
    """The fork server of one build: started at the build's start, stopped at its end.

    `modules`, if given, are what it loads instead of the jobs' libraries (:func:`serve`)."""

    def __init__(self, modules=()):
        import subprocess
        import tempfile
        import time
        from pathlib import Path

        self.folder = tempfile.mkdtemp(prefix="mems-accel-warm-")  # short: sockets have a limit
        self.path = str(Path(self.folder) / "socket")
        self.process = subprocess.Popen(
            [sys.executable, "-m", __name__, "--serve", self.path, str(os.getpid()), *modules],
            stdin=subprocess.DEVNULL,
        )
        # The socket is bound before the imports: once it is there, jobs can queue on it.
        deadline = time.monotonic() + 30
        while not os.path.exists(self.path) and self.process.poll() is None:
            if time.monotonic() > deadline:
                break  # jobs start cold rather than wait
            time.sleep(0.01)

    def stop(self):
        import contextlib
        import subprocess

        self.process.terminate()
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.process.wait(timeout=5)
        with contextlib.suppress(OSError):
            os.unlink(self.path)
            os.rmdir(self.folder)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--serve"]:
        serve(argv[1], int(argv[2]), argv[3:])
        return 0
    if not argv:
        print("usage: python -m mems_accel.pipeline.warm MODULE [ARGS...]", file=sys.stderr)
        return 2
    return run(argv[0], argv[1:])


if __name__ == "__main__":
    sys.exit(main())
