"""Shared matplotlib set-up: the Agg backend (no display), one style, saving to figures/."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

import paper_values as pv  # noqa: E402

plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 110, "axes.grid": True, "grid.alpha": 0.3,
                     "font.size": 10, "legend.framealpha": 0.85})


def new_figure(rows, cols, size, **kw):
    """A figure and its axes as a flat list."""
    fig, axes = plt.subplots(rows, cols, figsize=size, squeeze=False, **kw)
    return fig, list(axes.flat)


def save(fig, out_dir, name, top=1.0):
    """Lay out (leaving the top fraction above `top` free, for a figure legend) and write the PNG."""
    fig.tight_layout(rect=(0, 0, 1, top))
    fig.savefig(out_dir / name)
    plt.close(fig)


def no_data(ax, text="no data"):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.5", fontsize=12)


def wind_color(wind):
    """One colour per headwind of the paper, light (no wind) to dark (60 km/h); black otherwise."""
    winds = pv.WINDS_KM_H
    if wind not in winds:
        return "k"
    return plt.get_cmap("viridis")(0.8 - 0.8 * winds.index(wind) / (len(winds) - 1))


def case_label(case, text):
    """A legend entry that says when a curve comes from a run that did not complete."""
    return text if case.flown else f"{text} ({case.status})"


def stop_line(ax, t):
    if t is not None and np.isfinite(t):
        ax.axvline(t, color="0.3", ls="--", lw=0.8)
