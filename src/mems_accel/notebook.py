"""Run a jupytext notebook as one workflow step.

The workflow hands each notebook its parameters and its file paths by injecting a cell right
after the cell tagged ``parameters`` (the papermill convention), executes it in a fresh
kernel, and keeps the executed notebook and an HTML rendering of it.  A failing cell fails
the step with the notebook and the cell named; nothing is written but a copy of the failed
notebook under ``logs/``.

Command line (what the rules call)::

    python -m mems_accel.notebook NAME --spec '{"params": ..., "inputs": ..., "outputs": ...}'
"""

import argparse
import base64
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

from mems_accel import paths


def defaults(name):
    """Parameters and paths a notebook uses when opened by hand: the same the workflow gives."""
    from mems_accel import config

    io = paths.NOTEBOOK_IO[name]
    cfg = config.load()
    params = {section: cfg[section] for section in io.config}
    return params, _strings(io.input), _strings(io.output)


def _strings(mapping):
    return {key: str(value) for key, value in mapping.items()}


def _injected_cell(params, inputs, outputs):
    import nbformat

    source = "\n".join([
        "# Parameters injected by the workflow.",
        f"params = {params!r}",
        f"inputs = {inputs!r}",
        f"outputs = {outputs!r}",
    ])
    return nbformat.v4.new_code_cell(source, metadata={"tags": ["injected-parameters"]})


def _inject(nb, cell):
    tagged = [i for i, c in enumerate(nb.cells) if "parameters" in c.metadata.get("tags", [])]
    if not tagged:
        raise ValueError("the notebook has no cell tagged 'parameters'")
    nb.cells.insert(tagged[0] + 1, cell)


class NotebookFailed(RuntimeError):
    """A cell raised; the message names the notebook and the cell."""


def _failure(source, nb):
    """Name the failing cell as the author sees it: its number and line in `source`."""
    code_cells = [c for c in nb.cells if c.cell_type == "code"
                  and "injected-parameters" not in c.metadata.get("tags", [])]
    lines = Path(source).read_text().splitlines()
    for number, cell in enumerate(code_cells, start=1):
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                first = next((ln for ln in cell.source.splitlines() if ln.strip()), "")
                line = next((i for i, ln in enumerate(lines, 1) if first and ln == first), "?")
                return (f"{source}: code cell {number} (line {line}) raised "
                        f"{out['ename']}: {out['evalue']}\n  the cell begins: {first}")
    return f"{source}: execution failed"


def execute(source, params, inputs, outputs, ipynb, html, timeout=600):
    """Execute notebook `source` with the given parameters; write `ipynb` and `html`."""
    from jupyter_client.manager import KernelManager

    # Local sockets in a private folder: concurrent jobs never share an address.  The kernel
    # is started first, so that it boots while this process reads the notebook.
    sockets = tempfile.mkdtemp(prefix="mems-accel-kernel-")
    km = KernelManager(kernel_name="python3", transport="ipc", ip=os.path.join(sockets, "kernel"))
    km.start_kernel()
    try:
        nb = _run(source, km, params, inputs, outputs, timeout)
    finally:
        km.shutdown_kernel(now=True)  # the client does not own a kernel it was handed
        shutil.rmtree(sockets, ignore_errors=True)
    _write(nb, ipynb, html)


def _run(source, km, params, inputs, outputs, timeout):
    """Execute the notebook in the started kernel `km`; return it with its outputs."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError

    nb = jupytext.read(source)
    _inject(nb, _injected_cell(params, inputs, outputs))
    client = NotebookClient(nb, km=km, timeout=timeout, resources={"metadata": {"path": str(paths.ROOT)}})
    try:
        client.execute()
    except CellExecutionError:
        failed = paths.LOGS / "notebooks" / f"{Path(source).stem}.failed.ipynb"
        failed.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, failed)
        raise NotebookFailed(_failure(source, nb) + f"\n  executed notebook kept at {failed}") from None
    return nb


def _write(nb, ipynb, html):
    """The executed notebook, and an HTML page of it that needs no network to read.

    nbconvert's own HTML pulls MathJax and require.js from a CDN; going through Markdown
    and the report's pandoc step gives MathML and embedded images instead.
    """
    import nbformat

    from mems_accel.report import render_html

    Path(ipynb).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(ipynb).with_name(f".{Path(ipynb).name}.tmp")
    nbformat.write(nb, tmp)
    os.replace(tmp, ipynb)  # a killed job leaves no half-written notebook
    with tempfile.TemporaryDirectory() as folder:
        render_html(_markdown(nb, Path(folder)), html, title=Path(ipynb).stem, resource_dir=folder)


def _markdown(nb, folder):
    """The notebook as Markdown: text cells as they are, code fenced, outputs after it.

    Images are written to `folder`, where pandoc picks them up to embed them.
    """
    parts = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            parts.append(cell.source)
            continue
        parts.append(f"```python\n{cell.source}\n```")
        for j, out in enumerate(cell.get("outputs", [])):
            parts.append(_output(out, folder / f"cell{i}_{j}.png"))
    return "\n\n".join(p for p in parts if p) + "\n"


def _output(out, image):
    if out.get("output_type") == "stream":
        return f"```\n{out['text'].rstrip()}\n```"
    data = out.get("data", {})
    if "image/png" in data:
        image.write_bytes(base64.b64decode(data["image/png"]))
        return f"![]({image.name})"
    for kind in ("text/latex", "text/markdown"):
        if kind in data:
            return data[kind]
    if "text/plain" in data:
        return f"```\n{data['text/plain'].rstrip()}\n```"
    return ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("name", help="notebook name, a key of mems_accel.paths.NOTEBOOK_IO")
    parser.add_argument("--spec", required=True, help="JSON object with params, inputs and outputs")
    args = parser.parse_args(argv)
    spec = json.loads(args.spec)
    io = paths.NOTEBOOK_IO[args.name]
    try:
        execute(io.source, spec["params"], spec["inputs"], spec["outputs"], io.executed, io.html)
    except NotebookFailed as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    sys.exit(main())
