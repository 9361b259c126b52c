"""The project's plot style and a deterministic ``savefig``.

Every figure goes through :func:`savefig`, which drops the metadata that would change from
one build to the next (software version, creation date), so a figure's bytes depend on the
code and the pinned packages alone.
"""

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from mems_accel import paths  # noqa: E402

os.environ.setdefault("SOURCE_DATE_EPOCH", "0")
plt.style.use(paths.MATPLOTLIBRC)

_NO_METADATA = {
    ".png": {"Software": None},
    ".svg": {"Date": None, "Creator": None},
    ".pdf": {"CreationDate": None, "Producer": None, "Creator": None},
}


def savefig(fig, path):
    """Write `fig` to `path` without run-specific metadata and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    fig.savefig(tmp, metadata=_NO_METADATA.get(path.suffix.lower(), {}))
    os.replace(tmp, path)  # a killed build leaves no half-written figure behind
    plt.close(fig)
    return path


def figure(*args, **kwargs):
    """``plt.subplots`` with the project style already applied."""
    return plt.subplots(*args, **kwargs)
