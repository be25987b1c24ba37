"""A short synthetic marker sequence shared by the AR tests (rendered once per session), and
the inputs of a scene drawing a small sphere on its marker."""

import numpy as np
import pytest

from prtar.ar import synthetic
from prtar.ar.video import VideoWriter


@pytest.fixture(scope="session")
def sequence():
    # 20 orbit frames, 10 still, 14 panning away and back: ~3 s to render here.
    poses, segments = synthetic.trajectory(n_orbit=20, n_still=10, n_away=14)
    return synthetic.generate("city", poses=poses, segments=segments, seed=3)


@pytest.fixture(scope="session")
def sequence_video(sequence, tmp_path_factory):
    """The sequence as an mp4 (mp4v) plus its calibration YAML, as a user would have them."""
    import numpy as np

    from prtar.ar import calibration
    from prtar.ar.video import VideoWriter

    d = tmp_path_factory.mktemp("video")
    path = d / "seq.mp4"
    with VideoWriter(path, 30.0, sequence.size) as w:
        for f in sequence.frames:
            w.write(f)
    calib = d / "calib.yaml"
    calibration.save(
        calib, calibration.Calibration(sequence.camera_matrix, np.zeros(5), sequence.size)
    )
    return path, calib


#: The sphere drawn by the AR tests (metres).
SPHERE_RADIUS = 0.04


@pytest.fixture(scope="session")
def ar_inputs(sequence, sequence_video, tmp_path_factory):
    """A sphere asset (real precompute, low resolution), a small sky map, a scene file and
    a short clip: 6 tracked frames then the pan where the marker is lost."""
    import trimesh

    from prtar.lighting.envmap import write_environment
    from prtar.sg import grids
    from prtar.visibility import Mesh, precompute

    d = tmp_path_factory.mktemp("ar")
    ico = trimesh.creation.icosphere(subdivisions=2, radius=SPHERE_RADIUS)
    mesh = Mesh(
        np.asarray(ico.vertices) + [0, 0, SPHERE_RADIUS],
        np.asarray(ico.faces),
        np.asarray(ico.vertices) / SPHERE_RADIUS,
    )
    precompute(mesh, resolution=8, floor_extent=0.3, floor_resolution=8, progress=False).save(
        d / "sphere.prtar"
    )
    # The light: an SG world (a sky lobe and a sun lobe) as a real Light file — its
    # prefiltered levels from the real prefilter of that map, no fit needed (fast).
    from prtar.lighting import prefilter
    from prtar.lighting.light import Light
    from prtar.sg import SGArray, evaluate

    lobes = SGArray([[0, 0, 1.0], [0.3, 0.2, 0.93]], [1.0, 300.0], [[1.0] * 3, [40.0] * 3])
    dirs = grids.equirect_directions(32, 64).reshape(-1, 3)
    sky = evaluate(dirs, lobes.axes, lobes.sharpness, lobes.amplitude).reshape(32, 64, 3)
    sky = sky.astype(np.float32)
    Light(lobes, prefilter.prefilter(sky), environment=sky).save(d / "sky.light")
    write_environment(d / "sky.exr", sky)
    _, calib = sequence_video
    (d / "scene.toml").write_text(f"""
[marker]
dictionary = "4x4_50"
id = 0
size = 0.15
[camera]
calibration = "{calib}"
exposure = {sequence.exposure}
[asset]
path = "sphere.prtar"
[light]
kind = "light"
path = "sky.light"
""")
    lost = np.flatnonzero(~sequence.marker_visible)
    keep = list(range(3)) + list(range(lost[0] - 1, lost[0] + 7))
    clip = d / "clip.mp4"
    with VideoWriter(clip, 30.0, sequence.size) as w:
        for i in keep:
            w.write(sequence.frames[i])
    short = d / "short.mp4"
    with VideoWriter(short, 30.0, sequence.size) as w:
        w.write(sequence.frames[0])
    return d, clip, keep, short
