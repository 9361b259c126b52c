"""Edit each file of the package, and add a sentence to each notebook, in turn, and see which
rules a dry run of the tiny build schedules.

    python tests/edit_each.py TINY_BUILD FOLDER RESULT_JSON

The expectation is each file's importers, from the import graph (a notebook: its own step),
and every rule that uses their results, from the rule graph.  The shared fixture
``edited_each`` (conftest.py) runs this in a process of its own as soon as the tiny build is
there, beside the other tests: its dry runs are forks of one process that has imported
Snakemake, and a fork is only safe from a process that runs no threads.  Two workers, one per
core, take half of the files each.
Writes ``{"checked": N, "wrong": {file: {"want": [...], "got": [...]}}, "scheduled": {file:
[...]}}`` for the package's files under "files" and for the notebooks under "notebooks": the
files whose rules were not the expected ones, and the rules each edit scheduled.
"""

import json
import multiprocessing
import os
import shutil
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from conftest import ROOT, TINY, ForkedSnakemake, scheduled
from mems_accel.pipeline import deps, manifest, paths
from mems_accel.pipeline.steps import STEPS

NOTEBOOK_RUNNER = ROOT / paths.PACKAGE / "pipeline" / "notebook.py"


def package_files():
    return sorted(
        p for p in (ROOT / paths.PACKAGE).rglob("*") if p.is_file() and "__pycache__" not in p.parts
    )


def notebook_files():
    return sorted(ROOT / step.notebook for step in STEPS.values())


# A sentence of text, as a Markdown cell of the percent format, at the end of a notebook.
SENTENCE = b"\n# %% [markdown]\n# A sentence added to the text.\n"


def expected_steps(module):
    """The notebook steps (and other rules) whose notebook is `module` or whose code closure
    holds it."""
    src = ROOT / "src"
    runner = deps.closure([NOTEBOOK_RUNNER], src)
    steps = {
        name
        for name, step in STEPS.items()
        if module == ROOT / step.notebook
        or module in deps.closure([ROOT / step.notebook, NOTEBOOK_RUNNER], src)
    }
    rules = {
        "report": deps.closure([ROOT / paths.PACKAGE / "pipeline" / "report.py"], src),
        "sweep_point": deps.closure([ROOT / paths.PACKAGE / "pipeline" / "sweep_point.py"], src),
        "rulegraph": deps.closure(
            [
                ROOT / "Snakefile",
                *(ROOT / "rules").glob("*.smk"),
                ROOT / paths.PACKAGE / "figures" / "dag.py",
            ],
            src,
        ),
    }
    assert set(runner) <= set(rules["report"]) | set(runner)
    return steps | {rule for rule, files in rules.items() if module in files}


def downstream(rules, dot):
    """`rules` and every rule that uses their outputs, from the rule graph."""
    from mems_accel.figures import dag

    nodes, edges = dag.parse(dot)
    found = set(rules)
    for _ in nodes:
        found |= {nodes[b] for a, b in edges if nodes[a] in found}
    return found


def edit_each(modules, base, tiny):
    """Edit each of `modules` in turn in a copy of the checkout; the rules wrongly scheduled,
    and the rules scheduled by each edit."""
    checkout = manifest.project_copy(base / "checkout", ROOT)
    build = base / "build"
    shutil.copytree(tiny, build, symlinks=True)
    _move_records(build, checkout)
    snakemake = ForkedSnakemake(build)
    # Every parse walks the same files' imports: walked once here, each fork has them, and
    # walks again only the file it edits (its size and time are new).
    sources = [*(checkout / "notebooks").glob("*.py"), *(checkout / paths.PACKAGE).rglob("*.py")]
    deps.closure(sources, checkout / "src")
    # Snakemake's default rerun triggers, as a user's build runs with.
    args = ["-s", str(checkout / "Snakefile"), "--configfile", str(TINY), "--cores", "1"]
    assert snakemake("--touch", *args)[0] == 0
    code, dot = snakemake("--rulegraph", *args)
    dot = dot[dot.index("digraph") :]
    wrong, scheduled_by = {}, {}
    for module in modules:
        copy = checkout / module.relative_to(ROOT)
        original, stat = copy.read_bytes(), copy.stat()
        copy.write_bytes(original + _edit(module))
        try:
            code, out = snakemake("--dry-run", *args)
        finally:  # as it was, mtime included, so it does not count as edited next time
            copy.write_bytes(original)
            os.utime(copy, ns=(stat.st_atime_ns, stat.st_mtime_ns))
        assert code == 0, out[-3000:]
        want, got = downstream(expected_steps(module), dot), scheduled(out) - {"all"}
        name = module.relative_to(ROOT).as_posix()
        scheduled_by[name] = sorted(got)
        if got != want - {"all"}:
            wrong[name] = {"want": sorted(want), "got": sorted(got)}
    return wrong, scheduled_by


def _move_records(build, checkout):
    """Snakemake's records of the jobs of `build` (its metadata), each of this checkout's paths
    replaced by the copy's: as if the build had been made from `checkout`, whose files the
    edits change.  Otherwise the trigger on each job's input files would rerun every job.  A
    record missed here reruns its job, so it fails the test; it cannot hide a rerun."""
    moved = 0
    for record in (build / ".snakemake" / "metadata").iterdir():
        text = record.read_text()
        if f"{ROOT}/" in text:
            record.write_text(text.replace(f"{ROOT}/", f"{checkout}/"))
            moved += 1
    assert moved, f"no record of {build} names {ROOT}"


def _edit(path):
    """What is appended to `path`: a comment, or a sentence of text to a notebook."""
    if path.parent == ROOT / paths.NOTEBOOKS:
        return SENTENCE
    return b"\n/* edited */\n" if path.suffix == ".css" else b"\n# edited\n"


def main(tiny, base, result):
    import edit_keys  # here: it imports this module

    notebooks = notebook_files()
    files, keys = package_files() + notebooks, edit_keys.leaf_keys()
    base = Path(base)
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork")) as pool:
        file_parts = [
            pool.submit(edit_each, half, base / f"copy{i}", tiny)
            for i, half in enumerate([files[0::2], files[1::2]])
        ]
        key_parts = [
            pool.submit(edit_keys.edit_keys, half, base / f"keys{i}", tiny)
            for i, half in enumerate([keys[0::2], keys[1::2]])
        ]
        found = {}
        for name, parts, checked in (("files", file_parts, files), ("keys", key_parts, keys)):
            wrong, scheduled_by = {}, {}
            for part in parts:
                part_wrong, part_scheduled = part.result()
                wrong.update(part_wrong)
                scheduled_by.update(part_scheduled)
            found[name] = {"checked": len(checked), "wrong": wrong, "scheduled": scheduled_by}
    found["notebooks"] = _apart(found["files"], [p.relative_to(ROOT).as_posix() for p in notebooks])
    Path(result).write_text(json.dumps(found))


def _apart(found, names):
    """The entries of `found` (as :func:`main` writes it) for the files `names`, removed from it."""
    part = {
        "checked": len(names),
        "wrong": {n: found["wrong"].pop(n) for n in names if n in found["wrong"]},
        "scheduled": {n: found["scheduled"].pop(n) for n in names},
    }
    found["checked"] -= len(names)
    return part


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3]))
