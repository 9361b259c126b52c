"""The committed figures and report are what the workflow builds, byte for byte.

``figures/SHA256SUMS`` lists every figure the workflow writes and ``paper/report.pdf``.  The
fast tests check the manifest against the workflow and the working tree; the slow ones
rebuild the project from scratch in a copy at another path, with no network, and check the
result against the manifest: a clean rebuild is byte-identical and independent of where the
project lives.  The helpers here (copy, environment, shared build) are used by test_faults.py.
"""

import os
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import pytest

from conftest import ROOT, SNAKEMAKE
from mems_accel import manifest, paths
from mems_accel.manifest import env_for, outputs_to_rebuild, project_copy  # noqa: F401 (test_faults)

MANIFEST_CLI = [sys.executable, "-m", "mems_accel.manifest"]
LOOPBACK_PROXY = "http://127.0.0.1:9"  # the discard port: nothing listens, nothing leaves


# --- helpers shared with test_faults.py ------------------------------------------------------

def offline(cmd, env):
    """`cmd` and `env` so that no network is reachable: a loopback proxy, and, where the
    system allows it, an empty network namespace (``unshare -rn``)."""
    proxies = {k: LOOPBACK_PROXY for k in ("http_proxy", "https_proxy", "all_proxy",
                                            "HTTP_PROXY", "HTTPS_PROXY", "ALL_PROXY")}
    env = {**env, **proxies, "no_proxy": "", "NO_PROXY": ""}
    unshare = shutil.which("unshare")
    if unshare and subprocess.run([unshare, "-rn", "true"], capture_output=True).returncode == 0:
        return [unshare, "-rn", *cmd], env, "empty network namespace and loopback proxy"
    return cmd, env, "loopback proxy only (no unprivileged network namespace here)"


def run(cmd, cwd, env, timeout=900):
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


def check_against(tree):
    """``manifest check --against tree`` with this project's code and manifest."""
    return run([*MANIFEST_CLI, "check", "--against", str(tree)], ROOT, env_for(ROOT))


@dataclass
class Build:
    root: Path
    env: dict
    proc: subprocess.CompletedProcess
    isolation: str
    seconds: float

    @property
    def output(self):
        return self.proc.stdout + self.proc.stderr


_BUILDS = {}


def shared_build(tmp_path_factory):
    """One clean, offline build of a copy of the project per test session."""
    if "build" not in _BUILDS:
        root = project_copy(tmp_path_factory.mktemp("rebuilt") / "project")
        env = env_for(root)
        cmd, env, isolation = offline([*SNAKEMAKE, "--cores", "2"], env)
        start = time.monotonic()
        proc = run(cmd, root, env)
        _BUILDS["build"] = Build(root, env_for(root), proc, isolation, time.monotonic() - start)
    build = _BUILDS["build"]
    assert build.proc.returncode == 0, f"clean build of {build.root} failed:\n{build.output[-4000:]}"
    return build


def png_chunks(path):
    """Chunk types of a PNG file, in order."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    chunks, pos = [], 8
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        assert zlib.crc32(kind + body) == crc, f"{path}: bad CRC in chunk {kind!r}"
        chunks.append(kind.decode("ascii"))
        pos += 12 + length
    return chunks


PDF_DATES = re.compile(rb"/(CreationDate|ModDate)\b|xmp:(CreateDate|ModifyDate|MetadataDate)|D:\d{8}")


def assert_no_run_specific_data(root, forbidden=()):
    """No text chunks or dates in the PNGs, no dates in the PDF, no absolute paths anywhere."""
    for name in manifest.expected_files():
        path = Path(root) / name
        data = path.read_bytes()
        for text in forbidden:
            assert str(text).encode() not in data, f"{name} contains the path {text}"
        if path.suffix == ".png":
            chunks = png_chunks(path)
            assert not {"tEXt", "zTXt", "iTXt", "tIME"} & set(chunks), f"{name} has metadata: {chunks}"
        elif path.suffix == ".pdf":
            assert not (m := PDF_DATES.search(data)), f"{name} has a date: {m[0] if m else ''}"


# --- fast: the manifest and the working tree ---------------------------------------------------

def test_manifest_lists_exactly_the_workflow_figures_and_the_report():
    listed = manifest.read_manifest(paths.MANIFEST)
    assert sorted(listed) == manifest.expected_files(), (
        "figures/SHA256SUMS and the workflow disagree; after building and reviewing, run "
        ".venv/bin/python -m mems_accel.manifest accept")
    assert "paper/report.pdf" in listed
    figures = [n for n in listed if n != "paper/report.pdf"]
    assert figures and all(n.startswith("figures/") for n in figures)
    assert paths.MANIFEST.read_text() == manifest.format_manifest(listed), "not sorted sha256sum format"


def test_working_tree_matches_the_manifest():
    problems = manifest.compare(ROOT)
    assert not problems, "\n".join(map(str, problems)) + (
        "\nrun `.venv/bin/python -m mems_accel.manifest check` for diffs")


def test_committed_figures_and_pdf_carry_no_dates_versions_or_paths():
    assert_no_run_specific_data(ROOT, forbidden=[ROOT.resolve()])


def test_expected_files_follow_notebook_io():
    """The list is derived, not written down: every figure output of every notebook is in it."""
    figures = {paths.rel(p) for io in paths.NOTEBOOK_IO.values() for p in io.output.values()
               if Path(p).resolve().is_relative_to(paths.FIGURES.resolve())}
    assert figures | {"paper/report.pdf"} == set(manifest.expected_files())


# --- the check and accept commands, on copies -------------------------------------------------

def _tree(dest):
    """A project-like tree holding the figures, the PDF and a manifest of them, nothing else.

    The files are this working tree's (a stand-in image where one is missing, e.g. mid-build)
    and the manifest is written for them, so these tests do not depend on the tree being
    accepted.
    """
    from PIL import Image

    entries = {}
    for name in manifest.expected_files():
        target = dest / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if (ROOT / name).is_file():
            shutil.copy2(ROOT / name, target)
        elif target.suffix in (".png", ".gif"):
            Image.new("RGB", (400, 300), "white").save(target)
        else:
            target.write_bytes(b"stand-in for " + name.encode())
        entries[name] = manifest.digest(target)
    (dest / paths.rel(paths.MANIFEST)).write_text(manifest.format_manifest(entries))
    return dest


def _change_one_pixel(path):
    from PIL import Image

    with Image.open(path) as img:
        img.load()
    img = img.copy()
    x, y = img.width // 2, img.height // 2
    value = img.getpixel((x, y))
    if isinstance(value, tuple):  # invert the colour, keep the alpha
        value = tuple(255 - v for v in value[:3]) + tuple(value[3:])
    else:
        value = 255 - value
    img.putpixel((x, y), value)
    img.save(path)


def _cli(repo, *args):
    """The manifest command run with `repo` as the project root and this project's code."""
    env = {**env_for(repo), "PYTHONPATH": str(ROOT / "src")}
    return run([*MANIFEST_CLI, *args], repo, env)


def test_a_changed_figure_fails_the_check_with_a_diff_and_accept_takes_it(tmp_path):
    repo = _tree(tmp_path / "repo")
    build = shutil.copytree(repo, tmp_path / "build")
    figure = next(n for n in manifest.expected_files() if n.endswith(".png"))
    _change_one_pixel(build / figure)

    proc = _cli(repo, "check", "--against", str(build))
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert f"DIFFERS: {figure}" in out and out.count("DIFFERS") == 1, out
    rms = float(re.search(r"RMS difference ([0-9.]+)", out)[1])
    assert rms > 0 and "1 of " in out, out  # one pixel changed
    diffs = repo / "results" / "figure-diffs"
    stem = Path(figure).stem
    assert (diffs / f"{stem}-failed-diff.png").is_file()
    assert (diffs / Path(figure).name).read_bytes() == (build / figure).read_bytes()
    assert "manifest accept --from" in out

    proc = _cli(repo, "accept", "--from", str(build))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert f"accepted {figure}" in proc.stdout
    assert (repo / figure).read_bytes() == (build / figure).read_bytes()
    assert manifest.read_manifest(repo / paths.rel(paths.MANIFEST))[figure] == manifest.digest(build / figure)
    for args in (["check", "--against", str(build)], ["check"]):
        proc = _cli(repo, *args)
        assert proc.returncode == 0, proc.stdout + proc.stderr


def test_missing_unlisted_and_leftover_files_fail_the_check(tmp_path):
    repo = _tree(tmp_path / "repo")
    build = shutil.copytree(repo, tmp_path / "build")
    listed = manifest.read_manifest(repo / paths.rel(paths.MANIFEST))
    missing = next(n for n in manifest.expected_files() if n.startswith("figures/"))
    (build / missing).unlink()
    (build / "figures" / "old_figure.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    (build / "paper" / ".report.pdf.tmp").write_bytes(b"%PDF-1.7 half")
    proc = _cli(repo, "check", "--against", str(build))
    out = proc.stdout + proc.stderr
    assert proc.returncode == 1, out
    assert f"MISSING: {missing}" in out
    assert "NOT IN MANIFEST: figures/old_figure.png" in out
    assert "NOT IN MANIFEST: paper/.report.pdf.tmp" in out
    proc = _cli(repo, "accept", "--from", str(build))
    assert proc.returncode == 1 and missing in proc.stderr  # nothing half-accepted
    assert manifest.read_manifest(repo / paths.rel(paths.MANIFEST)) == listed


# --- slow: a clean rebuild elsewhere ------------------------------------------------------------

@pytest.fixture(scope="module")
def built(tmp_path_factory):
    return shared_build(tmp_path_factory)


@pytest.mark.slow
def test_clean_rebuild_at_another_path_is_byte_identical(built):
    assert built.root.resolve() != ROOT.resolve()
    for name in outputs_to_rebuild():
        assert (built.root / name).is_file(), f"the build did not write {name}"
    proc = check_against(built.root)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert f"{len(manifest.expected_files())} files match" in proc.stdout


@pytest.mark.slow
def test_rebuilt_files_carry_no_dates_or_paths(built):
    assert_no_run_specific_data(built.root, forbidden=[built.root.resolve(), ROOT.resolve()])


@pytest.mark.slow
def test_every_notebook_ran_in_the_copy(built):
    for name, io in paths.NOTEBOOK_IO.items():
        executed = built.root / paths.rel(io.executed)
        assert executed.is_file() and (built.root / paths.rel(io.html)).is_file(), name
        assert str(built.root) in executed.read_text(), f"{name} was not given the copy's paths"


def test_notebook_kernels_run_the_copys_code(tmp_path):
    """The runner and the kernel it starts both import the package from PYTHONPATH."""
    copy = project_copy(tmp_path / "project")
    source = tmp_path / "where.py"
    source.write_text(
        '# %% tags=["parameters"]\nparams, inputs, outputs = {}, {}, {}\n\n'
        "# %%\nimport sys, mems_accel\nfrom mems_accel import paths\n"
        "open(outputs['out'], 'w').write('\\n'.join([mems_accel.__file__, str(paths.ROOT), sys.executable]))\n")
    out = tmp_path / "where.txt"
    script = ("import sys, mems_accel; from mems_accel import notebook; "
              f"notebook.execute({str(source)!r}, {{}}, {{}}, {{'out': {str(out)!r}}}, "
              f"{str(tmp_path / 'where.ipynb')!r}, {str(tmp_path / 'where.html')!r}); "
              "print(mems_accel.__file__)")
    proc = run([sys.executable, "-c", script], copy, env_for(copy))
    assert proc.returncode == 0, proc.stderr
    runner_module = Path(proc.stdout.strip().splitlines()[-1])
    kernel_module, kernel_root, kernel_python = out.read_text().splitlines()
    assert runner_module == copy / "src" / "mems_accel" / "__init__.py"
    assert Path(kernel_module) == copy / "src" / "mems_accel" / "__init__.py"
    assert Path(kernel_root) == copy
    assert Path(kernel_python).resolve() == Path(sys.executable).resolve()


def test_accept_without_from_takes_the_working_tree_and_drops_stale_figures(tmp_path):
    repo = _tree(tmp_path / "repo")
    figure = next(n for n in manifest.expected_files() if n.endswith(".png"))
    _change_one_pixel(repo / figure)
    (repo / "figures" / "renamed_away.png").write_bytes(b"\x89PNG\r\n\x1a\n")
    proc = _cli(repo, "check")
    assert proc.returncode == 1
    assert f"DIFFERS: {figure}" in proc.stdout and "NOT IN MANIFEST: figures/renamed_away.png" in proc.stdout
    proc = _cli(repo, "accept")
    assert proc.returncode == 0, proc.stderr
    assert "removed figures/renamed_away.png" in proc.stdout and f"accepted {figure}" in proc.stdout
    assert not (repo / "figures" / "renamed_away.png").exists()
    assert _cli(repo, "check").returncode == 0
