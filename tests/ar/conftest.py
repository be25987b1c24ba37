"""A short synthetic marker sequence shared by the AR tests (rendered once per session)."""

import pytest

from prtar.ar import synthetic


@pytest.fixture(scope="session")
def sequence():
    # 20 orbit frames, 10 still, 14 panning away and back: ~3 s to render here.
    poses, segments = synthetic.trajectory(n_orbit=20, n_still=10, n_away=14)
    return synthetic.generate("city", poses=poses, segments=segments, seed=3)
