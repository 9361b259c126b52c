"""The project's plot style and a deterministic ``savefig``.

Importing this module changes nothing; :func:`use` applies the style, and :func:`figure`,
which every drawing of the project starts from, calls it.

Every figure goes through :func:`savefig`, which drops the metadata that would change from
one build to the next (software version, creation date), so a figure's bytes depend on the
code and the pinned packages alone.  In a notebook the saved PNG itself is shown under its
cell, so what a reader sees there is the file, drawn once; in a script the figure stays open.
"""

import contextlib
import io
import os
import sys
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.layout_engine import PlaceHolderLayoutEngine

from mems_accel.files import atomic_write

STYLE = Path(__file__).with_name("matplotlibrc")

_NO_METADATA = {
    ".png": {"Software": None},
    ".svg": {"Date": None, "Creator": None},
    ".pdf": {"CreationDate": None, "Producer": None, "Creator": None},
}


def savefig(fig, path):
    """Write `fig` to `path` without run-specific metadata, atomically; return the path.

    A figure laid out by ``tight_layout()`` is saved without its layout engine, which is put
    back afterwards (:func:`_drawn_once`)."""
    path = Path(path)
    buffer = io.BytesIO()
    with _drawn_once(fig):
        fig.savefig(
            buffer,
            format=path.suffix.lstrip(".").lower(),
            metadata=_NO_METADATA.get(path.suffix.lower(), {}),
        )
    atomic_write(path, buffer.getvalue())
    _show_saved(fig, path, buffer.getvalue())
    return path


@contextlib.contextmanager
def _drawn_once(fig):
    """`fig` without the engine that ``tight_layout()`` leaves, for as long as it is saved.

    That engine lays nothing out, yet with any engine Matplotlib's ``savefig`` draws the whole
    figure once more, unrendered, before drawing it.  The rc settings are held off while it
    is removed: with ``figure.autolayout`` or ``figure.constrained_layout.use`` on, "no
    engine" would be a new engine of that kind, which would lay the figure out again.
    """
    engine = fig.get_layout_engine()
    if not isinstance(engine, PlaceHolderLayoutEngine):
        yield
        return
    no_layout = {"figure.autolayout": False, "figure.constrained_layout.use": False}
    with plt.rc_context(no_layout):
        fig.set_layout_engine(None)
    try:
        yield
    finally:
        fig.set_layout_engine(engine)  # it keeps a colorbar's layout from being changed


def _show_saved(fig, path, data):
    """Under IPython, display the saved PNG at screen size and close the figure."""
    if path.suffix.lower() != ".png" or "IPython" not in sys.modules:
        return
    from IPython import get_ipython
    from IPython.display import Image, display

    if get_ipython() is None:
        return
    display(Image(data=data, width=round(fig.get_figwidth() * plt.rcParams["figure.dpi"])))
    plt.close(fig)  # the inline backend would draw it a second time


def use():
    """Apply the project's plot style, and a fixed build date for the files Matplotlib writes."""
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
    plt.style.use(STYLE)


def figure(*args, **kwargs):
    """``plt.subplots`` in the project style (applied first, see :func:`use`)."""
    use()
    return plt.subplots(*args, **kwargs)
