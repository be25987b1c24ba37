"""``prtar view ASSET --light LIGHT``: an interactive window (glfw) with the real-time renderer.

Drag with the left mouse button to orbit, scroll to move closer or farther; the title shows
frames per second. Parses options and calls ``prtar.render.gl.GLRenderer`` with the window's
OpenGL context; where no display exists it says so on one line.
"""

from __future__ import annotations

import os
import sys

from prtar.cli._common import add_asset_and_light, add_command, add_material, add_size, finite
from prtar.errors import PrtarError

#: SSDF components ``prtar view`` draws on a software rasteriser (llvmpipe), as a frame
#: budget: at K = 48 (the precompute's default on the sample models) the view's frame costs
#: twice the CPU of K = 12 (docs/benchmarks.md, "Real-time renderer").
SOFTWARE_COMPONENTS = 24


def register(sub) -> None:
    p = add_command(
        sub,
        "view",
        help="look at an asset in a light interactively (orbit with the mouse, fps shown)",
        description=(
            "Open a window showing ASSET (from `prtar precompute`) lit by LIGHT with the "
            "real-time OpenGL renderer, over a grey floor that receives its shadow. Drag to "
            "orbit, scroll to zoom, Esc or Q to quit. Needs a display."
        ),
    )
    add_asset_and_light(p)
    add_material(
        p, "material for every part (default: each part's own glTF material), as in `prtar render`"
    )
    add_size(p, "960x720", "window")
    p.add_argument("--fov", type=float, default=40.0, help="vertical field of view (degrees)")
    p.add_argument(
        "--samples",
        type=int,
        default=None,
        help="MSAA samples (default: 4 on a GPU, 0 on a software rasteriser such as llvmpipe)",
    )
    p.add_argument(
        "--diffuse",
        choices=("auto", "pixel", "vertex"),
        default="auto",
        help="diffuse transfer per pixel (exact) or per vertex (fast); auto: per vertex on a "
        "software rasteriser",
    )
    p.add_argument(
        "--max-components",
        type=int,
        default=None,
        help=f"draw only the first K SSDF PCA components (default: {SOFTWARE_COMPONENTS} on a "
        "software rasteriser, all on a GPU)",
    )
    p.add_argument("--exposure", type=float, default=0.0, help="exposure in stops")
    p.add_argument(
        "--background", default="0.5", metavar="GREY", help="floor/background grey (linear)"
    )
    p.add_argument(
        "--frames", type=int, default=0, help="quit after this many frames (0: run until closed)"
    )
    p.set_defaults(func=run)


def _open_window(width: int, height: int):
    """A glfw window with an OpenGL 3.3 core context, or PrtarError on one line."""
    try:
        import glfw
    except ImportError:
        raise PrtarError("prtar view needs glfw: pip install glfw") from None
    errors: list[str] = []
    glfw.set_error_callback(lambda code, text: errors.append(text.decode(errors="replace")))
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        if sys.platform.startswith("linux"):
            raise PrtarError(
                "no display to open a window on (DISPLAY and WAYLAND_DISPLAY are unset); "
                "use `prtar render` for pictures without one"
            )
    if not glfw.init():
        why = errors[-1] if errors else "glfw could not initialise"
        raise PrtarError(f"cannot open a window: {why}")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
    window = glfw.create_window(width, height, "prtar view", None, None)
    if not window:
        why = errors[-1] if errors else "no OpenGL 3.3 context"
        glfw.terminate()
        raise PrtarError(f"cannot open a window: {why}")
    glfw.make_context_current(window)
    glfw.swap_interval(0)
    return glfw, window


def run(args) -> int:
    import time

    from prtar.cli._common import (
        asset_material,
        check_exposure,
        check_fov,
        frame_object,
        load_asset,
        load_light,
        parse_material,
        parse_size,
    )

    width, height = parse_size(args.size)
    check_fov(args.fov)
    check_exposure(args.exposure)
    if args.frames < 0:
        raise PrtarError(f"--frames must be ≥ 0, got {args.frames}")
    try:
        background = finite(float(args.background), "--background", 0.0, low_open=False)
    except ValueError:
        raise PrtarError(f"--background must be a number, got {args.background!r}") from None
    if args.samples is not None and not 0 <= args.samples <= 16:
        raise PrtarError(f"--samples must be in 0..16, got {args.samples}")
    asset = load_asset(args.asset)  # bad files are reported before a window opens
    light = load_light(args.light)
    material = asset_material(asset, parse_material(args.material))
    glfw, window = _open_window(width, height)
    try:
        import moderngl
        import numpy as np

        from prtar.render.camera import Camera
        from prtar.render.gl import GLRenderer

        ctx = moderngl.create_context(require=330)
        software = any(
            k in ctx.info.get("GL_RENDERER", "").lower() for k in ("llvmpipe", "softpipe")
        )
        samples = args.samples if args.samples is not None else (0 if software else 4)
        components = args.max_components
        if components is None and software:
            components = SOFTWARE_COMPONENTS
        renderer = GLRenderer(
            asset,
            light,
            material,
            width,
            height,
            samples=samples,
            ctx=ctx,
            diffuse=args.diffuse,
            max_components=components,
        )
        diffuse = renderer.diffuse
        framing = frame_object(asset, 30.0, 25.0, None, width, height, args.fov)
        eye = framing.centre  # the framing orbit camera sits at the right distance
        lo = np.asarray(asset.vertices).min(axis=0)
        hi = np.asarray(asset.vertices).max(axis=0)
        centre = (lo + hi) / 2
        state = {
            "az": 30.0,
            "el": 25.0,
            "dist": float(np.linalg.norm(eye - centre)),
            "drag": None,
        }

        def on_button(win, button, action, mods):
            if button == glfw.MOUSE_BUTTON_LEFT:
                state["drag"] = glfw.get_cursor_pos(win) if action == glfw.PRESS else None

        def on_move(win, x, y):
            if state["drag"] is not None:
                x0, y0 = state["drag"]
                state["az"] -= 0.4 * (x - x0)
                state["el"] = float(np.clip(state["el"] + 0.4 * (y - y0), -5.0, 89.0))
                state["drag"] = (x, y)

        def on_scroll(win, dx, dy):
            state["dist"] *= 0.9**dy

        def on_key(win, key, scancode, action, mods):
            if action == glfw.PRESS and key in (glfw.KEY_ESCAPE, glfw.KEY_Q):
                glfw.set_window_should_close(win, True)

        glfw.set_mouse_button_callback(window, on_button)
        glfw.set_cursor_pos_callback(window, on_move)
        glfw.set_scroll_callback(window, on_scroll)
        glfw.set_key_callback(window, on_key)

        frames, shown, last = 0, 0, time.perf_counter()
        while not glfw.window_should_close(window):
            camera = Camera.orbit(
                state["az"], state["el"], state["dist"], centre, width, height, args.fov
            )
            renderer.draw(camera)
            screen = ctx.detect_framebuffer()
            screen.use()
            fw, fh = glfw.get_framebuffer_size(window)
            renderer.display(
                (0, 0, fw, fh), background=(background,) * 3, exposure=2.0**args.exposure
            )
            glfw.swap_buffers(window)
            glfw.poll_events()
            frames += 1
            now = time.perf_counter()
            if now - last >= 0.5:
                fps = (frames - shown) / (now - last)
                glfw.set_window_title(
                    window,
                    f"prtar view — {fps:.1f} fps — {width}×{height}, MSAA {samples}, "
                    f"diffuse per {diffuse}",
                )
                shown, last = frames, now
            if args.frames and frames >= args.frames:
                break
        renderer.release()
    finally:
        glfw.terminate()
    return 0
