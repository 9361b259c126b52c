"""style.savefig: a figure laid out with tight_layout() is drawn once when it is saved."""

from mems_accel.figures import style


def test_a_tightly_laid_out_figure_is_drawn_once_when_saved(tmp_path):
    fig, ax = style.figure()
    ax.plot([0, 1], [1, 0])
    ax.set_xlabel(r"$\zeta$ [1]")
    fig.tight_layout()
    draws = []
    fig.canvas.mpl_connect("draw_event", draws.append)
    try:
        style.savefig(fig, tmp_path / "f.png")
    finally:
        style.plt.close(fig)
    assert len(draws) == 1
    assert (tmp_path / "f.png").read_bytes().startswith(b"\x89PNG")
