"""Frame sources and sinks (images, folders, videos, camera devices), and the offline AR loop.

Frames inside prtar are RGB uint8 (OpenCV's BGR stays at this boundary). Video is read with
``cv2.VideoCapture`` and written with ``cv2.VideoWriter`` (mp4v) to a temporary file that is
renamed into place when complete (``prtar.fileio.atomic_path``).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from prtar.errors import PrtarError

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp"}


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
    """mp4 (mp4v) writer that appears at ``path`` only when closed without error."""

    def __init__(self, path, fps: float, size: tuple[int, int]):
        self.path, self.fps, self.size = Path(path), float(fps), tuple(int(s) for s in size)
        self._writer = None
        self._ctx = None

    def __enter__(self):
        import cv2

        from prtar.fileio import atomic_path

        self._ctx = atomic_path(self.path)
        tmp = self._ctx.__enter__()
        self._writer = cv2.VideoWriter(
            str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, self.size
        )
        if not self._writer.isOpened():
            self._ctx.__exit__(PrtarError, None, None)
            raise PrtarError("cannot open a video writer (mp4v) here", self.path)
        return self

    def write(self, rgb: np.ndarray) -> None:
        import cv2

        if rgb.shape[1::-1] != self.size:
            raise ValueError(f"frame size {rgb.shape[1::-1]} ≠ video size {self.size}")
        self._writer.write(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))

    def __exit__(self, *exc):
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
