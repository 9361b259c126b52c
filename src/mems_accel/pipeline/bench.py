"""Benchmarks of the pipeline, as medians over repeated runs; writes paper/benchmarks.md.

    python -m mems_accel.pipeline.bench [--runs N] [--skip-cold] [--suites]

Measured: the cold build of a clean copy of the project, with warm starts and with them off
(their ratio: what the fork server saves), the no-op rebuild, two edits of the inner loop
(one config key, one Markdown sentence of a notebook: seconds to the new PDF against the cold
build, and the rules each ran), each rule's time
(Snakemake's ``benchmark:`` files of the cold build), the overhead of running a notebook
through the project's runner against the same code as a plain script, and the dual-axis
right-hand side and a full solve, generated code against a hand-written NumPy version, at the
same accuracy.  With ``--suites``, also the README's two test commands, run in the checkout
against their budgets (the whole suite takes minutes a run).  Timings on a shared machine are
noisy: read the medians and the ratios.
"""

import argparse
import csv
import json
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mems_accel.pipeline import manifest, paths, warm

TARGETS = {"cold build": 30.0, "no-op rebuild": 2.0, "notebook overhead": 1.5}  # seconds
EDIT_TARGET = 0.35  # an inner-loop edit to a new PDF, as a fraction of the cold build
# The README's two test commands (after `.venv/bin/`), run in the checkout, with their budgets.
SUITES = {
    "full suite": ("pytest -n auto", "<", 125.0),
    "quick suite": ('pytest -m "not slow" -n auto', "≤", 30.0),
}
WARM_OFF = f"warm starts off (`{warm.VARIABLE}={warm.OFF}`: every job starts cold)"
EMPTY_NOTEBOOK = '# %% tags=["parameters"]\nparams, inputs, outputs = {}, {}, {}\n\n# %%\nx = 1\n'


def _wall(cmd, cwd, env=None):
    start = time.perf_counter()
    subprocess.run(
        cmd, cwd=cwd, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    return time.perf_counter() - start


@dataclass
class Builds:
    """Seconds of the build measurements, and the rules each inner-loop edit ran."""

    cold: list = field(default_factory=list)  # with warm starts
    cold_off: list = field(default_factory=list)  # with them off
    noop: list = field(default_factory=list)
    rules: dict = field(default_factory=dict)  # rule -> seconds, in the last warm cold build
    edits: dict = field(default_factory=dict)  # edit -> {"seconds": [...], "ran": [...]}
    suites: dict = field(default_factory=dict)  # SUITES label -> seconds


SNAKEMAKE = [sys.executable, "-m", "snakemake", "--cores", "2"]


def _fps(root, run):
    """A one-key edit: the animation's frame rate, to a new value each run."""
    config = root / paths.CONFIG
    text = config.read_text()
    fps = re.search(r"fps: (\d+)", text)
    config.write_text(text.replace(fps[0], f"fps: {int(fps[1]) + 1 + run}", 1))


def _sentence(root, run):
    """A one-sentence Markdown edit: under the title of one notebook."""
    notebook = root / paths.NOTEBOOKS / "frequency_response.py"
    lines = notebook.read_text().splitlines(keepends=True)
    lines.insert(1, f"#\n# A sentence added for the benchmark ({run}).\n")
    notebook.write_text("".join(lines))


EDITS = {"one config key (dual_axis.animation.fps)": _fps, "one Markdown sentence": _sentence}


def _ran(output):
    """The rules a Snakemake run ran, from its job table."""
    if "Job stats:" not in output:
        return []
    table = output.split("Job stats:")[1].split("total")[0].splitlines()[3:]
    return sorted({line.split()[0] for line in table if line.strip()} - {"all"})


def _inner_loop(root, env, run, found):
    """Each edit of EDITS on the built copy `root`, built to the new PDF."""
    for label, edit in EDITS.items():
        edit(root, run)
        start = time.perf_counter()
        proc = subprocess.run(SNAKEMAKE, cwd=root, env=env, capture_output=True, text=True)
        seconds = time.perf_counter() - start
        if proc.returncode:
            raise RuntimeError(f"the build after the edit {label!r} failed:\n{proc.stderr[-2000:]}")
        entry = found.setdefault(label, {"seconds": [], "ran": _ran(proc.stdout + proc.stderr)})
        entry["seconds"].append(seconds)


def builds(runs):
    """Cold builds of fresh copies with warm starts and with them off, in turns so that neither
    always goes first; no-op rebuilds and the inner-loop edits of the warm one; each rule's
    time in it."""
    found = Builds()
    for run in range(runs):
        for warm_starts in (True, False) if run % 2 == 0 else (False, True):
            tmp = manifest.project_copy(Path(tempfile.mkdtemp(prefix="mems-accel-bench-")))
            env = manifest.env_for(tmp, **{warm.VARIABLE: "" if warm_starts else warm.OFF})
            seconds = _wall(SNAKEMAKE, tmp, env)
            if warm_starts:
                found.cold.append(seconds)
                found.rules = _rule_times(tmp / "benchmarks")
                found.noop += [_wall(SNAKEMAKE, tmp, env) for _ in range(runs)]
                _inner_loop(tmp, env, run, found.edits)
            else:
                found.cold_off.append(seconds)
            shutil.rmtree(tmp)
    return found


def suite_times(runs):
    """Seconds of each of SUITES's commands in the checkout, `runs` times, in turns."""
    times = {label: [] for label in SUITES}
    for _ in range(runs):
        for label, (command, _, _) in SUITES.items():
            pytest = [sys.executable, "-m", *shlex.split(command)]
            times[label].append(_wall(pytest, paths.checkout()))
    return times


def _suite_rows(suites):
    if not suites:
        return []
    lines = ["", "| test suite (the README's command) | median [s] | min–max [s] | target [s] |"]
    lines.append("|---|---:|---:|---:|")
    for label, xs in suites.items():
        command, relation, target = SUITES[label]
        lines.append(
            f"| {label}: `{command}` | {_med(xs):.2f} | {min(xs):.2f}–{max(xs):.2f} "
            f"| {relation} {target:g} |"
        )
    return lines


def _rule_times(folder):
    times = {}
    for tsv in sorted(folder.rglob("*.tsv")):
        with open(tsv) as fh:
            row = next(csv.DictReader(fh, delimiter="\t"))
        times[str(tsv.relative_to(folder).with_suffix(""))] = float(row["s"])
    return times


def notebook_overhead(runs):
    """An empty notebook through the runner against the same code run as a plain script."""
    tmp = Path(tempfile.mkdtemp(prefix="mems-accel-bench-"))
    source = tmp / "empty.py"
    source.write_text(EMPTY_NOTEBOOK)
    job = json.dumps({"params": {}, "inputs": {}, "outputs": {}})
    runner = [
        sys.executable,
        "-c",
        "from mems_accel.pipeline.notebook import execute; "
        f"execute({str(source)!r}, {job!r}, {str(tmp / 'e.ipynb')!r}, {str(tmp / 'e.html')!r})",
    ]
    script = [sys.executable, str(source)]
    pairs = [(_wall(runner, tmp), _wall(script, tmp)) for _ in range(runs)]
    shutil.rmtree(tmp)
    return [a for a, _ in pairs], [b for _, b in pairs]


def dual_axis_rhs(runs):
    """Generated against hand-written NumPy right-hand side: per call, and a full solve."""
    from scipy.integrate import solve_ivp

    from mems_accel import dual_axis

    p = dual_axis.parameters()
    x = np.array([0.05, -0.02, 0.1, 0.3, -0.1, 0.2])
    rhs = {
        name: dual_axis.make_rhs("revolving", 1.0, backend=name) for name in ("generated", "numpy")
    }
    per_call = {}
    for name, f in rhs.items():
        samples = []
        for _ in range(runs):
            start = time.perf_counter()
            for _ in range(2000):
                f(0.3, x, p)
            samples.append((time.perf_counter() - start) / 2000)
        per_call[name] = samples
    t = np.linspace(0.0, 20.0, 2001)
    reference = solve_ivp(
        rhs["generated"],
        (0, 20),
        np.zeros(6),
        method="DOP853",
        t_eval=t,
        args=(p,),
        rtol=1e-13,
        atol=1e-14,
    ).y
    solves, errors = {}, {}
    for name, f in rhs.items():
        samples = []
        for _ in range(runs):
            start = time.perf_counter()
            sol = solve_ivp(
                f, (0, 20), np.zeros(6), method="DOP853", t_eval=t, args=(p,), rtol=1e-8, atol=1e-10
            )
            samples.append(time.perf_counter() - start)
        solves[name], errors[name] = samples, float(np.max(np.abs(sol.y - reference)))
    return per_call, solves, errors


def _med(xs):
    return statistics.median(xs)


def _warm_against_cold(cold, cold_off):
    """The cold build with warm starts against the same with them off, and the ratio."""
    if not (cold and cold_off):
        return []
    rows = [("warm starts (jobs forked from the fork server)", cold), (WARM_OFF, cold_off)]
    return [
        "",
        "| cold build (clean copy, 2 cores) | median [s] | min–max [s] |",
        "|---|---:|---:|",
        *(f"| {label} | {_med(xs):.2f} | {min(xs):.2f}–{max(xs):.2f} |" for label, xs in rows),
        f"| off ÷ warm (medians) | {_med(cold_off) / _med(cold):.2f} | |",
    ]


def _inner_loop_rows(found):
    """Each inner-loop edit: seconds to the new PDF, against the cold build, and what ran."""
    if not (found.edits and found.cold):
        return []
    lines = [
        "",
        "| edit of a built copy | median [s] | ÷ cold build | target | rules run |",
        "|---|---:|---:|---:|---|",
    ]
    for label, entry in found.edits.items():
        xs = entry["seconds"]
        lines.append(
            f"| {label} | {_med(xs):.2f} | {_med(xs) / _med(found.cold):.2f} "
            f"| ≤ {EDIT_TARGET:g} | {', '.join(entry['ran'])} |"
        )
    return lines


def table(found, runner, script, rhs):
    """The results as Markdown; `rhs` is what dual_axis_rhs returned."""
    per_call, solves, errors = rhs
    overhead = [a - b for a, b in zip(runner, script)]
    rows = [
        ("cold build (clean copy, 2 cores)", found.cold, TARGETS["cold build"]),
        ("no-op rebuild", found.noop, TARGETS["no-op rebuild"]),
        ("notebook overhead (runner − script)", overhead, TARGETS["notebook overhead"]),
    ]
    lines = ["| measurement | median [s] | min–max [s] | target [s] |", "|---|---:|---:|---:|"]
    for label, xs, target in rows:
        if xs:
            lines.append(
                f"| {label} | {_med(xs):.2f} | {min(xs):.2f}–{max(xs):.2f} | ≤ {target:g} |"
            )
    g, n = _med(per_call["generated"]), _med(per_call["numpy"])
    lines += [
        "",
        "| dual axis, revolving, γ = 1 | generated (SymPy) | hand-written NumPy | ratio |",
        "|---|---:|---:|---:|",
        f"| right-hand side, one call [µs] | {1e6 * g:.1f} | {1e6 * n:.1f} | {g / n:.2f} |",
        f"| solve t ∈ [0, 20], rtol 1e-8 [s] | {_med(solves['generated']):.3f} "
        f"| {_med(solves['numpy']):.3f} "
        f"| {_med(solves['generated']) / _med(solves['numpy']):.2f} |",
        f"| max error against rtol 1e-13 | {errors['generated']:.1e} | {errors['numpy']:.1e} | |",
    ]
    lines += _suite_rows(found.suites)
    lines += _inner_loop_rows(found)
    lines += _warm_against_cold(found.cold, found.cold_off)
    if found.rules:
        lines += ["", "| rule (cold build) | wall [s] |", "|---|---:|"]
        lines += [
            f"| {name} | {secs:.2f} |"
            for name, secs in sorted(found.rules.items(), key=lambda kv: -kv[1])
        ]
    return "\n".join(lines) + "\n"


HISTORY = "\n## History\n"  # the hand-written part of the file, from this heading on


def kept_history(path):
    """The history section of the benchmarks file at `path` (measurements that shaped the
    design, which the benchmarks do not repeat), to be written again after the new tables."""
    text = path.read_text() if path.exists() else ""
    return text[text.index(HISTORY) :] if HISTORY in text else ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3, help="repetitions of each measurement")
    parser.add_argument("--skip-cold", action="store_true", help="leave out the build measurements")
    parser.add_argument(
        "--suites", action="store_true", help="time the README's two test commands too (minutes)"
    )
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error("`--runs` must be at least 1")
    found = Builds() if args.skip_cold else builds(args.runs)
    if args.suites:
        found.suites = suite_times(args.runs)
    runner, script = notebook_overhead(args.runs)
    text = table(found, runner, script, dual_axis_rhs(args.runs))
    header = (
        f"# Benchmarks\n\nMedians of {args.runs} runs on {os.cpu_count()} cores (the no-op "
        f"rebuild: {args.runs} after each cold build; the rule times: the last cold build), "
        f"written by `.venv/bin/python -m mems_accel.pipeline.bench{' --suites' * args.suites}`."
        "\n\n"
    )
    out = paths.checkout() / paths.PAPER / "benchmarks.md"
    out.write_text(header + text + kept_history(out))
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
