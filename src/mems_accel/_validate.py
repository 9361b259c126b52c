"""Small argument validators shared by the numerical modules; errors name the argument."""

import numpy as np


def positive(name, value):
    """Return `value` as a float, or raise ValueError unless it is finite and > 0."""
    x = _real(name, value)
    if not x > 0:
        raise ValueError(f"`{name}` must be positive, got {value!r}")
    return x


def nonnegative(name, value):
    """Return `value` as a float, or raise ValueError unless it is finite and ≥ 0."""
    x = _real(name, value)
    if not x >= 0:
        raise ValueError(f"`{name}` must be non-negative, got {value!r}")
    return x


def times(name, value):
    """Return `value` as a 1-D float array of strictly increasing, finite times."""
    t = np.asarray(value, dtype=float)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"`{name}` must be a 1-D array of at least two times, got shape {t.shape}")
    if not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0):
        raise ValueError(f"`{name}` must be finite and strictly increasing")
    return t


def _real(name, value):
    if isinstance(value, (bool, np.bool_)) or not np.isscalar(value):
        raise ValueError(f"`{name}` must be a real number, got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"`{name}` must be a real number, got {value!r}") from None
    if not np.isfinite(x):
        raise ValueError(f"`{name}` must be finite, got {value!r}")
    return x
