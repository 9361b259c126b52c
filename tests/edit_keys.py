"""Change each leaf key of the configuration in turn and see which rules a dry run schedules.

The config twin of ``edit_each.py``: the expectation for a key is the rules that declare it
(the steps' keys in the step registry, the sweep point's), every rule that uses their results
(from the rule graph), and, for the keys that shape the sweep's grid, the points that the new
grid adds and the sweep that gathers them.  Each change is a configuration file laid over the
tiny one, dry-run against a copy of the tiny build with this checkout's Snakefile.
"""

import copy
import os
import shutil

import yaml

from conftest import ROOT, TINY, ForkedSnakemake, scheduled
from edit_each import downstream
from mems_accel.pipeline import deps, parameters, paths, steps
from mems_accel.pipeline.config import ConfigError, load_layers, load_schema, validate
from mems_accel.pipeline.steps import STEPS


def tiny_config():
    schema = load_schema(ROOT / paths.SCHEMA)
    return load_layers([ROOT / paths.CONFIG, TINY], {}, schema), schema


def candidates(value):
    """Other values for a leaf, most ordinary first (the first that validates is used)."""
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value - 1]
    if isinstance(value, float):
        return [value * 1.1, value * 0.9, value + 0.1] if value else [0.1, 1.0]
    if isinstance(value, str):
        return ["large" if value == "default" else "default", value + " (changed)"]
    if isinstance(value, list) and value:
        return [[changed, *value[1:]] for changed in candidates(value[0])]
    return []


def changed(cfg, schema, key):
    """`cfg` with the leaf `key` set to another valid value, and that value."""
    *parents, last = key.split(parameters.SEPARATOR)
    for value in candidates(parameters.value_at(cfg, key)):
        new = copy.deepcopy(cfg)
        node = new
        for part in parents:
            node = node[part]
        node[last] = value
        try:
            validate(new, schema)
        except ConfigError:
            continue
        return new, value
    raise ValueError(f"no valid other value for {key}")


def readers(key, old, new):
    """The rules that read `key`, and those a change of the sweep grid adds."""
    found = {
        name for name, step in STEPS.items() if any(parameters.covers(k, key) for k in step.keys)
    }
    if any(parameters.covers(k, key) for k in steps.SWEEP_POINT_KEYS):
        found.add("sweep_point")
    before, after = (set(paths.sweep_grid(c["sweep"])) for c in (old, new))
    if after - before:
        found |= {"sweep_point", "sweep"}  # new points to compute, and gather
    elif after != before:
        found.add("sweep")  # fewer points to gather
    return found


def edit_keys(keys, base, tiny):
    """Change each of `keys` in turn; the rules wrongly scheduled, and those each change
    scheduled."""
    build = base / "build"
    shutil.copytree(tiny, build, symlinks=True)
    snakemake = ForkedSnakemake(build)
    # Every parse walks the same files' imports: walked once here, each fork has them.
    sources = [*(ROOT / "notebooks").glob("*.py"), *(ROOT / paths.PACKAGE).rglob("*.py")]
    deps.closure(sources, ROOT / "src")
    args = ["-s", str(ROOT / "Snakefile"), "--cores", "1", "--configfile", str(TINY)]
    code, dot = snakemake("--rulegraph", *args)
    dot = dot[dot.index("digraph") :]
    code, out = snakemake("--dry-run", *args)
    assert code == 0 and not scheduled(out), f"the unchanged tiny build is not current:\n{out}"
    cfg, schema = tiny_config()
    layer = base / "changed.yaml"
    wrong, scheduled_by = {}, {}
    for key in keys:
        new, value = changed(cfg, schema, key)
        layer.write_text(yaml.safe_dump(parameters.nested(_layer(key, value, new))))
        code, out = snakemake("--dry-run", *args, str(layer))
        assert code == 0, out[-3000:]
        want = downstream(readers(key, cfg, new), dot) - {"all"}
        got = scheduled(out) - {"all"}
        scheduled_by[key] = sorted(got)
        if got != want:
            wrong[key] = {"want": sorted(want), "got": sorted(got)}
    os.remove(layer)
    return wrong, scheduled_by


def _layer(key, value, new):
    """The keys a layer sets to change `key` alone: a new device name comes with the device's
    other quantities, unchanged, since a device of its own name gives them where it is named
    (mems_accel.pipeline.config)."""
    if key == "device.name":
        return {f"device.{name}": v for name, v in new["device"].items()}
    return {key: value}


def leaf_keys():
    return sorted(parameters.leaf_keys(tiny_config()[0]))
