"""The build's gates hold under ``python -O``, and the notebooks use no other kind."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from mems_accel.require import CheckFailed, at_most, require

NOTEBOOKS = sorted((Path(__file__).parents[1] / "notebooks").glob("*.py"))


def test_require_passes_a_true_condition_and_names_a_false_one():
    require(True, "never shown")
    with pytest.raises(CheckFailed, match="energy drift 3e-04"):
        require(False, "energy drift 3e-04")


def test_a_bound_from_the_configuration_is_named_with_its_key_when_it_fails():
    at_most(1e-9, "dual_axis.energy_drift_target", 1e-9, "energy drift")  # the bound itself
    with pytest.raises(CheckFailed) as err:
        at_most(8.25e-9, "dual_axis.energy_drift_target", 1e-9, "energy drift")
    assert str(err.value) == "energy drift 8.2e-09, above `dual_axis.energy_drift_target` = 1e-09"
    with pytest.raises(CheckFailed) as err:
        at_most(2.0, "a.b", 1.0, "x is", remedy="make y smaller (`a.y`)")
    assert str(err.value) == "x is 2, above `a.b` = 1; or make y smaller (`a.y`)"


def test_require_still_raises_when_asserts_are_stripped():
    script = "from mems_accel.require import require\nassert False\nrequire(False, 'kept')"
    proc = subprocess.run([sys.executable, "-O", "-c", script], capture_output=True, text=True)
    assert proc.returncode != 0 and "CheckFailed: kept" in proc.stderr, proc.stderr


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_notebook_gates_with_a_bare_assert(notebook):
    tree = ast.parse(notebook.read_text())
    lines = [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Assert)]
    assert not lines, f"{notebook.name}: assert at lines {lines}; use mems_accel.require.require"


def _bounded_by_the_configuration(call):
    """A ``require(x <= cfg[...], ...)``: a gate against a configured bound."""
    test = call.args[0] if call.args else None
    return (
        isinstance(call.func, ast.Name)
        and call.func.id == "require"
        and isinstance(test, ast.Compare)
        and any(isinstance(c, ast.Subscript) for c in test.comparators)
    )


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_gate_against_a_configured_bound_names_its_key(notebook):
    """Such gates go through ``at_most``, whose message names the key to change."""
    tree = ast.parse(notebook.read_text())
    calls = [node for node in ast.walk(tree) if isinstance(node, ast.Call)]
    lines = [call.lineno for call in calls if _bounded_by_the_configuration(call)]
    assert not lines, f"{notebook.name}: require against cfg[...] at lines {lines}; use at_most"


def test_the_notebooks_are_found():
    assert len(NOTEBOOKS) >= 14
