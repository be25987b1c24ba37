import numpy as np
import pytest
import trimesh

from prtar import data
from prtar.errors import PrtarError
from prtar.visibility import load_mesh

PLACE_TOL = 1e-9


def test_bunny_glb_draco_placed_on_floor():
    m = load_mesh(data.path("bunny.glb"))
    assert m.vertices.shape == (2826, 3) and m.faces.shape == (5648, 3)
    lo, hi = m.vertices.min(axis=0), m.vertices.max(axis=0)
    assert abs(lo[2]) < PLACE_TOL
    np.testing.assert_allclose((lo[:2] + hi[:2]) / 2, 0, atol=PLACE_TOL)
    # reference: the file's bounds (trimesh, +Y up): y extent 1.8309 becomes the height
    assert hi[2] == pytest.approx(1.8309, abs=1e-3)
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1, atol=1e-6)
    # reference: bunny.glb material (data/README.md): baseColor 0.8 grey, rough 0.5
    assert m.material["baseColorFactor"][:3] == pytest.approx([0.8, 0.8, 0.8], abs=1e-2)
    assert m.material["roughnessFactor"] == pytest.approx(0.5)
    assert m.uvs is None


def test_normals_point_outwards_after_rotation():
    m = load_mesh(data.path("bunny.glb"))
    centre = m.vertices.mean(axis=0)
    outward = np.einsum("ij,ij->i", m.vertices - centre, m.normals) > 0
    assert outward.mean() > 0.8


def test_up_axis_scale_and_height(sphere_file, tmp_path):
    # a marker vertex at file (0, 0, 2) on a box tall along file +Y
    box = trimesh.creation.box(extents=(1.0, 3.0, 0.5))
    path = tmp_path / "box.obj"
    box.export(path)
    m = load_mesh(path, up="+Y")
    np.testing.assert_allclose(np.ptp(m.vertices, axis=0), [1.0, 0.5, 3.0], atol=1e-9)
    m = load_mesh(path, up="+Y", scale=0.1)
    np.testing.assert_allclose(np.ptp(m.vertices, axis=0), [0.1, 0.05, 0.3], atol=1e-9)
    m = load_mesh(path, up="+Y", height=0.6)
    np.testing.assert_allclose(np.ptp(m.vertices, axis=0), [0.2, 0.1, 0.6], atol=1e-9)
    # the recorded placement maps the file's vertices onto the stored ones
    src = np.asarray(trimesh.load(path, force="mesh").vertices)
    placed = src @ m.source_to_local[:3, :3].T + m.source_to_local[:3, 3]
    np.testing.assert_allclose(np.sort(placed, axis=0), np.sort(m.vertices, axis=0), atol=1e-9)
    s = load_mesh(sphere_file, up="+Z", place_on_floor=False)
    np.testing.assert_allclose(s.vertices.mean(axis=0), 0, atol=1e-9)


@pytest.mark.parametrize(
    "content, problem",
    [
        ("", "no triangles|cannot read"),
        ("this is not a mesh\n", "no triangles|cannot read"),
        ("v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "NaN"),
        ("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "degenerate"),
    ],
)
def test_bad_meshes_name_the_file(tmp_path, content, problem):
    path = tmp_path / "bad.obj"
    path.write_text(content)
    with pytest.raises(PrtarError, match=problem) as info:
        load_mesh(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


def test_missing_file_and_bad_up(tmp_path):
    with pytest.raises(PrtarError, match="no such mesh file"):
        load_mesh(tmp_path / "nothing.glb")
    with pytest.raises(PrtarError, match="up axis"):
        load_mesh(data.path("bunny.glb"), up="Y")


def test_a_file_with_two_materials_keeps_each_parts_material(tmp_path):
    # reference: a GLB made here from two boxes, a red dielectric and a blue metal
    # (tests/two_boxes.py), their factors as two_boxes wrote them (8-bit colours)
    import warnings

    from prtar.errors import PrtarWarning
    from tests import two_boxes

    path = tmp_path / "two.glb"
    two_boxes.write(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", PrtarWarning)  # nothing to warn about any more
        mesh = load_mesh(path)
    assert sorted(p.name for p in mesh.parts) == sorted(two_boxes.BOXES)
    for part in mesh.parts:
        colour, metal, rough = two_boxes.BOXES[part.name]
        np.testing.assert_allclose(part.material["baseColorFactor"], colour, atol=0.5 / 255)
        assert part.material["metallicFactor"] == metal
        # its faces and vertices: a contiguous block, every face inside its own vertices
        faces = mesh.faces[part.faces[0] : part.faces[1]]
        assert len(faces) == 12
        assert faces.min() >= part.vertices[0] and faces.max() < part.vertices[1]
    assert mesh.material == mesh.parts[0].material  # the first part's, for one-material code


def test_a_gltf_tangent_attribute_is_kept(tmp_path):
    # reference: a quad written with a TANGENT that MikkTSpace would not give (−y, w = −1)
    import json
    import struct

    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], np.float32)
    n = np.tile(np.float32([0, 0, 1]), (4, 1))
    t = np.tile(np.float32([0, -1, 0, -1]), (4, 1))
    uv = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], np.float32)
    idx = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    blobs = [v.tobytes(), n.tobytes(), t.tobytes(), uv.tobytes(), idx.tobytes()]
    offsets = np.cumsum([0] + [len(b) for b in blobs])
    binary = b"".join(blobs)
    binary += b"\0" * (-len(binary) % 4)
    kinds = [("VEC3", 5126, 4), ("VEC3", 5126, 4), ("VEC4", 5126, 4), ("VEC2", 5126, 4)]
    accessors = [
        {"bufferView": i, "componentType": c, "count": cnt, "type": k}
        for i, ((k, c, _), cnt) in enumerate(zip(kinds, [4, 4, 4, 4], strict=True))
    ]
    accessors[0].update(min=[0, 0, 0], max=[1, 1, 0])
    accessors.append({"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"})
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [
            {
                "primitives": [
                    {
                        "attributes": {"POSITION": 0, "NORMAL": 1, "TANGENT": 2, "TEXCOORD_0": 3},
                        "indices": 4,
                    }
                ]
            }
        ],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": int(o), "byteLength": len(b)}
            for o, b in zip(offsets, blobs, strict=False)
        ],
        "accessors": accessors,
    }
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(binary), 0x004E4942) + binary
    path = tmp_path / "tangent.glb"
    path.write_bytes(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)
    mesh = load_mesh(path, up="+Z", place_on_floor=False)
    assert mesh.tangents is not None
    np.testing.assert_allclose(mesh.tangents, t, atol=1e-6)


def test_the_files_own_normals_and_split_vertices_are_kept(tmp_path):
    # reference: a box written with 36 unshared vertices carrying their face normals (hard
    # edges); smoothing them would turn each corner normal diagonal
    box = trimesh.creation.box((0.1, 0.1, 0.1))
    box.unmerge_vertices()
    normals = box.face_normals.repeat(3, axis=0)
    flat = trimesh.Trimesh(box.vertices, box.faces, vertex_normals=normals, process=False)
    flat.export(tmp_path / "flat.glb", include_normals=True)
    mesh = load_mesh(tmp_path / "flat.glb")
    assert len(mesh.vertices) == 36
    # +Y up in the file becomes +Z: every normal still along one axis
    np.testing.assert_allclose(np.abs(mesh.normals).max(axis=1), 1.0, atol=1e-6)


def _glb_with_texture_transform(path, uv, transform):
    """A textured box GLB (trimesh's writer) with ``transform`` added to its material."""
    import json
    import struct

    from PIL import Image
    from trimesh.visual.material import PBRMaterial

    box = trimesh.creation.box((0.1, 0.1, 0.1))
    box.unmerge_vertices()
    image = Image.fromarray(np.full((4, 4, 3), 128, np.uint8))
    material = PBRMaterial(name="paint", baseColorTexture=image)
    box.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    raw = box.export(file_type="glb")
    length, _ = struct.unpack_from("<II", raw, 12)
    doc = json.loads(raw[20 : 20 + length])
    texture = doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]
    texture["extensions"] = {"KHR_texture_transform": transform}
    doc["extensionsUsed"] = ["KHR_texture_transform"]
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    rest = raw[20 + length :]
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    path.write_bytes(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


def test_khr_texture_transform_moves_the_uvs(tmp_path):
    # reference: the extension's formula written out per coordinate, in glTF's texture space
    # (v down; trimesh hands out v_up = 1 − v)
    uv = np.random.default_rng(0).uniform(0, 1, (36, 2))
    u, v = uv[:, 0], 1.0 - uv[:, 1]
    path = tmp_path / "moved.glb"
    _glb_with_texture_transform(path, uv, {"offset": [0.25, 0.5], "scale": [2.0, 3.0]})
    got = load_mesh(path).uvs  # glTF convention, as the file stores them
    np.testing.assert_allclose(got[:, 0], 2.0 * u + 0.25, atol=1e-6)
    np.testing.assert_allclose(got[:, 1], 3.0 * v + 0.5, atol=1e-6)
    _glb_with_texture_transform(path, uv, {"rotation": np.pi / 2})
    got = load_mesh(path).uvs
    # rotation r: u' = cos r u + sin r v, v' = −sin r u + cos r v
    np.testing.assert_allclose(got[:, 0], v, atol=1e-6)
    np.testing.assert_allclose(got[:, 1], -u, atol=1e-6)


def test_texture_samplers_are_read_per_slot(tmp_path):
    # reference: the samplers tests/sampled_quad.py wrote into the file, and OpenGL's texel
    # selection written out in tests/materials/test_texture.py at the quad's uvs (−1 … 2)
    from prtar.materials import from_gltf
    from prtar.materials import texture as tx
    from tests import sampled_quad
    from tests.materials.test_texture import _gl_lookup

    path = tmp_path / "quad.glb"
    textures = {
        "baseColorTexture": sampled_quad.texture(0),
        "metallicRoughnessTexture": sampled_quad.texture(1),
    }
    clamp_mirror = {"wrapS": 33071, "wrapT": 33648, "magFilter": 9728, "minFilter": 9984}
    samplers = {"baseColorTexture": clamp_mirror, "metallicRoughnessTexture": {"wrapS": 10497}}
    sampled_quad.write(path, samplers, textures)
    mesh = load_mesh(path)
    # the default sampler (REPEAT, LINEAR) is not kept; minFilter is not read
    assert mesh.parts[0].samplers == {
        "baseColorTexture": {"wrapS": 33071, "wrapT": 33648, "magFilter": 9728}
    }
    np.testing.assert_allclose([mesh.uvs.min(), mesh.uvs.max()], sampled_quad.UV_RANGE, atol=1e-6)
    material = from_gltf(mesh.material, mesh.textures, mesh.samplers)
    assert material.sampler("base_color") == tx.Sampler(tx.CLAMP_TO_EDGE, tx.MIRRORED_REPEAT, True)
    assert material.sampler("metallic_roughness") == tx.Sampler()
    uv = np.random.default_rng(3).uniform(*sampled_quad.UV_RANGE, (200, 2))
    base, _, _ = material.parameters(uv, len(uv))
    linear = tx.srgb_to_linear(textures["baseColorTexture"] / 255.0)
    expected = [_gl_lookup(linear, u, v, tx.CLAMP_TO_EDGE, tx.MIRRORED_REPEAT, True) for u, v in uv]
    np.testing.assert_allclose(base, expected, atol=1e-6)


def test_a_bad_or_unmatched_sampler_is_said(tmp_path):
    from prtar.errors import PrtarWarning
    from tests import sampled_quad

    path = tmp_path / "bad.glb"
    sampled_quad.write(path, {"baseColorTexture": {"wrapS": 10496}})
    with pytest.raises(PrtarError, match="bad.glb.*sampler 0.*wrap_s 10496"):
        load_mesh(path)
    sampled_quad.write(path, {"baseColorTexture": {"wrapT": 33071}}, named=False)
    with pytest.warns(PrtarWarning, match="unnamed material 0 has texture samplers"):
        mesh = load_mesh(path)
    assert mesh.parts[0].samplers == {}


def test_textures_are_not_upside_down(tmp_path):
    # reference: a texture red in its top half, blue below, and a glTF texture coordinate
    # v = 0.25 written in the file (glTF: v runs down from the top row) — that is red
    import json
    import struct

    from PIL import Image
    from trimesh.visual.material import PBRMaterial

    from prtar.materials import from_gltf

    texture = np.zeros((8, 8, 3), np.uint8)
    texture[:4] = (255, 0, 0)
    texture[4:] = (0, 0, 255)
    box = trimesh.creation.box((0.1, 0.1, 0.1))
    box.unmerge_vertices()
    uv = np.tile([0.5, 0.75], (len(box.vertices), 1))  # trimesh's v up
    material = PBRMaterial(name="p", baseColorTexture=Image.fromarray(texture))
    box.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    raw = box.export(file_type="glb")
    length, _ = struct.unpack_from("<II", raw, 12)
    doc = json.loads(raw[20 : 20 + length])
    accessor = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]]
    view = doc["bufferViews"][accessor["bufferView"]]
    start = 20 + length + 8 + view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    in_file = np.frombuffer(raw[start : start + 8], np.float32)
    np.testing.assert_allclose(in_file, [0.5, 0.25])  # what the file says
    path = tmp_path / "redblue.glb"
    path.write_bytes(raw)
    mesh = load_mesh(path)
    np.testing.assert_allclose(mesh.uvs[0], in_file, atol=1e-6)
    base, _, _ = from_gltf(mesh.material, mesh.textures).parameters(mesh.uvs[:1], 1)
    np.testing.assert_allclose(base[0], [1.0, 0.0, 0.0], atol=1e-6)


def test_emissive_and_occlusion_are_read(tmp_path):
    # reference: the factors and images written into the GLB here
    from PIL import Image
    from trimesh.visual.material import PBRMaterial

    glow = np.full((4, 4, 3), (200, 100, 0), np.uint8)
    ao = np.full((4, 4, 3), 90, np.uint8)
    box = trimesh.creation.box((0.1, 0.1, 0.1))
    box.unmerge_vertices()
    material = PBRMaterial(
        name="lamp",
        emissiveFactor=[1.0, 0.5, 0.25],
        emissiveTexture=Image.fromarray(glow),
        occlusionTexture=Image.fromarray(ao),
    )
    uv = np.full((len(box.vertices), 2), 0.5)
    box.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    box.export(tmp_path / "lamp.glb")
    mesh = load_mesh(tmp_path / "lamp.glb")
    np.testing.assert_allclose(mesh.material["emissiveFactor"], [1.0, 0.5, 0.25])
    np.testing.assert_array_equal(mesh.textures["emissiveTexture"][0, 0, :3], (200, 100, 0))
    assert mesh.textures["occlusionTexture"][0, 0, 0] == 90  # kept, not applied (mesh.py)
