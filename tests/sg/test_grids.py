import numpy as np
import pytest

from prtar.sg import grids


@pytest.mark.parametrize("r", [1, 4, 17, 32])
def test_cube_solid_angles_sum_to_sphere(r):
    # reference: the sphere's area, 4π
    assert grids.cube_solid_angles(r).sum() == pytest.approx(4 * np.pi, rel=1e-12)


def test_cube_solid_angle_matches_projected_area():
    # reference: for a small texel, Ω ≈ area · cos / dist² at its centre
    r = 64
    omega = grids.cube_solid_angles(r)[4]
    c = (np.arange(r) + 0.5) / r * 2 - 1
    y, x = np.meshgrid(c, c, indexing="ij")
    approx = (2 / r) ** 2 / (1 + x**2 + y**2) ** 1.5
    assert np.allclose(omega, approx, rtol=2e-3)


@pytest.mark.parametrize("r", [3, 8, 32])
def test_cube_texel_index_inverts_directions(r):
    d = grids.cube_directions(r).reshape(-1, 3)
    assert np.array_equal(grids.cube_texel_index(d, r), np.arange(6 * r * r))


def test_cube_faces_follow_opengl_table():
    d = grids.cube_directions(2)
    major = np.argmax(np.abs(d), axis=-1)
    sign = np.take_along_axis(d, major[..., None], -1)[..., 0] > 0
    for f in range(6):
        assert np.all(major[f] == f // 2) and np.all(sign[f] == (f % 2 == 0))
    # +Z face: row 0 is t near 0, i.e. tc = -1 → y = +1 (OpenGL's flipped t)
    assert d[4, 0, 0, 1] > 0 and d[4, 0, 0, 0] < 0


def test_equirect_round_trip_and_area():
    h, w = 16, 32
    d = grids.equirect_directions(h, w)
    x, y = grids.equirect_pixel_coords(d, h, w)
    assert np.allclose(x, np.arange(w)[None, :]) and np.allclose(y, np.arange(h)[:, None])
    assert grids.equirect_solid_angles(h, w).sum() == pytest.approx(4 * np.pi)
    assert d[0, 0, 2] > 0.99  # row 0 looks up (+Z)


def test_equirect_follows_blender():
    # reference: Cycles' direction_to_equirectangular (kernel/geom/..., Blender 4):
    # u = −atan2(d_y, d_x)/2π + ½, v = atan2(d_z, hypot(d_x, d_y))/π + ½ (v = 1 at the top).
    h, w = 16, 32
    d = grids.equirect_directions(h, w)
    u_cycles = np.mod(-np.arctan2(d[..., 1], d[..., 0]) / (2 * np.pi) + 0.5, 1.0)
    v_cycles = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1])) / np.pi + 0.5
    assert np.allclose(u_cycles, ((np.arange(w) + 0.5) / w)[None, :])
    assert np.allclose(v_cycles, 1.0 - ((np.arange(h) + 0.5) / h)[:, None])
    # the image centre looks along +X, u = ¼ along +Y (not mirrored: u = ¾ is −Y)
    centre = grids.equirect_direction(np.pi / 2, 0.5)
    quarter = grids.equirect_direction(np.pi / 2, 0.25)
    assert np.allclose(centre, [1, 0, 0]) and np.allclose(quarter, [0, 1, 0])
    assert np.allclose(grids.equirect_direction(np.pi / 2, 0.75), [0, -1, 0])


@pytest.mark.parametrize("r", [1, 3, 8])
def test_cube_border_lands_on_the_neighbouring_faces(r):
    ring, face, s, t = grids.cube_border(r)
    n = r + 2
    # every border texel of the padded face once, and nothing inside
    assert len({tuple(x) for x in ring}) == len(ring) == 4 * n - 4
    assert np.all(
        (ring[:, 0] == 0) | (ring[:, 0] == n - 1) | (ring[:, 1] == 0) | (ring[:, 1] == n - 1)
    )
    # reference: the OpenGL face table (module docstring) — a direction one texel beyond a
    # face's edge has a different major axis, so it never falls on the face itself; and it
    # sits within half a texel of the neighbour's edge (s or t within 1/(2R) of 0 or 1)
    for f in range(6):
        assert np.all(face[f] != f)
        near_edge = np.minimum(np.minimum(s[f], 1 - s[f]), np.minimum(t[f], 1 - t[f]))
        assert np.all(near_edge <= 0.5 / r + 1e-12)


def test_average_cube_corners():
    rng = np.random.default_rng(0)
    padded = rng.random((6, 5, 5))
    expected = (padded[:, 1, 0] + padded[:, 0, 1] + padded[:, 1, 1]) / 3
    grids.average_cube_corners(padded)
    np.testing.assert_allclose(padded[:, 0, 0], expected)
