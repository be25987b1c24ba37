"""Pictures of cube-map functions (for ``prtar inspect``): the horizontal-cross layout.

Layout (OpenGL's usual cross; each face drawn as stored, ``[row, col]``):

            +Y
        −X  +Z  +X  −Z
            −Y
"""

from __future__ import annotations

import numpy as np

from prtar.fileio import atomic_path
from prtar.sg.grids import FACE_NAMES

#: (cross row, cross column) of each face, in ``sg.grids`` face order +X −X +Y −Y +Z −Z.
CROSS_CELLS = ((1, 2), (1, 0), (0, 1), (2, 1), (1, 1), (1, 3))


def cube_cross(values: np.ndarray, resolution: int) -> np.ndarray:
    """values (6R²,) or (6, R, R)  →  (3R, 4R) float with NaN outside the cross."""
    r = int(resolution)
    faces = np.asarray(values, dtype=float).reshape(6, r, r)
    out = np.full((3 * r, 4 * r), np.nan)
    for f, (i, j) in enumerate(CROSS_CELLS):
        out[i * r : (i + 1) * r, j * r : (j + 1) * r] = faces[f]
    return out


def plot_vertex(path, resolution: int, panels: list[tuple[str, np.ndarray, str]], title: str):
    """Write a PNG of cube-map crosses: panels = [(caption, values (6R²,), "vis"|"ssdf")]."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), squeeze=False)
    r = int(resolution)
    for ax, (caption, values, kind) in zip(axes[0], panels, strict=True):
        image = cube_cross(values, r)
        if kind == "vis":
            im = ax.imshow(image, cmap="gray", vmin=0, vmax=1, interpolation="nearest")
        else:
            im = ax.imshow(
                image, cmap="RdBu", vmin=-np.pi / 2, vmax=np.pi / 2, interpolation="nearest"
            )
            fig.colorbar(im, ax=ax, fraction=0.035, label="radians")
        for f, (i, j) in enumerate(CROSS_CELLS):
            ax.text(j * r + 1, i * r + 1, FACE_NAMES[f], color="orange", fontsize=7, va="top")
        ax.set_title(caption, fontsize=9)
        ax.set_axis_off()
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
