"""The package code a step runs, computed from the imports of its source.

A step's code inputs are the package module it runs and the closure of its notebook's (or
module's) ``mems_accel`` imports: every module imported directly or through another, the
``__init__.py`` of each package on the way (Python runs them on import), and the data files a
module opens beside itself (``Path(__file__).with_name("...")``).  Nothing is listed by hand,
so a new import is a new dependency the moment it is written.
"""

import ast
import functools
import hashlib
import json
import re
from pathlib import Path

from mems_accel.pipeline.results import atomic_write

PACKAGE = "mems_accel"
# An import line in a Snakefile or rule file, which are not Python that `ast` can read.
_SMK_IMPORT = re.compile(
    r"^\s*(?:from\s+(mems_accel[\w.]*)\s+import\s+([\w, ]+)|import\s+(mems_accel[\w.]*))", re.M
)


@functools.lru_cache(maxsize=None)  # a parse asks for each module many times: stat it once
def module_file(src, name):
    """The file of module `name` (dotted) under the source folder `src`, or None."""
    base = Path(src).joinpath(*name.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def module_name(path, src):
    """The dotted name of the package file `path` under `src` (a package: its own name); the
    inverse of :func:`module_file`."""
    return ".".join(Path(path).relative_to(src).with_suffix("").parts).removesuffix(".__init__")


# Where a build keeps what each source text imports, by the text's SHA-256, so that a parse of
# the workflow parses again only the files that changed.  Set by the Snakefile.
CACHE = None


def _version(path):
    """`path` and its size and modification time: the caches below take a file edited while
    the process runs (a parse after an edit, in the same process) as a new file."""
    stat = Path(path).stat()
    return Path(path), stat.st_size, stat.st_mtime_ns


def _scan(path):
    """What the Python source `path` imports and opens, from one walk of its syntax tree.

    Returns the dotted names of the mems_accel modules (or module attributes) it imports, and
    the names of the files it opens beside itself with ``Path(__file__).with_name("...")``.
    """
    return _scan_version(*_version(path))


@functools.lru_cache(maxsize=None)
def _scan_version(path, size, mtime_ns):
    text = path.read_bytes()
    stored = None if CACHE is None else Path(CACHE) / f"{hashlib.sha256(text).hexdigest()}.json"
    if stored is not None and stored.is_file():
        names, data = json.loads(stored.read_text())
    else:
        names, data = _walk(text, path)
        if stored is not None:
            atomic_write(stored, json.dumps([names, data]))
    return frozenset(names), frozenset(path.with_name(n) for n in data)


def _walk(text, path):
    names, data = set(), set()
    for node in ast.walk(ast.parse(text, filename=str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names if a.name.split(".")[0] == PACKAGE}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module.split(".")[0] == PACKAGE:
                names |= {node.module, *(f"{node.module}.{a.name}" for a in node.names)}
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr == "with_name"
            and node.args
            and isinstance(node.args[0], ast.Constant)
            and isinstance(node.args[0].value, str)
        ):
            data.add(node.args[0].value)
    return sorted(names), sorted(data)


def _with_packages(name):
    """`name` and every package above it: importing a.b.c runs a/__init__.py and a/b/__init__.py."""
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts) + 1)]


def _direct(src, names):
    """The files of the modules `names` refer to (attributes of a module count as the module)."""
    files = set()
    for name in names:
        for prefix in _with_packages(name):
            if (found := module_file(src, prefix)) is not None:
                files.add(found)
    return files


def _module_deps(path):
    return _module_deps_version(*_version(path))


@functools.lru_cache(maxsize=None)
def _module_deps_version(path, size, mtime_ns):
    names, data = _scan_version(path, size, mtime_ns)
    return frozenset(_direct(_src_of(path), names) | data)


def imports(path):
    """The package modules that the module `path` imports itself, function-level imports too."""
    return sorted(p for p in _module_deps(Path(path).resolve()) if p.suffix == ".py")


def _src_of(path):
    """The folder holding the ``mems_accel`` package that `path` belongs to."""
    for parent in Path(path).parents:
        if parent.name == PACKAGE:
            return parent.parent
    raise ValueError(f"{path} is not inside a {PACKAGE} package")


def closure(files, src):
    """The package files among `files` and every package file they import, directly or not.

    Parameters
    ----------
    files : iterable of path-like
        Notebooks, modules or rule files; ``.smk`` files and Snakefiles are scanned for import
        lines, everything else is parsed as Python.
    src : path-like
        The folder that holds the ``mems_accel`` package (``src/`` of a checkout).

    Returns
    -------
    list of Path
        Sorted, absolute.
    """
    src = Path(src).resolve()
    todo = set()
    for f in map(Path, files):
        if f.suffix == ".smk" or f.name == "Snakefile":
            text = f.read_text()
            names = {m[3] or m[1] for m in _SMK_IMPORT.finditer(text)}
            names |= {
                f"{m[1]}.{n.strip()}"
                for m in _SMK_IMPORT.finditer(text)
                if m[1]
                for n in m[2].split(",")
            }
            todo |= _direct(src, names)
        else:
            f = f.resolve()
            todo |= _direct(src, _scan(f)[0])
            if src / PACKAGE in f.parents:
                # The module a rule runs is code of the rule, and so is each package above it,
                # whose __init__.py Python runs first.
                todo |= _direct(src, [module_name(f, src)]) | {f}
    seen = set()
    while todo:  # each path was built from the resolved `src` (the package holds no symlinks)
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        if path.suffix == ".py":
            todo |= _module_deps(path) - seen
    return sorted(seen)
