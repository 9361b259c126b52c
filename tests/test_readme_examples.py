"""The README's Python examples run as written, and say what they show."""

import numpy as np

from conftest import ROOT, readme_blocks


def test_every_python_example_of_the_readme_runs_in_a_fresh_namespace():
    blocks = readme_blocks("python")
    assert len(blocks) == 2, len(blocks)
    for block in blocks:
        exec(compile(block, "README.md", "exec"), {})


def test_the_old_call_gives_the_records_call_bits():
    """ "The old calls, with the fields one by one, still work and give the same bits"."""
    (example,) = [b for b in readme_blocks("python") if "same = " in b]
    names = {}
    exec(compile(example, "README.md", "exec"), names)
    run, same = names["run"], names["same"]
    for field in ("t", "q", "qdot", "packaging", "lengths"):
        a, b = getattr(run, field), getattr(same, field)
        assert a.dtype == b.dtype and np.array_equal(a, b), field
        assert a.tobytes() == b.tobytes(), field


def test_jupytext_finds_the_notebooks_settings_beside_them_and_a_save_keeps_each_file():
    """JupyterLab started in notebooks/ (as the README says) sees no file above that folder,
    so the settings must lie in it; saving a notebook with what a session adds (a kernel,
    cell metadata) writes the same .py back."""
    import jupytext
    from jupytext.config import find_jupytext_configuration_file
    from jupytext.config import load_jupytext_configuration_file as load

    notebooks = ROOT / "notebooks"
    found = find_jupytext_configuration_file(str(notebooks))
    assert found == str(notebooks / "jupytext.toml"), found
    settings = load(found)
    assert (settings.formats, settings.notebook_metadata_filter) == (["py:percent"], "-all")
    for path in sorted(notebooks.glob("*.py")):
        text = path.read_text()
        nb = jupytext.reads(text, fmt="py:percent")
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
        nb.metadata["jupytext"] = {
            "notebook_metadata_filter": settings.notebook_metadata_filter,
            "cell_metadata_filter": settings.cell_metadata_filter,
        }
        for cell in nb.cells:
            cell.metadata["collapsed"] = False
        assert jupytext.writes(nb, fmt=settings.formats[0]) == text, path.name
