"""The file kinds prtar tells apart by suffix (lower case, with the dot): one set per kind.

Every reader and writer that chooses by extension uses these, so that a ``.tiff`` is an image
everywhere (it once was a video to the fisheye light source, which then failed to decode it).
"""

from __future__ import annotations

import os
from pathlib import Path

#: 8-bit (or 16-bit) images OpenCV reads and writes; their values are sRGB.
LDR_IMAGE = frozenset({".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp"})
#: Linear high-dynamic-range images.
HDR_IMAGE = frozenset({".exr", ".hdr"})
IMAGE = LDR_IMAGE | HDR_IMAGE
#: Videos written through ffmpeg (H.264) or OpenCV, and read by ``cv2.VideoCapture``.
VIDEO = frozenset({".mp4", ".mov", ".mkv", ".avi", ".m4v", ".webm"})
#: Meshes trimesh loads (glTF binary and text, OBJ, PLY, STL, OFF).
MESH = frozenset({".glb", ".gltf", ".obj", ".ply", ".stl", ".off"})
#: Calibration files ``cv2.FileStorage`` reads and writes.
CALIBRATION = frozenset({".yaml", ".yml", ".xml", ".json"})


def suffix(path: str | os.PathLike) -> str:
    """The lower-case suffix of ``path`` (``""`` when it has none)."""
    return Path(path).suffix.lower()


def is_image(path: str | os.PathLike) -> bool:
    return suffix(path) in IMAGE


def is_mesh(path: str | os.PathLike) -> bool:
    return suffix(path) in MESH
