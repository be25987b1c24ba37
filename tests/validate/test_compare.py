"""A small-resolution validation run: prtar and the baselines against Mitsuba 3.

Scene: a 0.1 m sphere on the floor under an SG world (a soft sun, λ = 150, 40° up, plus a
dim sky lobe), so prtar's light is exact and its error is the visibility and cosine
approximations (docs/method.md §3, §5); Mitsuba sees the same world as a 128 × 256 envmap.
"""

import numpy as np
import pytest

pytest.importorskip("mitsuba", reason="Mitsuba 3 not installed (pip install 'prtar[reference]')")

from prtar.cli.validate import material_for  # noqa: E402
from prtar.validate import compare, report  # noqa: E402
from tests.validate import scenes  # noqa: E402

#: Measured on this scene (48 × 48, 64 spp, llvm_ad_rgb, seeds 0/1): prtar numpy 34.3 dB vs
#: Mitsuba direct on object + floor (noise floor 44.7 dB); bound 1.8 dB below, for other
#: CPUs and the scalar variant.
PRTAR_PSNR_MIN_DB = 32.5
#: prtar's measured lead over the better baseline on this scene is 5.1 dB; require 1.
LEAD_DB = 1.0


@pytest.fixture(scope="module")
def validation():
    asset = scenes.sphere_asset(radius=0.1, subdivisions=3, resolution=16)
    az, el = np.radians(30.0), np.radians(40.0)
    sun = [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
    light = scenes.sg_world(
        [sun, [0.0, 0.0, 1.0]], [150.0, 1.0], [[40.0, 38.0, 35.0], [0.3, 0.35, 0.4]], (128, 256)
    )
    camera = compare.default_camera(asset.vertices, 48)
    return compare.run(
        asset,
        light,
        material_for("diffuse", None),
        camera,
        spp=64,
        gi=False,
        methods=[compare.PRTAR_NUMPY, compare.POINT_LIGHTS, compare.SH_PRT],
    )


def _psnr(validation, method, region="all"):
    for row in validation.metrics:
        if (row["method"], row["reference"], row["region"]) == (method, "mitsuba direct", region):
            return row["psnr_db"]
    raise KeyError(method)


def test_prtar_stays_within_its_measured_error(validation):
    assert not validation.errors
    assert _psnr(validation, compare.PRTAR_NUMPY) >= PRTAR_PSNR_MIN_DB


def test_prtar_is_ahead_of_both_baselines(validation):
    mine = _psnr(validation, compare.PRTAR_NUMPY)
    assert mine >= _psnr(validation, compare.POINT_LIGHTS) + LEAD_DB
    assert mine >= _psnr(validation, compare.SH_PRT) + LEAD_DB


def test_regions_and_noise_floor(validation):
    regions = validation.regions
    assert regions["object"].any() and regions["floor"].any()
    assert not (regions["object"] & regions["floor"]).any()
    # The noise floor bounds what can be measured; prtar must not beat it by more than the
    # noise estimate's own scatter (a sign that the comparison is broken, not that prtar is
    # better than the truth).
    assert validation.noise_floor_db["mitsuba direct"] > _psnr(validation, compare.PRTAR_NUMPY)


def test_report_is_written(validation, tmp_path):
    import json

    index = report.write(validation, tmp_path / "rep")
    page = index.read_text(encoding="utf-8")
    assert "PSNR" in page and "mitsuba_direct.png" in page
    data = json.loads((tmp_path / "rep" / "metrics.json").read_text())
    assert {r["method"] for r in data["metrics"]} >= {compare.PRTAR_NUMPY, compare.SH_PRT}
    assert (tmp_path / "rep" / "prtar_numpy_error.png").is_file()
