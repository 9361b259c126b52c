"""config/README.md's key tables are the schema's: every key, its meaning, default and bounds."""

import copy
import json
import re

import yaml

from conftest import ROOT
from mems_accel.pipeline import config_readme, parameters, paths

README = ROOT / paths.SCHEMA.parent / "README.md"
SCHEMA = json.loads((ROOT / paths.SCHEMA).read_text())
_HEADING = re.compile(r"^#{2,3} `([\w.]+)`$")
_ROW = re.compile(r"^\| `(\w+)` \|")


def documented_keys(text):
    """The dotted keys that the README's tables list, each under its section's heading."""
    inside = text.partition(config_readme.BEGIN)[2].partition(config_readme.END)[0]
    keys, section = [], None
    for line in inside.splitlines():
        if m := _HEADING.match(line):
            section = m[1]
        elif (m := _ROW.match(line)) and section:
            keys.append(f"{section}.{m[1]}")
    return keys


def leaf_keys(mapping, prefix=""):
    """The dotted keys of a configuration whose values are not mappings themselves."""
    for key, v in mapping.items():
        if isinstance(v, dict):
            yield from leaf_keys(v, f"{prefix}{key}.")
        else:
            yield f"{prefix}{key}"


def test_the_committed_tables_are_the_ones_the_schema_gives():
    text = README.read_text()
    assert config_readme.updated(text, SCHEMA) == text


def test_every_key_of_the_config_is_in_a_table_once():
    config = yaml.safe_load((ROOT / paths.CONFIG).read_text())
    documented = documented_keys(README.read_text())
    assert len(documented) == len(set(documented))
    assert sorted(leaf_keys(config)) == sorted(documented)


def test_a_changed_default_or_a_new_key_shows_in_the_tables():
    text = README.read_text()
    changed = copy.deepcopy(SCHEMA)
    changed["properties"]["sweep"]["properties"]["E"]["default"] = 0.25
    new = {"type": "integer", "minimum": 2, "default": 7, "description": "A new key [1]."}
    changed["properties"]["realistic"]["properties"]["n_new"] = new
    rewritten = config_readme.updated(text, changed)
    assert rewritten != text
    assert "| `n_new` | A new key [1]. | 7 | integer, ≥ 2 |" in rewritten
    assert "realistic.n_new" in documented_keys(rewritten)
    assert re.search(r"^\| `E` \| .* \| 0\.25 \|", rewritten, re.M)


def test_values_are_shown_as_in_the_config():
    assert config_readme.value(1.0) == "1" and config_readme.value(1e-11) == "1e-11"
    assert config_readme.value([1.0, "resonance"]) == "[1, `resonance`]"
    assert config_readme.value(list(range(10))) == "0 … 9 (10 values)"
    bounded = {"type": "number", "exclusiveMinimum": 0, "exclusiveMaximum": 1}
    assert config_readme.admits(bounded) == "> 0, < 1"
    listed = {"type": "array", "minItems": 4, "maxItems": 4, "items": bounded}
    assert config_readme.admits(listed) == "a list of 4, each > 0, < 1"


def schema_defaults(node, prefix=""):
    """(dotted key, default) of every key of the schema that has one: its own, else its
    section's (the device's k and zeta), as the tables show it."""
    given = node.get("default", {})
    for key, sub in node.get("properties", {}).items():
        if "properties" in sub:
            yield from schema_defaults(sub, f"{prefix}{key}.")
        elif "default" in sub or key in given:
            yield f"{prefix}{key}", sub.get("default", given.get(key))


def test_the_defaults_shown_are_the_values_of_config_yaml():
    """The tables' default column comes from the schema; config/config.yaml is what a build
    runs with. Every key of the file has a default in the schema, and each is the file's
    value; the device's alternatives f0 and Q have none, and the file sets neither."""
    values = yaml.safe_load((ROOT / paths.CONFIG).read_text())
    defaults = dict(schema_defaults(SCHEMA))
    assert {k: parameters.value_at(values, k) for k in defaults} == defaults
    assert set(leaf_keys(values)) == set(defaults)
