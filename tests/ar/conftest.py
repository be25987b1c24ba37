"""A short synthetic marker sequence shared by the AR tests (rendered once per session)."""

import pytest

from prtar.ar import synthetic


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
