"""The renderer contract's result: one frame's images (``prtar.render.backend``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Frame:
    """One rendered frame, the renderer contract.

    Parameters
    ----------
    color : (h, w, 3) float32
        Linear radiance premultiplied by ``alpha``.
    alpha : (h, w) float32
        Coverage of the object.
    floor_ratio : (h, w, 3) float32
        The floor's shadow ratio, 1 = unshadowed (and wherever no floor is seen).
    diffuse, specular : (h, w, 3) float32 or None
        The two terms apart (the numpy renderer with ``terms=True``).
    """

    color: np.ndarray
    alpha: np.ndarray
    floor_ratio: np.ndarray
    diffuse: np.ndarray | None = None
    specular: np.ndarray | None = None

    def keys(self) -> list[str]:
        """The images the frame holds (the dict the renderers returned before)."""
        return [
            k
            for k in ("color", "alpha", "floor_ratio", "diffuse", "specular")
            if self[k] is not None
        ]

    def __getitem__(self, key: str) -> np.ndarray:
        if key not in ("color", "alpha", "floor_ratio", "diffuse", "specular"):
            raise KeyError(key)
        return getattr(self, key)

    def __contains__(self, key) -> bool:
        return key in self.keys()

    def items(self):
        return [(k, self[k]) for k in self.keys()]

    @classmethod
    def of(cls, images: dict) -> Frame:
        """A frame from the reference renderer's dict of images."""
        return cls(**{k: images[k] for k in images})
