"""One AR session for files and devices: source → tracker → light feed → renderer →
compositor → sink.

``prtar ar`` (a video in, an mp4 out), ``prtar live`` (a camera in, a window out) and the
demo run the same :class:`ARSession`, each frame one :meth:`ARSession.step`; they differ
only in their source and sink. Frame I/O is below it (``prtar.ar.video``), the light that
follows a fisheye camera beside it (``prtar.ar.lightsource.LightFeed``, on its own thread),
the exposure measured on the marker's paper inside it (``prtar.ar.exposure``). Per-frame
records and the "marker not found" rule are here, once, for ``prtar track`` too.

Stage timings (seconds, per frame): decode (on the decoding thread), track, light (taking
over a new light), exposure, render, readback, composite, sink (handing the frame to the
encoding thread or the window), and loop (the whole frame on the loop's thread).
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

import numpy as np

from prtar import suffixes, visibility
from prtar.ar import calibration
from prtar.ar.compose import Compositor
from prtar.ar.exposure import ExposureTracker
from prtar.ar.floor import FloorAlbedoTracker
from prtar.ar.lightsource import build_light
from prtar.ar.pose import MarkerTracker, rotation_vector
from prtar.ar.video import (
    FrameSource,
    ThreadedSource,
    ThreadedWriter,
    VideoWriter,
    write_image,
    write_json,
)
from prtar.errors import PrtarError
from prtar.materials.parts import with_factors

STAGES = (
    "decode",
    "track",
    "light",
    "exposure",
    "render",
    "readback",
    "composite",
    "sink",
    "loop",
)


def frame_record(index: int, time_s: float, result, exposure=None) -> dict:
    """The JSON-ready record of one tracked frame.

    Parameters
    ----------
    index : int
        The frame's index.
    time_s : float
        Its time, seconds.
    result : prtar.ar.pose.TrackResult
        What the tracker found.
    exposure : (3,) float, optional
        The frame's measured exposure.

    Returns
    -------
    dict
        Keys: frame, time_s, status (tracked | held | lost), rvec (Rodrigues, radians), tvec
        (metres), marker_to_camera (4×4) of the drawn (filtered) pose or null,
        reprojection_error_px of this frame's PnP (null when not seen), ambiguous, and
        exposure (3,) when measured.
    """
    pose = result.marker_to_camera
    record = {
        "frame": int(index),
        "time_s": round(float(time_s), 6),
        "status": result.status,
        "rvec": None if pose is None else rotation_vector(pose).round(7).tolist(),
        "tvec": None if pose is None else pose[:3, 3].round(7).tolist(),
        "marker_to_camera": None if pose is None else pose.round(7).tolist(),
        "reprojection_error_px": None
        if result.status != "tracked"
        else round(float(result.reprojection_error), 5),
        "ambiguous": bool(result.ambiguous),
    }
    if exposure is not None:
        record["exposure"] = np.asarray(exposure, float).round(7).tolist()
    return record


def require_marker(records: list[dict], target, source_name) -> None:
    """PrtarError when the marker was tracked in none of the frames."""
    if not any(r["status"] == "tracked" for r in records):
        what = "the marker" if target is None else f"marker {target.spec()}"
        raise PrtarError(f"{what} not found in any of {len(records)} frame(s)", source_name)


def track_records(source, make_tracker, progress=None) -> list[dict]:
    """Track every frame of ``source`` (``prtar track``); per-frame :func:`frame_record`.

    Parameters
    ----------
    source : iterable of (h, w, 3) uint8
        The frames (a ``prtar.ar.video`` reader).
    make_tracker : callable(width, height) -> MarkerTracker
        Called at the first frame (so the calibration can be scaled to the video's size).
    progress : callable(done), optional
        Called after each frame with the frames done.

    Returns
    -------
    list of dict
        One :func:`frame_record` per frame.

    Raises
    ------
    PrtarError
        When the marker is seen in no frame at all.
    """
    records, tracker = [], None
    for i, t, rgb in source:
        if tracker is None:
            tracker = make_tracker(rgb.shape[1], rgb.shape[0])
        records.append(frame_record(i, t, tracker.update(rgb, t)))
        if progress is not None:
            progress(i + 1)
    require_marker(records, None if tracker is None else tracker.target, source.name)
    return records


def load_material(scene, asset):
    """The asset's glTF material — each part's own, for an asset of several — with the
    scene's ``[material]`` overrides applied to every part (``prtar.materials.parts``).

    Keys: base_color [r, g, b] (linear), roughness, metallic — glTF metallic-roughness factors.
    """
    over = dict(scene.material)
    known = {
        "base_color": "baseColorFactor",
        "roughness": "roughnessFactor",
        "metallic": "metallicFactor",
    }
    unknown = sorted(set(over) - set(known))
    if unknown:
        raise PrtarError(f"[material] unknown key(s) {unknown}; known: {sorted(known)}", scene.path)
    factors = {}
    for key, gltf in known.items():
        if key in over:
            value = over[key]
            if key == "base_color":
                value = [float(v) for v in value] + [1.0] * (4 - len(value))
            factors[gltf] = value
    return with_factors(asset, factors)


@dataclass
class Step:
    """One frame through :meth:`ARSession.step`.

    Attributes
    ----------
    rgb : (h, w, 3) uint8
        The camera frame.
    result : prtar.ar.pose.TrackResult
        Its tracking result.
    pose : (4, 4) float or None
        The local-to-camera transform the object is drawn at (None: not drawn).
    exposure : (3,) float
        This frame's exposure.
    timing : dict of str to float
        Its stage seconds (:data:`STAGES`).
    image : (h, w, 3) uint8 or None
        The composite (the camera frame itself where nothing is drawn), or None where it is
        left in the compositor's GL target (``read_back=False``).
    """

    index: int
    rgb: np.ndarray
    result: object
    pose: np.ndarray | None
    exposure: np.ndarray
    image: np.ndarray | None
    timing: dict


class ARSession:
    """The AR frame loop's state: tracker, light (and its feed), exposure, compositor.

    Toggles: ``shadow`` (the cast shadow on the floor), ``light_updates`` (the feed).

    Parameters
    ----------
    scene : prtar.ar.scene.Scene
        The scene file's contents.
    fisheye : str or int, optional
        Overrides the scene's light (a still, a video, a device index or a stream;
        ``prtar.ar.lightsource.initial_environment``).
    renderer : str
        As ``prtar.ar.compose.Compositor``.
    samples : int
        As ``prtar.ar.compose.Compositor``.
    ctx : moderngl.Context, optional
        A window's GL context.
    diffuse : str
        The GL renderer's diffuse mode (``Compositor``'s ``diffuse``).
    threaded_light : bool
        Run a light feed's updates on their own thread.
    compositor_options : dict, optional
        Further ``Compositor`` keywords (``gl_composite``, GL options).
    """

    def __init__(
        self,
        scene,
        fisheye=None,
        renderer: str = "auto",
        samples: int = 4,
        ctx=None,
        diffuse: str = "pixel",
        threaded_light: bool = True,
        compositor_options: dict | None = None,
    ):
        if scene.calibration is None:
            raise PrtarError("[camera] calibration is not set", scene.path)
        if scene.asset is None:
            raise PrtarError("[asset] path is not set", scene.path)
        self.scene = scene
        self.calibration = calibration.load(scene.calibration)
        self.asset = visibility.load(scene.asset)
        self.material = load_material(scene, self.asset)
        t0 = time.perf_counter()
        self.light, self.feed = build_light(scene, fisheye, threaded=threaded_light)
        self.light_seconds = time.perf_counter() - t0
        self.renderer, self.samples, self.ctx, self.diffuse = renderer, samples, ctx, diffuse
        self.compositor_options = dict(compositor_options or {})
        self.shadow = True
        self.light_updates = True
        self.tracker = self.compositor = self.exposure = self.floor = None
        #: the floor's albedo the renderer draws with: the scene's, or measured (``floor``)
        self.floor_albedo = scene.floor_albedo
        self.size = None
        self.counts = {"tracked": 0, "held": 0, "lost": 0}
        self.records: list[dict] = []
        self.timings: list[dict] = []

    def start(self, width: int, height: int) -> None:
        """Set up for frames of this size (the calibration is scaled to it)."""
        self.size = (int(width), int(height))
        c = self.calibration.scaled_to(*self.size)
        self.camera_matrix, self.distortion = c.camera_matrix, c.distortion
        s = self.scene
        self.tracker = MarkerTracker(
            s.target, c.camera_matrix, c.distortion, s.refinement, s.hold_frames
        )
        if s.auto_exposure:
            self.exposure = ExposureTracker(s.target, self.light, s.paper_albedo, s.exposure)
        if s.floor_albedo is None and s.bounces > 0:
            self.floor = FloorAlbedoTracker(s.target, self.asset, self.light, s.local_to_marker)

    def make_compositor(self):
        """The compositor (GL start-up); made at the first pose, or at once for a window."""
        if self.compositor is None:
            self.compositor = Compositor(
                self.asset,
                self.material,
                self.light,
                *self.size,
                self.camera_matrix,
                self.scene.exposure,
                self.renderer,
                self.samples,
                ctx=self.ctx,
                diffuse=self.diffuse,
                distortion=self.distortion,
                floor_albedo=self.floor_albedo,
                bounces=self.scene.bounces,
                **self.compositor_options,
            )
            if self.feed is not None:  # pack each new light's levels on the feed's thread
                self.feed.prepare = self.compositor.prepare_light
        return self.compositor

    def track(self, index: int, time_s: float, rgb: np.ndarray, timing: dict):
        """Track, take over a new light, measure the exposure: (local_to_camera | None,
        exposure (3,), TrackResult). Appends this frame's record."""
        if self.tracker is None:
            self.start(rgb.shape[1], rgb.shape[0])
        t0 = time.perf_counter()
        r = self.tracker.update(rgb, time_s)
        t1 = time.perf_counter()
        if self.feed is not None and self.light_updates:
            new = self.feed.poll(time_s)
            if new is not None:
                self.light = new
                if self.compositor is not None:
                    self.compositor.update_light(new, self.feed.prepared(new))
                if self.exposure is not None:
                    self.exposure.set_light(new)
                if self.floor is not None:
                    self.floor.set_light(new)
        t2 = time.perf_counter()
        exposure = np.broadcast_to(np.asarray(self.scene.exposure, float), (3,))
        seen = r.marker_to_camera if r.status == "tracked" else None
        if self.exposure is not None:
            exposure = self.exposure.update(rgb, seen, self.camera_matrix, self.distortion)
        if self.floor is not None and (self.exposure is None or self.exposure.measured):
            albedo = self.floor.update(rgb, seen, exposure, self.camera_matrix, self.distortion)
            if albedo is not None:
                self.floor_albedo = albedo
                if self.compositor is not None:
                    self.compositor.set_floor_albedo(albedo)
        timing.update(track=t1 - t0, light=t2 - t1, exposure=time.perf_counter() - t2)
        self.counts[r.status] += 1
        self.records.append(
            frame_record(index, time_s, r, exposure if self.exposure is not None else None)
        )
        pose = (
            None if r.marker_to_camera is None else self.scene.local_to_camera(r.marker_to_camera)
        )
        return pose, exposure, r

    def step(
        self,
        index: int,
        time_s: float,
        rgb: np.ndarray,
        decode_s: float = 0.0,
        read_back: bool = True,
    ) -> Step:
        """One frame through tracker, light, exposure, renderer and compositor: the frame
        loop's body, for ``prtar ar`` (:meth:`run`) and ``prtar live`` alike. Its timing
        joins :attr:`timings` (its ``loop`` is this call; a caller with a sink adds to it).

        Parameters
        ----------
        index : int
            The frame's index.
        time_s : float
            Its time, seconds.
        rgb : (h, w, 3) uint8
            The camera frame.
        decode_s : float
            Seconds its decoding took (joins the timing).
        read_back : bool
            False leaves the composite in the compositor's GL target where it has one (a
            window shows that texture; :meth:`read` reads it back).

        Returns
        -------
        Step
            The frame's result.
        """
        timing = dict.fromkeys(STAGES, 0.0)
        timing["decode"] = decode_s
        t0 = time.perf_counter()
        pose, exposure, r = self.track(index, time_s, rgb, timing)
        image = rgb
        if pose is not None:
            c = self.make_compositor()
            if read_back or c.composite_texture is None:
                image = c.frame(rgb, pose, exposure, self.shadow)
                timing.update(c.timings)
            else:  # drawn only: no read-back stage
                c.draw(rgb, pose, exposure, self.shadow)
                timing.update(render=c.timings["render"], composite=c.timings["composite"])
                image = None
        timing["loop"] = time.perf_counter() - t0
        self.timings.append(timing)
        return Step(index, rgb, r, pose, exposure, image, timing)

    def read(self, step: Step) -> np.ndarray:
        """``step``'s composite, (h, w, 3) uint8: its image, or read back from the GL target
        it was left in (the last one drawn)."""
        return step.image if step.image is not None else self.compositor.read(step.rgb)

    def draw_still(self, step: Step) -> None:
        """``step``'s object drawn once more into the GL target as ``prtar render`` draws it
        (``Compositor.draw(still=True)``), with the shadow as it is now: a paused frame."""
        self.compositor.draw(step.rgb, step.pose, step.exposure, self.shadow, still=True)

    def run(self, source, sink, on_frame=None, progress=None, started=None) -> dict:
        """Every frame of ``source`` (iterating ``(index, t, rgb[, decode_s])``) through
        :meth:`step` into ``sink.write``; frames in = frames out. Returns the summary;
        its ``first_frame_seconds`` counts from ``started`` (a ``perf_counter`` time, e.g.
        before loading the session; default: this call)."""
        wall = time.perf_counter()
        started = wall if started is None else started
        first_frame_s = None
        for item in source:
            i, t, rgb = item[:3]
            step = self.step(i, t, rgb, item[3] if len(item) > 3 else 0.0)
            t0 = time.perf_counter()
            sink.write(step.image)
            step.timing["sink"] = time.perf_counter() - t0
            step.timing["loop"] += step.timing["sink"]
            if first_frame_s is None:
                first_frame_s = time.perf_counter() - started
            if on_frame is not None:
                on_frame(i, rgb, step.image, step.result.status)
            if progress is not None:
                progress(i + 1, len(source))
        require_marker(self.records, self.scene.target, source.name)
        return self.summary(time.perf_counter() - wall, first_frame_s)

    def summary(self, wall_s: float, first_frame_s: float | None = None) -> dict:
        """Counts, timings and the last Light used. ``stage_median_ms``: the median of each
        stage over the frames where the object was drawn (``drawn_frames`` of them; decode
        and track over all frames), and ``drawn_fps`` = 1000 / their median loop time."""
        n = len(self.records)
        drawn = [t for t in self.timings if t["render"] > 0] or self.timings
        stages = {}
        for k in STAGES:
            pool = self.timings if k in ("decode", "track") else drawn
            if pool:
                stages[k] = round(1e3 * statistics.median(t[k] for t in pool), 3)
        render = sum(t["render"] + t["readback"] + t["composite"] for t in self.timings)
        loop = stages.get("loop")
        return {
            "frames": n,
            **self.counts,
            "renderer": None if self.compositor is None else self.compositor.name,
            "why_not_gl": None if self.compositor is None else self.compositor.why_not_gl,
            "light_seconds": round(self.light_seconds, 3),
            "light_updates": 0 if self.feed is None else self.feed.updates,
            "light_max_ms": round(1e3 * max((t["light"] for t in self.timings), default=0), 3),
            "light": self.light,
            "floor_albedo": None
            if self.floor_albedo is None
            else [round(float(v), 4) for v in np.broadcast_to(self.floor_albedo, (3,))],
            "bounces": self.scene.bounces,
            "render_seconds_per_frame": round(render / max(n, 1), 4),
            "stage_median_ms": stages,
            "drawn_frames": sum(1 for t in self.timings if t["render"] > 0),
            "drawn_fps": round(1e3 / loop, 2) if loop else None,
            "wall_seconds": round(wall_s, 3),
            # from the command's start (loading, light, GL start-up) to the first frame out
            "first_frame_seconds": None if first_frame_s is None else round(first_frame_s, 3),
            "fps": round(n / max(wall_s, 1e-9), 2),
            "size": self.size,
        }

    def close(self) -> None:
        if self.compositor is not None:
            self.compositor.release()
            self.compositor = None
        if self.feed is not None:
            self.feed.close()


def run_ar(
    scene,
    video,
    output,
    fisheye=None,
    poses_path=None,
    renderer: str = "auto",
    progress=None,
    on_frame=None,
    samples: int = 4,
    threads: bool = True,
    compositor_options: dict | None = None,
    diffuse: str = "auto",
    started: float | None = None,
) -> dict:
    """``prtar ar``: track the marker in ``video``, draw the asset lit by the scene's light,
    write the composite video to ``output`` (atomically; an image name, for an image
    ``video``, gets the one composite as that image). Returns the session's summary
    (counts, timings, and under "light" the last Light used).

    Parameters
    ----------
    scene : prtar.ar.scene.Scene
        The scene file's contents.
    video : str or path
        The input video or image.
    output : str or path
        The composite video (or image).
    fisheye : str or int, optional
        Overrides the scene's light (as :class:`ARSession`).
    poses_path : str or path, optional
        Where to write the per-frame records (:func:`frame_record`) as JSON.
    renderer : str
        As ``prtar.ar.compose.Compositor``.
    progress : callable(done, total), optional
        Called after each frame.
    on_frame : callable(index, input rgb, composite rgb, status), optional
        E.g. to keep stills.
    samples : int
        As ``prtar.ar.compose.Compositor``.
    threads : bool
        Decode, encode and the light feed on their own threads (False: all inline, for
        measuring what the threads save).
    compositor_options : dict, optional
        Further ``Compositor`` keywords.
    diffuse : str
        The GL renderer's diffuse mode ("auto": per vertex on llvmpipe, per pixel on a GPU;
        ``prtar.render.gl.GLRenderer``).
    started : float, optional
        A ``time.perf_counter`` time the summary's ``first_frame_seconds`` counts from
        (default: this call; ``prtar ar`` gives the command's start).

    Returns
    -------
    dict
        The session's summary.
    """
    started = time.perf_counter() if started is None else started
    source = FrameSource(video)  # a missing/bad video fails before any loading
    session = ARSession(
        scene,
        fisheye,
        renderer,
        samples,
        diffuse=diffuse,
        threaded_light=threads,
        compositor_options=compositor_options,
    )
    reader = ThreadedSource(source) if threads else source
    try:
        if suffixes.suffix(output) in suffixes.LDR_IMAGE:
            sink = _ImageWriter(output)
        elif threads:
            sink = ThreadedWriter(output, source.fps)
        else:
            sink = _InlineWriter(output, source.fps)
        with sink:
            summary = session.run(reader, sink, on_frame, progress, started)
    finally:
        session.close()
        if threads:
            reader.close()
        else:
            source.close()
    if poses_path is not None:
        write_json(poses_path, session.records)
    return summary


class _ImageWriter:
    """The one composite of an image input, written as the image ``path`` names (PNG, JPEG…)
    when the run ends without error; a second frame is a PrtarError (a video goes to a video
    name)."""

    def __init__(self, path):
        self.path, self._frame = path, None

    def __enter__(self):
        return self

    def write(self, rgb):
        if self._frame is not None:
            raise PrtarError("an image holds one frame; write the video to an .mp4", self.path)
        self._frame = rgb

    def __exit__(self, exc_type, *exc):
        if exc_type is None and self._frame is not None:
            write_image(self.path, self._frame)
        return False


class _InlineWriter:
    """A :class:`~prtar.ar.video.VideoWriter` on the loop's thread, opened at the first
    frame (the baseline ``ThreadedWriter`` is measured against)."""

    def __init__(self, path, fps):
        self.path, self.fps, self._w = path, fps, None

    def __enter__(self):
        return self

    def write(self, rgb):
        if self._w is None:
            self._w = VideoWriter(self.path, self.fps, (rgb.shape[1], rgb.shape[0])).__enter__()
        self._w.write(rgb)

    def __exit__(self, *exc):
        if self._w is not None:
            return self._w.__exit__(*exc)
        return False
