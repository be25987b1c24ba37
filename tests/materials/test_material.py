import numpy as np
import pytest

from prtar import materials as M
from prtar.errors import PrtarError
from prtar.materials import quadrature as q
from prtar.sg import core

#: furnace integrals by peak quadrature centred on n (Gauss-Legendre, horizon on a node boundary)
FURNACE_REL = 1e-9
#: SG lobes vs analytic specular × cos at normal incidence (relative L2 over incident
#: directions; measured values in docs/accuracy.md)
LOBE_FIT_NORMAL = {
    "blinn-phong": 0.01,
    "cook-torrance": 0.06,
    "ggx": 0.06,
    "ward": 0.04,
    "ashikhmin-shirley": 0.03,
    "lafortune": 0.02,
}
N = np.array([0.0, 0.0, 1.0])


def _view(deg):
    t = np.radians(deg)
    return np.array([np.sin(t), 0.0, np.cos(t)])


MATERIALS = {
    "blinn-phong": lambda: M.BlinnPhong(kd=0.5, ks=0.3, exponent=200),
    "cook-torrance": lambda: M.CookTorrance(kd=0.5, m=0.2),
    "ggx": lambda: M.MetallicRoughness(roughness=0.2),
    "ward": lambda: M.Ward(alpha_x=0.3, alpha_y=0.1),
    "ashikhmin-shirley": lambda: M.AshikhminShirley(nu=1000, nv=100),
    "lafortune": lambda: M.Lafortune(),
}


@pytest.mark.parametrize("name", MATERIALS)
def test_contract_shapes(name, rng):
    mat = MATERIALS[name]()
    n = core.normalize(rng.normal(size=(7, 3)) + [0, 0, 3])
    o = core.normalize(rng.normal(size=(7, 3)) + [0, 0, 3])
    axes, sharp, amp = mat.specular_lobes(n, o, None)
    k = mat.lobe_count
    assert axes.shape == (7, k, 3) and sharp.shape == (7, k) and amp.shape == (7, k, 3)
    assert np.allclose(np.linalg.norm(axes, axis=-1), 1.0) and np.all(sharp > 0)
    assert np.all(amp >= 0)
    i = core.normalize(rng.normal(size=(7, 5, 3)))
    assert mat.brdf(n, o, i, None).shape == (7, 5, 3)
    assert mat.diffuse_albedo(None, 7).shape == (7, 3)


@pytest.mark.parametrize("name", MATERIALS)
def test_lobes_match_analytic_brdf_at_normal_incidence(name):
    # reference: the analytic BRDF, integrated by peak quadrature (quadrature.lobe_fit_error)
    assert q.lobe_fit_error(MATERIALS[name](), N, N) < LOBE_FIT_NORMAL[name]


def test_white_furnace_gives_the_diffuse_albedo():
    # reference: ∫ a/π cos θ dω = a (the contract); specular switched off
    mat = M.BlinnPhong(kd=[0.2, 0.5, 0.9], ks=0.0, exponent=10)
    for deg in (0, 45, 80):
        alb = q.directional_albedo(mat, N, _view(deg), width=0.5, center=N)
        assert np.allclose(alb, [0.2, 0.5, 0.9], rtol=FURNACE_REL)


@pytest.mark.parametrize("exponent", [500.0, 5000.0])
def test_blinn_phong_energy_normalisation(exponent):
    # reference: for large n the specular albedo at normal incidence tends to ks (energy) and
    # to 4 ks with the thesis's (n+2)/(2π) (the half-vector Jacobian 1/(4 h·o) at h = n)
    for normalization, want in (("energy", 0.3), ("thesis", 1.2)):
        mat = M.BlinnPhong(kd=0, ks=0.3, exponent=exponent, normalization=normalization)
        alb = q.directional_albedo(mat, N, N, width=1 / np.sqrt(exponent), specular_only=True)
        assert alb[0] == pytest.approx(want, rel=4 / exponent + 1e-3)


@pytest.mark.parametrize(
    "make",
    [
        lambda: M.CookTorrance(m=0.1, f0=0.5),
        lambda: M.MetallicRoughness(base_color=1.0, metallic=1.0, roughness=0.15),
    ],
)
def test_microfacet_albedo_at_normal_incidence_is_f0(make):
    # reference: with a normalised NDF, ∫ D F G/(4 cos cos) cos dω_i → F0 at o = n for a
    # smooth surface (G ≈ 1, F ≈ F0 near the mirror direction)
    mat = make()
    alb = q.directional_albedo(mat, N, N, width=0.02, specular_only=True)
    f0 = mat.f0 if hasattr(mat, "f0") else np.ones(3)
    assert np.allclose(alb, f0, rtol=0.03)


def test_albedo_never_exceeds_one_for_energy_models():
    # invariant: the energy-normalised specular terms reflect at most all the light, at every
    # view angle tested (kd is added on top uncoupled, as in eq. 4, so only ρs is checked)
    for mat in (
        M.BlinnPhong(kd=0.6, ks=0.4, exponent=50),
        M.CookTorrance(kd=0.5, m=0.3, f0=0.5, ks=1.0),
        M.MetallicRoughness(base_color=0.9, metallic=1.0, roughness=0.4),
    ):
        for deg in (0, 40, 70, 85):
            alb = q.directional_albedo(mat, N, _view(deg), width=0.1, specular_only=True)
            assert np.all(alb <= 1.0 + 1e-6)


def test_specular_lobe_axis_is_the_mirror_direction(rng):
    mat = M.BlinnPhong()
    n = core.normalize(rng.normal(size=(20, 3)))
    o = core.normalize(n + 0.8 * rng.normal(size=(20, 3)))
    axes, _, _ = mat.specular_lobes(n, o)
    mirror = 2 * np.sum(o * n, 1, keepdims=True) * n - o
    assert np.allclose(axes[:, 0], core.normalize(mirror), atol=1e-12)


def test_metallic_roughness_channels_and_f0():
    # glTF 2.0: metallic in B, roughness in G; F0 = mix(0.04, base, metal); a = base (1 − metal)
    mr = np.zeros((1, 2, 3), np.uint8)
    mr[0, 0] = (0, 255, 0)  # left texel: rough, dielectric
    mr[0, 1] = (0, 51, 255)  # right texel: roughness 0.2, metal
    base = np.full((1, 2, 3), 255, np.uint8)
    mat = M.MetallicRoughness(
        base_color=(0.5, 0.25, 1.0, 1.0),
        metallic=1.0,
        roughness=1.0,
        base_color_texture=base,
        metallic_roughness_texture=mr,
    )
    uv = np.array([[0.25, 0.5], [0.75, 0.5]])
    b, metal, rough = mat.parameters(uv, 2)
    assert np.allclose(metal, [0, 1]) and np.allclose(rough, [1, 0.2])
    assert np.allclose(mat.diffuse_albedo(uv, 2), [[0.5, 0.25, 1.0], [0, 0, 0]])
    n = np.tile(N, (2, 1))
    _, _, amp = mat.specular_lobes(n, n, uv)
    # at o = n, F(o·n = 1) = F0 exactly: lobe colours are 0.04 grey and the base colour
    ratio = amp[:, 0] / amp[:, 0, :1]
    assert np.allclose(ratio[0], 1.0) and np.allclose(ratio[1], [1.0, 0.5, 2.0])
    with pytest.raises(PrtarError, match="texture coordinates"):
        mat.specular_lobes(n, n, None)


def test_svbrdf_exponent_follows_the_luminance_map():
    # reference: n = n_min (n_max/n_min)^lum, lum = texel/255 (linear data texture)
    tex = np.array([[0, 255, 128]], np.uint8)
    mat = M.BlinnPhongSVBRDF(tex, n_min=4, n_max=400)
    uv = np.array([[1 / 6, 0.5], [0.5, 0.5], [5 / 6, 0.5]])
    assert np.allclose(mat.exponent(uv), [4, 400, 4 * 100 ** (128 / 255)])
    n = np.tile(N, (3, 1))
    _, sharp, _ = mat.specular_lobes(n, n, uv)
    assert np.allclose(sharp[:, 0], mat.exponent(uv) / 4)  # warp at normal incidence
    with pytest.raises(PrtarError):
        mat.specular_lobes(n, n, None)


def test_svbrdf_kd_map_is_decoded_from_srgb():
    tex = np.zeros((1, 1), np.uint8)
    kd_map = np.full((1, 1, 3), 128, np.uint8)
    mat = M.BlinnPhongSVBRDF(tex, kd=0.5, kd_map=kd_map)
    alb = mat.diffuse_albedo(np.array([[0.3, 0.3]]), 1)
    assert np.allclose(alb, 0.5 * 0.2158605, rtol=1e-5)  # reference: sRGB 128/255 → 0.21586


def test_normal_map_on_metallic_roughness():
    nt = np.full((2, 2, 3), (255, 128, 255), np.uint8)  # tilted towards +u
    mat = M.MetallicRoughness(normal_texture=nt)
    n = np.tile(N, (1, 1))
    out = mat.shading_normals(n, np.array([[1.0, 0, 0, 1]]), np.array([[0.5, 0.5]]))
    assert out[0, 0] > 0.6 and out[0, 2] > 0.6
    with pytest.raises(PrtarError, match="tangents"):
        mat.shading_normals(n, None, np.array([[0.5, 0.5]]))


def test_gpu_uniforms_reproduce_the_lookup():
    # the documented GLSL lookup, done from the exported arrays, equals ggx_ndf_lobes
    mat = M.MetallicRoughness(roughness=0.37)
    u = mat.gpu_uniforms()
    r0, r1, size = u["ggx_roughness"][0], u["ggx_roughness"][-1], len(u["ggx_roughness"])
    x = (0.37 - r0) / (r1 - r0) * (size - 1)
    i, f = int(np.floor(x)), x - np.floor(x)
    s = u["ggx_scaled_sharpness"][i] * (1 - f) + u["ggx_scaled_sharpness"][i + 1] * f
    alpha2 = 0.37**4
    n = N[None]
    _, sharp, _ = M.lobes.ggx_ndf_lobes(n, 0.37, 2)
    assert np.allclose(sharp[0], s / alpha2, rtol=1e-5)


def test_bad_parameters_raise_prtar_error():
    with pytest.raises(PrtarError):
        M.BlinnPhong(exponent=-1)
    with pytest.raises(PrtarError):
        M.BlinnPhong(kd=[1, 2])
    with pytest.raises(PrtarError):
        M.MetallicRoughness(metallic=2)
    with pytest.raises(PrtarError):
        M.BlinnPhong(normalization="nope")


@pytest.mark.parametrize("name", MATERIALS)
def test_views_behind_the_surface_have_no_specular(name, rng):
    mat = MATERIALS[name]()
    n = np.tile(N, (4, 1))
    o = core.normalize(np.array([[1.0, 0, -0.01], [0.3, 0.2, -1], [1, 0, 0.2], [0, 0, 1]]))
    _, _, amp = mat.specular_lobes(n, o)
    assert np.all(amp[:2] == 0) and np.all(amp[2:].sum(axis=(1, 2)) > 0)
    i = core.normalize(rng.normal(size=(4, 6, 3)) + [0, 0, 1])
    spec = mat.specular_brdf(n, o, i)
    assert np.all(spec[:2] == 0)


#: float32 texture decoding vs float64 sRGB: relative error of one float32 rounding step
FLOAT32_TEXTURE_RTOL = 1e-6


def test_gltf_emission_is_factor_times_the_decoded_texture():
    # reference: glTF 2.0 — emitted radiance = emissiveFactor × sRGB-decoded emissiveTexture
    from prtar.color import srgb_to_linear
    from prtar.materials import from_gltf

    texture = np.zeros((2, 2, 3), np.uint8)
    texture[0, 0] = (255, 128, 0)
    texture[1, 1] = (10, 200, 90)
    material = from_gltf({"emissiveFactor": [2.0, 1.0, 0.5]}, {"emissiveTexture": texture})
    uv = np.array([[0.25, 0.25], [0.75, 0.75]])  # the texel centres (0, 0) and (1, 1)
    expected = np.array([2.0, 1.0, 0.5]) * srgb_to_linear(texture[[0, 1], [0, 1]] / 255.0)
    # textures are decoded to float32 (prtar.materials.texture.as_float_texture)
    np.testing.assert_allclose(material.emission(uv, 2), expected, rtol=FLOAT32_TEXTURE_RTOL)
    # no factor: nothing is emitted (glTF's default emissiveFactor is 0)
    assert not from_gltf({}, {"emissiveTexture": texture}).emission(uv, 2).any()
    assert not M.MetallicRoughness().emission(None, 3).any()
