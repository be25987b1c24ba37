import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.materials import samples, uv


def test_spherical_uv_of_known_points():
    # reference: the documented formulas, points on the axes around the origin
    pts = np.array([[1, 0, 0], [0, 1, 0], [-1, 0, 1e-9], [0, 0, 1], [0, 0, -1], [0, -1, 0]], float)
    got = uv.spherical_uv(pts, centre=(0, 0, 0))
    want = [[0.5, 0.5], [0.75, 0.5], [1.0, 0.5], [0.5, 0.0], [0.5, 1.0], [0.25, 0.5]]
    assert np.allclose(got, want, atol=1e-6)


def test_cylindrical_uv_top_is_v_zero():
    pts = np.array([[1, 0, 0], [1, 0, 2], [0, 1, 1]], float)
    got = uv.cylindrical_uv(pts, centre=(0, 0, 1))
    assert np.allclose(got[:, 1], [1, 0, 0.5]) and got[2, 0] == pytest.approx(0.75)


def test_bad_vertices_and_method():
    with pytest.raises(PrtarError):
        uv.spherical_uv(np.zeros((3, 2)))
    with pytest.raises(PrtarError):
        uv.project_uv(np.zeros((3, 3)), "planar")


def test_sample_textures_are_seamless_in_u_and_span_the_range():
    tex = samples.sample_textures(64)
    e, kd = tex["exponent_map"], tex["kd_map"]
    assert e.shape == (64, 128) and kd.shape == (64, 128, 3)
    assert e.min() <= 30 and e.max() >= 250  # rough and sharp both present
    assert np.array_equal(e[:, 0], e[:, 64])  # the pattern repeats with period ½ in u
    mat = samples.sample_svbrdf(32)
    n = np.tile([0.0, 0.0, 1.0], (3, 1))
    ax, sharp, amp = mat.specular_lobes(n, n, np.array([[0.1, 0.1], [0.1, 0.5], [0.1, 0.9]]))
    assert sharp[0, 0] < sharp[2, 0]  # rough top, sharp bottom


def test_ensure_uv_keeps_existing_and_projects_missing():
    v = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]])
    own = np.array([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]])
    assert np.allclose(uv.ensure_uv(v, own), own)
    assert np.allclose(uv.ensure_uv(v, None), uv.spherical_uv(v))
    assert samples.sample_svbrdf(16).needs_uv
