"""A cache of generated numerical code, so that a process can skip the symbolic work.

Deriving the dual-axis equations and lambdifying them takes seconds; the functions it
produces are plain Python source.  The dual-axis derivation step of the workflow saves that
source once; every later step loads it in milliseconds, without importing SymPy.  The cache
is keyed by the derivation module's own source and the SymPy version, so a change to either
makes it stale and the functions are derived afresh.
"""

import hashlib
import inspect
import json
import math
from importlib.metadata import version
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from mems_accel.results import atomic_write

# What lambdify's "math" and "numpy" printers expect to find by name.
_NAMESPACES = {
    "math": {**vars(math), "builtins": __builtins__},
    "numpy": {**vars(np), "builtins": __builtins__},
}


def source_key(module_file):
    """Hash of a derivation module's source and the SymPy version that printed the code."""
    digest = hashlib.sha256(Path(module_file).read_bytes())
    digest.update(version("sympy").encode())
    return digest.hexdigest()


def save(path, key, functions):
    """Write `functions` ({name: (lambdified function, "math" or "numpy")}) to `path`."""
    data = {"key": key, "functions": {name: {"namespace": ns, "source": inspect.getsource(fn)}
                                      for name, (fn, ns) in functions.items()}}
    atomic_write(path, json.dumps(data, indent=1, sort_keys=True))


def load(path, key):
    """The cached functions as attributes of a namespace, or None if absent or stale."""
    path = Path(path)
    if not path.exists():
        return None
    data = json.loads(path.read_text())
    if data.get("key") != key:
        return None
    functions = {}
    for name, entry in data["functions"].items():
        namespace = dict(_NAMESPACES[entry["namespace"]])
        exec(compile(entry["source"], f"<generated {name}>", "exec"), namespace)  # noqa: S102
        functions[name] = namespace["_lambdifygenerated"]
    return SimpleNamespace(**functions)
