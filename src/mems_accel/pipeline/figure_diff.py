"""How a regenerated figure or report differs from its committed version, and whether by little.

Images are compared as matplotlib's image tests and pytest-mpl compare them
(:func:`matplotlib.testing.compare.compare_images`): by the RMS of the difference of their
RGB(A) values, on the 0-255 scale; an animation frame by frame.  The report PDF is compared by
the text it prints: its glyphs in content order, page by page, as the typography guard reads
them (PDFium, through pypdfium2).

Each comparison returns a :class:`Diff`: the lines to print and whether the difference is
within the tolerance it was given.  Without one (``tolerance=None``: byte-exact) nothing is.
:func:`explain` finds the committed version of a file, keeps both beside the diff and picks
the comparison by the file's type.
"""

import hashlib
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from mems_accel.pipeline import paths

RMS_TOLERANCE = 2.0
"""The largest RMS (0-255 scale) by which a figure may differ off the reference platform.

pytest-mpl's default.  Other float kernels move a curve by a fraction of a pixel: built with
OpenBLAS's Nehalem kernels instead of Haswell's, one figure changed, 44 pixels by one level,
RMS 0.011.  In a 960x720 plot of two curves, scaling them so that they move by at most 0.03
pixels gives 0.14, by 0.3 pixels 1.2, by 3 pixels 8.0; rendering its text without hinting gives
10.6.  So 2 passes rounding and fails a visible change of the data or of the rendering.
"""


@dataclass(frozen=True)
class Diff:
    lines: list  # what to print under the file's name, indented
    within: bool  # within the tolerance given (never when byte-exactness was asked for)
    rms: float = None  # of an image (0: identical pixels), when it was measured


def _pixel_stats(expected, actual):
    import numpy as np
    from PIL import Image

    a = np.asarray(Image.open(expected).convert("RGBA"), dtype=int)
    b = np.asarray(Image.open(actual).convert("RGBA"), dtype=int)
    if a.shape != b.shape:
        return f"size {a.shape[1]}x{a.shape[0]} -> {b.shape[1]}x{b.shape[0]}"
    changed = np.any(a != b, axis=-1)
    return (
        f"{changed.sum():,} of {changed.size:,} pixels changed ({changed.mean():.4%}), "
        f"largest channel change {np.abs(a - b).max()}"
    )


def png_diff(expected, actual, tolerance=None):
    """The RMS difference of two PNGs, a difference image beside `actual`, and the verdict.

    ``compare_images`` with ``tol=0`` reports the RMS of any difference; holding that against
    `tolerance` is the test ``compare_images(tol=tolerance)`` makes.
    """
    from matplotlib.testing.compare import compare_images
    from matplotlib.testing.exceptions import ImageComparisonFailure

    try:
        result = compare_images(str(expected), str(actual), tol=0, in_decorator=True)
    except ImageComparisonFailure as err:
        return Diff([f"  images cannot be overlaid: {err}"], within=False)
    if result is None:
        lines = ["  RMS difference 0: identical pixels, only the encoding or metadata changed"]
        return Diff(lines, within=tolerance is not None, rms=0.0)
    rms = result["rms"]
    lines = [
        f"  RMS difference {rms:.4f} (0-255 scale), {_pixel_stats(expected, actual)}",
        f"  difference image {result['diff']}",
    ]
    return Diff(lines, within=tolerance is not None and rms <= tolerance, rms=rms)


def _frames(path):
    """An animation's frames, as RGBA arrays, and their durations."""
    import numpy as np
    from PIL import Image, ImageSequence

    with Image.open(path) as img:
        return [
            (np.asarray(f.convert("RGBA")), f.info.get("duration"))
            for f in ImageSequence.Iterator(img)
        ]


def _frame_pngs(index, x, y, prefix):
    """Frame `index` of the committed (`x`) and the regenerated (`y`) animation, as PNGs."""
    from PIL import Image

    out = (Path(f"{prefix}-frame{index}-expected.png"), Path(f"{prefix}-frame{index}.png"))
    Image.fromarray(x).save(out[0])
    Image.fromarray(y).save(out[1])
    return out


def _timing_changes(fa, fb):
    """What changed in an animation's timeline: the number of frames, their durations."""
    lines = []
    if len(fa) != len(fb):
        lines.append(f"  {len(fa)} frames -> {len(fb)} frames")
    if [d for _, d in fa[: len(fb)]] != [d for _, d in fb[: len(fa)]]:
        lines.append("  the frame durations changed")
    return lines


def gif_diff(expected, actual, prefix, tolerance=None):
    """Two animations frame by frame, each changed frame as by :func:`png_diff`.

    Byte-exact, the first changed frame is shown.  With a tolerance every changed frame is held
    against it, and the first beyond it is shown, or else the one with the largest RMS.  The
    frames compared are written as PNGs, ``{prefix}-frame{i}.png``.
    """
    import numpy as np

    fa, fb = _frames(expected), _frames(actual)
    timing = _timing_changes(fa, fb)
    changed = [
        i
        for i, ((x, _), (y, _)) in enumerate(zip(fa, fb))
        if x.shape != y.shape or not np.array_equal(x, y)
    ]
    if not changed:
        if timing:
            return Diff([*timing, "  the frames in common are identical"], within=False)
        lines = ["  identical frames: only the palette or encoding changed"]
        return Diff(lines, within=tolerance is not None, rms=0.0)
    compared = []
    for i in changed if tolerance is not None else changed[:1]:
        compared.append((i, png_diff(*_frame_pngs(i, fa[i][0], fb[i][0], prefix), tolerance)))
        if not compared[-1][1].within:
            break
    i, shown = max(compared, key=lambda c: (not c[1].within, c[1].rms or 0.0))
    head = f"  frame {changed[0]} is the first that differs:"
    if tolerance is not None:
        head = f"  {len(changed)} of {len(fa)} frames differ, the first {changed[0]}; frame {i}:"
    return Diff([*timing, head, *shown.lines], within=not timing and shown.within, rms=shown.rms)


def report_text(pdf):
    """The text the PDF file `pdf` prints: per page, its glyphs in content order, joined."""
    from mems_accel.pipeline import guard

    found, sizes = guard.glyphs(Path(pdf).read_bytes())
    pages = [[] for _ in sizes]
    for glyph in found:
        pages[glyph.page - 1].append(glyph.char)
    return ["".join(chars) for chars in pages]


def text_diff(expected, actual, context=30):
    """Whether two PDFs print the same text, page by page; else where they first part."""
    a, b = report_text(expected), report_text(actual)
    if a == b:
        size = sum(map(len, a))
        return Diff([f"  the same text ({len(a)} pages, {size:,} characters)"], within=True)
    if len(a) != len(b):
        return Diff([f"  the text differs: {len(a)} pages -> {len(b)} pages"], within=False)
    page = next(n for n, (x, y) in enumerate(zip(a, b)) if x != y)
    x, y = a[page], b[page]
    at = next((k for k, (p, q) in enumerate(zip(x, y)) if p != q), min(len(x), len(y)))
    start = max(0, at - context)
    return Diff(
        [
            f"  the text differs on page {page + 1}, character {at + 1}:",
            f"    committed:   {x[start : at + context]!r}",
            f"    regenerated: {y[start : at + context]!r}",
        ],
        within=False,
    )


def _committed(name, want, against):
    """The committed bytes of `name` (those the manifest hashes), if they can be found."""
    checkout, candidates = paths.checkout(), []
    if against is not None:
        candidates.append(lambda: (checkout / name).read_bytes())
    candidates.append(
        lambda: (
            subprocess.run(
                ["git", "show", f"HEAD:{name}"], cwd=checkout, capture_output=True, check=True
            ).stdout
        )
    )
    for get in candidates:
        try:
            data = get()
        except (OSError, subprocess.CalledProcessError):
            continue
        if hashlib.sha256(data).hexdigest() == want:
            return data
    return None


@dataclass(frozen=True)
class Comparison:
    """One check's setting: the tree checked (`root`, given as `against` or None for this
    checkout), where diffs go, the manifest's `entries` and the RMS `tolerance` (None: exact)."""

    root: Path
    against: Path
    diffs: Path
    entries: dict
    tolerance: float


def explain(name, comparison):
    """Keep the regenerated file in the diffs and compare it with the committed one (a Diff)."""
    root, diffs, tolerance = comparison.root, comparison.diffs, comparison.tolerance
    src = Path(root) / name
    diffs.mkdir(parents=True, exist_ok=True)
    stem, suffix = Path(name).stem, Path(name).suffix.lower()
    kept = diffs / Path(name).name
    shutil.copyfile(src, kept)
    lines = [f"  regenerated file kept at {kept}"]
    reference = _committed(name, comparison.entries[name], comparison.against)
    if reference is None:
        lines.append("  the committed version (with the manifest's checksum) is not found: no diff")
        return Diff(lines, within=False)
    expected = diffs / f"{stem}-expected{Path(name).suffix}"
    expected.write_bytes(reference)
    lines.append(f"  committed file copied to {expected}")
    if suffix == ".gif":
        diff = gif_diff(expected, kept, diffs / stem, tolerance)
    elif suffix == ".png":
        diff = png_diff(expected, kept, tolerance)
    elif suffix == ".pdf" and tolerance is not None:
        diff = text_diff(expected, kept)
    else:
        size = f"size {len(reference)} -> {src.stat().st_size} bytes"
        diff = Diff([f"  {size} (no visual diff for {suffix})"], within=False)
    return Diff(lines + diff.lines, diff.within)
