"""Frame I/O below the AR loop: sources (images, folders, videos, camera devices, URLs and
GStreamer pipelines) and sinks (mp4 files, images, JSON), each optionally on its own thread.

Frames inside prtar are RGB uint8 (OpenCV's BGR stays at this boundary). Video is read with
``cv2.VideoCapture`` and written as H.264 by imageio-ffmpeg's bundled ffmpeg (or
``cv2.VideoWriter`` mp4v where that is missing) to a temporary file that is renamed into
place when complete and checked (``prtar.fileio.atomic_path``, :class:`VideoWriter`).
Nothing here knows about markers, light or rendering: the loop (``prtar.ar.session``) and the
light feed (``prtar.ar.lightsource``) both read from here.
"""

from __future__ import annotations

import json
import os
import queue
import signal
import subprocess
import tempfile
import threading
import time
from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path

import cv2
import imageio_ffmpeg
import numpy as np

from prtar import suffixes
from prtar.checks import read_image
from prtar.errors import PrtarError
from prtar.fileio import atomic_path, atomic_write_bytes, atomic_write_image
from prtar.suffixes import LDR_IMAGE as IMAGE_SUFFIXES  # frames OpenCV reads

#: Frames decoded ahead by :class:`ThreadedSource` (and queued by :class:`ThreadedWriter`):
#: enough to ride out a slow frame, few enough that memory stays flat (4 × 0.9 MB at 640×480).
QUEUE_DEPTH = 4


def source_kind(source) -> str:
    """What a ``--camera``/``--video`` argument names: "device" (an index), "stream" (a URL
    or a GStreamer pipeline), "files" (a list), "folder", "image" or "video"."""
    if isinstance(source, (list, tuple)):
        return "files"
    if isinstance(source, (int, np.integer)):
        return "device"
    text = str(source).strip()
    if text.lstrip("+-").isdigit():
        return "device"
    if "://" in text or "!" in text:
        return "stream"
    p = Path(text)
    if p.is_dir():
        return "folder"
    return "image" if p.suffix.lower() in IMAGE_SUFFIXES else "video"


def check_device_index(index) -> int:
    """A camera index, checked before OpenCV sees it (``cv2.VideoCapture(-1)`` crashes in
    some builds, and a missing V4L2 node makes it print warnings then hang or fail)."""
    try:
        index = int(index)
    except (TypeError, ValueError):
        raise PrtarError(f"camera index must be an integer, got {index!r}") from None
    if index < 0:
        raise PrtarError(f"camera index must be ≥ 0, got {index}")
    if os.name == "posix" and Path("/dev").is_dir() and not Path(f"/dev/video{index}").exists():
        raise PrtarError(f"camera {index} not found (no /dev/video{index})")
    return index


class FrameSource:
    """Frames from an image, a list or folder of images, a video file, a device index, or a
    URL / GStreamer pipeline that OpenCV opens (:func:`source_kind`).

    ``len()`` is the frame count when known (0 for a device or a stream); iterate for
    ``(index, timestamp_seconds, rgb (h, w, 3) uint8)``, or call :meth:`read`.
    """

    live = False

    def __init__(self, source, fps: float | None = None):
        self._cap = None
        self._first = None
        self._files: list[Path] = []
        self._next_file = 0
        self._count = 0
        self._fps_given = fps
        self.fps = fps or 30.0
        self.name = str(source)
        kind = source_kind(source)
        if kind == "files":
            self._files = [Path(s) for s in source]
        elif kind == "device":
            index = check_device_index(source)
            self._open(cv2.VideoCapture(index), f"camera {index} not found or gives no frames")
            self.live = True
            return
        elif kind == "stream":
            text = str(source).strip()
            cap = (
                cv2.VideoCapture(text, cv2.CAP_GSTREAMER) if "!" in text else cv2.VideoCapture(text)
            )
            self._open(cap, "cannot open this stream (URL or GStreamer pipeline)", source)
            self.live = True
            return
        elif kind == "folder":
            p = Path(source)
            self._files = sorted(q for q in p.iterdir() if q.suffix.lower() in IMAGE_SUFFIXES)
            if not self._files:
                raise PrtarError("no images in this folder", p)
        elif not Path(source).exists():
            raise PrtarError("file not found", source)
        elif kind == "image":
            self._files = [Path(source)]
        else:
            p = Path(source)
            self._open(
                cv2.VideoCapture(str(p)),
                "cannot read video (not a video, or no decodable frame)",
                p,
            )
            # OpenCV says -1 where a container does not tell (an EXR read as a video)
            self._count = max(int(self._cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0), 0)
            return
        for f in self._files:
            if not f.is_file():
                raise PrtarError("file not found", f)

    def _open(self, cap, message: str, path=None) -> None:
        ok, first = cap.read() if cap.isOpened() else (False, None)
        if not ok:
            cap.release()
            raise PrtarError(message, path)
        self._cap, self._first = cap, first
        self.fps = self._fps_given or cap.get(cv2.CAP_PROP_FPS) or 30.0

    def __len__(self) -> int:
        return len(self._files) if self._cap is None else self._count

    def read(self) -> np.ndarray | None:
        """The next frame (RGB uint8), or None at the end."""
        if self._cap is None:
            if self._next_file >= len(self._files):
                return None
            f = self._files[self._next_file]
            self._next_file += 1
            img = read_image(f, cv2.IMREAD_COLOR)  # its size checked before decoding
            return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
        if self._first is not None:
            frame, self._first = self._first, None
        else:
            ok, frame = self._cap.read()
            if not ok:
                return None
        return cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)

    def __iter__(self) -> Iterator[tuple[int, float, np.ndarray]]:
        i = 0
        while (rgb := self.read()) is not None:
            yield i, i / self.fps, rgb
            i += 1

    def close(self) -> None:
        if self._cap is not None:
            self._cap.release()
            self._cap = None


class ThreadedSource:
    """A :class:`FrameSource` decoded on its own thread, at most ``depth`` frames ahead.

    For a file every frame arrives (frames in = frames out). For a live device or stream
    (``drop=True``) a full queue drops its oldest frame, so the loop always gets the newest
    and latency stays one frame. Iterate for ``(index, timestamp_s, rgb, decode_s)``; a
    decoding error is raised in the reading thread.
    """

    def __init__(self, source: FrameSource, depth: int = QUEUE_DEPTH, drop: bool | None = None):
        self.source = source
        self.fps, self.name, self.live = source.fps, source.name, source.live
        self.drop = source.live if drop is None else bool(drop)
        self._queue: queue.Queue = queue.Queue(maxsize=max(int(depth), 1))
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="prtar-decode", daemon=True)
        self._thread.start()

    def __len__(self) -> int:
        return len(self.source)

    def _put(self, item) -> bool:
        while not self._stop.is_set():
            try:
                self._queue.put(item, timeout=0.1)
                return True
            except queue.Full:
                if self.drop:
                    try:
                        self._queue.get_nowait()
                    except queue.Empty:
                        pass
        return False

    def _run(self) -> None:
        i, start = 0, time.perf_counter()
        try:
            while not self._stop.is_set():
                t0 = time.perf_counter()
                rgb = self.source.read()
                decode_s = time.perf_counter() - t0
                if rgb is None:
                    break
                stamp = (t0 - start) if self.live else i / self.fps
                if not self._put((i, stamp, rgb, decode_s)):
                    return
                i += 1
        except BaseException as exc:  # handed to the reader, raised there
            self._put(exc)
            return
        self._put(None)

    def __iter__(self):
        while True:
            item = self._queue.get()
            if item is None:
                return
            if isinstance(item, BaseException):
                raise item
            yield item

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.source.close()


#: libx264's preset for every mp4 prtar writes. The encoder is ffmpeg's own process, but it
#: shares the cores with the loop: ultrafast keeps nearly medium's quality at a fraction of its
#: CPU, for a larger file (docs/benchmarks.md, "Figures behind the code's constants").
ENCODE_PRESET = "ultrafast"


class H264Encoder:
    """libx264 (yuv420p, plays in browsers) in ffmpeg's own process, imageio-ffmpeg's bundled
    binary, writing ``path``: :meth:`send` (h, w, 3) uint8 RGB frames, then :meth:`close`,
    which waits for ffmpeg and raises a one-line PrtarError unless it exited 0. Its stderr
    goes to a temporary file, whose last line is the error's reason ("No space left on
    device"); it runs in its own session, so a Ctrl-C on the terminal reaches prtar alone,
    and :meth:`kill` ends it where the run is interrupted. ``name``: the file the errors
    name (the output a temporary ``path`` becomes; default ``path``)."""

    def __init__(
        self,
        path,
        size: tuple[int, int],
        fps: float,
        preset: str = ENCODE_PRESET,
        name=None,
    ):
        self.path = Path(path)
        self.name = self.path if name is None else Path(name)
        self.frames = 0
        w, h = (int(v) for v in size)
        rate = Fraction(float(fps)).limit_denominator()
        # imageio-ffmpeg's write_frames(quality=8) command: crf = int((1 - 8 / 10) · 51)
        cmd = [
            imageio_ffmpeg.get_ffmpeg_exe(),
            "-y",
            "-f",
            "rawvideo",
            "-vcodec",
            "rawvideo",
            "-s",
            f"{w}x{h}",
            "-pix_fmt",
            "rgb24",
            "-r",
            str(rate),
            "-i",
            "-",
            "-an",
            "-vcodec",
            "libx264",
            "-pix_fmt",
            "yuv420p",
            "-crf",
            "10",
            "-v",
            "error",
            "-preset",
            preset,
            str(self.path),
        ]
        self._log = tempfile.TemporaryFile()
        self._proc = subprocess.Popen(
            cmd,
            stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL,
            stderr=self._log,
            start_new_session=True,
        )

    def _reason(self) -> str:
        """ffmpeg's last line on stderr, else how it ended (a signal: a file size limit)."""
        self._log.seek(0)
        lines = [t.strip() for t in self._log.read().decode(errors="replace").splitlines()]
        lines = [t for t in lines if t]
        code = self._proc.returncode
        if lines:
            return lines[-1]
        if code is not None and code < 0:
            return f"killed by signal {-code} ({signal.strsignal(-code)})"
        return f"exit status {code}"

    def send(self, rgb: np.ndarray) -> None:
        try:
            self._proc.stdin.write(np.ascontiguousarray(rgb, dtype=np.uint8))
        except (BrokenPipeError, OSError):
            self._proc.wait()
            raise PrtarError(f"the encoder (ffmpeg) stopped: {self._reason()}", self.name) from None
        self.frames += 1

    def close(self) -> None:
        """Finish the file; PrtarError unless ffmpeg exited 0."""
        try:
            try:
                self._proc.stdin.close()
            except OSError:
                pass
            code = self._proc.wait()
        except BaseException:
            self.kill()
            raise
        if code != 0:
            reason = self._reason()
            self._log.close()
            raise PrtarError(f"the encoder (ffmpeg) failed: {reason}", self.name)
        self._log.close()

    def kill(self) -> None:
        """Stop ffmpeg at once (an interrupted or failed run: its file is thrown away)."""
        if self._proc.poll() is None:
            self._proc.kill()
        self._proc.wait()
        self._log.close()


def h264_writer(path, size: tuple[int, int], fps: float, preset: str = ENCODE_PRESET, name=None):
    """An :class:`H264Encoder` at ``path``: send it (h, w, 3) uint8 RGB frames, then close
    it. ``size`` (w, h) must be even. Raises where there is no bundled ffmpeg."""
    return H264Encoder(path, size, fps, preset, name)


def decoded_frames(path) -> int:
    """How many frames the video at ``path`` holds, 0 where it does not open: its
    container's count, once its last frame decodes and none follows it (a file cut short,
    or with no index (moov atom), is 0 or its frames counted one by one)."""
    cap = cv2.VideoCapture(str(path))
    try:
        if not cap.isOpened():
            return 0
        count = int(cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0)
        if count > 0 and cap.set(cv2.CAP_PROP_POS_FRAMES, count - 1):
            if cap.grab() and not cap.grab():
                return count
        cap.release()
        cap = cv2.VideoCapture(str(path))
        count = 0
        while cap.grab():
            count += 1
        return count
    finally:
        cap.release()


class VideoWriter:
    """mp4 writer that appears at ``path`` only when closed without error, and only once
    the written file decodes with every frame sent (:func:`decoded_frames`): an encoder that
    failed (its exit status) or a file cut short (a full disk) is a PrtarError, and an
    earlier file at ``path`` stays as it was.

    H.264 (yuv420p, plays in browsers) through imageio-ffmpeg's bundled ffmpeg when it is
    there and the size is even (libx264 at :data:`ENCODE_PRESET`); otherwise OpenCV's
    ``mp4v`` (MPEG-4 part 2).
    """

    def __init__(self, path, fps: float, size: tuple[int, int]):
        self.path, self.fps, self.size = Path(path), float(fps), tuple(int(s) for s in size)
        if suffixes.suffix(self.path) not in suffixes.VIDEO:
            allowed = ", ".join(sorted(suffixes.VIDEO))
            raise PrtarError(f"a video needs a video name ({allowed})", self.path)
        self._writer = None
        self._ffmpeg = None
        self._ctx = None
        self._tmp = None
        self.frames = 0
        self.codec = None

    def __enter__(self):
        self._ctx = atomic_path(self.path)
        self._tmp = self._ctx.__enter__()
        try:
            self._open(self._tmp)
        except BaseException as exc:
            self._ctx.__exit__(type(exc), exc, None)
            raise
        return self

    def _open(self, tmp) -> None:
        w, h = self.size
        if w % 2 == 0 and h % 2 == 0:
            try:
                self._ffmpeg = h264_writer(tmp, (w, h), self.fps, name=self.path)
                self.codec = "h264"
                return
            except Exception:  # no bundled ffmpeg: OpenCV below
                self._ffmpeg = None
        self._writer = cv2.VideoWriter(
            str(tmp), cv2.VideoWriter_fourcc(*"mp4v"), self.fps, self.size
        )
        if not self._writer.isOpened():
            raise PrtarError("cannot open a video writer (mp4v) here", self.path)
        self.codec = "mp4v"

    def write(self, rgb: np.ndarray) -> None:
        if rgb.shape[1::-1] != self.size:
            raise ValueError(f"frame size {rgb.shape[1::-1]} ≠ video size {self.size}")
        if self._ffmpeg is not None:
            self._ffmpeg.send(rgb)
        else:
            self._writer.write(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))
        self.frames += 1

    def _finish(self) -> None:
        """Close the encoder; PrtarError unless it succeeded and the file holds every frame."""
        if self._ffmpeg is not None:
            encoder, self._ffmpeg = self._ffmpeg, None
            encoder.close()
        if self._writer is not None:
            self._writer.release()
            self._writer = None
        if self.frames and (got := decoded_frames(self._tmp)) != self.frames:
            raise PrtarError(
                f"the written video decodes with {got} of its {self.frames} frames (a full "
                "disk?); the earlier output is kept",
                self.path,
            )

    def __exit__(self, *exc):
        if exc[0] is not None:  # the run failed: throw the file away, the encoder with it
            if self._ffmpeg is not None:
                self._ffmpeg.kill()
                self._ffmpeg = None
            if self._writer is not None:
                self._writer.release()
            return self._ctx.__exit__(*exc)
        try:
            self._finish()
        except BaseException as error:
            if self._ffmpeg is not None:
                self._ffmpeg.kill()
            self._ctx.__exit__(type(error), error, error.__traceback__)
            raise
        return self._ctx.__exit__(None, None, None)


class ThreadedWriter:
    """Encode frames on their own thread (a :class:`VideoWriter`, opened at the first frame
    when the size is known). ``write`` queues at most ``depth`` frames and then waits, so
    memory stays flat; an encoding error is raised at the next ``write`` or at exit. The
    file appears at ``path`` only when the whole video is written without error."""

    def __init__(self, path, fps: float, depth: int = QUEUE_DEPTH):
        self.path, self.fps = path, fps
        self.encode_s = 0.0
        self._queue: queue.Queue = queue.Queue(maxsize=max(int(depth), 1))
        self._error: BaseException | None = None
        self._writer: VideoWriter | None = None
        self._closing = False  # set by __exit__: write what is queued, then stop
        self._thread = threading.Thread(target=self._run, name="prtar-encode", daemon=True)

    def __enter__(self):
        self._thread.start()
        return self

    def _next(self):
        """The next frame queued, None once the writer is closing and none is left. Waits in
        steps: the caller's put can be cut short between queueing a frame and waking this
        thread (a signal's KeyboardInterrupt raised in the main thread, ``prtar.cli``'s
        watchdog), and a wait without a timeout then never ended (``prtar ar`` hung after a
        SIGTERM about once in eight)."""
        while True:
            try:
                return self._queue.get(timeout=0.1)
            except queue.Empty:
                if self._closing:
                    return None

    def _run(self) -> None:
        while (rgb := self._next()) is not None:
            if self._error is not None:
                continue  # drain: the caller sees the error
            try:
                t0 = time.perf_counter()
                if self._writer is None:
                    size = (rgb.shape[1], rgb.shape[0])
                    self._writer = VideoWriter(self.path, self.fps, size).__enter__()
                self._writer.write(rgb)
                self.encode_s += time.perf_counter() - t0
            except BaseException as exc:
                self._error = exc

    def write(self, rgb: np.ndarray) -> None:
        if self._error is not None:
            raise self._error
        self._queue.put(rgb)

    def __exit__(self, exc_type, exc, tb):
        self._closing = True
        self._thread.join()
        if exc_type is None and self._error is not None:
            exc_type, exc, tb = type(self._error), self._error, None
            if self._writer is not None:
                self._writer.__exit__(exc_type, exc, tb)
            raise self._error
        if self._writer is not None:
            return self._writer.__exit__(exc_type, exc, tb)
        return False


def write_image(path, rgb: np.ndarray) -> None:
    """Write an RGB uint8 image (PNG/JPEG by suffix) atomically."""
    atomic_write_image(path, cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))


def write_json(path, obj) -> None:
    atomic_write_bytes(path, (json.dumps(obj, indent=1) + os.linesep).encode())
