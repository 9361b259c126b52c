"""The argument validators of the numerical model; every error names the argument in backticks.

Scalar validators return a Python float; array validators return a float ndarray of the input's
shape (not broadcast) and report the first offending entry.
"""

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


def finite(name, value):
    """Return `value` as a float, or raise ValueError unless it is a finite real number."""
    return _real(name, value)


def positive_array(name, value):
    """`value` as a float array, checked finite and > 0 everywhere."""
    value = np.asarray(value, dtype=float)
    _require(name, value, np.isfinite(value) & (value > 0), "must be positive and finite")
    return value


def nonnegative_array(name, value):
    """`value` as a float array, checked finite and ≥ 0 everywhere."""
    value = np.asarray(value, dtype=float)
    _require(name, value, np.isfinite(value) & (value >= 0), "must be non-negative and finite")
    return value


def open_unit_interval(name, value):
    """`value` as a float array, checked to lie in (0, 1) everywhere (nan fails)."""
    value = np.asarray(value, dtype=float)
    _require(name, value, (value > 0) & (value < 1), "must lie in (0, 1)")
    return value


def springs(name, value, n=4):
    """Spring constants as a tuple of `n` floats ≥ 0; a scalar means `n` equal springs."""
    value = nonnegative_array(name, value)
    if value.ndim == 0:
        return (float(value),) * n
    if value.shape != (n,):
        raise ValueError(f"`{name}` must be a scalar or {n} values, got shape {value.shape}")
    return tuple(value.tolist())


def vector(name, value, n=3):
    """`value` as a float array of shape (n,), every entry finite."""
    value = np.asarray(value, dtype=float)
    if value.shape != (n,) or not np.all(np.isfinite(value)):
        raise ValueError(f"`{name}` must be {n} finite values, got shape {value.shape}")
    return value


def one_of(name, value, choices):
    """Return `value` unchanged, or raise ValueError listing `choices` unless it is one of them."""
    if value not in choices:
        raise ValueError(f"`{name}` must be one of {', '.join(choices)}; got {value!r}")
    return value


def _require(name, value, ok, requirement):
    """Raise ValueError naming `name` and the first bad entry unless `ok` holds everywhere."""
    if not np.all(ok):
        bad = np.asarray(value)[~np.asarray(ok)].flat[0].item()
        raise ValueError(f"`{name}` {requirement}, got {bad}")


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
