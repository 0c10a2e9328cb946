r"""What every panel of the figures shares: fonts, the finish, the paper's line.

Readability at the gallery's saved size (6.6 x 5.4 in): legends, ticks and axis
labels are at least :data:`FONT_SIZE`; :func:`finish` sets them and the title;
:data:`PAPER_LINE` is how a value the paper publishes is drawn, in
:data:`rowcouple.pictures.palette.PAPER_COLOUR`.
"""

from __future__ import annotations

from . import palette

__all__ = ["FONT_SIZE", "PAPER_LINE", "finish", "new_axes"]

#: Smallest font of legends, ticks and axis labels, [pt] (at the saved size).
FONT_SIZE = 9
#: Line style of a published value (:mod:`rowcouple.pictures.published`).
PAPER_LINE = dict(color=palette.PAPER_COLOUR, lw=1.1, ls=(0, (4, 2)), zorder=1)


def finish(ax, title, legend_size=FONT_SIZE, loc="best", legend_title=None):
    """Legend, tick fonts and optional title, shared by every figure; returns ``ax``."""
    legend = ax.legend(loc=loc, fontsize=legend_size, title=legend_title, title_fontsize=legend_size)
    if legend_title:
        legend._legend_box.align = "left"
    ax.tick_params(labelsize=FONT_SIZE)
    ax.xaxis.label.set_size(max(FONT_SIZE, ax.xaxis.label.get_size()))
    ax.yaxis.label.set_size(max(FONT_SIZE, ax.yaxis.label.get_size()))
    if title:
        ax.set_title(title, fontsize=10)
    return ax


def new_axes(ax, **subplot_kw):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 5.2), **subplot_kw)
    return ax
