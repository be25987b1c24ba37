"""The shading definition: SSDF lookup, floor-grid interpolation, diffuse/specular/floor terms
against independent references (exact 1-D integrals, sphere quadrature, closed forms)."""

import numpy as np
import pytest

from prtar.render import shading
from prtar.sg import SGArray, grids
from prtar.sg.core import COSINE_AMPLITUDE, COSINE_SHARPNESS

#: float32 texture arithmetic
TEXEL_TOL = 1e-5
#: diffuse transfer of an unoccluded point against the exact irradiance (relative): the SSDF
#: grid (R = 16) and the f_h / cosine tables
UNOCCLUDED_REL_TOL = 0.01


def _random_pca(rng, r, k):
    mean = rng.normal(size=6 * r * r)
    basis = rng.normal(size=(k, 6 * r * r))
    return mean, basis


def test_ssdf_lookup_hits_texel_values_at_texel_centres(rng):
    r, k = 8, 5
    mean, basis = _random_pca(rng, r, k)
    tex = shading.SSDFTexture.from_pca(mean, basis, r)
    dirs = grids.cube_directions(r).reshape(-1, 3)
    pick = rng.choice(len(dirs), 40, replace=False)
    coeffs = rng.normal(size=(40, k))
    got = tex.sample(dirs[pick][:, None, :], coeffs)[:, 0]
    # reference: the reconstructed SSDF mean + c·basis at those texels
    expected = mean[pick] + np.einsum("mk,km->m", coeffs, basis[:, pick])
    np.testing.assert_allclose(got, expected, atol=1e-4)


def test_pad_cube_edges_are_the_adjacent_faces_edge_texels(rng):
    r = 6
    cube = rng.normal(size=(6, r, r))
    padded = shading.pad_cube(cube)
    np.testing.assert_array_equal(padded[:, 1:-1, 1:-1], cube.astype(np.float32))
    # reference: by hand from the OpenGL face table (prtar.sg.grids) — beyond the +Z face's
    # right edge (sc > 1) lies +X, whose left column (sc' = −z/x → −1) holds the same rows
    # (tc' = −y/x = tc); beyond +Z's bottom edge (tc > 1, y → −1) lies −Y, whose first row
    # (tc' = −z/|y| → −1) holds the same columns (sc' = x/|y| = sc). GL_TEXTURE_CUBE_MAP_SEAMLESS
    # fetches exactly these texels across an edge.
    np.testing.assert_array_equal(padded[4, 1:-1, -1], cube[0, :, 0].astype(np.float32))
    np.testing.assert_array_equal(padded[4, -1, 1:-1], cube[3, 0, :].astype(np.float32))
    # a corner pad is the mean of the three texels around it
    expected = (cube[4, -1, -1] + padded[4, -1, -2] + padded[4, -2, -1]) / 3
    np.testing.assert_allclose(padded[4, -1, -1], expected, rtol=1e-6)


def test_ssdf_lookup_is_continuous_across_seams(rng):
    r = 8
    smooth = grids.cube_directions(r).reshape(-1, 3) @ np.array([0.3, -0.5, 0.8])
    tex = shading.SSDFTexture.from_pca(smooth, np.zeros((0, 6 * r * r)), r)
    # a great circle through edges and near corners, finely sampled
    t = np.linspace(0, 2 * np.pi, 4001)
    dirs = np.stack([np.cos(t), np.sin(t) * 0.7, np.sin(t) * 0.7 + 0.05], axis=-1)
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    values = tex.sample(dirs[:, None, :], np.zeros((len(dirs), 0)))[:, 0]
    # a linear function sampled bilinearly: steps are bounded by its slope × the step
    assert np.max(np.abs(np.diff(values))) < 0.01
    np.testing.assert_allclose(values, dirs @ np.array([0.3, -0.5, 0.8]), atol=0.05)


def test_pad_cube_bad_shape():
    with pytest.raises(ValueError, match=r"\(6, R, R"):
        shading.pad_cube(np.zeros((5, 4, 4)))


def test_floor_grid_interpolation(rng):
    c = np.linspace(-0.2, 0.2, 5)
    y, x = np.meshgrid(np.linspace(-0.1, 0.3, 3), c, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=-1)
    coeffs = rng.normal(size=(15, 4))
    inside, got = shading.floor_grid_interpolate(points, points, (3, 5), coeffs)
    assert inside.all()
    np.testing.assert_allclose(got, coeffs, atol=TEXEL_TOL)
    mid = np.array([[-0.1, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -0.2, 0.0]])
    inside, got = shading.floor_grid_interpolate(mid, points, (3, 5), coeffs)
    assert inside.tolist() == [True, False, False]
    # reference: (−0.1, 0) is midway between grid points (row 0.5, col 1) and (row 0.5, col 2)
    g = coeffs.reshape(3, 5, 4)
    expected = (g[0, 1] + g[1, 1]) / 2
    np.testing.assert_allclose(got[0], expected, atol=TEXEL_TOL)


def _open_plate_ssdf(r=16):
    """SSDF of a point with only its tangent plane (normal +Z) closing the sphere, from the
    exact grid SSDF of prtar.visibility.ssdf."""
    from prtar.visibility.ssdf import ssdf

    dirs = grids.cube_directions(r).reshape(-1, 3)
    vis = (dirs[:, 2] > 0)[None]
    return shading.SSDFTexture.from_pca(ssdf(vis, r)[0], np.zeros((0, 6 * r * r)), r)


@pytest.mark.parametrize("elevation_deg", [90.0, 60.0, 30.0, 10.0])
@pytest.mark.parametrize("sharpness", [2.0, 50.0, 500.0])
def test_diffuse_unoccluded_accurate_matches_exact_irradiance(elevation_deg, sharpness):
    from prtar.sg import cosine

    tex = _open_plate_ssdf()
    e = np.radians(elevation_deg)
    axes = np.array([[np.cos(e), 0.0, np.sin(e)]])
    lobes = SGArray(axes, [sharpness], [[1.0, 2.0, 3.0]])
    n = np.array([[0.0, 0.0, 1.0]])
    got = shading.diffuse_transfer(n, tex, np.zeros((1, 0)), lobes, "accurate")
    # reference: the exact 1-D integral of prtar.sg.cosine
    exact = cosine.irradiance_exact(n, axes, np.array([sharpness]), np.array([[1.0, 2.0, 3.0]]))
    np.testing.assert_allclose(got, exact, rtol=UNOCCLUDED_REL_TOL)


@pytest.mark.parametrize("elevation_deg", [90.0, 45.0, 10.0])
def test_diffuse_unoccluded_sg_mode_is_the_hemisphere_integral_of_the_product(elevation_deg):
    from prtar.sg.quadrature import gauss_sphere

    tex = _open_plate_ssdf()
    e = np.radians(elevation_deg)
    axis = np.array([np.cos(e), 0.0, np.sin(e)])
    lobes = SGArray([axis], [8.0], [[1.0, 1.0, 1.0]])
    n = np.array([[0.0, 0.0, 1.0]])
    got = shading.diffuse_transfer(n, tex, np.zeros((1, 0)), lobes, "sg")[0, 0]
    # reference: ∫_{z>0} G(v; n, 2.133, 1.170) L(v) dv by Gauss product quadrature
    v, w = gauss_sphere(200, 400)
    integrand = COSINE_AMPLITUDE * np.exp(COSINE_SHARPNESS * (v[:, 2] - 1))
    integrand *= np.exp(8.0 * (v @ axis - 1)) * (v[:, 2] > 0)
    np.testing.assert_allclose(got, np.sum(w * integrand), rtol=UNOCCLUDED_REL_TOL)


def test_fully_closed_point_is_black():
    r = 8
    closed = np.full(6 * r * r, -np.pi)
    tex = shading.SSDFTexture.from_pca(closed, np.zeros((0, 6 * r * r)), r)
    lobes = SGArray([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], [3.0, 300.0], [[1.0] * 3, [5.0] * 3])
    n = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8]])
    for mode in shading.COSINE_MODES:
        got = shading.diffuse_transfer(n, tex, np.zeros((2, 0)), lobes, mode)
        np.testing.assert_allclose(got, 0.0, atol=1e-9)


def test_floor_ratio_grid_of_an_sg_light_without_a_map():
    # reference: with nothing blocked the ratio is 1, with the whole upper hemisphere blocked
    # 0, for a Light that has only its SG lobes (no environment map)
    from types import SimpleNamespace

    r = 8
    lobes = SGArray([[0.0, 0.6, 0.8], [0.0, 0.0, 1.0]], [200.0, 1.0], [[3.0, 1, 1], [0.5] * 3])
    light = SimpleNamespace(lobes=lobes, environment=None)
    d = 6 * r * r
    open_asset = SimpleNamespace(
        resolution=r, floor_run_indptr=np.array([0, 0]), floor_runs=np.zeros((0, 2), int)
    )
    np.testing.assert_allclose(shading.floor_ratio_grid(open_asset, light), 1.0)
    closed = SimpleNamespace(
        resolution=r, floor_run_indptr=np.array([0, 1]), floor_runs=np.array([[0, d]])
    )
    np.testing.assert_allclose(shading.floor_ratio_grid(closed, light), 0.0, atol=1e-6)


def test_specular_unoccluded_is_the_lobe_against_the_light():
    from prtar.sg import inner_product, product

    tex = _open_plate_ssdf()

    class Light:  # Γ_L of a single SG light, exact (SG inner product)
        lobes = SGArray([[0.0, 0.0, 1.0]], [30.0], [[2.0, 2.0, 2.0]])

        def specular(self, d, s):
            return inner_product(d, s, 1.0, self.lobes.axes, 30.0, self.lobes.amplitude)

    n = np.array([[0.0, 0.0, 1.0]])
    axes = np.array([[[0.0, 0.0, 1.0]]])
    sharp, amp = np.array([[100.0]]), np.array([[[0.5, 0.5, 0.5]]])
    got = shading.specular_radiance(n, tex, np.zeros((1, 0)), axes, sharp, amp, Light())
    # reference: the product lobe Q = cos ⊗ ρ, fully visible (its axis is the normal, λ ≈ 102:
    # the hemisphere holds all but e^(−102) of it), integrated against L by the closed form
    q_axis, q_sharp, q_amp = product(
        n, COSINE_SHARPNESS, COSINE_AMPLITUDE, axes[0], sharp[0], amp[0]
    )
    expected = inner_product(q_axis, q_sharp, q_amp, [[0.0, 0.0, 1.0]], 30.0, [[2.0] * 3])
    np.testing.assert_allclose(got, expected, rtol=2e-3)
    # no lobes → no specular
    none = shading.specular_radiance(
        n, tex, np.zeros((1, 0)), np.zeros((1, 0, 3)), np.zeros((1, 0)), np.zeros((1, 0, 3)), None
    )
    assert none.shape == (1, 3) and not none.any()


def test_bad_cosine_mode():
    tex = _open_plate_ssdf(4)
    lobes = SGArray([[0.0, 0.0, 1.0]], [1.0], [[1.0] * 3])
    with pytest.raises(ValueError, match="cosine"):
        shading.diffuse_transfer(np.array([[0, 0, 1.0]]), tex, np.zeros((1, 0)), lobes, "hill")


def test_floor_edge_weight_fades_the_shadow_at_the_grid_border():
    # reference: smoothstep t²(3 − 2t) of the distance to the nearest border / FLOOR_FADE
    shape = (11, 21)  # (gy, gx): columns 0..20, rows 0..10
    coords = np.array([[0.0, 5.0], [20.0, 5.0], [10.0, 0.0], [10.0, 5.0], [1.25, 5.0]])
    w = shading.floor_edge_weight(coords, shape, fade=0.125)
    t = (1.25 / 20) / 0.125
    np.testing.assert_allclose(w, [0.0, 0.0, 0.0, 1.0, t * t * (3 - 2 * t)])
    ramp = shading.floor_edge_weight(np.c_[np.linspace(0, 10, 41), np.full(41, 5.0)], shape)
    assert np.all(np.diff(ramp) >= 0) and ramp[-1] == 1.0


#: widen_lobes vs the brute-force average of the warped lobe over Gaussian-spread normals,
#: relative L2 over the lobe's neighbourhood (measured 0.044 at 30° incidence, where the warp's
#: anisotropy, which one isotropic SG cannot hold, is the residual; unwidened: 0.84).
WIDEN_L2_TOL = 0.08


def test_widened_lobe_is_the_average_over_spread_normals():
    # reference: Gauss-Hermite quadrature (40 × 40) over normal offsets δ ~ N(0, σ² I₂) of
    # the Blinn-Phong half-vector lobe warped per normal (eqs. 34–39)
    sharpness_d, variance = 400.0, 0.004
    n, t, b = np.eye(3)[2], np.eye(3)[0], np.eye(3)[1]
    o = np.array([np.sin(np.radians(30)), 0.0, np.cos(np.radians(30))])

    def warped(normals):
        c = normals @ o
        axis = 2 * c[:, None] * normals - o
        return axis / np.linalg.norm(axis, axis=1, keepdims=True), sharpness_d / (4 * c)

    x, w = np.polynomial.hermite_e.hermegauss(40)
    x, w = x * np.sqrt(variance), w / w.sum()
    dx, dy = (v.ravel()[:, None] for v in np.meshgrid(x, x))
    normals = n + dx * t + dy * b
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    axes, sharp = warped(normals)
    axis0, sharp0 = warped(n[None])
    u = np.cross(axis0[0], b)
    g = np.linspace(-0.35, 0.35, 61)
    gu, gv = (v.ravel()[:, None] for v in np.meshgrid(g, g))
    dirs = axis0[0] + gu * u + gv * b
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    weights = np.outer(w, w).ravel()[:, None]
    brute = (weights * np.exp(sharp[:, None] * (axes @ dirs.T - 1))).sum(axis=0)

    s, a = shading.widen_lobes(
        o[None], axis0[None], sharp0[None], np.ones((1, 1, 3)), np.array([variance])
    )
    model = a[0, 0, 0] * np.exp(s[0, 0] * (dirs @ axis0[0] - 1))
    assert np.linalg.norm(model - brute) / np.linalg.norm(brute) < WIDEN_L2_TOL
    # no spread: the lobes unchanged
    s0, a0 = shading.widen_lobes(
        o[None], axis0[None], sharp0[None], np.ones((1, 1, 3)), np.array([0.0])
    )
    np.testing.assert_allclose(s0, sharp0[None])
    np.testing.assert_allclose(a0, 1.0)


def test_normal_variance_is_clamped():
    dx = np.array([[0.3, 0.0, 0.0], [30.0, 0.0, 0.0]])
    dy = np.array([[0.0, 0.4, 0.0], [0.0, 0.0, 0.0]])
    var = shading.normal_variance(dx, dy)
    assert var[0] == pytest.approx(shading.SPECULAR_AA_VARIANCE * 0.25)
    assert var[1] == shading.SPECULAR_AA_THRESHOLD


def test_specular_aa_taps_are_the_quarter_pixel_normals():
    # reference: a normal field linear over the pixel, n(x, y) = n0 + x ∂n/∂x + y ∂n/∂y,
    # evaluated at the centres (±¼, ±¼) of the pixel's quarters and normalised
    n0 = np.array([[0.0, 0.0, 1.0]])
    dx, dy = np.array([[0.2, 0.0, 0.0]]), np.array([[0.0, -0.1, 0.05]])
    taps = shading.specular_aa_taps(n0, dx, dy)
    assert taps.shape == (4, 1, 3)
    for tap, (a, b) in zip(taps, shading.SPECULAR_AA_TAPS, strict=True):
        want = n0 + a * dx + b * dy
        np.testing.assert_allclose(tap, want / np.linalg.norm(want), atol=1e-12)
    # no spread: every tap is the normal itself
    np.testing.assert_allclose(shading.specular_aa_taps(n0, 0 * dx, 0 * dy), [n0] * 4)


#: 4 widened taps vs 1 widened lobe, against the brute-force mean over a box of normals whose
#: reflections span ~10 widths of the warped lobe (a highlight smaller than the pixel):
#: measured, the taps' RMS error over 9 light directions is 0.35 of the one lobe's (0.02 for a
#: lobe 10× wider, spanning ~3 widths)
TAPS_GAIN_TOL = 0.6


def test_taps_stand_for_a_box_of_normals_wider_than_the_lobe():
    # reference: the warped Blinn-Phong lobe toward one light direction, averaged over a
    # 64 × 64 grid of normals spanning the pixel's box n0 + x ∂n/∂x + y ∂n/∂y, |x|, |y| ≤ ½
    sharpness_d = 20000.0  # warped: λ_W = 5000, σ_W ≈ 0.014 rad
    o = np.array([0.0, 0.0, 1.0])
    n0 = np.array([0.0, 0.0, 1.0])
    dn = 0.07  # rad per pixel: reflections over the box span 2 dn = 0.14 rad
    dx, dy = np.array([dn, 0.0, 0.0]), np.array([0.0, dn, 0.0])

    def lobe(normals, light, variance):
        c = normals @ o
        axis = 2 * c[:, None] * normals - o
        axis /= np.linalg.norm(axis, axis=1, keepdims=True)
        sharp, amp = shading.widen_lobes(
            np.repeat(o[None], len(normals), 0), axis[:, None], (sharpness_d / (4 * c))[:, None],
            np.ones((len(normals), 1, 3)), np.full(len(normals), variance),
        )  # fmt: skip
        return amp[:, 0, 0] * np.exp(sharp[:, 0] * (axis @ light - 1))

    g = (np.arange(64) + 0.5) / 64 - 0.5
    gx, gy = (v.ravel()[:, None] for v in np.meshgrid(g, g))
    box = n0 + gx * dx + gy * dy
    box /= np.linalg.norm(box, axis=1, keepdims=True)
    variance = shading.normal_variance(dx[None], dy[None])[0]
    taps = shading.specular_aa_taps(n0[None], dx[None], dy[None])[:, 0]
    errors = {"one": [], "taps": []}
    for s in np.linspace(-0.1, 0.1, 9):  # light directions across the footprint
        light = np.array([s, 0.3 * s, 1.0])
        light /= np.linalg.norm(light)
        truth = lobe(box, light, 0.0).mean()
        errors["one"].append(lobe(n0[None], light, variance)[0] - truth)
        errors["taps"].append(lobe(taps, light, variance / 4).mean() - truth)
    one, four = (np.linalg.norm(errors[k]) for k in ("one", "taps"))
    assert four < TAPS_GAIN_TOL * one, (four, one)


@pytest.mark.parametrize("elevation_deg", [80.0, 45.0, 20.0])
def test_specular_cosine_modes_against_quadrature(elevation_deg):
    # reference: ∫ ρ*(v) max(0, n·v) L(v) dv by prtar.sg.quadrature.lobe_quadrature clipped to
    # the tangent plane (the unoccluded plate closes only that), for a narrow lobe (λ = 300, a
    # GGX r = 0.3 lobe's) under a smooth SG light of known closed-form Γ_L
    from prtar.sg import inner_product
    from prtar.sg.core import evaluate
    from prtar.sg.quadrature import lobe_quadrature

    tex = _open_plate_ssdf(32)
    e = np.radians(elevation_deg)
    p = np.array([np.cos(e), 0.0, np.sin(e)])
    light_lobe = (p, 4.0, np.array([1.0, 0.5, 0.25]))

    class Light:
        def specular(self, d, s):
            return inner_product(d, s, 1.0, light_lobe[0], light_lobe[1], light_lobe[2])

    n = np.array([[0.0, 0.0, 1.0]])
    axes, sharp, amp = p[None, None], np.array([[300.0]]), np.array([[[0.5, 0.5, 0.5]]])
    dirs, w = lobe_quadrature(p, 300.0, halfspace=n[0])
    integrand = (
        evaluate(dirs, p, 300.0, [0.5])
        * np.maximum(dirs @ n[0], 0.0)
        * evaluate(dirs, p, 4.0, [1.0])
    )
    truth = float(np.sum(integrand * w)) * light_lobe[2]
    accurate = shading.specular_radiance(
        n, tex, np.zeros((1, 0)), axes, sharp, amp, Light(), None, "accurate"
    )
    sg = shading.specular_radiance(n, tex, np.zeros((1, 0)), axes, sharp, amp, Light(), None, "sg")
    # the exact cosine fraction, the f_h ratio (1 on an open plate) and Γ_L at the lobe axis:
    # left is the light's variation across the lobe against the cosine's (measured ≤ 3e-4)
    np.testing.assert_allclose(accurate[0], truth, rtol=2e-3)
    # the single cosine SG (docs/accuracy.md's metal budget): +15 / −11 / −15 % here
    assert np.max(np.abs(sg[0] / truth - 1)) > 0.1
    assert shading.SPECULAR_COSINE == "sg"  # what both renderers draw (the constant's note)


def test_visible_part_of_a_lobe_cut_by_a_half_space():
    # reference: ∫ G(v; p, λ) L(v) [v·b > 0] dv by prtar.sg.quadrature.lobe_quadrature clipped
    # to the half-space, with L an SG light brighter on the open side; the SSDF is the exact
    # grid SSDF of that half-space (prtar.visibility.ssdf), b = +z
    from prtar.sg import inner_product
    from prtar.sg.core import evaluate
    from prtar.sg.quadrature import lobe_quadrature

    tex = _open_plate_ssdf(32)
    light_axis, light_sharpness = np.array([0.0, np.cos(0.3), np.sin(0.3)]), 20.0

    class Light:
        def specular(self, d, s):
            return inner_product(d, s, 1.0, light_axis, light_sharpness, [[1.0, 1.0, 1.0]])

    sharpness = 300.0
    for elevation_deg in (-4.0, -1.0, 2.0, 5.0):  # the lobe's axis about the boundary
        e = np.radians(elevation_deg)
        p = np.array([0.0, np.cos(e), np.sin(e)])
        dirs, w = lobe_quadrature(p, sharpness, halfspace=np.array([0.0, 0.0, 1.0]))
        lobe = evaluate(dirs, p, sharpness, [1.0]) * evaluate(dirs, light_axis, 20.0, [1.0])
        truth = float(np.sum(lobe * w))
        got = {}
        for shift in (True, False):
            theta, offset = shading.lobe_visibility(
                tex, np.zeros((1, 0)), p[None, None], np.array([[sharpness]]), shift
            )
            seen = (p + offset[0, 0]) / np.linalg.norm(p + offset[0, 0])
            fraction = shading.visible_fraction(theta, sharpness)[0, 0]
            got[shift] = fraction * float(Light().specular(seen[None], sharpness)[0, 0])
        # the light read at the visible part's axis: within 1.5 % (measured ≤ 0.61 %); at the
        # lobe's own axis the open side's brightness is missed by 3–44 %
        assert abs(got[True] / truth - 1) < 0.015, (elevation_deg, got, truth)
        assert abs(got[True] / truth - 1) < 0.5 * abs(got[False] / truth - 1)
    # far from the boundary nothing moves: a lobe 30° inside the open side
    p = np.array([[[0.0, np.cos(0.5), np.sin(0.5)]]])
    _, offset = shading.lobe_visibility(tex, np.zeros((1, 0)), p, np.array([[sharpness]]))
    assert not offset.any()


def test_metal_on_a_sphere_against_ray_cast_quadrature():
    # reference: prtar.render.ground_truth.shade_points — the analytic GGX, the map by a
    # 128 × 256 quadrature, Embree visibility (docs/accuracy.md, "Metals: where the error comes
    # from", the budget's truth (a)). A low glow over a dim sky, so the floor's horizon cuts
    # the metal's lobes where the light changes fastest.
    from prtar.materials import MetallicRoughness
    from prtar.render import ground_truth, reference
    from prtar.visibility.raycast import Occluder
    from tests.render import scenes

    asset = scenes.sphere_on_floor(resolution=16)
    glow = [-np.cos(np.radians(8.0)), 0.0, np.sin(np.radians(8.0))]
    light = scenes.sg_world(SGArray([glow, [0, 0, 1.0]], [40.0, 1.0], [[4.0] * 3, [0.3] * 3]))
    metal = MetallicRoughness(base_color=(0.9,) * 3, metallic=1.0, roughness=0.3)
    scene = reference.Scene.from_asset(asset, metal)
    occluder = Occluder(scene.vertices, scene.faces, floor=True)
    v = scene.vertices.astype(float)
    n = scene.normals / np.linalg.norm(scene.normals, axis=1, keepdims=True)
    o = np.array([-1.0, 0.0, 0.7]) - v
    o /= np.linalg.norm(o, axis=1, keepdims=True)
    front = np.nonzero(np.sum(n * o, axis=1) > 0.3)[0]
    seen = front[occluder.visible(v[front], o[front][:, None, :], n[front])[:, 0]][::2]
    quad = ground_truth.environment_quadrature(light.environment, 128, 256)
    truth = ground_truth.shade_points(occluder, v[seen], n[seen], o[seen], None, metal, *quad)
    axes, sharpness, amplitude = metal.specular_lobes(n[seen], o[seen])
    error = {}
    for shift in (True, False):
        got = shading.specular_radiance(
            n[seen],
            scene.ssdf,
            scene.coefficients[seen],
            axes,
            sharpness,
            amplitude,
            light,
            shift=shift,
        )
        error[shift] = np.linalg.norm(got - truth["specular"]) / np.linalg.norm(truth["specular"])
    # measured 8.0 % relative RMS with the visible part, 14.0 % at the lobes' own axes
    assert error[True] < 0.10 and error[True] < 0.8 * error[False], error
