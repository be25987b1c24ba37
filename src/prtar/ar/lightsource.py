"""The scene's light source → a ``prtar.lighting.Light`` in the asset's local frame.

Kinds (``prtar.ar.scene.LIGHT_KINDS``): an equirectangular map in the marker frame; one
fisheye image; bracketed fisheye images merged to radiance (Debevec, in
``prtar.lighting.hdr``; never ``MergeMertens``, which is exposure fusion, not radiance —
docs/method.md §6); a saved light file; a fisheye video or camera, whose light follows the
frames with a warm-started SG fit (``LightFeed``).

Fisheye pixels are mapped to directions by the lens in the scene's ``[light.lens]``
(``prtar.lighting.fisheye``) with ``fisheye_to_local`` = (M_wm · M_lw)⁻¹ · M_fm, so the
map arrives directly in the frame the asset was precomputed in.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from prtar.errors import PrtarError

#: Albedo assumed for the floor when filling the directions the upward fisheye cannot see.
FLOOR_FILL_ALBEDO = 0.3


def rotate_environment(env: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Resample an equirect map given in frame a into frame b, ``rotation`` = R_a→b (3, 3)."""
    from prtar.lighting.envmap import sample_equirect
    from prtar.sg import grids

    rotation = np.asarray(rotation, float)[:3, :3]
    if np.allclose(rotation, np.eye(3)):
        return np.asarray(env, np.float32)
    h, w = env.shape[:2]
    dirs_b = grids.equirect_directions(h, w).reshape(-1, 3)
    dirs_a = dirs_b @ rotation  # R⁻¹ d = Rᵀ d, row vectors
    return sample_equirect(env, dirs_a).reshape(h, w, 3).astype(np.float32)


def lens_arguments(lens: dict) -> dict:
    """Keyword arguments of ``prtar.lighting.fisheye`` from a scene's ``[light.lens]``."""
    return {
        "lens": str(lens.get("model", "equidistant")),
        "fov": float(lens.get("fov_deg", 185.0)),
        "center": None if lens.get("centre") is None else tuple(lens["centre"]),
        "radius": None if lens.get("radius") is None else float(lens["radius"]),
    }


def fisheye_environment(fisheye_linear: np.ndarray, scene) -> np.ndarray:
    """Equirect map (local frame) from a linear fisheye image (h, w, 3)."""
    from prtar.lighting.fisheye import fisheye_to_environment

    return fisheye_to_environment(
        fisheye_linear,
        fisheye_to_marker=scene.fisheye_to_local,
        lower_fill=FLOOR_FILL_ALBEDO,
        **lens_arguments(scene.light.lens),
    )


def read_fisheye(path: Path) -> np.ndarray:
    """A fisheye photo as linear RGB (8-bit files are sRGB-decoded; EXR/HDR kept)."""
    from prtar.lighting.envmap import read_image

    return np.asarray(read_image(path), np.float32)


def merge_bracketed(paths: list[Path], exposure_times: list[float]) -> np.ndarray:
    """Radiance (relative, linear) from bracketed 8-bit exposures (Debevec merge of
    ``prtar.lighting.hdr``). Pixels saturated in every exposure (a lamp, the sun) have only
    a lower bound: they are reported on stderr and kept at the merge's value."""
    import sys

    import cv2

    from prtar.lighting.hdr import merge_exposures

    images = []
    for p in paths:
        img = cv2.imread(str(p), cv2.IMREAD_COLOR)
        if img is None:
            raise PrtarError("cannot read image", p)
        images.append(cv2.cvtColor(img, cv2.COLOR_BGR2RGB))
    radiance, saturated = merge_exposures(images, exposure_times)
    if saturated.any():
        print(
            f"prtar: warning: {int(saturated.sum())} fisheye pixels are saturated in every "
            "exposure (their radiance is a lower bound); add a shorter exposure",
            file=sys.stderr,
        )
    return radiance


def initial_environment(scene, fisheye: str | None = None) -> tuple[np.ndarray, object]:
    """The first environment map (local frame) and, for video/camera light, a frame feed."""
    from prtar.ar.video import FrameSource

    src = scene.light
    kind, path = src.kind, src.path
    if fisheye is not None:  # --fisheye on the command line overrides the scene
        from prtar.suffixes import is_image

        kind = "image" if is_image(fisheye) else "video"  # a .tiff once became a "video"
        path = Path(fisheye)
    if kind == "environment":
        from prtar.lighting.envmap import read_environment

        env = read_environment(path)
        return rotate_environment(env, np.linalg.inv(scene.local_to_marker)), None
    if kind == "image":
        if not Path(path).is_file():
            raise PrtarError("fisheye image not found", path)
        return fisheye_environment(read_fisheye(path), scene), None
    if kind == "bracketed":
        return fisheye_environment(merge_bracketed(src.images, src.exposure_times), scene), None
    feed = FrameSource(path if kind == "video" else int(src.device))
    first = feed.read()
    if first is None:
        raise PrtarError("fisheye source gives no frames", feed.name)
    from prtar.ar.compose import srgb8_to_linear

    return fisheye_environment(srgb8_to_linear(first), scene), feed


class LightFeed:
    """A light that follows a fisheye video/camera: every ``every`` user frames the next
    fisheye frame is mapped and the SG fit re-run, warm-started from the last lobes."""

    def __init__(self, feed, scene, light, every: int = 1):
        self.feed, self.scene, self.light = feed, scene, light
        self.every = max(int(every), 1)
        self._count = 0

    def step(self):
        """Advance one user frame; returns a new Light or None when unchanged."""
        from prtar.ar.compose import srgb8_to_linear
        from prtar.lighting.light import LIVE_WORKING_HEIGHT, from_environment

        self._count += 1
        if self.feed is None or self._count % self.every:
            return None
        frame = self.feed.read()
        if frame is None:  # the fisheye video ended: keep the last light
            self.feed = None
            return None
        env = fisheye_environment(srgb8_to_linear(frame), self.scene)
        self.light = from_environment(
            env,
            lobes=self.scene.light.lobes,
            previous=self.light,
            working_height=LIVE_WORKING_HEIGHT,
            source={"kind": "feed"},
        )
        return self.light


def build_light(scene, fisheye: str | None = None):
    """(Light, LightFeed | None) for a scene."""
    from prtar.lighting.light import from_environment

    if scene.light.kind == "light" and fisheye is None:
        from prtar.lighting.light import load

        if not np.allclose(scene.local_to_marker, np.eye(4)):
            raise PrtarError(
                "[light] kind = 'light' needs identity local_to_world and world_to_marker "
                "(a light file cannot be turned); use kind = 'environment'",
                scene.path,
            )
        return load(scene.light.path), None

    env, feed = initial_environment(scene, fisheye)
    light = from_environment(env, lobes=scene.light.lobes, source={"kind": scene.light.kind})
    return light, (LightFeed(feed, scene, light) if feed is not None else None)
