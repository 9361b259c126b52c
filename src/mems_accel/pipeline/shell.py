"""Execute a notebook's code cells in this process, keeping their outputs as a kernel would.

A workflow step is one process and one notebook, so a kernel of its own (a second process,
sockets, a second start-up) buys no isolation the step does not already have, and delays every
step.  IPython's own shell runs the cells here instead: figures go through the same
inline backend, and streams, displays, results and errors become the notebook's outputs in
the order they appear.
"""

import base64
import contextlib
import io
import signal
import sys

import matplotlib
import nbformat
from IPython.core.displayhook import DisplayHook
from IPython.core.displaypub import DisplayPublisher
from IPython.core.interactiveshell import InteractiveShell
from traitlets import Type
from traitlets.config import Config

INLINE = "module://matplotlib_inline.backend_inline"  # what a Jupyter kernel sets


class CellFailed(Exception):
    """A cell raised; its error is the last output of that cell."""


def _json_data(data):
    """Binary display data (PNG, JPEG) as base64 text, as nbformat stores it."""
    return {
        kind: base64.b64encode(value).decode("ascii") if isinstance(value, bytes) else value
        for kind, value in data.items()
    }


class _Publisher(DisplayPublisher):
    def publish(self, data, metadata=None, source=None, *, transient=None, update=False, **kw):
        self.shell.outputs.append(
            nbformat.v4.new_output("display_data", data=_json_data(data), metadata=metadata or {})
        )

    def clear_output(self, wait=False):
        self.shell.outputs.clear()


class _ResultHook(DisplayHook):
    """The value of a cell's last expression, as an ``execute_result``."""

    def write_output_prompt(self):
        pass

    def write_format_data(self, format_dict, md_dict=None):
        self.shell.outputs.append(
            nbformat.v4.new_output(
                "execute_result",
                data=_json_data(format_dict),
                metadata=md_dict or {},
                execution_count=self.shell.cell_count,
            )
        )


class _Stream(io.TextIOBase):
    """``sys.stdout`` or ``sys.stderr`` of a cell: text joins the cell's outputs."""

    def __init__(self, shell, name):
        self.shell, self.stream = shell, name

    def writable(self):
        return True

    def write(self, text):
        if not text:
            return 0
        outputs = self.shell.outputs
        if outputs and outputs[-1].output_type == "stream" and outputs[-1].name == self.stream:
            outputs[-1].text += text
        else:
            outputs.append(nbformat.v4.new_output("stream", name=self.stream, text=text))
        return len(text)


class _Shell(InteractiveShell):
    displayhook_class = Type(_ResultHook)
    display_pub_class = Type(_Publisher)
    outputs = []  # the running cell's, replaced for each cell
    cell_count = None  # and its execution count

    def enable_gui(self, gui=None):
        pass  # inline figures need no event loop

    def _showtraceback(self, etype, evalue, stb):
        self.outputs.append(
            nbformat.v4.new_output(
                "error", ename=etype.__name__, evalue=str(evalue), traceback=list(stb)
            )
        )


def _shell():
    """The process's shell, fresh: a second notebook in one process (tests) starts clean."""
    if "matplotlib.pyplot" in sys.modules:  # no figure of the process's own shows as the notebook's
        sys.modules["matplotlib.pyplot"].close("all")
    if _Shell.initialized():
        shell = _Shell.instance()
        shell.reset(new_session=True)  # namespace emptied, counts from 1 again
        return shell
    config = Config()
    config.HistoryManager.enabled = False  # no history database outside the build folder
    # No output cache (Out, _1, ...): the notebooks read none, and with one IPython's reset,
    # which its exit handler runs, ends in a full garbage collection of every loaded library,
    # a tenth of a second a step about to end.
    config.InteractiveShell.cache_size = 0
    return _Shell.instance(config=config)


def run(nb, timeout=600):
    """Execute the code cells of `nb` in order, filling in their outputs.

    Stops at the first cell that raises (:class:`CellFailed`) or runs longer than `timeout`
    seconds, as a kernel-driven run does.
    """
    shell = _shell()
    # As `%matplotlib inline` in a kernel: each figure is shown when its cell ends.  Said
    # outright, because the backend attaches itself on import only if Matplotlib is not yet
    # loaded (a warm start has it loaded).
    matplotlib.use(INLINE)
    shell.enable_matplotlib("inline")

    def too_long(signum, frame):
        raise TimeoutError(f"the cell ran longer than {timeout} s")

    previous = signal.signal(signal.SIGALRM, too_long)
    streams = _Stream(shell, "stdout"), _Stream(shell, "stderr")
    try:
        with contextlib.redirect_stdout(streams[0]), contextlib.redirect_stderr(streams[1]):
            for cell in (c for c in nb.cells if c.cell_type == "code"):
                shell.outputs = cell.outputs = []
                cell.execution_count = shell.cell_count = shell.execution_count
                signal.alarm(timeout)
                try:
                    result = shell.run_cell(cell.source, store_history=True)
                finally:
                    signal.alarm(0)
                if not result.success:
                    raise CellFailed(cell.source)
    finally:
        signal.signal(signal.SIGALRM, previous)
