"""The figure helpers every report figure uses: the pyplot module (Agg, no display) and
one way to save a figure (a PNG through a temporary name and a rename, then closed), and
the variance spectrum the report's spectra figures share."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .results import atomic_path


def plt():
    """matplotlib.pyplot on the Agg backend (reports are written without a display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


def save(fig, path: Path) -> Path:
    """Save a figure as a PNG at `path` (complete or absent: temporary name, rename) and close it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt().close(fig)
    return path


def psd(t: np.ndarray, y: np.ndarray, t_from: float) -> tuple[np.ndarray, np.ndarray]:
    """Hann periodogram (density) of y from t_from on (the whole record when that leaves < 64 samples)."""
    from scipy.signal import periodogram

    keep = t >= t_from
    if keep.sum() < 64:
        keep = np.ones_like(t, dtype=bool)
    fs = 1.0 / (t[1] - t[0])
    return periodogram(y[keep], fs=fs, window="hann", detrend="linear", scaling="density")
