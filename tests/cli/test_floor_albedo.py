"""``--floor-albedo`` and ``--bounces`` on ``prtar render``: global illumination, as
``picture(floor_albedo=..., bounces=...)`` draws it; bad values are one line.

Reference values: the same command without the option (a black floor, today's pixels), and
the bounce's direction: it lights the object from below, so the object's lower half gains
more than its upper half.
"""

from __future__ import annotations

import numpy as np
import pytest

from prtar.cli import main
from prtar.render.image import read_image_linear
from tests.cli.test_bad_input import _run, files  # noqa: F401 (the shared fixture)

ARGS = ["--exposure", "0", "--tonemap", "clip", "--renderer", "numpy", "--size", "48x36"]


def _render(files, out, *extra):  # noqa: F811
    argv = ["render", files / "asset.prtar", "--light", files / "room.light", "-o", out]
    argv += ["--background", "none", "--camera", "orbit:30,10", *ARGS, "--quiet", *extra]
    assert main([str(a) for a in argv]) == 0
    return read_image_linear(out)


def test_the_floor_lights_the_object_from_below(files, tmp_path):  # noqa: F811
    black = _render(files, tmp_path / "black.png")
    white = _render(files, tmp_path / "white.png", "--floor-albedo", "0.9")
    zero = _render(files, tmp_path / "zero.png", "--floor-albedo", "0")
    np.testing.assert_array_equal(zero, black)  # albedo 0: the direct light alone
    none = _render(files, tmp_path / "none.png", "--floor-albedo", "0.9", "--bounces", "0")
    np.testing.assert_array_equal(none, black)  # no bounce gathered: the same
    one = _render(files, tmp_path / "one.png", "--floor-albedo", "0.9", "--bounces", "1")
    assert black.sum() < one.sum() < white.sum()  # each bounce adds light
    lit = black.sum(axis=2) > 0
    rows = np.nonzero(lit.any(axis=1))[0]
    mid = (rows[0] + rows[-1]) // 2
    gain = white.sum(axis=2) - black.sum(axis=2)
    assert gain[lit].min() >= -1e-6
    lower, upper = gain[mid:][lit[mid:]].mean(), gain[:mid][lit[:mid]].mean()
    assert lower > upper
    assert lower > 0.01 * black[lit].mean()


@pytest.mark.parametrize("value", ["x", "1.5", "-0.1", "0.5,0.5", "nan", "0.2,0.3,2"])
def test_a_bad_floor_albedo_is_one_line(files, tmp_path, capsys, value):  # noqa: F811
    out = tmp_path / "a.png"
    argv = ["render", files / "asset.prtar", "--light", files / "room.light", "-o", out]
    err = _run([*argv, "--floor-albedo", value], capsys, out)
    assert "--floor-albedo must be auto, A or R,G,B in [0, 1]" in err


def test_the_plain_backdrop_lends_its_grey_to_the_floor(files, tmp_path):  # noqa: F811
    # --background plain: auto is the backdrop's own grey (global illumination on); the
    # backdrop itself is the same display grey either way
    def plain(out, *extra):
        argv = ["render", files / "asset.prtar", "--light", files / "room.light", "-o", out]
        argv += ["--background", "plain", "--camera", "orbit:30,10", *ARGS, "--quiet", *extra]
        assert main([str(a) for a in argv]) == 0
        return read_image_linear(out)

    auto = plain(tmp_path / "auto.png")
    grey = plain(tmp_path / "grey.png", "--floor-albedo", "0.6")
    direct = plain(tmp_path / "direct.png", "--floor-albedo", "0")
    np.testing.assert_array_equal(auto, grey)
    assert auto.sum() > direct.sum()


@pytest.mark.parametrize("value", ["-1", "65"])
def test_a_bad_bounce_count_is_one_line(files, tmp_path, capsys, value):  # noqa: F811
    out = tmp_path / "a.png"
    argv = ["render", files / "asset.prtar", "--light", files / "room.light", "-o", out]
    err = _run([*argv, "--bounces", value], capsys, out)
    assert "--bounces must be in 0..64" in err
