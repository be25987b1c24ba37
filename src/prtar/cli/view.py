"""``prtar view ASSET --light LIGHT``: an interactive window (glfw) with the real-time renderer.

Drag with the left mouse button to orbit, scroll to move closer or farther; the title shows
frames per second. Parses options and calls ``prtar.render.gl.GLRenderer`` with the window's
OpenGL context; where no display exists it says so on one line.

While the view moves it draws with the renderer's interactive settings (on a software
rasteriser: no anti-aliasing, per-vertex diffuse, fewer SSDF components). Once it has rested
for ``--still`` seconds it draws the view once more as ``prtar render`` would (4-sample
coverage anti-aliasing with the adaptive supersampling, per-pixel diffuse, every component)
and keeps that still on screen, drawing nothing more, until the next input.
"""

from __future__ import annotations

import os
import sys
import time

import moderngl

from prtar.cli._common import (
    bounces,
    check_fov,
    finite,
    floor_albedo,
    parse_size,
)
from prtar.cli._load import asset_material, load_asset, load_light, parse_material
from prtar.cli.render import auto_exposure, exposure_line, parse_exposure
from prtar.errors import PrtarError
from prtar.render import settings
from prtar.render.camera import Camera
from prtar.render.gl import GLRenderer
from prtar.render.picture import orbit_target

#: what the window title says the still frame is
STILL_DESCRIPTION = "anti-aliased with refinement, diffuse per pixel"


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
    width, height = parse_size(args.size)
    check_fov(args.fov)

    exposure = parse_exposure(args.exposure)
    gathered = bounces(args.bounces)
    if args.frames < 0:
        raise PrtarError(f"--frames must be ≥ 0, got {args.frames}")
    try:
        background = finite(float(args.background), "--background-grey", 0.0, low_open=False)
    except ValueError:
        raise PrtarError(f"--background-grey must be a number, got {args.background!r}") from None
    albedo = floor_albedo(args.floor_albedo, min(background, 1.0))
    if args.samples is not None and not 0 <= args.samples <= 16:
        raise PrtarError(f"--aa-samples must be in 0..16, got {args.samples}")
    still_after = finite(args.still, "--still", 0.0, low_open=False)
    asset = load_asset(args.asset)  # bad files are reported before a window opens
    light = load_light(args.light)
    material = asset_material(asset, parse_material(args.material))
    glfw, window = _open_window(width, height)
    try:
        ctx = moderngl.create_context(require=330)
        if exposure is None:  # metered in the window's context (a second one may not open)
            exposure = auto_exposure(
                asset, light, material, ctx=ctx, floor_albedo=albedo, bounces=gathered
            )
            print(exposure_line(f"{exposure:+.2f}", False), file=sys.stderr)
        # the floor grey is a display grey: the exposure moves the object, not it
        floor_grey = background * 2.0**-exposure
        preset = settings.interactive(settings.Device.of_context(ctx))
        given = {
            "samples": args.samples,
            "max_components": args.max_components,
            "diffuse": args.diffuse,
            "bounces": gathered,
        }
        preset = preset.replace(**{k: v for k, v in given.items() if v is not None})
        components = preset.shading.max_components
        renderer = GLRenderer(
            asset, light, material, width, height, ctx=ctx,
            shading=preset.shading, sampling=preset.sampling, floor_albedo=albedo,
        )  # fmt: skip
        samples = renderer.samples
        diffuse = renderer.diffuse
        view = Orbit.framing(asset, width, height, args.fov)
        stills = StillFrames(
            lambda: GLRenderer(
                asset,
                light,
                material,
                width,
                height,
                ctx=ctx,
                floor_albedo=albedo,
                bounces=gathered,
            ),  # fmt: skip
            renderer,
            components,
            still_after,
        )
        glfw.set_mouse_button_callback(window, view.on_button)
        glfw.set_cursor_pos_callback(window, view.on_move)
        glfw.set_scroll_callback(window, view.on_scroll)

        def on_key(win, key, scancode, action, mods):
            if action == glfw.PRESS and key in (glfw.KEY_ESCAPE, glfw.KEY_Q):
                glfw.set_window_should_close(win, True)

        glfw.set_key_callback(window, on_key)
        glfw.set_window_refresh_callback(window, lambda win: stills.expose())

        def show(drawn) -> None:
            ctx.screen.use()  # the window's (detect_framebuffer would find the renderer's)
            fw, fh = glfw.get_framebuffer_size(window)
            drawn.display_pass.operator = args.tonemap
            drawn.display((0, 0, fw, fh), background=(floor_grey,) * 3, exposure=2.0**exposure)
            glfw.swap_buffers(window)

        frames, shown, last = 0, 0, time.perf_counter()
        while not glfw.window_should_close(window):
            camera = view.camera(width, height, args.fov)
            now = time.perf_counter()
            step = stills.step(camera, glfw.get_framebuffer_size(window), now)
            if step == "rest":  # the still is on screen: nothing to draw until an input
                if args.frames:  # a bounded run ends here: no frame comes without an input
                    break
                if stills.exposed:
                    show(stills.drawn)
                    stills.exposed = False
                glfw.wait_events_timeout(0.1)
                continue
            t0 = time.perf_counter()
            stills.drawn.draw(camera)
            show(stills.drawn)
            glfw.poll_events()
            frames += 1
            now = time.perf_counter()
            if step == "still":
                glfw.set_window_title(
                    window,
                    f"prtar view — still ({STILL_DESCRIPTION}, {now - t0:.2f} s) — "
                    f"{width}×{height}",
                )
                shown, last = frames, now
            elif now - last >= 0.5:
                fps = (frames - shown) / (now - last)
                glfw.set_window_title(
                    window,
                    f"prtar view — {fps:.1f} fps — {width}×{height}, MSAA {samples}, "
                    f"diffuse per {diffuse}",
                )
                shown, last = frames, now
            if args.frames and frames >= args.frames:
                break
        stills.release()
        renderer.release()
    finally:
        glfw.terminate()
    return 0


class Orbit:
    """The view's orbit camera, moved by the mouse (drag: azimuth and elevation; scroll:
    distance). Angles in degrees, distance in metres, around ``centre (3,)``."""

    def __init__(self, centre, azimuth: float, elevation: float, distance: float):
        self.centre, self.azimuth, self.elevation = centre, azimuth, elevation
        self.distance, self.drag = distance, None

    @classmethod
    def framing(cls, asset, width: int, height: int, fov: float) -> Orbit:
        """Where ``prtar render`` looks from by default (orbit:30,25, the object framed)."""
        centre, distance = orbit_target(asset, width, height, fov)
        return cls(centre, 30.0, 25.0, distance)

    def camera(self, width: int, height: int, fov: float):
        return Camera.orbit(
            self.azimuth, self.elevation, self.distance, self.centre, width, height, fov
        )

    def on_button(self, win, button, action, mods) -> None:
        import glfw

        if button == glfw.MOUSE_BUTTON_LEFT:
            self.drag = glfw.get_cursor_pos(win) if action == glfw.PRESS else None

    def on_move(self, win, x, y) -> None:
        if self.drag is not None:
            x0, y0 = self.drag
            self.azimuth -= 0.4 * (x - x0)
            self.elevation = min(max(self.elevation + 0.4 * (y - y0), -5.0), 89.0)
            self.drag = (x, y)

    def on_scroll(self, win, dx, dy) -> None:
        self.distance *= 0.9**dy


class StillFrames:
    """When to draw the still frame, and with which renderer.

    make_still : () → the still's GLRenderer (its defaults: ``prtar render``'s settings), made
    at the first rest — unless the interactive renderer already anti-aliases and refines
    with per-pixel diffuse and every component, as on a GPU: it is then the still's too,
    and resting only stops the redraws;  components : the interactive renderer's component
    budget (None: all);  rest_s : seconds of an unchanged camera before the still (0: never)
    """

    def __init__(self, make_still, renderer, components: int | None, rest_s: float):
        self.renderer, self.rest_s = renderer, float(rest_s)
        self._make = make_still
        self._still = None
        same = renderer.antialias != "none" and renderer.refine > 0
        same = same and renderer.diffuse == "pixel" and components is None
        self._own = not same  # the still needs a renderer of its own
        self.drawn = renderer  #: the renderer whose frame is (to be) on screen
        self.exposed = False  #: the window asked for a redraw while the still was shown
        self._key, self._since, self._resting = None, 0.0, False

    def expose(self) -> None:
        self.exposed = True

    def step(self, camera, window_size, now: float) -> str:
        """ "move" (draw with the interactive renderer), "still" (draw the still now) or
        "rest" (the still is shown: draw nothing) for this ``camera`` at time ``now``."""
        key = (camera.world_to_camera.tobytes(), tuple(window_size))
        if key != self._key:
            self._key, self._since, self._resting = key, now, False
        if self._resting:
            return "rest"
        if self.rest_s > 0 and now - self._since >= self.rest_s:
            if self._own and self._still is None:
                self._still = self._make()
            self.drawn = self._still if self._own else self.renderer
            self._resting = True
            return "still" if self._own else "rest"
        self.drawn = self.renderer
        return "move"

    def release(self) -> None:
        if self._still is not None:
            self._still.release()
