"""Load and validate the workflow configuration.

The schema (``config/config.schema.json``) is the single statement of what each key means,
its units, its bounds and its default.  Errors name the key and the rule it breaks, so a bad
value stops the workflow before any job runs.
"""

import json
from pathlib import Path

import jsonschema
import yaml

from mems_accel import paths


class ConfigError(ValueError):
    """A configuration that cannot be used; the message names the key."""


def load_schema(path=paths.SCHEMA):
    return json.loads(Path(path).read_text())


def read_yaml(path):
    """Parse `path` as YAML (safe loader: values are data, never code)."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except yaml.YAMLError as err:
        raise ConfigError(f"{path} is not valid YAML: {err}") from None
    return {} if data is None else data


def merge(base, overrides):
    """`base` with `overrides` laid over it, mapping by mapping (neither is changed)."""
    merged = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def typed(overrides):
    """Command-line overrides with their text leaves read as YAML scalars: "-1" → -1.

    Snakemake hands nested ``--config`` values over as strings; the safe loader turns them
    into numbers, booleans or lists, never into code.
    """
    if isinstance(overrides, dict):
        return {key: typed(value) for key, value in overrides.items()}
    if isinstance(overrides, str):
        try:
            return yaml.safe_load(overrides)
        except yaml.YAMLError:
            return overrides
    return overrides


def _key(error):
    parts = []
    for p in error.absolute_path:
        parts.append(f"[{p}]" if isinstance(p, int) else f".{p}")
    return "".join(parts).lstrip(".") or "<top level>"


def _with_defaults(instance, schema):
    """Fill missing keys from the schema's defaults, recursing into objects."""
    if schema.get("type") != "object" or not isinstance(instance, dict):
        return instance
    filled = dict(instance)
    for name, sub in schema.get("properties", {}).items():
        if name not in filled and "default" in sub:
            filled[name] = json.loads(json.dumps(sub["default"]))
        if name in filled:
            filled[name] = _with_defaults(filled[name], sub)
    return filled


def validate(data, schema=None, source="config"):
    """Return `data` with defaults filled in, or raise ConfigError naming each bad key."""
    schema = load_schema() if schema is None else schema
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: the top level must be a mapping of sections, got {type(data).__name__}")
    data = _with_defaults(data, schema)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(data), key=lambda e: list(map(str, e.absolute_path)))
    lines = [f"  `{_key(e)}`: {e.message} (rule: {e.validator})" for e in errors]
    if not errors:
        lines = [f"  `{key}`: {message}" for key, message in _relations(data)]
    if lines:
        raise ConfigError(f"{source} is invalid:\n" + "\n".join(lines))
    return data


def _relations(data):
    """Rules between keys, which a JSON schema cannot state; yields (key, message)."""
    for section in ("dual_axis", "sweep"):
        part = data.get(section, {})
        if part and not part["d"] < part["h"] / 2**0.5:
            yield f"{section}.d", (f"{part['d']} must be below h/√2 = {part['h'] / 2**0.5:.4g}, "
                                   "or the springs have no room (rest length h/√2 − d ≤ 0)")
    sweep = data.get("sweep", {})
    if sweep and not sweep["scan_min"] < sweep["scan_max"]:
        yield "sweep.scan_min", f"{sweep['scan_min']} must be below sweep.scan_max = {sweep['scan_max']}"


def load(path=paths.CONFIG):
    """Read and validate the configuration file at `path`."""
    return validate(read_yaml(path), source=str(path))


def section(name, path=paths.CONFIG):
    """One validated top-level section, e.g. ``section("single_axis")``."""
    return load(path)[name]
