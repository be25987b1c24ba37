"""The GL composite pass against the numpy composite (``prtar.render.composite``)."""

import numpy as np
import pytest

from prtar.ar import compose, scene
from prtar.errors import PrtarError

from .conftest import SPHERE_RADIUS

# GL encodes sRGB with the exact formula and rounds to 8 bits; numpy goes through a
# 4096-level table: the two differ by at most one level (measured max 1)
MAX_LEVELS = 1


def _sphere(sequence, ar_inputs):
    """The AR fixture's scene and its sphere's Compositor arguments (asset, material, light,
    width, height, camera matrix)."""
    from prtar import visibility
    from prtar.ar.session import load_material
    from prtar.lighting.light import load

    d = ar_inputs[0]
    sc = scene.load(d / "scene.toml")
    asset = visibility.load(d / "sphere.prtar")
    light = load(d / "sky.light")
    return sc, (asset, load_material(sc, asset), light, *sequence.size, sequence.camera_matrix)


@pytest.mark.gl
def test_gl_composite_pass_matches_the_numpy_composite(sequence, ar_inputs):
    sc, args = _sphere(sequence, ar_inputs)
    exposure = np.array([0.9, 1.0, 1.2]) * sc.exposure  # per channel, like a measured one
    out = {}
    for gl_composite in (True, False):
        try:
            c = compose.Compositor(*args, 1.0, "gl", 4, gl_composite=gl_composite)
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        pose = sequence.marker_to_camera[0]
        out[gl_composite] = [
            c.frame(sequence.frames[0], pose, exposure, shadow).astype(int)
            for shadow in (True, False)
        ]
        c.release()
    for a, b in zip(out[True], out[False], strict=True):
        assert np.abs(a - b).max() <= MAX_LEVELS
    drawn = np.abs(out[True][0] - sequence.frames[0]).max(axis=2) > 30
    assert drawn.sum() > 500  # the sphere is there


@pytest.mark.gl
def test_a_tone_map_rolls_off_the_bright_object_alone_in_gl_as_in_numpy(sequence, ar_inputs):
    # the sphere exposed 8× brighter than the scene says: clipped it saturates; PBR Neutral
    # (--tonemap neutral) rolls its highlights off (short of 255 below a display-linear
    # 14), on the object only (the camera's pixels,
    # display-referred already, stay as they are); the GL pass and numpy agree on both
    sc, args = _sphere(sequence, ar_inputs)
    exposure = 8.0 * np.array([0.9, 1.0, 1.2]) * sc.exposure
    pose, frame = sequence.marker_to_camera[0], sequence.frames[0]
    out, alpha = {}, None
    for operator in ("clip", "neutral"):
        for gl_composite in (True, False):
            try:
                c = compose.Compositor(
                    *args, 1.0, "gl", 4, gl_composite=gl_composite, tonemap=operator
                )
            except PrtarError as exc:
                pytest.skip(f"no GL here: {exc}")
            out[operator, gl_composite] = c.frame(frame, pose, exposure).astype(int)
            if alpha is None:
                alpha = c.render(pose)["alpha"]
            c.release()
        assert np.abs(out[operator, True] - out[operator, False]).max() <= MAX_LEVELS, operator
    solid = alpha >= 1.0
    clipped = (out["clip", False][solid] >= 255).any(axis=-1).mean()
    rolled = (out["neutral", False][solid] >= 255).any(axis=-1).mean()
    # measured: 44 % of the solid sphere's pixels at 255 clipped, 0.06 % (its sharpest
    # highlight) with neutral
    assert clipped > 0.2 and rolled < 0.01, (clipped, rolled)
    for gl_composite in (True, False):
        away = out["clip", gl_composite][alpha == 0] - out["neutral", gl_composite][alpha == 0]
        assert not away.any()  # the frame (and the floor's shadow on it) unchanged
    with pytest.raises(PrtarError, match="tone-mapping operator"):
        compose.Compositor(*args, 1.0, "numpy", 1, tonemap="filmic")


def test_tone_object_is_the_operator_on_the_unpremultiplied_colour():
    from prtar.render import tone

    color = np.array([[[0.5, 0.25, 0.1], [0.0, 0.0, 0.0], [3.0, 1.0, 0.5]]])
    alpha = np.array([[0.5, 0.0, 1.0]])
    assert np.array_equal(compose.tone_object(color, alpha, 2.0, "clip"), np.float32(2 * color))
    got = compose.tone_object(color, alpha, 2.0, "neutral")
    want = alpha[..., None] * tone.neutral(2.0 * color / np.maximum(alpha, 1e-9)[..., None])
    np.testing.assert_allclose(got, want, atol=1e-6)
    assert not got[0, 1].any()


#: FloorLookup's per-axis tables interpolated linearly against the exact piecewise-linear
#: index map, in grid cells (compose.FLOOR_AXIS_SAMPLES's promise; measured 1.9e-3)
AXIS_INDEX_TOL = 3e-3


def test_floor_axis_tables_follow_the_receivers_index_map():
    from prtar.render.shading import floor_grid_coords
    from prtar.visibility import floor_grid

    # the default receiver grid (128², extent 12, fine near the object) of a 13 cm object
    points, shape = floor_grid(np.array([[-0.05, -0.04, 0.0], [0.06, 0.05, 0.13]]))
    lo, hi, index = compose.floor_axis_tables(points, shape)
    n = len(index)
    rng = np.random.default_rng(5)
    at = np.zeros((4000, 3))
    at[:, :2] = lo + rng.random((4000, 2)) * (hi - lo)
    # reference: the reference renderer's own map (prtar.render.shading.floor_grid_coords)
    exact = floor_grid_coords(at, points, shape)
    t = (at[:, :2] - lo) / (hi - lo) * (n - 1)
    got = np.stack([np.interp(t[:, k], np.arange(n), index[:, k]) for k in (0, 1)], axis=1)
    assert np.abs(got - exact).max() < AXIS_INDEX_TOL
    assert exact.min() >= 0 and exact.max() <= shape[0] - 1


def test_pixel_to_floor_inverts_the_projection():
    # reference: a floor point projected with K [R | t] comes back from its pixel
    from prtar.ar.pose import pose_matrix

    k = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    world_to_camera = pose_matrix(np.array([2.2, 0.1, 0.3]), np.array([0.02, -0.01, 0.5]))
    x = np.array([0.03, -0.04, 0.0, 1.0])
    c = world_to_camera @ x
    uv = (k @ c[:3])[:2] / c[2]
    h = compose.FloorLookup.pixel_to_floor(k, world_to_camera) @ np.array([*uv, 1.0])
    assert h[2] > 0  # in front of the camera
    np.testing.assert_allclose(h[:2] / h[2], x[:2], atol=1e-9)


@pytest.mark.gl
def test_coloured_light_casts_a_coloured_shadow_in_the_composite(sequence, ar_inputs):
    # a blue sky and a warm sun: the sun's shadow on the floor keeps the sky's blue, so the
    # background is darkened more in red than in blue there — by the renderer's own RGB floor
    # ratio (prtar.render.shading.floor_ratio_grid), in the GL composite pass and the numpy one
    import trimesh

    from prtar import visibility
    from prtar.ar.session import load_material
    from prtar.lighting import prefilter
    from prtar.lighting.light import Light
    from prtar.render import reference
    from prtar.sg import SGArray, evaluate, grids

    sc = scene.load(ar_inputs[0] / "scene.toml")
    # the AR fixture's sphere, with receivers reaching past its shadow (default extent)
    ico = trimesh.creation.icosphere(subdivisions=2, radius=SPHERE_RADIUS)
    mesh = visibility.Mesh(
        np.asarray(ico.vertices) + [0, 0, SPHERE_RADIUS],
        np.asarray(ico.faces),
        np.asarray(ico.vertices) / SPHERE_RADIUS,
    )
    asset = visibility.precompute(mesh, resolution=8, floor_resolution=32, progress=False)
    sun = np.array([0.75, 0.35, 0.56]) / np.linalg.norm([0.75, 0.35, 0.56])
    lobes = SGArray([[0, 0, 1.0], sun], [1.0, 100.0], [[0.05, 0.2, 1.5], [80, 30, 3]])
    # a map fine enough to hold the sun (the floor ratio integrates the map, not the lobes)
    dirs = grids.equirect_directions(128, 256).reshape(-1, 3)
    sky = evaluate(dirs, lobes.axes, lobes.sharpness, lobes.amplitude).reshape(128, 256, 3)
    light = Light(lobes, prefilter.prefilter(sky.astype(np.float32)), environment=sky)
    grey = np.full_like(sequence.frames[0], 160)
    pose = sequence.marker_to_camera[0]
    for gl_composite in (True, False):
        try:
            c = compose.Compositor(
                asset, load_material(sc, asset), light, *sequence.size,
                sequence.camera_matrix, 1.0, "gl", 4, gl_composite=gl_composite,
            )  # fmt: skip
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        out = c.frame(grey, pose, np.ones(3), True)
        off_object = c.render(pose)["alpha"] == 0
        c_camera = c._camera(pose)
        c.release()
        ratio = compose.srgb8_to_linear(out) / compose.srgb8_to_linear(grey)
        shadow = off_object & (ratio.mean(-1) < 0.8)
        assert shadow.sum() > 50, "the sun must cast a shadow on the floor"
        red, blue = ratio[shadow][:, 0].mean(), ratio[shadow][:, 2].mean()
        # the renderer's own RGB ratio there (numpy reference, same camera)
        ref = reference.render(asset, light, load_material(sc, asset), c_camera, samples=1)
        expected = ref["floor_ratio"][shadow].mean(0)
        # 8-bit output over a shadow the numpy reference samples at pixel centres too
        np.testing.assert_allclose([red, blue], expected[[0, 2]], atol=0.03)
        assert blue > red + 0.1, (gl_composite, red, blue)


@pytest.mark.gl
def test_a_still_frame_is_the_renderers_defaults_composited(sequence, ar_inputs):
    # reference: a compositor whose renderer has GLRenderer's own defaults (prtar render's:
    # anti-aliased with the adaptive supersampling, per-pixel diffuse, every component) —
    # settings.STILL instead of the camera-rate preset — drawing the same frame
    from prtar.render import settings
    from prtar.render.gl.renderer import is_software

    sc, args = _sphere(sequence, ar_inputs)
    try:
        live = compose.Compositor(*args, sc.exposure, "gl", 4, diffuse="auto")
    except PrtarError as exc:
        pytest.skip(f"no GL here: {exc}")
    full = compose.Compositor(*args, sc.exposure, "gl", 4, ctx=live._gl.ctx, preset=settings.STILL)
    frame, pose = sequence.frames[0], sequence.marker_to_camera[0]
    live.draw(frame, pose, still=True)
    still = live.read(frame).astype(int)
    full.draw(frame, pose)
    expected = full.read(frame).astype(int)
    live.draw(frame, pose)
    fast = live.read(frame).astype(int)
    software = is_software(live._gl.ctx)
    full.release()
    live.release()
    assert np.array_equal(still, expected)
    if software:  # the camera-rate frame differs (on a GPU the two settings can agree)
        assert np.abs(fast - expected).max() > 10


@pytest.mark.gl
@pytest.mark.parametrize("distortion", [None, [-0.2, 0.05, 0.0, 0.0, 0.0]])
def test_a_bounded_frame_owes_nothing_to_earlier_frames(sequence, ar_inputs, distortion):
    # reference: the same compositor unbounded (it clears, draws and composites the whole
    # frame every time). The bounded one draws only inside the object's box, and outside it
    # its targets hold an earlier frame's object: the composite must not read them. The
    # poses jump by the sphere's radius, so that each new box's edge runs through where the
    # last frame's sphere was (as when a lost marker's object stood still while the video
    # moved on, and a 1-pixel line of the old object showed at the new box's edge)
    sc, args = _sphere(sequence, ar_inputs)
    start = sequence.marker_to_camera[0]
    poses = []
    for shift in ([-1, 0], [0, -1], [1, 0], [0, 1], [-0.7, 0.7]):
        moved = start.copy()
        moved[:2, 3] += SPHERE_RADIUS * np.asarray(shift)  # camera frame, metres
        poses += [start, moved]
    frame = sequence.frames[0]
    out = {}
    for bounded in (True, False):
        try:
            c = compose.Compositor(*args, sc.exposure, "gl", 4, bounded=bounded,
                                   distortion=distortion)  # fmt: skip
        except PrtarError as exc:
            pytest.skip(f"no GL here: {exc}")
        out[bounded] = [c.frame(frame, p).astype(int) for p in poses]
        c.release()
    for i, (a, b) in enumerate(zip(out[True], out[False], strict=True)):
        diff = np.abs(a - b).max(axis=2)
        assert diff.max() <= MAX_LEVELS, (i, np.argwhere(diff > MAX_LEVELS)[:5].tolist())
