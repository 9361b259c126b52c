"""The notebook runner: parameters reach the notebook, failures name the cell."""

import json

import nbformat
import pytest

from mems_accel import notebook, paths

GOOD = '''# %% [markdown]
# A tiny notebook.

# %% tags=["parameters"]
params, inputs, outputs = {"x": 1}, {}, {"out": "unused"}

# %%
from pathlib import Path
Path(outputs["out"]).write_text(str(params["x"] * 2))
'''

BAD = GOOD + '''
# %%
raise ValueError("broken on purpose")
'''


def test_injected_parameters_override_the_defaults(tmp_path):
    source = tmp_path / "good.py"
    source.write_text(GOOD)
    out = tmp_path / "out.txt"
    notebook.execute(source, {"x": 21}, {}, {"out": str(out)}, tmp_path / "good.ipynb", tmp_path / "good.html")
    assert out.read_text() == "42"
    nb = nbformat.read(tmp_path / "good.ipynb", as_version=4)
    assert any("injected-parameters" in c.metadata.get("tags", []) for c in nb.cells)
    html = (tmp_path / "good.html").read_text()
    assert "<script src=\"http" not in html and "A tiny notebook" in html


def test_failing_cell_is_named_and_nothing_is_written(tmp_path):
    source = tmp_path / "bad.py"
    source.write_text(BAD)
    ipynb, html = tmp_path / "bad.ipynb", tmp_path / "bad.html"
    with pytest.raises(notebook.NotebookFailed) as err:
        notebook.execute(source, {"x": 1}, {}, {"out": str(tmp_path / "o.txt")}, ipynb, html)
    message = str(err.value)
    assert "bad.py" in message and "code cell 3" in message and "broken on purpose" in message
    assert not ipynb.exists() and not html.exists()


def test_notebook_without_parameters_cell_is_refused(tmp_path):
    source = tmp_path / "plain.py"
    source.write_text("# %%\nx = 1\n")
    with pytest.raises(ValueError, match="parameters"):
        notebook.execute(source, {}, {}, {}, tmp_path / "p.ipynb", tmp_path / "p.html")


def test_every_notebook_has_a_parameters_cell_and_reads_paths_from_the_workflow():
    import jupytext

    for name, io in paths.NOTEBOOK_IO.items():
        nb = jupytext.read(io.source)
        tagged = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
        assert len(tagged) == 1, name
        assert f'defaults("{name}")' in tagged[0].source, name
        text = io.source.read_text()
        assert "figures/" not in text and "results/" not in text, f"{name} names a path itself"


def test_defaults_match_what_the_workflow_injects():
    params, inputs, outputs = notebook.defaults("single_axis_sinusoidal")
    assert set(params) == {"single_axis"}
    assert outputs["phase_portraits_sinusoidal"].endswith("figures/phase_portraits_sinusoidal.png")
    json.dumps([params, inputs, outputs])  # plain data only
