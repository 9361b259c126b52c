"""style.savefig: a figure laid out with tight_layout() is drawn once when it is saved, into the
bytes Matplotlib's own savefig gives, and keeps its layout engine afterwards."""

import io

import pytest

from mems_accel.figures import style


def _laid_out(colorbar=False):
    fig, ax = style.figure()
    image = ax.imshow([[0.0, 1.0], [2.0, 3.0]])
    ax.set_xlabel(r"$\zeta$ [1]")
    if colorbar:
        fig.colorbar(image, ax=ax)
    fig.tight_layout(rect=(0.0, 0.0, 0.9, 1.0))
    return fig


def _matplotlibs_own(fig):
    """The PNG Matplotlib's savefig writes, with the engine in place: the unrendered draw, then
    the real one."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    return buffer.getvalue()


def test_a_tightly_laid_out_figure_is_drawn_once_into_the_same_bytes(tmp_path):
    fig = _laid_out()
    expected = _matplotlibs_own(fig)
    draws = []
    fig.canvas.mpl_connect("draw_event", draws.append)
    try:
        style.savefig(fig, tmp_path / "f.png")
    finally:
        style.plt.close(fig)
    assert len(draws) == 1
    assert (tmp_path / "f.png").read_bytes() == expected


# Matplotlib refuses tight_layout() on a constrained figure with a colorbar: that one has none.
@pytest.mark.parametrize(
    "setting, colorbar", [("figure.autolayout", True), ("figure.constrained_layout.use", False)]
)
@pytest.mark.filterwarnings("ignore:The figure layout has changed to tight")
def test_a_users_automatic_layout_does_not_lay_it_out_again(tmp_path, setting, colorbar):
    """With either rc setting on, "no engine" would be a new engine of that kind, and a second
    layout would lose the rect."""
    with style.plt.rc_context({setting: True}):
        fig = _laid_out(colorbar)
        engine = fig.get_layout_engine()
        expected = _matplotlibs_own(fig)
        try:
            style.savefig(fig, tmp_path / "f.png")
        finally:
            style.plt.close(fig)
    assert (tmp_path / "f.png").read_bytes() == expected
    assert fig.get_layout_engine() is engine
