"""Frame sources and sinks (images, folders, videos, camera devices), and the offline AR loop.

Frames inside prtar are RGB uint8 (OpenCV's BGR stays at this boundary). Video is read with
``cv2.VideoCapture`` and written as H.264 through imageio-ffmpeg (or ``cv2.VideoWriter``
mp4v where that is missing) to a temporary file that is renamed into place when complete
(``prtar.fileio.atomic_path``).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from prtar.errors import PrtarError
from prtar.suffixes import LDR_IMAGE as IMAGE_SUFFIXES  # frames OpenCV reads


class FrameSource:
    """Frames from an image, a list or folder of images, a video file, or a device index.

    ``len()`` is the frame count when known (0 for a live device); iterate for
    ``(index, timestamp_seconds, rgb (h, w, 3) uint8)``.
    """

    def __init__(self, source, fps: float | None = None):
        import cv2

        self._cap = None
        self._files: list[Path] = []
        self.fps = fps or 30.0
        self.name = str(source)
        if isinstance(source, (list, tuple)):
            self._files = [Path(s) for s in source]
        elif isinstance(source, int) or (isinstance(source, str) and source.isdigit()):
            self._open_device(int(source))
            return
        else:
            p = Path(source)
            if p.is_dir():
                self._files = sorted(q for q in p.iterdir() if q.suffix.lower() in IMAGE_SUFFIXES)
                if not self._files:
                    raise PrtarError("no images in this folder", p)
            elif not p.exists():
                raise PrtarError("file not found", p)
            elif p.suffix.lower() in IMAGE_SUFFIXES:
                self._files = [p]
            else:
                cap = cv2.VideoCapture(str(p))
                ok, first = cap.read() if cap.isOpened() else (False, None)
                if not ok:
                    cap.release()
                    raise PrtarError("cannot read video (not a video, or no decodable frame)", p)
                self._cap = cap
                self._first = first
                self.fps = fps or (cap.get(cv2.CAP_PROP_FPS) or 30.0)
                self._count = int(cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0)
                return
        for f in self._files:
            if not f.is_file():
                raise PrtarError("file not found", f)

    def _open_device(self, index: int) -> None:
        import cv2

        cap = cv2.VideoCapture(index)
        ok, first = cap.read() if cap.isOpened() else (False, None)
        if not ok:
            cap.release()
            raise PrtarError(f"camera {index} not found or gives no frames")
        self._cap, self._first, self._count, self.live = cap, first, 0, True
        self.fps = cap.get(cv2.CAP_PROP_FPS) or self.fps

    live = False

    def __len__(self) -> int:
        return len(self._files) if self._cap is None else self._count

    def __iter__(self) -> Iterator[tuple[int, float, np.ndarray]]:
        import cv2

        if self._cap is None:
            for i, f in enumerate(self._files):
                img = cv2.imread(str(f), cv2.IMREAD_COLOR)
                if img is None:
                    raise PrtarError("cannot read image", f)
                yield i, i / self.fps, cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
            return
        frame, i = self._first, 0
        while frame is not None:
            yield i, i / self.fps, cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)
            i += 1
            ok, frame = self._cap.read()
            if not ok:
                frame = None

    def read(self) -> np.ndarray | None:
        """Next live frame (RGB) or None (devices and videos)."""
        import cv2

        if self._first is not None:
            frame, self._first = self._first, None
        else:
            ok, frame = self._cap.read()
            if not ok:
                return None
        return cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)

    _first = None

    def close(self) -> None:
        if self._cap is not None:
            self._cap.release()


class VideoWriter:
    """mp4 writer that appears at ``path`` only when closed without error.

    H.264 (yuv420p, plays in browsers) through imageio-ffmpeg's bundled ffmpeg when it is
    there and the size is even; otherwise OpenCV's ``mp4v`` (MPEG-4 part 2).
    """

    def __init__(self, path, fps: float, size: tuple[int, int]):
        self.path, self.fps, self.size = Path(path), float(fps), tuple(int(s) for s in size)
        self._writer = None
        self._ffmpeg = None
        self._ctx = None
        self.codec = None

    def __enter__(self):
        from prtar.fileio import atomic_path

        self._ctx = atomic_path(self.path)
        tmp = self._ctx.__enter__()
        try:
            self._open(tmp)
        except BaseException as exc:
            self._ctx.__exit__(type(exc), exc, None)
            raise
        return self

    def _open(self, tmp) -> None:
        import cv2

        w, h = self.size
        if w % 2 == 0 and h % 2 == 0:
            try:
                import imageio_ffmpeg

                gen = imageio_ffmpeg.write_frames(
                    str(tmp),
                    (w, h),
                    fps=self.fps,
                    codec="libx264",
                    pix_fmt_out="yuv420p",
                    quality=8,
                    macro_block_size=2,
                    ffmpeg_log_level="error",
                )
                gen.send(None)
                self._ffmpeg, self.codec = gen, "h264"
                return
            except Exception:  # no bundled ffmpeg / no libx264: OpenCV below
                self._ffmpeg = None
        self._writer = cv2.VideoWriter(
            str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, self.size
        )
        if not self._writer.isOpened():
            raise PrtarError("cannot open a video writer (mp4v) here", self.path)
        self.codec = "mp4v"

    def write(self, rgb: np.ndarray) -> None:
        import cv2

        if rgb.shape[1::-1] != self.size:
            raise ValueError(f"frame size {rgb.shape[1::-1]} ≠ video size {self.size}")
        if self._ffmpeg is not None:
            self._ffmpeg.send(np.ascontiguousarray(rgb, dtype=np.uint8))
        else:
            self._writer.write(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))

    def __exit__(self, *exc):
        if self._ffmpeg is not None:
            self._ffmpeg.close()
        if self._writer is not None:
            self._writer.release()
        return self._ctx.__exit__(*exc)


def write_image(path, rgb: np.ndarray) -> None:
    """Write an RGB uint8 image (PNG/JPEG by suffix) atomically."""
    import cv2

    from prtar.fileio import atomic_path

    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR)):
            raise PrtarError("cannot write image", path)


def write_json(path, obj) -> None:
    import json

    from prtar.fileio import atomic_write_bytes

    atomic_write_bytes(path, (json.dumps(obj, indent=1) + os.linesep).encode())


def track_records(source: FrameSource, make_tracker, progress=None) -> list[dict]:
    """Track every frame of ``source``; per-frame JSON-ready records.

    make_tracker : callable(width, height) → a ``MarkerTracker``, called at the first frame
    (so the calibration can be scaled to the video's size).

    Each record: frame, time_s, status (tracked | held | lost), rvec (Rodrigues, radians),
    tvec (metres), marker_to_camera (4×4) of the drawn (filtered) pose or null,
    reprojection_error_px of this frame's PnP (null when not seen), ambiguous.
    Raises :class:`PrtarError` when the marker is seen in no frame at all.
    """
    from prtar.ar.pose import rotation_vector

    records, seen, tracker = [], 0, None
    for i, t, rgb in source:
        if tracker is None:
            tracker = make_tracker(rgb.shape[1], rgb.shape[0])
        r = tracker.update(rgb, t)
        seen += r.status == "tracked"
        pose = r.marker_to_camera
        records.append(
            {
                "frame": i,
                "time_s": round(float(t), 6),
                "status": r.status,
                "rvec": None if pose is None else rotation_vector(pose).round(7).tolist(),
                "tvec": None if pose is None else pose[:3, 3].round(7).tolist(),
                "marker_to_camera": None if pose is None else pose.round(7).tolist(),
                "reprojection_error_px": None
                if r.status != "tracked"
                else round(float(r.reprojection_error), 5),
                "ambiguous": bool(r.ambiguous),
            }
        )
        if progress is not None:
            progress(i + 1)
    if not seen:
        what = "the marker" if tracker is None else f"marker {tracker.target.spec()}"
        raise PrtarError(
            f"{what} not found in any of {len(records)} frame(s)",
            source.name,
        )
    return records


def load_material(scene, asset):
    """The asset's glTF material with the scene's ``[material]`` overrides applied.

    Keys: base_color [r, g, b] (linear), roughness, metallic — glTF metallic-roughness factors.
    """
    from prtar.materials import from_gltf

    material = dict(asset.material or {})
    pbr = dict(material.get("pbrMetallicRoughness", material))
    over = dict(scene.material)
    known = {
        "base_color": "baseColorFactor",
        "roughness": "roughnessFactor",
        "metallic": "metallicFactor",
    }
    unknown = sorted(set(over) - set(known))
    if unknown:
        raise PrtarError(f"[material] unknown key(s) {unknown}; known: {sorted(known)}", scene.path)
    for key, gltf in known.items():
        if key in over:
            value = over[key]
            if key == "base_color":
                value = [float(v) for v in value] + [1.0] * (4 - len(value))
            pbr[gltf] = value
    material = {k: v for k, v in material.items() if k not in known.values()}
    material["pbrMetallicRoughness"] = pbr
    return from_gltf(material, asset.textures)


def run_ar(
    scene,
    video,
    output,
    fisheye: str | None = None,
    poses_path=None,
    renderer: str = "auto",
    progress=None,
    on_frame=None,
    samples: int = 4,
) -> dict:
    """``prtar ar``: track the marker in ``video``, draw the asset lit by the scene's light,
    write the composite video to ``output`` (atomically). Returns a summary dict (counts,
    timings, and under "light" the last Light used).

    progress : optional callable(done, total);  on_frame : optional callable(index, input
    rgb, composite rgb, status) — e.g. to keep stills
    """
    import time

    from prtar import visibility
    from prtar.ar import calibration
    from prtar.ar.compose import Compositor
    from prtar.ar.lightsource import build_light
    from prtar.ar.pose import MarkerTracker

    if scene.calibration is None:
        raise PrtarError("[camera] calibration is not set", scene.path)
    if scene.asset is None:
        raise PrtarError("[asset] path is not set", scene.path)
    calib = calibration.load(scene.calibration)
    asset = visibility.load(scene.asset)
    material = load_material(scene, asset)
    source = FrameSource(video)
    start = time.perf_counter()
    light, feed = build_light(scene, fisheye)
    light_s = time.perf_counter() - start
    compositor = tracker = None
    records, counts = [], {"tracked": 0, "held": 0, "lost": 0}
    render_s = 0.0
    size = None
    try:
        with _LazyWriter(output, source.fps) as writer:
            for i, t, rgb in source:
                if tracker is None:
                    size = (rgb.shape[1], rgb.shape[0])
                    c = calib.scaled_to(*size)
                    tracker = MarkerTracker(
                        scene.target,
                        c.camera_matrix,
                        c.distortion,
                        scene.refinement,
                        scene.hold_frames,
                    )
                r = tracker.update(rgb, t)
                if compositor is None and r.marker_to_camera is not None:
                    # made at the first pose: no GL start-up for a video without the marker
                    compositor = Compositor(
                        asset,
                        material,
                        light,
                        size[0],
                        size[1],
                        c.camera_matrix,
                        scene.exposure,
                        renderer,
                        samples,
                    )
                if feed is not None:
                    new = feed.step()
                    if new is not None:
                        light = new
                        if compositor is not None:
                            compositor.update_light(new)
                counts[r.status] += 1
                pose = (
                    None
                    if r.marker_to_camera is None
                    else scene.local_to_camera(r.marker_to_camera)
                )
                t0 = time.perf_counter()
                out = rgb if compositor is None else compositor.frame(rgb, pose)
                render_s += time.perf_counter() - t0
                writer.write(out)
                if on_frame is not None:
                    on_frame(i, rgb, out, r.status)
                records.append(
                    {
                        "frame": i,
                        "time_s": round(float(t), 6),
                        "status": r.status,
                        "marker_to_camera": None
                        if r.marker_to_camera is None
                        else r.marker_to_camera.round(7).tolist(),
                        "reprojection_error_px": None
                        if r.status != "tracked"
                        else round(float(r.reprojection_error), 5),
                    }
                )
                if progress is not None:
                    progress(i + 1, len(source))
            if counts["tracked"] == 0:
                raise PrtarError(
                    f"marker {scene.target.spec()} not found in any of {len(records)} frame(s)",
                    source.name,
                )
    finally:
        if compositor is not None:
            compositor.release()
        source.close()
    if poses_path is not None:
        write_json(poses_path, records)
    return {
        "frames": len(records),
        **counts,
        "renderer": None if compositor is None else compositor.name,
        "why_not_gl": None if compositor is None else compositor.why_not_gl,
        "light_seconds": round(light_s, 3),
        "light": light,
        "render_seconds_per_frame": round(render_s / max(len(records), 1), 4),
        "size": size,
    }


class _LazyWriter:
    """A :class:`VideoWriter` opened at the first frame (when the size is known)."""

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
