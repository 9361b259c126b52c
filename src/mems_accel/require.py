"""The build's gates: a result that must hold, or the step fails with a sentence saying why.

A bare ``assert`` is removed by ``python -O``, so a gate written as one would let a wrong
result through silently.  :func:`require` always runs.
"""


class CheckFailed(AssertionError):
    """A computed result is not what the model requires (an assertion that ``-O`` keeps)."""


def require(condition, message):
    """Raise :class:`CheckFailed` with `message` unless `condition` is true.

    `message` says what failed, with the numbers that show it (e.g. ``"energy drift 3e-4"``).
    """
    if not condition:
        raise CheckFailed(message)


def at_most(value, key, limit, what, remedy=None):
    """:func:`require` ``value <= limit``, `limit` being the configuration key `key`'s value;
    the message says `what` was found, and names the key, so that a user knows what to change
    (e.g. ``"energy drift 8.3e-09, above `dual_axis.energy_drift_target` = 1.0e-09"``), and
    the `remedy` other than a wider bound, if there is one."""
    other = f"; or {remedy}" if remedy else ""
    require(value <= limit, f"{what} {value:.2g}, above `{key}` = {limit:.2g}{other}")
