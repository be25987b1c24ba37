import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.materials import texture as tx

EXACT = 1e-12


@pytest.fixture
def tex():
    # 2 rows × 3 columns, one channel: value = 10·row + col (row 0 is the top of the image).
    return np.array([[0.0, 1.0, 2.0], [10.0, 11.0, 12.0]])[..., None]


def test_texel_centres_return_texels(tex):
    # reference: glTF uv convention, texel (i, j) centre at ((j+½)/w, (i+½)/h)
    i, j = np.meshgrid(np.arange(2), np.arange(3), indexing="ij")
    uv = np.stack([(j.ravel() + 0.5) / 3, (i.ravel() + 0.5) / 2], 1)
    assert np.allclose(tx.sample_texture(tex, uv)[:, 0], tex[i.ravel(), j.ravel(), 0], atol=EXACT)


def test_bilinear_between_texels_and_wrap(tex):
    # reference: hand-computed averages of neighbouring texels
    uv = np.array(
        [
            [1 / 3, 0.25],  # between columns 0 and 1 of the top row → 0.5
            [2 / 3, 0.5],  # between texels (0,1),(0,2),(1,1),(1,2) → (1 + 2 + 11 + 12)/4
            [0.0, 0.25],  # u = 0 blends the last and first columns: (2 + 0)/2 = 1
            [0.5, 0.0],  # v = 0 blends the top row with the bottom row (wrap): (1 + 11)/2 = 6
            [1 / 6 + 1.0, 0.25 - 3.0],  # whole-number shifts wrap back to texel (0, 0)
        ]
    )
    expected = [0.5, 6.5, 1.0, 6.0, 0.0]
    assert np.allclose(tx.sample_texture(tex, uv)[:, 0], expected, atol=1e-9)


def _gl_texel(i: int, size: int, mode: int) -> int:
    """OpenGL 4.6 core, table 8.20, written out for one integer texel coordinate."""
    if mode == tx.REPEAT:
        return i % size
    if mode == tx.CLAMP_TO_EDGE:
        return min(max(i, 0), size - 1)

    def mirror(a):
        return a if a >= 0 else -(1 + a)

    return (size - 1) - mirror((i % (2 * size)) - size)  # MIRRORED_REPEAT


def _gl_lookup(tex, u, v, wrap_s, wrap_t, nearest):
    """OpenGL 4.6 core §8.14.2 for one (u, v), texel by texel: NEAREST takes texel
    (wrap(⌊v·h⌋), wrap(⌊u·w⌋)); LINEAR weights i0 = wrap(⌊v·h − ½⌋), i1 = wrap(⌊v·h − ½⌋ + 1)
    (and j the same along u) by α = frac(u·w − ½), β = frac(v·h − ½)."""
    import math

    h, w = tex.shape[:2]
    x, y = u * w, v * h
    if nearest:
        return tex[_gl_texel(math.floor(y), h, wrap_t), _gl_texel(math.floor(x), w, wrap_s)]
    j, i = math.floor(x - 0.5), math.floor(y - 0.5)
    alpha, beta = x - 0.5 - j, y - 0.5 - i
    j0, j1 = _gl_texel(j, w, wrap_s), _gl_texel(j + 1, w, wrap_s)
    i0, i1 = _gl_texel(i, h, wrap_t), _gl_texel(i + 1, h, wrap_t)
    return (
        (1 - alpha) * (1 - beta) * tex[i0, j0]
        + alpha * (1 - beta) * tex[i0, j1]
        + (1 - alpha) * beta * tex[i1, j0]
        + alpha * beta * tex[i1, j1]
    )


WRAPS = (tx.REPEAT, tx.CLAMP_TO_EDGE, tx.MIRRORED_REPEAT)


@pytest.mark.parametrize("nearest", [False, True])
@pytest.mark.parametrize("wrap_t", WRAPS)
@pytest.mark.parametrize("wrap_s", WRAPS)
def test_every_wrap_mode_and_filter_is_opengls_formula(tex, wrap_s, wrap_t, nearest):
    # reference: the GL spec's texel selection written out above, point by point, at uvs
    # from −2.6 to 3.6 (three periods either side) and at the texel centres and edges
    rng = np.random.default_rng(int(wrap_s + 3 * wrap_t + nearest))
    uv = np.concatenate(
        [
            rng.uniform(-2.6, 3.6, (300, 2)),
            np.stack(np.meshgrid(np.arange(-7, 20) / 6, np.arange(-5, 14) / 4), -1).reshape(-1, 2)
            + 1e-3,
        ]
    )
    sampler = tx.Sampler(wrap_s, wrap_t, nearest)
    got = tx.sample_texture(tex, uv, sampler)[:, 0]
    expected = [_gl_lookup(tex, u, v, wrap_s, wrap_t, nearest)[0] for u, v in uv]
    np.testing.assert_allclose(got, expected, atol=1e-9)


def test_clamp_and_mirror_by_hand(tex):
    # reference: hand-picked texels of the 2 × 3 texture (value 10·row + col)
    clamp = tx.Sampler(tx.CLAMP_TO_EDGE, tx.CLAMP_TO_EDGE)
    mirror = tx.Sampler(tx.MIRRORED_REPEAT, tx.MIRRORED_REPEAT)
    uv = np.array([[0.0, 0.25], [1.0, 0.25], [-3.0, 9.0], [0.5, 0.0]])
    # u = 0 is the first column alone (REPEAT would blend in the last: 1.0); far outside,
    # the corner texel; v = 0 the top row alone
    np.testing.assert_allclose(tx.sample_texture(tex, uv, clamp)[:, 0], [0, 2, 10, 1], atol=EXACT)
    # mirrored: u = 1 + 1/6 is u = 5/6 (column 2), u = −1/6 is 1/6 (column 0), u = 2 + 1/2
    # the middle column again, v = −1/4 is v = 1/4 (row 0); at u = 1 both sides are column 2
    uv = np.array([[1 + 1 / 6, 0.25], [-1 / 6, 0.25], [2.5, -0.25], [1.0, 0.75]])
    np.testing.assert_allclose(tx.sample_texture(tex, uv, mirror)[:, 0], [2, 0, 1, 12], atol=EXACT)


def test_mirror_and_clamp_equal_a_repeat_of_the_mirrored_or_padded_texture(tex):
    # reference: MIRRORED_REPEAT is REPEAT of the texture followed by its mirror image (width
    # 2w, 2h, at uv / 2); CLAMP_TO_EDGE inside the edge-padded texture (np.pad "edge"), whose
    # border is far enough that nothing reaches it
    rng = np.random.default_rng(7)
    uv = rng.uniform(-1.9, 2.9, (500, 2))
    tiled = np.concatenate([tex, tex[::-1]], axis=0)
    tiled = np.concatenate([tiled, tiled[:, ::-1]], axis=1)
    for nearest in (False, True):
        mirror = tx.Sampler(tx.MIRRORED_REPEAT, tx.MIRRORED_REPEAT, nearest)
        np.testing.assert_allclose(
            tx.sample_texture(tex, uv, mirror),
            tx.sample_texture(tiled, uv / 2, tx.Sampler(nearest=nearest)),
            atol=1e-9,
        )
    pad = 20  # texels on each side: |uv| < 3 stays 3 texture widths (≤ 9 texels) inside
    padded = np.pad(tex, ((pad, pad), (pad, pad), (0, 0)), mode="edge")
    h, w = tex.shape[:2]
    inner = (uv * [w, h] + pad) / [w + 2 * pad, h + 2 * pad]
    clamp = tx.Sampler(tx.CLAMP_TO_EDGE, tx.CLAMP_TO_EDGE)
    np.testing.assert_allclose(
        tx.sample_texture(tex, uv, clamp), tx.sample_texture(padded, inner), atol=1e-9
    )


def test_samplers_from_gltf():
    # reference: glTF 2.0's sampler object (defaults REPEAT, REPEAT; minFilter is not read)
    assert tx.Sampler.from_gltf(None) == tx.Sampler() == tx.Sampler.from_gltf({})
    s = tx.Sampler.from_gltf({"wrapS": 33071, "wrapT": 33648, "magFilter": 9728, "minFilter": 1})
    assert s == tx.Sampler(tx.CLAMP_TO_EDGE, tx.MIRRORED_REPEAT, nearest=True)
    assert tx.Sampler.from_gltf(s.gltf()) == s
    assert s.gltf() == {"wrapS": 33071, "wrapT": 33648, "magFilter": 9728}
    for bad, word in (({"wrapS": 10496}, "wrap_s"), ({"magFilter": 9984}, "magFilter")):
        with pytest.raises(PrtarError, match=word):
            tx.Sampler.from_gltf(bad)
    with pytest.raises(PrtarError, match="sampler object"):
        tx.Sampler.from_gltf("clamp")


def test_srgb_round_trip_and_known_values():
    # reference: IEC 61966-2-1 (0.5 sRGB ≈ 0.21404 linear; 0.04045 is the knee)
    assert tx.srgb_to_linear(0.5) == pytest.approx(0.2140411, rel=1e-6)
    assert tx.srgb_to_linear(0.04045) == pytest.approx(0.04045 / 12.92, rel=1e-9)
    c = np.linspace(0, 1, 101)
    assert np.allclose(tx.linear_to_srgb(tx.srgb_to_linear(c)), c, atol=1e-9)


def test_float_texture_decodes_colour_but_not_alpha():
    img = np.full((1, 1, 4), 128, np.uint8)
    out = tx.as_float_texture(img, srgb=True)
    assert out[0, 0, 0] == pytest.approx(tx.srgb_to_linear(128 / 255), rel=1e-6)
    assert out[0, 0, 3] == pytest.approx(128 / 255, rel=1e-6)
    assert tx.as_float_texture(img, srgb=False)[0, 0, 0] == pytest.approx(128 / 255)
    with pytest.raises(PrtarError):
        tx.as_float_texture(np.zeros((2, 2, 2, 2)), srgb=False)


def test_bad_uv_shape(tex):
    with pytest.raises(ValueError, match=r"uv must be \(n, 2\)"):
        tx.sample_texture(tex, np.zeros((3, 3)))


def _quad():
    # a unit square in the z = 0 plane, u along +x, v along −y (v down from the top: y = 1 is v = 0)
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    n = np.tile([0.0, 0.0, 1.0], (4, 1))
    return v, f, n, uv


def test_tangents_follow_u_and_bitangent_points_up_the_image():
    v, f, n, uv = _quad()
    tg = tx.corner_tangents(v, f, n, uv).reshape(-1, 4)  # MikkTSpace, float32 inside
    assert np.allclose(tg[:, :3], [1, 0, 0], atol=1e-6)
    # reference: glTF, bitangent = w · n × t must point along −v, here +y
    b = tg[:, 3:4] * np.cross(n[f.reshape(-1)], tg[:, :3])
    assert np.allclose(b, [0, 1, 0], atol=1e-6)
    # the uvs mirrored in u: the tangent turns round and the handedness with it
    mirrored = tx.corner_tangents(v, f, n, uv * [-1, 1]).reshape(-1, 4)
    assert np.allclose(mirrored[:, :3], [-1, 0, 0], atol=1e-6)
    b = mirrored[:, 3:4] * np.cross(n[f.reshape(-1)], mirrored[:, :3])
    assert np.allclose(b, [0, 1, 0], atol=1e-6)


def test_a_files_own_tangents_are_used_as_they_are():
    v, f, n, uv = _quad()
    own = np.tile([0.0, 1.0, 0.0, -1.0], (4, 1))  # not what MikkTSpace would give
    np.testing.assert_array_equal(tx.corner_tangents(v, f, n, uv, own), own[f])


def test_mikktspace_on_a_curved_mesh_against_the_uv_gradient():
    # reference: on a sphere with (longitude, latitude) uvs ∂p/∂u is the east direction and
    # ∂p/∂(−v) the north one, analytically; MikkTSpace's tangent must follow east and its
    # bitangent north, to its angular resolution
    import trimesh

    sphere = trimesh.creation.uv_sphere(radius=1.0, count=[24, 48])
    p = np.asarray(sphere.vertices)
    keep = np.abs(p[:, 2]) < 0.9  # away from the poles and the faces that touch them
    faces = np.asarray(sphere.faces)
    faces = faces[keep[faces].all(axis=1)]
    lon = np.arctan2(p[:, 1], p[:, 0])
    uvs = np.column_stack([lon / (2 * np.pi), 0.5 - np.arcsin(np.clip(p[:, 2], -1, 1)) / np.pi])
    corners = faces.reshape(-1)
    # the seam at lon = ±π: keep the faces that do not straddle it
    faces = faces[np.ptp(uvs[faces][..., 0], axis=1) < 0.5]
    corners = faces.reshape(-1)
    tg = tx.corner_tangents(p, faces, p, uvs).reshape(-1, 4)
    east = np.column_stack([-np.sin(lon), np.cos(lon), np.zeros_like(lon)])[corners]
    north = np.cross(p[corners], east)
    assert np.median(np.sum(tg[:, :3] * east, axis=1)) > 0.999
    b = tg[:, 3:4] * np.cross(p[corners], tg[:, :3])
    assert np.min(np.sum(b * north, axis=1)) > 0.95


def test_split_corners_splits_only_where_corners_disagree():
    f = np.array([[0, 1, 2], [0, 2, 3]])
    same = np.tile([1.0, 0, 0, 1], (2, 3, 1))
    source, values, faces = tx.split_corners(f, same)
    assert sorted(source) == [0, 1, 2, 3]
    np.testing.assert_array_equal(source[faces], f)
    differ = same.copy()
    differ[1, :, 3] = -1.0  # the second face mirrored: vertices 0 and 2 appear twice
    source, values, faces = tx.split_corners(f, differ)
    assert sorted(source) == [0, 0, 1, 2, 2, 3]
    np.testing.assert_array_equal(source[faces], f)
    np.testing.assert_array_equal(values[faces], differ)


def test_normal_map_flat_and_tilted():
    v, f, n, uv = _quad()
    tg = np.tile([1.0, 0.0, 0.0, 1.0], (4, 1))  # +u = +x, bitangent +y (the test above)
    flat = np.tile([0.5, 0.5, 1.0], (4, 1))
    assert np.allclose(tx.perturb_normals(n, tg, flat), n, atol=1e-12)
    # tangent-space (1, 0, 1)/√2 encoded as (c+1)/2: tilts 45° towards +u = +x
    tilted = np.tile([1.0, 0.5, 1.0], (4, 1))
    assert np.allclose(tx.perturb_normals(n, tg, tilted), [2**-0.5, 0, 2**-0.5], atol=1e-12)
    up = np.tile([0.5, 1.0, 1.0], (4, 1))  # tangent-space +Y = image up = −v = +y here
    assert np.allclose(tx.perturb_normals(n, tg, up), [0, 2**-0.5, 2**-0.5], atol=1e-12)
