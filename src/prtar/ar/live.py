"""``prtar live``: the AR session in a window, as frames arrive.

The same :class:`prtar.ar.session.ARSession` as ``prtar ar``: each frame is one
``ARSession.step`` (pose, held frames, light, exposure, render, composite); only the source
and the sink differ. The source is any ``prtar.ar.video.FrameSource`` (a device index, a
video file, an image folder, a URL or GStreamer pipeline), decoded on its own thread (a
live device drops stale frames, so latency stays one frame). The sink is a glfw window: the
object is rendered on the window's OpenGL context and composited in a GL pass
(``prtar.ar.compose.GLComposite``; ``step(read_back=False)``), and the window shows that
target directly: no read-back unless the composite is recorded (``record``) or a snapshot
is taken.

Keys: q / Esc quit, space pause, s snapshot (PNG of the window), h the cast shadow on/off,
l the light update on/off. The window opens at once with the first frame dimmed and
"starting..." (the scene, asset, light and GL start-up load after it). An overlay shows the
frame rate, the latency (frame decoded → shown) and the tracking state, or "paused"; the
window title says the same. A paused frame is drawn once
more as ``prtar render`` would (the renderer's defaults: anti-aliased with the adaptive
supersampling, per-pixel diffuse, every SSDF component; ``Compositor.draw(still=True)``),
where the camera-rate settings of a CPU rasteriser leave those out.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import cv2
import moderngl
import numpy as np

from prtar.ar.session import ARSession
from prtar.ar.video import FrameSource, ThreadedSource, ThreadedWriter, write_image, write_json
from prtar.errors import PrtarError
from prtar.render.gl import shaders

#: Overlay text box (pixels) and how often its text is redrawn (seconds).
OVERLAY_SIZE = (360, 22)
OVERLAY_PERIOD = 0.25


def open_window(width: int, height: int, title: str, visible: bool = True):
    """A glfw window with a current OpenGL 3.3 core context; PrtarError when impossible."""
    try:
        import glfw
    except ImportError:
        raise PrtarError("prtar live needs glfw (pip install glfw)") from None
    if not glfw.init():
        raise PrtarError("cannot open a window: no display (glfw could not initialise)")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
    glfw.window_hint(glfw.VISIBLE, bool(visible))
    window = glfw.create_window(width, height, title, None, None)
    if not window:
        glfw.terminate()
        raise PrtarError("cannot open a window (no OpenGL 3.3 context on this display)")
    glfw.make_context_current(window)
    glfw.swap_interval(0)
    return glfw, window


def overlay_image(text: str, size: tuple[int, int] = OVERLAY_SIZE) -> np.ndarray:
    """White text on a half-transparent black box.  returns (h, w, 4) uint8 RGBA"""
    w, h = size
    img = np.zeros((h, w, 4), np.uint8)
    img[..., 3] = 150
    cv2.putText(img, text, (6, h - 7), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255, 255), 1)
    return img


def starting_image(rgb: np.ndarray) -> np.ndarray:
    """The first camera frame dimmed, with "starting..." across its middle: what the
    window shows at once, while the scene, asset, light and GL start-up load (seconds).
    returns (h, w, 3) uint8"""
    img = (np.asarray(rgb, np.float32) * 0.3).astype(np.uint8)
    h, w = img.shape[:2]
    text, font = "starting...", cv2.FONT_HERSHEY_SIMPLEX
    scale = max(0.5, w / 640)
    thick = max(1, round(2 * scale))
    (tw, th), _ = cv2.getTextSize(text, font, scale, thick)
    cv2.putText(img, text, ((w - tw) // 2, (h + th) // 2), font, scale, (255,) * 3, thick)
    return img


def paused_text(text: str) -> str:
    """The overlay while paused: the last frame's line with its rates replaced by
    "paused"."""
    rest = text.split("frame", 1)
    return "paused  (space resumes)" + (f"  frame{rest[1]}" if len(rest) == 2 else "")


class Window:
    """The live sink: shows a GL texture (the composite) and the overlay; handles keys."""

    def __init__(self, width: int, height: int, title: str = "prtar live"):
        self.glfw, self.handle = open_window(width, height, title)
        self.ctx = moderngl.create_context()
        self.width, self.height = width, height
        self.title = title
        source = shaders.assemble("blit")  # shaders/blit.vert, blit.frag
        self.program = self.ctx.program(
            vertex_shader=source["vertex"], fragment_shader=source["fragment"]
        )
        self.vao = self.ctx.vertex_array(self.program, [])
        self.frame = self.ctx.texture((width, height), 3, alignment=1)
        self.overlay = self.ctx.texture(OVERLAY_SIZE, 4)
        self.keys: list[str] = []
        names = {
            self.glfw.KEY_ESCAPE: "quit",
            self.glfw.KEY_Q: "quit",
            self.glfw.KEY_SPACE: "pause",
            self.glfw.KEY_P: "pause",
            self.glfw.KEY_S: "snapshot",
            self.glfw.KEY_H: "shadow",
            self.glfw.KEY_L: "light",
        }

        def on_key(_window, key, _scancode, action, _mods):
            if action == self.glfw.PRESS and key in names:
                self.keys.append(names[key])

        self._on_key = on_key  # keep a reference: glfw holds only a weak one
        self.glfw.set_key_callback(self.handle, on_key)

    @property
    def closed(self) -> bool:
        return bool(self.glfw.window_should_close(self.handle))

    def show(self, rgb, texture=None, box=None, text: str | None = None, snapshot=False):
        """Draw the frame ``rgb`` full-window, ``texture`` (the composite) over it inside
        ``box`` (x, y, w, h) image pixels (None: all of it), the overlay, and swap.

        snapshot : also return what was drawn, (h, w, 3) uint8 RGB top row first, read from
        the window's back buffer before the swap (glReadPixels)
        """
        self.ctx.screen.use()
        fw, fh = self.glfw.get_framebuffer_size(self.handle)
        self.ctx.viewport = (0, 0, fw, fh)
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        self.program["image"].value = 0
        self.program["opacity"].value = 1.0
        # the uploaded frame and the composite target both hold image row 0 at texel row 0
        if texture is None or box is not None:
            self.frame.write(np.ascontiguousarray(rgb, dtype=np.uint8))
            self._quad(self.frame, (0, 0, self.width, self.height))
        if texture is not None:
            self._quad(texture, (0, 0, self.width, self.height) if box is None else box)
        if text is not None:
            self.overlay.write(overlay_image(text))
        ow, oh = OVERLAY_SIZE
        self.ctx.enable(moderngl.BLEND)
        self.ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
        self.overlay.use(0)
        x1, y0 = -1.0 + 2.0 * ow / fw, 1.0 - 2.0 * oh / fh
        self.program["rect"].value = (-1.0, y0, x1, 1.0)
        self.program["uv_rect"].value = (0.0, 0.0, 1.0, 1.0)
        self.vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        self.ctx.disable(moderngl.BLEND)
        shot = None
        if snapshot:
            data = self.ctx.screen.read(viewport=(0, 0, fw, fh), components=3, alignment=1)
            shot = np.frombuffer(data, np.uint8).reshape(fh, fw, 3)[::-1].copy()
        self.glfw.swap_buffers(self.handle)
        return shot

    def _quad(self, texture, box) -> None:
        """``texture``'s pixels ``box`` (x, y, w, h; image rows from the top) at the same
        place of the window."""
        x, y, w, h = box
        W, H = self.width, self.height
        texture.use(0)
        self.program["uv_rect"].value = (x / W, y / H, (x + w) / W, (y + h) / H)
        self.program["rect"].value = (
            2.0 * x / W - 1.0,
            1.0 - 2.0 * (y + h) / H,
            2.0 * (x + w) / W - 1.0,
            1.0 - 2.0 * y / H,
        )
        self.vao.render(moderngl.TRIANGLE_STRIP, vertices=4)

    def poll(self) -> list[str]:
        """Pending key actions (quit, pause, snapshot, shadow, light)."""
        self.glfw.poll_events()
        keys, self.keys = self.keys, []
        if self.closed:
            keys.append("quit")
        return keys

    def set_title(self, text: str) -> None:
        self.glfw.set_window_title(self.handle, text)

    def close(self) -> None:
        for obj in (self.vao, self.program, self.frame, self.overlay):
            obj.release()
        self.glfw.destroy_window(self.handle)
        self.glfw.terminate()


def run_live(
    scene,
    camera="0",
    fisheye_camera=None,
    max_frames: int | None = None,
    record=None,
    poses_path=None,
    snapshot_dir=".",
    renderer: str = "gl",
    compositor_options: dict | None = None,
) -> dict:
    """Run the live loop until the window closes, q/Esc, the source ends or ``max_frames``.

    camera, fisheye_camera : device index, video file, image folder, URL or pipeline
    record : write the composite as an mp4 here (encoded on its own thread)
    poses_path : write the per-frame records as JSON here
    compositor_options : ``prtar.ar.compose.Compositor`` keywords (e.g. ``max_components``)
    Returns the session summary (frames, fps, median stage timings, snapshots written).
    """
    source = FrameSource(camera)  # a bad camera fails here, before any window or loading
    reader = ThreadedSource(source)
    window = session = None
    snapshots: list[str] = []
    try:
        frames = iter(reader)
        first = next(frames, None)
        if first is None:
            raise PrtarError("the camera gives no frames", source.name)
        h, w = first[2].shape[:2]
        # the window at once, saying it is starting, before the seconds of loading below
        window = Window(w, h, "prtar live - starting…")
        starting = starting_image(first[2])
        for _ in range(2):  # twice: the first swap can come before the window is mapped
            window.show(starting, text="starting: scene, asset, light, GL")
            window.poll()
        session = ARSession(
            scene,
            fisheye_camera,
            renderer,
            ctx=window.ctx,
            diffuse="auto",
            compositor_options=compositor_options,
        )
        session.start(w, h)
        session.make_compositor()  # GL start-up now, on the window's context
        sink = ThreadedWriter(record, source.fps) if record is not None else None
        if sink is not None:
            sink.__enter__()
        start = last_title = time.perf_counter()
        count, paused, item, text = 0, False, first, ""
        resumed = False  # the overlay's "paused" is to be replaced at once
        step = None  # the frame shown (``ARSession.step``)
        still = False  # the paused frame's still is to be drawn
        latency = []
        try:
            while item is not None:
                snapshot = False
                for key in window.poll():
                    if key == "quit":
                        item = None
                    elif key == "pause":
                        paused = still = not paused
                        resumed = not paused
                    elif key == "shadow":
                        session.shadow = not session.shadow
                        still = paused
                    elif key == "light":
                        session.light_updates = not session.light_updates
                    elif key == "snapshot":
                        snapshot = True
                if item is None:
                    break
                if paused and step is not None:
                    overlay = paused_text(text)
                    if still and step.image is None:
                        # drawn in GL: the paused frame once more as prtar render draws it
                        t0 = time.perf_counter()
                        session.draw_still(step)
                        seconds = time.perf_counter() - t0
                        window.set_title(
                            f"prtar live - paused: still, anti-aliased with refinement "
                            f"({seconds:.2f} s) - {overlay}"
                        )
                    elif still:
                        window.set_title(f"prtar live - paused - {overlay}")
                    still = False
                    shot = window.show(*_shown(session, step), text=overlay, snapshot=snapshot)
                    _save_snapshot(shot, snapshot_dir, snapshots)
                    time.sleep(0.02)
                    continue
                i, t, rgb, decode_s = item
                arrived = time.perf_counter()
                step = session.step(i, t, rgb, decode_s, read_back=False)
                if sink is not None:
                    t0 = time.perf_counter()
                    sink.write(session.read(step))
                    step.timing["sink"] = time.perf_counter() - t0
                now = time.perf_counter()
                if now - last_title > OVERLAY_PERIOD or count == 0 or resumed:
                    fps = count / max(now - start, 1e-9)
                    lat = 1e3 * _median(latency[-30:]) if latency else 0.0
                    status = step.result.status
                    text = f"{fps:5.1f} fps  {lat:5.1f} ms  frame {i}  marker {status}"
                    window.set_title(f"prtar live - {text}")
                    last_title, resumed = now, False
                shot = window.show(*_shown(session, step), text=text, snapshot=snapshot)
                _save_snapshot(shot, snapshot_dir, snapshots)
                latency.append(time.perf_counter() - arrived + decode_s)
                step.timing["loop"] = time.perf_counter() - arrived
                count += 1
                if max_frames is not None and count >= max_frames:
                    break
                item = next(frames, None)
        finally:
            if sink is not None:
                sink.__exit__(None, None, None)
        wall = time.perf_counter() - start
        if poses_path is not None:
            write_json(poses_path, session.records)
        summary = session.summary(wall)
        summary.pop("light")
        summary["snapshots"] = snapshots
        summary["latency_median_ms"] = round(1e3 * _median(latency), 2) if latency else None
        return summary
    finally:
        if session is not None:
            session.close()
        reader.close()
        if window is not None:
            window.close()


def _median(values) -> float:
    return float(statistics.median(values))


def _save_snapshot(shot, folder, snapshots: list) -> None:
    if shot is not None:
        path = Path(folder) / f"snapshot_{len(snapshots):03d}.png"
        write_image(path, shot)
        snapshots.append(str(path))


def _shown(session, step):
    """What :meth:`Window.show` draws for ``step``: its composite image, or the camera frame
    under the compositor's GL target and the box last drawn into it."""
    if step.image is not None:
        return step.image, None, None
    c = session.compositor
    return step.rgb, c.composite_texture, c.composite_box
