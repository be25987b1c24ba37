import numpy as np
import pytest
import trimesh

from prtar.sg import grids
from prtar.visibility import Occluder

R = 8
DIRS = grids.cube_directions(R).reshape(-1, 3)


def test_inside_a_closed_box_sees_nothing(box_mesh):
    occ = Occluder(*box_mesh, floor=False)
    points = np.array([[0.0, 0.0, 0.5], [0.2, -0.3, 0.1], [0.4, 0.4, 0.9]])
    assert not occ.visible(points, DIRS).any()


def test_vertex_under_a_closed_box_sees_nothing(box_mesh):
    # a floor point (normal +Z) right under the box bottom: upper hemisphere hits the box,
    # lower hemisphere is its tangent plane / the floor
    occ = Occluder(*box_mesh, floor=True)
    vis = occ.visible(np.array([[0.1, 0.1, 0.0]]), DIRS, np.array([[0.0, 0.0, 1.0]]))
    assert not vis.any()


def test_box_faces_see_their_tangent_hemisphere_minus_the_floor(box_mesh):
    # reference: a flat face of a convex solid on the floor sees exactly {d·n > 0} minus
    # {d_z < 0} (the floor)
    occ = Occluder(*box_mesh, floor=True)
    points = np.array([[0.5, 0.1, 0.3], [-0.2, 0.5, 0.6], [0.1, 0.2, 1.0]])
    normals = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    vis = occ.visible(points, DIRS, normals)
    expected = (normals @ DIRS.T > 0) & (DIRS[:, 2] >= 0)[None]
    assert np.array_equal(vis, expected)
    no_floor = Occluder(*box_mesh, floor=False).visible(points, DIRS, normals)
    assert np.array_equal(no_floor, normals @ DIRS.T > 0)


def test_sphere_vertices_see_their_tangent_hemisphere():
    # reference: a convex polyhedron's vertex sees its tangent hemisphere, minus directions
    # within a facet angle of the tangent plane (which meet the neighbouring facets)
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.5)
    v = np.asarray(sphere.vertices) + [0, 0, 0.5]
    n = np.asarray(sphere.vertex_normals)
    occ = Occluder(v, sphere.faces, floor=True)
    vis = occ.visible(v[::7], DIRS, n[::7])
    cos = n[::7] @ DIRS.T
    expected = (cos > 0) & (DIRS[:, 2] >= 0)[None]
    clear = np.abs(cos) > 0.15  # 0.15 > sin(facet angle ≈ 4°) with margin
    assert np.array_equal(vis[clear], expected[clear])
    assert not vis[~expected].any()  # nothing closed by rule is ever open


def test_floor_point_under_a_plate_matches_analytic_intersection():
    # reference: a ray from p hits the horizontal square |x|,|y| ≤ a at height h iff
    # d_z > 0 and p + (h/d_z) d lands inside the square
    a, h = 0.5, 0.4
    plate = trimesh.creation.box(extents=(2 * a, 2 * a, 1e-3))
    v = np.asarray(plate.vertices) + [0, 0, h]
    occ = Occluder(v, plate.faces, floor=True)
    dirs = grids.cube_directions(16).reshape(-1, 3)
    p = np.array([[0.2, -0.1, 0.0]])
    vis = occ.visible(p, dirs, np.array([[0.0, 0, 1]]))[0]
    up = dirs[:, 2] > 1e-9
    t = np.where(up, (h - 5e-4) / np.where(up, dirs[:, 2], 1), np.inf)
    hit_xy = p[0, :2] + t[:, None] * dirs[:, :2]
    inside = up & (np.abs(hit_xy) <= a).all(axis=1)
    margin = (np.abs(np.abs(hit_xy) - a) > 0.01).all(axis=1) | ~up  # skip grazing the edge
    expected = up & ~inside
    assert np.array_equal(vis[margin], expected[margin])


def test_per_point_directions_and_occluded(box_mesh):
    occ = Occluder(*box_mesh, floor=True)
    points = np.array([[0.5, 0.0, 0.5], [0.0, 0.0, 1.0]])
    normals = np.array([[1.0, 0, 0], [0, 0, 1.0]])
    per_point = np.stack([DIRS, -DIRS])  # (m, d, 3)
    vis = occ.visible(points, per_point, normals)
    assert np.array_equal(vis[0], occ.visible(points[:1], DIRS, normals[:1])[0])
    assert np.array_equal(vis[1], occ.visible(points[1:], -DIRS, normals[1:])[0])
    assert np.array_equal(occ.occluded(points, per_point, normals), ~vis)


def test_bad_shapes(box_mesh):
    occ = Occluder(*box_mesh)
    with pytest.raises(ValueError, match="points"):
        occ.visible(np.zeros((3, 2)), DIRS)
    with pytest.raises(ValueError, match="directions"):
        occ.visible(np.zeros((3, 3)), np.zeros((2, 5, 3)))
    with pytest.raises(ValueError, match="normals"):
        occ.visible(np.zeros((3, 3)), DIRS, np.zeros((2, 3)))


def test_bounding_sphere_culling_changes_nothing():
    # reference: the same query with culling off (every direction ray cast)
    sphere = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    v = np.asarray(sphere.vertices) + [0.1, 0, 0.3]
    rng = np.random.default_rng(7)
    points = np.column_stack([rng.uniform(-2, 2, (40, 2)), np.zeros(40)])
    up = np.broadcast_to([0.0, 0, 1], points.shape)
    dirs = grids.cube_directions(12).reshape(-1, 3)
    culled = Occluder(v, sphere.faces)
    plain = Occluder(v, sphere.faces)
    plain.cull = False
    a, b = culled.visible(points, dirs, up), plain.visible(points, dirs, up)
    assert np.array_equal(a, b) and (~a & (dirs[:, 2] > 0)).any()
    assert culled.rays_cast < plain.rays_cast / 3
