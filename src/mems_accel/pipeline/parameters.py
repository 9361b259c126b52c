"""The configuration keys a step declares, and the record of which ones its notebook reads.

A step declares the keys it uses by dotted path (``dual_axis.animation.fps``) in the step
registry.  The workflow hands each rule exactly those values as parameters of their own, so
Snakemake's params trigger reruns a step only when one of its own keys changes, and the
notebook receives them as JSON in its injected cell.  There they form a nested mapping,
``params["dual_axis"]["animation"]["fps"]``, that holds only the declared keys and records
every read: reading another key fails at once, naming it, and a declared key that is never
read fails the step at its end, as an unread declared input does.
"""

import json

SEPARATOR = "."


class UndeclaredKey(KeyError):
    """A notebook read a config key its step does not declare."""

    def __str__(self):  # KeyError would print the message quoted, as a repr
        return self.args[0]


def value_at(config, key):
    """The value at dotted `key` of `config`; KeyError names the first missing part."""
    node = config
    for depth, part in enumerate(key.split(SEPARATOR)):
        if not isinstance(node, dict) or part not in node:
            missing = SEPARATOR.join(key.split(SEPARATOR)[: depth + 1])
            raise KeyError(f"config key `{missing}` does not exist")
        node = node[part]
    return node


# Keys of which a section takes exactly one (the device's f0 or k, Q or zeta): a step declares
# both, and receives the one the configuration gives.
ALTERNATIVES = {"device": (("f0", "k"), ("Q", "zeta"))}


def _absent_alternative(config, key):
    section, _, name = key.partition(SEPARATOR)
    pairs = ALTERNATIVES.get(section, ())
    return any(name in pair for pair in pairs) and name not in config.get(section, {})


def flat(config, keys):
    """``{dotted key: value}`` of the declared `keys`, less the alternatives not given."""
    return {key: value_at(config, key) for key in keys if not _absent_alternative(config, key)}


def nested(values):
    """A nested mapping from ``{dotted key: value}``."""
    tree = {}
    for key, value in values.items():
        *parents, last = key.split(SEPARATOR)
        node = tree
        for part in parents:
            node = node.setdefault(part, {})
        node[last] = value
    return tree


def leaf_keys(config, prefix=""):
    """Every leaf of `config` as a dotted key; a list is a leaf."""
    for name, value in config.items():
        key = f"{prefix}{SEPARATOR}{name}" if prefix else name
        if isinstance(value, dict) and value:
            yield from leaf_keys(value, key)
        else:
            yield key


def covers(declared, key):
    """Whether the declared key `declared` is `key` or a section holding it."""
    return key == declared or key.startswith(declared + SEPARATOR)


class Recorded(dict):
    """A nested mapping of the declared values that records which keys are read.

    It is a dict, so library functions that take a config section work unchanged; the ways
    of reading a value (indexing, ``get``, ``items``, ``values``, ``**`` and ``dict()``)
    record what they read.
    """

    def __init__(self, tree, step, path="", reads=None):
        self.step, self.path = step, path
        self.reads = set() if reads is None else reads
        super().__init__(
            {
                name: Recorded(value, step, self._key(name), self.reads)
                if isinstance(value, dict)
                else value
                for name, value in tree.items()
            }
        )

    def _key(self, name):
        return f"{self.path}{SEPARATOR}{name}" if self.path else str(name)

    def __getitem__(self, name):
        if not dict.__contains__(self, name):
            raise UndeclaredKey(
                f"config key `{self._key(name)}` is not declared for step `{self.step}`: "
                "add it to the step's keys in mems_accel/pipeline/steps.py (a section: the "
                "keys in it that the step reads)"
            )
        self.reads.add(self._key(name))
        return dict.__getitem__(self, name)

    def get(self, name, default=None):
        return self[name]  # a fallback would hide an undeclared key

    def __iter__(self):  # through keys() and __getitem__, so `**` and dict() record reads
        return dict.__iter__(self)

    def items(self):
        return [(name, self[name]) for name in dict.keys(self)]

    def values(self):
        return [self[name] for name in dict.keys(self)]

    def copy(self):
        return {name: self[name] for name in dict.keys(self)}

    def __reduce__(self):  # deepcopy and pickle give plain data, read in full
        return dict, (self.copy(),)

    def unread(self, declared):
        """The keys of `declared` of which the notebook read nothing."""
        return [key for key in declared if not any(covers(key, read) for read in self.reads)]


def to_json(values):
    """The declared values as the JSON text a notebook's injected cell reads."""
    return json.dumps(values, sort_keys=True, allow_nan=False)


_INJECTED = []  # the parameters of the notebook this process runs, for the runner's check


def injected(step, job):
    """``params, inputs, outputs`` of a workflow run, from the JSON text `job`.

    What the injected cell of a notebook calls; `job` holds ``params`` (dotted keys),
    ``inputs`` and ``outputs``.  The parameters are kept for :func:`last_injected`.
    """
    data = json.loads(job)
    params = Recorded(nested(data["params"]), step)
    _INJECTED[:] = [params]
    return params, data["inputs"], data["outputs"]


def last_injected():
    """The parameters the last :func:`injected` call made, or None."""
    return _INJECTED[0] if _INJECTED else None
