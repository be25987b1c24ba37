"""The Mitsuba export matches prtar's conventions: envmap orientation, camera, BSDF, depth."""

import numpy as np
import pytest

from prtar.lighting.envmap import sample_equirect
from prtar.render.camera import Camera
from prtar.sg import grids

mitsuba = pytest.importorskip("mitsuba", reason="Mitsuba 3 not installed (prtar[reference])")

from prtar.validate import mitsuba_scene as ms  # noqa: E402

#: float32 interpolation in Mitsuba's texture vs prtar's cv2.remap bilinear lookup.
LOOKUP_TOL = 2e-3
#: Centroid of a tiny emitting sphere vs its projected centre (pixels): the sphere's
#: perspective bulge plus box-filtered Monte Carlo noise at 64 spp.
PROJECTION_TOL_PX = 0.1


@pytest.fixture(scope="module")
def mi():
    return ms.load_mitsuba()


def _eval_envmap(mi, environment, directions):
    import drjit as dr

    emitter = mi.load_dict(ms.envmap_dict(mi, environment))
    si = dr.zeros(mi.SurfaceInteraction3f, len(directions))
    d = -np.asarray(directions, dtype=np.float32)  # wi points away from the emitter
    si.wi = mi.Vector3f(d[:, 0], d[:, 1], d[:, 2])
    out = np.asarray(emitter.eval(si))
    return out.T if out.shape[0] == 3 and out.shape[-1] != 3 else out


def test_envmap_eval_matches_prtar_lookup(mi):
    # reference: prtar.lighting.envmap.sample_equirect (the map lookup every prtar layer uses)
    rng = np.random.default_rng(1)
    env = rng.uniform(0.0, 1.0, (16, 32, 3)).astype(np.float32)
    centres = grids.equirect_directions(16, 32).reshape(-1, 3)
    random = rng.normal(size=(2000, 3))
    random /= np.linalg.norm(random, axis=1, keepdims=True)
    poles = np.array([[0, 0, 1.0], [0, 0, -1.0], [1e-3, 0, 1.0], [0, 1e-3, -1.0]])
    poles /= np.linalg.norm(poles, axis=1, keepdims=True)
    for d in (centres, random, poles):
        got = _eval_envmap(mi, env, d)
        want = sample_equirect(env, d)
        assert np.abs(got - want).max() < LOOKUP_TOL


def test_envmap_sampling_heads_for_the_one_bright_texel(mi):
    # reference: a single texel a million times brighter than the rest at θ = 60°, φ = 45°
    # (prtar's grid): Mitsuba's importance sampling from the origin must pick its direction,
    # independently of the lookup test's interpolation detail.
    import drjit as dr

    h, w = 32, 64
    env = np.full((h, w, 3), 1e-3, np.float32)
    i, j = h // 3, w // 8
    env[i, j] = 1e3
    light_dir = grids.equirect_directions(h, w)[i, j]
    emitter = mi.load_dict(ms.envmap_dict(mi, env))
    n = 4096
    ref = dr.zeros(mi.Interaction3f, n)
    u = np.random.default_rng(2).uniform(size=(n, 2)).astype(np.float32)
    ds, _ = emitter.sample_direction(ref, mi.Point2f(u[:, 0], u[:, 1]))
    d = np.asarray(ds.d)
    d = d.T if d.shape[0] == 3 else d
    assert np.median(d @ light_dir) > np.cos(np.radians(8.0))


def test_unmodified_file_reads_the_same_in_mitsuba(mi, tmp_path):
    # reference: Mitsuba's own envmap loading the EXR file as written (no resampling, no
    # mirrored columns), rotated only by ENV_TO_WORLD: a lamp in the file must light from the
    # direction prtar reads for it, and not from its mirror image.
    import drjit as dr

    from prtar.lighting.envmap import read_environment, write_environment

    h, w = 32, 64
    env = np.full((h, w, 3), 1e-3, np.float32)
    i, j = 10, 13  # θ ≈ 59°, u ≈ 0.21: a lamp towards +Y, off the symmetry planes
    env[i, j] = 1e3
    path = tmp_path / "lamp.exr"
    write_environment(path, env)
    lamp = grids.equirect_directions(h, w)[i, j]
    mirrored = lamp * np.array([1.0, -1.0, 1.0])
    assert np.argmax(read_environment(path).sum(-1)) == i * w + j
    emitter = mi.load_dict(
        {
            "type": "envmap",
            "filename": str(path),
            "to_world": mi.ScalarTransform4f(ms.ENV_TO_WORLD.tolist()),
        }
    )
    n = 4096
    u = np.random.default_rng(3).uniform(size=(n, 2)).astype(np.float32)
    ds, _ = emitter.sample_direction(dr.zeros(mi.Interaction3f, n), mi.Point2f(u[:, 0], u[:, 1]))
    d = np.asarray(ds.d)
    d = d.T if d.shape[0] == 3 else d
    # a texel is 5.6° wide; Mitsuba puts its rows' centres on the row edges (half a row off)
    assert np.median(d @ lamp) > np.cos(np.radians(8.0))
    assert np.median(d @ mirrored) < np.cos(np.radians(30.0))
    # and prtar's lighting fit, from the same file, puts its brightest lobe there too
    from prtar.lighting import from_environment

    light = from_environment(read_environment(path))
    brightest = light.lobes.axes[np.argmax(light.lobes.amplitude.sum(-1))]
    assert brightest @ lamp > np.cos(np.radians(8.0))


def test_camera_projects_like_opencv(mi):
    # reference: Camera.project (OpenCV K, pixel centres at integers) of a small emitter's
    # centre vs the centroid of its image in Mitsuba.
    cam = Camera.orbit(30.0, 25.0, 3.0, target=(0.1, 0.0, 0.2), width=96, height=64)
    cam.K[0, 2] -= 7.3  # an off-centre principal point, as a real calibration has
    cam.K[1, 2] += 4.1
    point = np.array([0.35, -0.2, 0.4])
    want = cam.project(point[None])[0]
    scene = mi.load_dict(
        {
            "type": "scene",
            "integrator": {"type": "direct"},
            "sensor": ms.sensor_dict(mi, cam.K, cam.world_to_camera, 96, 64, 64),
            "ball": {
                "type": "sphere",
                "center": point.tolist(),
                "radius": 0.02,
                "emitter": {"type": "area", "radiance": {"type": "rgb", "value": 1.0}},
            },
        }
    )
    img = np.asarray(mi.render(scene))[..., 0]
    v, u = np.mgrid[0:64, 0:96]
    got = np.array([(img * u).sum(), (img * v).sum()]) / img.sum()
    assert np.abs(got - want).max() < PROJECTION_TOL_PX


def test_sensor_rejects_non_square_pixels(mi):
    from prtar.errors import PrtarError

    K = np.array([[100.0, 0, 50], [0, 90.0, 40], [0, 0, 1]])
    with pytest.raises(PrtarError, match="fx = fy"):
        ms.sensor_dict(mi, K, np.eye(4), 100, 80, 4)


def _mitsuba_brdf(mi, material, views, incident):
    """Mitsuba's BSDF value f (without its cosine) for normal +Z.  (n, 3), (n, 3) → (n, 3)"""
    import drjit as dr

    bsdf = mi.load_dict(ms.bsdf_dict(material))
    si = dr.zeros(mi.SurfaceInteraction3f, len(views))
    si.sh_frame = mi.Frame3f(mi.Vector3f(0, 0, 1))
    si.n = mi.Normal3f(0, 0, 1)
    si.wi = mi.Vector3f(*views.T.astype(np.float32))
    wo = mi.Vector3f(*incident.T.astype(np.float32))
    value = np.asarray(bsdf.eval(mi.BSDFContext(), si, wo))
    value = value.T if value.shape[0] == 3 else value
    return value / incident[:, 2:3]


def _hemisphere(rng, n):
    d = rng.normal(size=(n, 3))
    d[:, 2] = np.abs(d[:, 2]) + 1e-3
    return d / np.linalg.norm(d, axis=1, keepdims=True)


#: Cosine-weighted relative L1 difference, Mitsuba's GGX blend vs prtar's glTF BRDF at
#: roughness 0.3: measured 0.032 (seed 0, 20 000 pairs; Fresnel and Smith differences, see
#: ``bsdf_dict``), bound set 25 % above.
GGX_MAPPING_L1 = 0.04
#: The same for a GGX metal (base 0.9, metallic 1, roughness 0.3): measured 0.022.
METAL_MAPPING_L1 = 0.03


def test_bsdf_mapping_against_prtar_brdf(mi):
    # reference: prtar.materials Material.brdf, the analytic BRDF the ground truth integrates.
    from prtar.materials.material import BlinnPhong, MetallicRoughness

    rng = np.random.default_rng(0)
    views, incident = _hemisphere(rng, 4000), _hemisphere(rng, 4000)
    normals = np.tile([0.0, 0.0, 1.0], (4000, 1))
    lambert = BlinnPhong(kd=[0.6, 0.4, 0.2], ks=0.0)
    got = _mitsuba_brdf(mi, lambert, views, incident)
    want = lambert.brdf(normals, views, incident[:, None])[:, 0]
    assert np.allclose(got, want, rtol=1e-5)
    w = (views[:, 2] * incident[:, 2])[:, None]
    for material, bound in (
        (MetallicRoughness(base_color=(0.8, 0.8, 0.8), roughness=0.3), GGX_MAPPING_L1),
        (
            MetallicRoughness(base_color=(0.9, 0.9, 0.9), metallic=1.0, roughness=0.3),
            METAL_MAPPING_L1,
        ),
    ):
        got = _mitsuba_brdf(mi, material, views, incident)
        want = material.brdf(normals, views, incident[:, None])[:, 0]
        assert (np.abs(got - want) * w).sum() / (want * w).sum() < bound
