"""What the report's figures reproduced here share: the axes' grid, the formats a figure may be
written in, and writing it (SVG without a date, so a redrawn figure is byte for byte the same).
Imported by fig3.py, fig7.py and fig8_fig9.py from this folder; chooses matplotlib's Agg backend,
so no display is needed."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.ticker import AutoMinorLocator  # noqa: E402

FORMATS = ("png", "svg", "pdf")


def style_axes(ax, label_size=9):
    """Minor ticks, a light major and a lighter minor grid behind the data; tick labels at
    label_size points (None: matplotlib's own size)."""
    ax.xaxis.set_minor_locator(AutoMinorLocator())
    ax.yaxis.set_minor_locator(AutoMinorLocator())
    ax.grid(True, which="major", color="#cccccc", linewidth=0.6)
    ax.grid(True, which="minor", color="#eeeeee", linewidth=0.4)
    ax.set_axisbelow(True)
    if label_size is not None:
        ax.tick_params(labelsize=label_size)


def parse_formats(parser, text):
    """The --format list ("png,svg"), lower case; a format matplotlib is not asked for here is a
    usage error through the script's own parser."""
    formats = [f.strip().lower() for f in text.split(",") if f.strip()]
    for f in formats:
        if f not in FORMATS:
            parser.error(f"--format: '{f}' is not one of {', '.join(FORMATS)}")
    return formats


def save(fig, prefix, formats, dpi):
    """Writes PREFIX.EXT for each format, closes the figure, returns the paths written."""
    written = []
    for ext in formats:
        path = f"{prefix}.{ext}"
        fig.savefig(path, dpi=dpi, format=ext, metadata={"Date": None} if ext == "svg" else None)
        written.append(path)
    plt.close(fig)
    return written
