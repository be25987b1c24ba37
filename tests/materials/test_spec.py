import numpy as np
import pytest

from prtar import materials as M
from prtar.errors import PrtarError


def test_blinn_phong_spec():
    m = M.from_spec("blinn-phong:exponent=200,kd=0.6,ks=0.3")
    assert isinstance(m, M.BlinnPhong)
    assert m.exponent == 200 and np.allclose(m.kd, 0.6) and np.allclose(m.ks, 0.3)


def test_ggx_spec_with_a_colour():
    m = M.from_spec("ggx:roughness=0.3,metallic=0,color=0.8,0.7,0.6")
    assert isinstance(m, M.MetallicRoughness)
    assert m.roughness == 0.3 and np.allclose(m.base_color, [0.8, 0.7, 0.6, 1.0])
    assert isinstance(M.from_spec("metallic-roughness:roughness=0.5"), M.MetallicRoughness)


def test_other_models_parse():
    assert M.from_spec("cook-torrance:m=0.2,f0=0.9,0.6,0.3").m == 0.2
    assert isinstance(M.from_spec("ward:alpha_x=0.2,alpha_y=0.1"), M.Ward)
    assert isinstance(M.from_spec("ashikhmin-shirley:nu=100,nv=10"), M.AshikhminShirley)
    laf = M.from_spec("lafortune:kd=0.4,lobe=-1,-1,1,30,lobe=0,0,1,5")
    assert laf.cosine_lobes.shape == (2, 4) and laf.cosine_lobes[1, 3] == 5


def test_svbrdf_sample_and_files(tmp_path):
    import cv2

    m = M.from_spec("svbrdf")
    assert isinstance(m, M.BlinnPhongSVBRDF)
    img = np.tile(np.arange(0, 256, 64, dtype=np.uint8), (4, 1))
    cv2.imwrite(str(tmp_path / "n.png"), img)
    m = M.from_spec(f"svbrdf:exponent_map={tmp_path / 'n.png'},kd=0.5,n_min=2,n_max=200")
    assert m.n_min == 2 and m.exponent(np.array([[1 / 8, 0.5]]))[0] == pytest.approx(2.0)


@pytest.mark.parametrize(
    "spec",
    [
        "chrome",
        "blinn-phong:exponent=abc",
        "blinn-phong:shininess=3",
        "blinn-phong:exponent=-3",
        "blinn-phong:kd=0.1,0.2",
        "blinn-phong:exponent=2,exponent=3",
        "ggx:roughness=3",
        "lafortune:lobe=1,2,3",
        "svbrdf:exponent_map=/no/such/file.png",
        "blinn-phong:200",
    ],
)
def test_bad_specs_raise_one_line_errors(spec):
    with pytest.raises(PrtarError) as err:
        M.from_spec(spec)
    assert "\n" not in str(err.value)


def test_from_gltf_bunny_material():
    # the bunny's material as stored in bunny.glb
    mat = {
        "name": "base",
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.8, 0.8, 0.8, 1],
            "roughnessFactor": 0.5,
            "metallicFactor": 0,
        },
    }
    m = M.from_gltf(mat, {})
    assert m.roughness == 0.5 and m.metallic == 0 and np.allclose(m.base_color[:3], 0.8)
    assert np.allclose(m.diffuse_albedo(None, 2), 0.8)


def test_from_gltf_defaults_and_textures_by_index():
    m = M.from_gltf(None)
    assert m.metallic == 1.0 and m.roughness == 1.0  # glTF defaults
    tex = np.full((2, 2, 3), 255, np.uint8)
    mat = {
        "pbrMetallicRoughness": {"baseColorTexture": {"index": 3}},
        "normalTexture": {"index": 0, "scale": 0.5},
    }
    m = M.from_gltf(mat, {3: tex, 0: np.full((2, 2, 3), 128, np.uint8)})
    assert m.base_color_texture is not None and m.normal_texture is not None
    assert m.normal_scale == 0.5


def test_from_gltf_with_the_mesh_loader():
    # the real bunny through prtar.visibility's loader (the layer before this one)
    from prtar import data
    from prtar.visibility.mesh import load_mesh

    mesh = load_mesh(data.path("bunny.glb"))
    m = M.from_gltf(mesh.material, mesh.textures)
    # reference: bunny.glb's JSON (baseColorFactor 0.8 grey, roughness 0.5, metallic 0)
    assert m.roughness == pytest.approx(0.5) and m.metallic == 0
    assert np.allclose(m.base_color[:3], 0.8, atol=1e-6)
