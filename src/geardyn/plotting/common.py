"""Shared figure plumbing: the style, panel labels and a deterministic save."""

from __future__ import annotations

import contextlib
from importlib import resources
from pathlib import Path
from typing import Iterable, Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = Path(str(resources.files("geardyn.plotting") / "style.mplstyle"))
# Fixed metadata so that a rerun writes identical bytes (no creation date).
_METADATA = {
    "pdf": {"Creator": "geardyn", "Producer": "geardyn", "CreationDate": None},
    "png": {"Software": "geardyn"},
}


@contextlib.contextmanager
def figure_style(figures: Mapping | None = None):
    """Apply the package style plus the config's ``figures`` overrides."""
    figures = figures or {}
    rc = {}
    if "font_size" in figures:
        fs = figures["font_size"]
        rc.update({"font.size": fs, "axes.labelsize": fs, "axes.titlesize": fs,
                   "xtick.labelsize": fs - 1, "ytick.labelsize": fs - 1,
                   "legend.fontsize": fs - 1})
    with plt.style.context([str(STYLE), rc]):
        yield


def panel_label(ax, letter: str) -> None:
    """Paper-style panel label '(a)' under the axes."""
    ax.set_title(f"({letter})", loc="left", fontweight="bold")


def save_figure(fig, paths: Iterable[str | Path], dpi: int = 300) -> None:
    """Save ``fig`` to each path (format from the suffix) with fixed metadata, atomically
    and by the output rule of every writer (:func:`geardyn.io.atomic_output`: a device
    or a full disk is a one-line error, never a half-written figure)."""
    from ..io import atomic_output

    for p in paths:
        p = Path(p)
        fmt = p.suffix.lstrip(".")
        with atomic_output(p) as tmp:
            fig.savefig(tmp, format=fmt, dpi=dpi, metadata=_METADATA.get(fmt))
    plt.close(fig)
