"""The project's plot style and a deterministic ``savefig``.

Every figure goes through :func:`savefig`, which drops the metadata that would change from
one build to the next (software version, creation date), so a figure's bytes depend on the
code and the pinned packages alone.  The figure stays open, so that a notebook shows it under
its cell; the backend is whatever the process has (inline in a notebook, Agg in a script).
"""

import io
import os
from pathlib import Path

import matplotlib.pyplot as plt

from mems_accel.pipeline.results import atomic_write

STYLE = Path(__file__).with_name("matplotlibrc")
os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
plt.style.use(STYLE)

_NO_METADATA = {
    ".png": {"Software": None},
    ".svg": {"Date": None, "Creator": None},
    ".pdf": {"CreationDate": None, "Producer": None, "Creator": None},
}


def savefig(fig, path):
    """Write `fig` to `path` without run-specific metadata, atomically; return the path."""
    path = Path(path)
    buffer = io.BytesIO()
    fig.savefig(
        buffer,
        format=path.suffix.lstrip(".").lower(),
        metadata=_NO_METADATA.get(path.suffix.lower(), {}),
    )
    return atomic_write(path, buffer.getvalue())


def figure(*args, **kwargs):
    """``plt.subplots`` with the project style already applied."""
    return plt.subplots(*args, **kwargs)
