"""The scene's light source → a ``prtar.lighting.Light`` in the asset's local frame.

Kinds (``prtar.ar.scene.LIGHT_KINDS``): an equirectangular map in the marker frame; one
fisheye image; bracketed fisheye images merged to radiance (Debevec, in
``prtar.lighting.hdr``; never ``MergeMertens``, which is exposure fusion, not radiance);
a saved light file; a fisheye video or camera, whose light follows the frames with a
warm-started SG fit on its own thread (``LightFeed``).

Fisheye pixels are mapped to directions by the lens in the scene's ``[light.lens]``
(``prtar.lighting.fisheye``) with ``fisheye_to_local`` = (M_wm · M_lw)⁻¹ · M_fm, so the
map arrives directly in the frame the asset was precomputed in.
"""

from __future__ import annotations

import hashlib
import sys
import threading
import time
from pathlib import Path

import cv2
import numpy as np

from prtar import checks
from prtar.ar.compose import srgb8_to_linear
from prtar.ar.video import FrameSource
from prtar.cache import entry_path
from prtar.errors import PrtarError
from prtar.lighting.envmap import read_environment, read_image, sample_equirect
from prtar.lighting.fisheye import fisheye_to_environment
from prtar.lighting.hdr import merge_exposures
from prtar.lighting.light import LIVE_WORKING_HEIGHT, from_environment, load
from prtar.sg import grids
from prtar.suffixes import is_image

#: Albedo assumed for the floor when filling the directions the upward fisheye cannot see.
FLOOR_FILL_ALBEDO = 0.3


def rotate_environment(env: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Resample an equirect map given in frame a into frame b.

    Parameters
    ----------
    env : (h, w, 3) float
        The equirect map, frame a.
    rotation : (3, 3) or (4, 4) float
        R_a→b (a 4 × 4's linear part).

    Returns
    -------
    (h, w, 3) float32
        The map in frame b.
    """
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
    return fisheye_to_environment(
        fisheye_linear,
        fisheye_to_marker=scene.fisheye_to_local,
        lower_fill=FLOOR_FILL_ALBEDO,
        **lens_arguments(scene.light.lens),
    )


def read_fisheye(path: Path) -> np.ndarray:
    """A fisheye photo as linear RGB (8-bit files are sRGB-decoded; EXR/HDR kept)."""
    return np.asarray(read_image(path), np.float32)


def merge_bracketed(paths: list[Path], exposure_times: list[float]) -> np.ndarray:
    """Radiance (relative, linear) from bracketed 8-bit exposures (Debevec merge of
    ``prtar.lighting.hdr``). Pixels saturated in every exposure (a lamp, the sun) have only
    a lower bound: they are reported on stderr and kept at the merge's value."""
    images = []
    for p in paths:
        images.append(cv2.cvtColor(checks.read_image(p, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB))
    radiance, saturated = merge_exposures(images, exposure_times)
    if saturated.any():
        print(
            f"prtar: warning: {int(saturated.sum())} fisheye pixels are saturated in every "
            "exposure (their radiance is a lower bound); add a shorter exposure",
            file=sys.stderr,
        )
    return radiance


#: Least time (seconds, the loop's clock: video time for a file, wall time for a device)
#: between two light updates from a fisheye feed. Each update costs the fit on the light's
#: thread and, on the loop's thread, the swap into the renderer (levels upload and floor
#: ratio map; their times: docs/benchmarks.md, "AR loop"); a room's light changes slower
#: than 2 Hz.
LIGHT_PERIOD = 0.5


def initial_environment(scene, fisheye=None) -> tuple[np.ndarray, object]:
    """The first environment map (local frame) and, for video/camera light, the open
    ``FrameSource`` of fisheye frames (else None).

    Parameters
    ----------
    scene : prtar.ar.scene.Scene
        The scene (its light and ``local_to_marker``).
    fisheye : str or int, optional
        Overrides the scene's light — a still (by suffix), or a video file, device index,
        folder, URL or GStreamer pipeline (``prtar.ar.video.source_kind``).

    Returns
    -------
    env : (H, 2H, 3) float32
        The environment map, the asset's local frame.
    feed : prtar.ar.video.FrameSource or None
        The open fisheye frames for video/camera light.
    """
    src = scene.light
    kind, path = src.kind, src.path
    if fisheye is not None:  # --fisheye on the command line overrides the scene
        kind = "image" if is_image(fisheye) else "video"  # a .tiff once became a "video"
        path = Path(fisheye)
    if kind == "environment":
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

    return fisheye_environment(srgb8_to_linear(first), scene), feed


class LightFeed:
    """A light that follows a fisheye video/camera, updated beside the frame loop.

    Every ``period`` seconds of the loop's clock a worker thread maps the fisheye frame
    nearest the loop's time (a file: the frame whose timestamp reaches it; a device: the
    newest) to an environment map and re-runs the SG fit and prefilter, warm-started from the
    last lobes (``prtar.lighting.from_environment`` at ``LIVE_WORKING_HEIGHT``). The loop
    never waits for the fit: :meth:`poll` hands over a whole new ``Light`` when one is
    ready, else None (the renderer's swap of it still runs on the loop's thread).
    ``threaded=False`` does the same work inside :meth:`poll`, for tests and measuring it.
    """

    def __init__(self, feed, scene, light, threaded: bool = True, period: float = LIGHT_PERIOD):
        self.feed, self.scene, self.light = feed, scene, light
        self.period = float(period)
        #: optional callable(Light) → the renderer's CPU half of a swap (packing the levels),
        #: run on the worker thread after each fit (``Compositor.prepare_light``)
        self.prepare = None
        self._prepared = (None, None)
        self._asked = -np.inf  # loop time of the last request
        self.updates = 0
        self.update_s = 0.0
        self.enabled = True
        self._fisheye_time = 0.0  # timestamp of the fisheye frame behind self.light
        self._wanted = 0.0
        self._ready = None
        self._error: BaseException | None = None
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._stop = threading.Event()
        self._thread = None
        if threaded:
            self._thread = threading.Thread(target=self._run, name="prtar-light", daemon=True)
            self._thread.start()

    def _next_frame(self):
        """The fisheye frame for the wanted time (a file: the first whose timestamp reaches
        it, or its last frame); None when the feed has ended."""
        if self.feed is None:
            return None
        skipped = None
        while True:
            frame = self.feed.read()
            if frame is None:  # the fisheye video ended: keep the last light
                self.feed.close()
                self.feed = None
                return skipped
            self._fisheye_time += 1.0 / self.feed.fps
            if self.feed.live or self._fisheye_time >= self._wanted:
                return frame
            skipped = frame

    def _update(self, frame):
        t0 = time.perf_counter()
        env = fisheye_environment(srgb8_to_linear(frame), self.scene)
        light = from_environment(
            env,
            lobes=self.scene.light.lobes,
            previous=self.light,
            working_height=LIVE_WORKING_HEIGHT,
            source={"kind": "feed"},
        )
        self.update_s += time.perf_counter() - t0
        self.updates += 1
        return light

    def _run(self) -> None:
        try:
            while not self._stop.is_set():
                if not self._wake.wait(0.5):
                    continue
                self._wake.clear()
                if self._stop.is_set() or not self.enabled:
                    continue
                frame = self._next_frame()
                if frame is None:
                    return  # the feed has ended
                light = self._update(frame)
                prepare = self.prepare
                prepared = None if prepare is None else prepare(light)
                with self._lock:
                    self.light = self._ready = light
                    self._prepared = (light, prepared)
        except BaseException as exc:  # raised in the loop's thread at the next poll
            self._error = exc

    def poll(self, time_s: float):
        """The loop is at ``time_s`` seconds: a new whole Light when one is ready, else None."""
        if self._error is not None:
            raise self._error
        due = time_s >= self._asked + self.period
        if due:
            self._asked = self._wanted = float(time_s)
        if self._thread is None:
            if not due:
                return None
            if not self.enabled:
                return None
            frame = self._next_frame()
            if frame is None:
                return None
            self.light = self._update(frame)
            return self.light
        with self._lock:
            ready, self._ready = self._ready, None
        if due:
            self._wake.set()
        return ready

    def prepared(self, light):
        """What :attr:`prepare` made for ``light`` on the worker thread, or None."""
        with self._lock:
            done, prepared = self._prepared
        return prepared if done is light else None

    def close(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=10)
        if self.feed is not None:
            self.feed.close()


def build_light(scene, fisheye=None, threaded: bool = True):
    """(Light, LightFeed | None) for a scene; ``fisheye`` as in :func:`initial_environment`."""
    if scene.light.kind == "light" and fisheye is None:
        if not np.allclose(scene.local_to_marker, np.eye(4)):
            raise PrtarError(
                "[light] kind = 'light' needs identity local_to_world and world_to_marker "
                "(a light file cannot be turned); use kind = 'environment'",
                scene.path,
            )
        return load(scene.light.path), None

    env, feed = initial_environment(scene, fisheye)
    source = {"kind": scene.light.kind}
    if feed is not None:  # a feed's first frame is new every run
        light = from_environment(env, lobes=scene.light.lobes, source=source)
        return light, LightFeed(feed, scene, light, threaded)
    return cached_light(env, scene.light.lobes, source), None


#: The modules a Light from an environment map is computed by (``prtar.cache`` keys on their
#: source, so an edit to the fit or the prefilter builds the light again).
LIGHT_MODULES = (
    "prtar.lighting.light",
    "prtar.lighting.fit",
    "prtar.lighting.prefilter",
    "prtar.lighting.sh",
    "prtar.lighting.envmap",
    "prtar.color",
    "prtar.sg.core",
    "prtar.sg.cosine",
    "prtar.sg.grids",
    "prtar.sg.quadrature",
    "prtar.sg.table",
)


def cached_light(env: np.ndarray, lobes: int | None, source: dict):
    """``prtar.lighting.from_environment(env, lobes, source=source)``, kept on disk
    (``prtar.cache``, keyed by the map's bytes and the lighting code): a scene whose light
    is a still image, map or bracket set gets the same Light in a new process without the fit
    and the prefilter (their share of the first frame: docs/benchmarks.md, "AR loop").

    Parameters
    ----------
    env : (H, 2H, 3) float32
        The equirect map, the asset's local frame.
    lobes : int, optional
        A fixed lobe count, or None to choose it by fit error (``prtar.lighting.fit``).
    source : dict
        What the light came from (kept in the light, and in the cache key).

    Returns
    -------
    prtar.lighting.Light
    """
    env = np.ascontiguousarray(env, dtype=np.float32)
    digest = hashlib.sha256(env.tobytes()).hexdigest()
    parameters = (env.shape, digest, lobes, sorted(source.items()))
    path = entry_path("light", parameters, LIGHT_MODULES, ".light")
    if path is not None and path.is_file():
        try:
            light = load(path)
            light.source = {**light.source, "cache": str(path)}
            return light
        except PrtarError:
            pass  # an unreadable entry: build it again
    light = from_environment(env, lobes=lobes, source=source)
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            light.save(path)
        except (OSError, PrtarError):  # no room or no right to write: the cache is skipped
            pass
    return light
