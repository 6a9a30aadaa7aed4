"""Orthogonal-slice figures of volumes (Z, Y, X): the central axial, coronal and sagittal slices,
with label contours overlaid. Used by ``echofusion simulate --preview`` and the HTML report."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echofusion.io.atomic import atomic_path


def _central_slices(array: np.ndarray) -> list[np.ndarray]:
    z, y, x = (s // 2 for s in array.shape)
    # xy-plane (constant z), yz-plane (constant x), xz-plane (constant y)
    return [array[z, :, :], array[:, :, x].T, array[:, y, :]]


def orthogonal_slices_figure(arrays: list[np.ndarray], titles: list[str] | None = None,
                             labels: list[np.ndarray | None] | None = None, cmap: str = "gray",
                             vmax: float | None = None):
    """A matplotlib Figure with one row per array (Z, Y, X): its central xy (constant z), yz
    (constant x; depth down) and xz (constant y) slices, and the contour of ``labels[i]`` (same
    shape, > 0 = inside) in each panel. Grey values are shown from 0 to ``vmax`` (default: the
    array's maximum)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    n = len(arrays)
    fig = Figure(figsize=(9.0, 3.0 * n + 0.3), dpi=100)
    names = ("xy (z = centre)", "yz (x = centre)", "xz (y = centre)")
    for row, array in enumerate(arrays):
        array = np.asarray(array)
        label = None if labels is None else labels[row]
        panels = _central_slices(array)
        contours = _central_slices(np.asarray(label)) if label is not None else [None] * 3
        top = float(vmax) if vmax is not None else float(max(array.max(), 1e-6))
        for col in range(3):
            ax = fig.add_subplot(n, 3, row * 3 + col + 1)
            ax.imshow(panels[col], cmap=cmap, vmin=0, vmax=top, interpolation="nearest")
            if contours[col] is not None and np.any(contours[col] > 0) and not np.all(contours[col] > 0):
                ax.contour((contours[col] > 0).astype(float), levels=[0.5], colors=["#ff5a36"], linewidths=0.8)
            ax.set_xticks([])
            ax.set_yticks([])
            title = names[col]
            if titles is not None and col == 0:
                title = f"{titles[row]}: {title}"
            ax.set_title(title, fontsize=8)
    fig.tight_layout()
    return fig


def save_png(fig, path: str | Path, dpi: int = 100) -> None:
    """Write a matplotlib Figure as a PNG atomically."""
    with atomic_path(path) as tmp:
        fig.savefig(str(tmp), format="png", dpi=dpi)
