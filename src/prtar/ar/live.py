"""``prtar live``: the composite in a window, from a camera, as frames arrive.

The user camera (``cv2.VideoCapture(index)``) feeds the tracker; the object is rendered by
``prtar.render.gl.GLRenderer`` on the *window's* OpenGL context (glfw) and composited on
the CPU in linear light (``prtar.ar.compose``); the result is drawn as a texture. The window
title shows the frame rate and the tracking state. A fisheye camera (``--fisheye-camera``)
updates the light as its frames arrive (warm-started SG fit, ``LightFeed``).
Esc or q closes the window.
"""

from __future__ import annotations

import time

import numpy as np

from prtar.errors import PrtarError

_VERTEX = """
#version 330
in vec2 pos;
out vec2 uv;
void main() { uv = vec2(0.5 * (pos.x + 1.0), 0.5 * (1.0 - pos.y)); gl_Position = vec4(pos, 0, 1); }
"""
_FRAGMENT = """
#version 330
uniform sampler2D frame;
in vec2 uv;
out vec4 color;
void main() { color = vec4(texture(frame, uv).rgb, 1.0); }
"""


def open_window(width: int, height: int, title: str):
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
    window = glfw.create_window(width, height, title, None, None)
    if not window:
        glfw.terminate()
        raise PrtarError("cannot open a window (no OpenGL 3.3 context on this display)")
    glfw.make_context_current(window)
    glfw.swap_interval(0)
    return glfw, window


def run_live(scene, camera: int = 0, fisheye_camera: int | None = None, max_frames=None):
    """Run the live loop until the window closes (or ``max_frames``). Returns mean fps."""
    import moderngl

    from prtar import visibility
    from prtar.ar import calibration
    from prtar.ar.compose import Compositor
    from prtar.ar.lightsource import LightFeed, build_light, fisheye_environment
    from prtar.ar.pose import MarkerTracker
    from prtar.ar.video import FrameSource, load_material

    if scene.calibration is None or scene.asset is None:
        raise PrtarError("the scene needs [camera] calibration and [asset] path", scene.path)
    source = FrameSource(int(camera))  # PrtarError "camera N not found" first, before a window
    first = source.read()
    h, w = first.shape[:2]
    calib = calibration.load(scene.calibration).scaled_to(w, h)
    asset = visibility.load(scene.asset)
    material = load_material(scene, asset)
    if fisheye_camera is not None:
        from prtar.ar.compose import srgb8_to_linear
        from prtar.lighting.light import from_environment

        feed = FrameSource(int(fisheye_camera))
        env = fisheye_environment(srgb8_to_linear(feed.read()), scene)
        light = from_environment(env, lobes=scene.light.lobes)
        feed = LightFeed(feed, scene, light, every=15)
    else:
        light, feed = build_light(scene)
        if feed is not None:
            feed.every = 15
    glfw, window = open_window(w, h, "prtar live")
    ctx = moderngl.create_context()
    tracker = MarkerTracker(
        scene.target, calib.camera_matrix, calib.distortion, scene.refinement, scene.hold_frames
    )
    # Real time first: per-vertex diffuse on a software rasteriser (GLRenderer's "auto").
    compositor = Compositor(
        asset,
        material,
        light,
        w,
        h,
        calib.camera_matrix,
        scene.exposure,
        "gl",
        ctx=ctx,
        diffuse="auto",
    )
    program = ctx.program(vertex_shader=_VERTEX, fragment_shader=_FRAGMENT)
    quad = ctx.buffer(np.array([-1, -1, 1, -1, -1, 1, 1, 1], np.float32).tobytes())
    vao = ctx.vertex_array(program, [(quad, "2f", "pos")])
    texture = ctx.texture((w, h), 3)
    frames, start, last = 0, time.perf_counter(), time.perf_counter()
    rgb = first
    try:
        while not glfw.window_should_close(window):
            if rgb is None:
                break
            now = time.perf_counter()
            r = tracker.update(rgb, now - start)
            if feed is not None:
                new = feed.step()
                if new is not None:
                    compositor.update_light(new)
            pose = None if r.marker_to_camera is None else scene.local_to_camera(r.marker_to_camera)
            out = compositor.frame(rgb, pose)
            ctx.screen.use()
            fw, fh = glfw.get_framebuffer_size(window)
            ctx.viewport = (0, 0, fw, fh)
            texture.write(np.ascontiguousarray(out).tobytes())
            texture.use(0)
            vao.render(moderngl.TRIANGLE_STRIP)
            glfw.swap_buffers(window)
            glfw.poll_events()
            for key in (glfw.KEY_ESCAPE, glfw.KEY_Q):
                if glfw.get_key(window, key) == glfw.PRESS:
                    glfw.set_window_should_close(window, True)
            frames += 1
            if now - last > 0.5:
                fps = frames / (now - start)
                glfw.set_window_title(window, f"prtar live — {fps:.1f} fps — marker {r.status}")
                last = now
            if max_frames is not None and frames >= max_frames:
                break
            rgb = source.read()
    finally:
        compositor.release()
        source.close()
        glfw.destroy_window(window)
        glfw.terminate()
    return frames / max(time.perf_counter() - start, 1e-9)
