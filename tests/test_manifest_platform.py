"""The manifest records its platform; there the check is byte-exact, elsewhere close enough.

A small tree (a plot, an animation, a report PDF) stands in for the project's outputs, and
the workflow's list of outputs is narrowed to it, so that each check takes a fraction of a
second.  The platform is set by replacing :func:`float_kernels.kernel_platform`.
"""

import shutil
import subprocess

import pytest
from PIL import Image, ImageDraw, PngImagePlugin

from mems_accel.pipeline import figure_diff, float_kernels, manifest, paths

REFERENCE, ELSEWHERE = "Linux x86_64", "Darwin arm64"
PLOT, ANIMATION, REPORT = "figures/plot.png", "figures/animation.gif", "paper/report.pdf"
W, H = 200, 150  # the plot's size in pixels
TEXT = "Resonance at 1.00 kHz"


def _plot(path):
    img = Image.new("RGB", (W, H), "white")
    ImageDraw.Draw(img).line([(10, 140), (190, 10)], fill=(31, 119, 180), width=2)
    img.save(path)


def _animation(path, frames=None):
    """Three frames of a square moving right, on a palette of white, black and light grey."""
    if frames is None:
        frames = []
        for k in range(3):
            frame = Image.new("P", (64, 64), 0)
            frame.putpalette([255, 255, 255, 0, 0, 0, 235, 235, 235])
            ImageDraw.Draw(frame).rectangle([5 + 10 * k, 5, 20 + 10 * k, 20], fill=1)
            frames.append(frame)
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=100, loop=0)
    return frames


def _pdf(path, text=TEXT, slope=1.0):
    """A one-page PDF printing `text` over a line of `slope` (which changes bytes, not text)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(3, 2))
    fig.text(0.1, 0.8, text)
    axes = fig.add_axes([0.1, 0.1, 0.8, 0.5], xticks=[], yticks=[], ylim=(0, 2))
    axes.plot([0, 1], [0, slope])
    fig.savefig(path, metadata={"CreationDate": None, "Producer": None, "Creator": None})


@pytest.fixture
def trees(tmp_path, monkeypatch):
    """A checkout whose manifest was made on REFERENCE, and an identical rebuilt copy."""
    repo = tmp_path / "repo"
    for name in (PLOT, ANIMATION, REPORT):
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
    _plot(repo / PLOT)
    _animation(repo / ANIMATION)
    _pdf(repo / REPORT)
    monkeypatch.setattr(manifest, "expected_files", lambda: sorted([PLOT, ANIMATION, REPORT]))
    monkeypatch.setenv(paths.ROOT_VARIABLE, str(repo))
    monkeypatch.setattr(float_kernels, "kernel_platform", lambda: REFERENCE)
    manifest.write(repo)
    return repo, shutil.copytree(repo, tmp_path / "build")


def _check(build, platform, monkeypatch, capsys):
    monkeypatch.setattr(float_kernels, "kernel_platform", lambda: platform)
    code = manifest.check(against=build, diffs=build.parent / "diffs")
    return code, capsys.readouterr().out


def _retouch(path, dx=60):
    """Lower the red of the top-right pixel (white, away from the line) by `dx`."""
    with Image.open(path) as img:
        img = img.convert("RGB")
    img.putpixel((W - 1, 0), (255 - dx, 255, 255))
    img.save(path)


def _blacken(path, side=40):
    with Image.open(path) as img:
        img = img.convert("RGB")
    ImageDraw.Draw(img).rectangle([0, 0, side - 1, side - 1], fill="black")
    img.save(path)


def _one_rms(dx):
    """The RMS of one channel of one pixel changed by `dx` in an opaque W x H RGB image."""
    return (dx**2 / (3 * W * H)) ** 0.5


def test_the_manifest_records_its_platform_and_sha256sum_still_reads_it(trees):
    repo, _ = trees
    text = (repo / paths.MANIFEST).read_text()
    assert text.splitlines()[0] == f"# platform: {REFERENCE}"
    assert manifest.recorded_platform(repo / paths.MANIFEST) == REFERENCE
    assert sorted(manifest.read_manifest(repo / paths.MANIFEST)) == [ANIMATION, PLOT, REPORT]
    proc = subprocess.run(
        ["sha256sum", "--check", "--strict", str(paths.MANIFEST)],
        cwd=repo,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0 and proc.stdout.count(": OK") == 3, proc.stdout + proc.stderr


def test_accept_records_this_platform(trees, monkeypatch, capsys):
    repo, build = trees
    _retouch(build / PLOT)
    monkeypatch.setattr(float_kernels, "kernel_platform", lambda: ELSEWHERE)
    assert manifest.accept(build) == 0
    assert f"made on {ELSEWHERE}, no longer on {REFERENCE}" in capsys.readouterr().out
    assert manifest.recorded_platform() == ELSEWHERE
    assert manifest.read_manifest()[PLOT] == manifest.digest(build / PLOT)


def _metadata_only(path):
    """The same pixels in other bytes: a text chunk added."""
    info = PngImagePlugin.PngInfo()
    info.add_text("Comment", "other bytes, same pixels")
    with Image.open(path) as img:
        img = img.copy()
    img.save(path, pnginfo=info)


@pytest.mark.parametrize("change", [_retouch, _metadata_only])
def test_on_the_reference_platform_a_changed_byte_fails(trees, monkeypatch, capsys, change):
    _, build = trees
    change(build / PLOT)
    code, out = _check(build, REFERENCE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {PLOT}" in out, out
    assert "off the reference platform" not in out and "WITHIN TOLERANCE" not in out


def test_off_the_platform_a_small_pixel_change_passes_and_says_so(trees, monkeypatch, capsys):
    _, build = trees
    _retouch(build / PLOT, dx=60)
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 0, out
    tolerance = figure_diff.RMS_TOLERANCE
    said = [line for line in out.splitlines() if line.startswith("off the reference platform")]
    assert len(said) == 1 and ELSEWHERE in said[0] and REFERENCE in said[0], out
    assert f"within RMS {tolerance:g} (0-255 scale)" in said[0]
    assert f"WITHIN TOLERANCE: {PLOT}" in out
    assert f"RMS difference {_one_rms(60):.4f}" in out and _one_rms(60) < tolerance
    assert "3 files match" in out and "1 of them within tolerance" in out


def test_off_the_platform_a_large_change_fails(trees, monkeypatch, capsys):
    _, build = trees
    _blacken(build / PLOT, side=40)
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {PLOT}" in out, out
    # 40 x 40 pixels from white to black in all three channels
    rms = 255 * (40 * 40 / (W * H)) ** 0.5
    assert f"RMS difference {rms:.4f}" in out and rms > figure_diff.RMS_TOLERANCE
    assert (build.parent / "diffs" / "plot-failed-diff.png").is_file()


def test_off_the_platform_an_animation_is_compared_frame_by_frame(trees, monkeypatch, capsys):
    _, build = trees
    frames = _animation(build / ANIMATION)
    frames[1].putpixel((60, 60), 2)  # white to light grey: 20 in each channel, one pixel
    _animation(build / ANIMATION, frames)
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 0 and f"WITHIN TOLERANCE: {ANIMATION}" in out, out
    rms = (3 * 20**2 / (3 * 64 * 64)) ** 0.5
    assert "1 of 3 frames differ" in out and f"RMS difference {rms:.4f}" in out
    ImageDraw.Draw(frames[2]).rectangle([0, 40, 63, 63], fill=1)  # a quarter of a frame black
    _animation(build / ANIMATION, frames)
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {ANIMATION}" in out and "frame 2:" in out, out


def test_a_report_with_other_bytes_but_the_same_text_passes_only_off_the_platform(
    trees, monkeypatch, capsys
):
    repo, build = trees
    _pdf(build / REPORT, slope=2.0)
    assert (build / REPORT).read_bytes() != (repo / REPORT).read_bytes()
    code, out = _check(build, REFERENCE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {REPORT}" in out, out
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 0 and f"WITHIN TOLERANCE: {REPORT}" in out and "the same text" in out, out


def test_off_the_platform_a_report_with_other_text_fails(trees, monkeypatch, capsys):
    _, build = trees
    _pdf(build / REPORT, text="Resonance at 1.01 kHz")
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {REPORT}" in out, out
    assert "the text differs on page 1, character 17" in out  # "1.00" and "1.01" part there
    assert "'Resonance at 1.01 kHz'" in out


def test_off_the_platform_the_report_fails_with_a_failing_figure(trees, monkeypatch, capsys):
    _, build = trees
    _pdf(build / REPORT, slope=2.0)
    _blacken(build / PLOT)
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {REPORT}" in out and "the same text" in out, out
    assert f"its figures do not all agree: {PLOT}" in out


def _git(repo, *args):
    subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True)


def _commit(repo):
    _git(repo, "add", "-A")
    _git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "figures")


def test_without_against_the_committed_file_is_the_one_in_git_head(trees, monkeypatch, capsys):
    """A check of the working tree itself compares a changed figure with git's HEAD, and
    only if HEAD holds the bytes the manifest hashes."""
    repo, _ = trees
    _git(repo, "init", "-q")
    _commit(repo)
    _retouch(repo / PLOT, dx=60)
    diffs = repo.parent / "diffs"
    monkeypatch.setattr(float_kernels, "kernel_platform", lambda: ELSEWHERE)
    assert manifest.check(diffs=diffs) == 0
    out = capsys.readouterr().out
    assert f"WITHIN TOLERANCE: {PLOT}" in out and f"RMS difference {_one_rms(60):.4f}" in out
    assert (diffs / "plot-expected.png").read_bytes() == subprocess.run(
        ["git", "show", f"HEAD:{PLOT}"], cwd=repo, capture_output=True, check=True
    ).stdout
    assert (diffs / "plot.png").read_bytes() == (repo / PLOT).read_bytes()
    _commit(repo)  # HEAD now holds the changed figure, not the one the manifest hashes
    assert manifest.check(diffs=diffs) == 1
    out = capsys.readouterr().out
    assert f"DIFFERS: {PLOT}" in out and "is not found: no diff" in out, out


@pytest.mark.parametrize("change", ["a frame more", "slower frames"])
def test_off_the_platform_an_animation_with_another_timeline_fails(
    trees, monkeypatch, capsys, change
):
    """Identical frames pass the RMS test, but not another number or timing of frames."""
    _, build = trees
    frames = _animation(build / ANIMATION)
    path = build / ANIMATION
    if change == "a frame more":  # the square one step further (GIF merges equal frames)
        extra = frames[-1].copy()
        ImageDraw.Draw(extra).rectangle([35, 5, 50, 20], fill=1)
        frames[0].save(path, save_all=True, append_images=[*frames[1:], extra], duration=100)
        said = "3 frames -> 4 frames"
    else:
        frames[0].save(path, save_all=True, append_images=frames[1:], duration=150, loop=0)
        said = "the frame durations changed"
    code, out = _check(build, ELSEWHERE, monkeypatch, capsys)
    assert code == 1 and f"DIFFERS: {ANIMATION}" in out and said in out, out
    assert (build.parent / "diffs" / "animation-expected.gif").is_file()
