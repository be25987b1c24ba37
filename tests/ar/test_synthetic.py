import numpy as np
import pytest

from prtar.ar import synthetic
from prtar.ar.markers import MarkerTarget
from prtar.render.camera import look_at

EXACT = 1e-9


def test_upward_irradiance_of_a_constant_sky_is_pi():
    # reference: ∫ max(0, ω_z) dω = π (closed form)
    env = np.ones((64, 128, 3), np.float32)
    np.testing.assert_allclose(synthetic.upward_irradiance(env), np.pi, rtol=1e-6)


def test_upward_irradiance_sees_only_the_upper_hemisphere():
    env = np.zeros((64, 128, 3), np.float32)
    env[32:] = 5.0  # light only from below the horizon
    np.testing.assert_allclose(synthetic.upward_irradiance(env), 0.0, atol=EXACT)


def test_look_at_puts_the_target_on_the_optical_axis_and_up_up():
    centre, target = np.array([0.3, -0.4, 0.5]), np.array([0.01, 0.02, 0.0])
    m = look_at(centre, target)
    np.testing.assert_allclose(m[:3, :3] @ m[:3, :3].T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(m[:3, :3]), 1.0, atol=1e-12)
    np.testing.assert_allclose(m @ np.append(centre, 1), [0, 0, 0, 1], atol=1e-12)
    t = m @ np.append(target, 1)
    np.testing.assert_allclose(t[:2], 0.0, atol=1e-12)
    assert t[2] > 0
    above = m @ np.array([0.01, 0.02, 0.1, 1.0])  # a point straight above the target
    assert above[1] < 0  # OpenCV y points down: "up" is negative image y


def test_supersampled_matrix_block_averages_to_the_original_pixel():
    k = synthetic.default_camera_matrix()
    kss = synthetic.supersampled_matrix(k, 3)
    p = np.array([0.1, -0.05, 0.7])
    uv = (k @ p)[:2] / p[2]
    uvs = (kss @ p)[:2] / p[2]
    # pixel i of the small image is the mean of big pixels 3i, 3i+1, 3i+2 (centre 3i + 1)
    np.testing.assert_allclose(uvs, 3 * uv + 1, atol=1e-12)


def test_paper_texture_marker_edges_on_texel_boundaries():
    target = MarkerTarget("4x4_50", 3, 0.1)
    paper, (x0, y0), ppm = synthetic.paper_texture(target, ppm=1000)
    side = paper.shape[0]
    np.testing.assert_allclose([-x0, y0], side / ppm / 2)
    marker_px = target.size * ppm
    assert abs(marker_px - round(marker_px)) < 1e-9
    margin = int(round((side - marker_px) / 2))
    # the marker's outer border is black right inside its edge and white right outside
    assert paper[margin, margin, 0] < 0.1 and paper[margin - 1, margin - 1, 0] > 0.5


def test_frames_show_the_marker_where_the_truth_says(sequence):
    # The projected marker centre lies inside its black border ring's interior pattern,
    # and a point on the paper margin (0.6 × size from the centre along x) is bright.
    k = sequence.camera_matrix
    s = sequence.target.size
    for i in np.flatnonzero(sequence.marker_visible)[:5]:
        pose = sequence.marker_to_camera[i]
        for point, bright in (([0.45 * s, 0.0, 0.0], False), ([0.6 * s, 0.0, 0.0], True)):
            cam = pose[:3, :3] @ np.array(point) + pose[:3, 3]
            u, v = (k @ cam)[:2] / cam[2]
            value = sequence.frames[i][int(round(v)), int(round(u))].mean()
            assert (value > 170) if bright else (value < 90), (i, point, value)


def test_sequence_has_its_segments_and_leaves_the_view(sequence):
    assert set(sequence.segments) == {"orbit", "still", "away"}
    assert sequence.frames[0].dtype == np.uint8 and sequence.frames[0].shape == (480, 640, 3)
    away = sequence.segments == "away"
    assert not sequence.marker_visible[away].all()  # the marker leaves …
    assert sequence.marker_visible[away][-1]  # … and comes back
    assert sequence.marker_visible[sequence.segments != "away"].all()


def test_generate_refuses_a_bad_environment(tmp_path):
    from prtar.errors import PrtarError

    bad = tmp_path / "x.exr"
    bad.write_bytes(b"not an exr")
    with pytest.raises(PrtarError):
        synthetic.load_environment(str(bad))


def test_fisheye_view_sees_the_sequence_sky(sequence):
    # reference: the equidistant lens maps the zenith to the image centre and 90° from the
    # axis to 90/92.5 of the circle's radius; compare with the HDRI's own pixels there.
    from prtar.lighting.envmap import sample_equirect

    fe = synthetic.fisheye_view(sequence, size=257)
    env = sequence.environment
    centre = fe[128, 128]
    np.testing.assert_allclose(centre, sample_equirect(env, np.array([[0.0, 0, 1]]))[0], rtol=0.05)
    r = 128.5 * 90 / 92.5  # the horizon ring, pixels from the centre
    ring = fe[128, int(round(128 + r))]  # +x in the image = marker +X
    np.testing.assert_allclose(ring, sample_equirect(env, np.array([[1.0, 0, 0]]))[0], rtol=0.1)
    assert np.all(fe[0, 0] == 0)  # outside the image circle
