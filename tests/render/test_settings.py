"""``prtar.render.settings``: typed settings, the one place "auto" is decided, the one producer
of the object program's defines, and the presets the commands draw with.

Reference values: the rules the renderers followed before the settings were typed, written
out here (GLRenderer's "auto" anti-aliasing, specular AA and refinement; the AR loop's options
on a CPU rasteriser; the defines ``object_sources`` wrote for each specular AA variant).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from prtar.errors import PrtarError
from prtar.render import settings
from prtar.render.settings import Antialias, Device, Diffuse, Sampling, Shading, SpecularAA

CPU = Device(software=True, max_samples=8)
GPU = Device(software=False, max_samples=8, sample_shading=True)


def test_auto_is_decided_by_the_device():
    shading, sampling = settings.resolve(Shading(), Sampling(), CPU)
    assert sampling.antialias == Antialias.COVERAGE and sampling.samples == 4
    assert shading.specular_aa == SpecularAA.TAPS
    assert sampling.refine == settings.REFINE_THRESHOLD
    shading, sampling = settings.resolve(Shading(), Sampling(), GPU)
    assert sampling.antialias == Antialias.MSAA and shading.specular_aa == SpecularAA.TAPS
    # one sample: no anti-aliasing, so neither specular AA nor the refinement
    shading, sampling = settings.resolve(Shading(), Sampling(samples=1), GPU)
    assert sampling.antialias == Antialias.NONE
    assert shading.specular_aa == SpecularAA.OFF and sampling.refine == 0.0
    # more samples than the driver allows are clamped
    assert settings.resolve(Shading(), Sampling(samples=64), GPU)[1].samples == 8


def test_auto_diffuse_follows_the_device_and_the_normal_map():
    auto = Sampling(diffuse=Diffuse.AUTO)
    assert settings.resolve(Shading(), auto, CPU)[1].diffuse == Diffuse.VERTEX
    assert settings.resolve(Shading(), auto, CPU, normal_map=True)[1].diffuse == Diffuse.PIXEL
    assert settings.resolve(Shading(), auto, GPU)[1].diffuse == Diffuse.PIXEL


def test_what_a_device_cannot_do_is_one_line():
    with pytest.raises(PrtarError, match="per-sample shading"):
        settings.resolve(Shading(), Sampling(antialias="sample"), CPU)
    assert settings.resolve(Shading(), Sampling(antialias="sample"), GPU)[1].antialias == "sample"


def test_bad_values_name_the_choices():
    with pytest.raises(PrtarError, match="cosine must be one of sg, accurate, got 'cos'"):
        Shading(cosine="cos")
    with pytest.raises(PrtarError, match="specular_aa must be one of auto, off, taps"):
        Shading(specular_aa="yes")
    with pytest.raises(PrtarError, match="max_components must be a count"):
        Shading(max_components=-1)
    with pytest.raises(PrtarError, match="refine must be a threshold"):
        Sampling(refine=-0.5)
    with pytest.raises(TypeError, match="no such setting: sampels"):
        settings.STILL.replace(sampels=4)


def test_legacy_spellings_become_enums():
    assert Shading(specular_aa=True).specular_aa == SpecularAA.TAPS
    assert Shading(specular_aa=False).specular_aa == SpecularAA.OFF
    assert Shading(specular_aa=None).specular_aa == SpecularAA.AUTO
    assert Sampling(refine=True).refine == settings.REFINE_THRESHOLD
    assert Sampling(refine=False).refine == 0.0
    assert Shading(cosine="accurate").cosine is settings.Cosine.ACCURATE


def test_settings_are_frozen_and_hashable():
    a, b = Shading(max_lobes=8), Shading(max_lobes=8)
    assert a == b and hash(a) == hash(b)
    assert len({a: 1, b: 2, Shading(): 3}) == 2  # a program cache keyed by them
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.max_lobes = 4


def test_defines_of_each_specular_aa_variant():
    # reference: object_sources' defines before the settings were typed
    sampling = Sampling(diffuse=Diffuse.PIXEL)
    expected = {
        SpecularAA.OFF: (0, 1, 4),
        SpecularAA.TAPS: (1, 1, 4),
        SpecularAA.FULL: (1, 0, 4),
        SpecularAA.LOBE: (1, 1, 1),
    }
    for aa, (on, shared, taps) in expected.items():
        d = settings.glsl_defines(Shading(specular_aa=aa), sampling, 16, 7)
        got = d["SPECULAR_AA"], d["SPECULAR_AA_SHARED"], d["SPECULAR_AA_TAP_COUNT"]
        assert got == (on, shared, taps), aa
    d = settings.glsl_defines(
        Shading(cosine="accurate", specular_aa="off", visible_part=False),
        Sampling(diffuse="vertex", antialias="sample"),
        16,
        7,
    )
    assert (d["COSINE_ACCURATE"], d["DIFFUSE_PER_VERTEX"], d["VISIBLE_PART"]) == (1, 1, 0)
    assert (d["SAMPLE_SHADING"], d["MAX_LOBES"], d["LEVELS"]) == (1, 16, 7)
    with pytest.raises(ValueError, match="resolved"):
        settings.glsl_defines(Shading(), sampling, 16, 7)  # specular_aa still "auto"


def test_camera_rate_presets_are_the_loops_options():
    # reference: the AR loop's options on a CPU rasteriser before the presets (specular AA
    # "lobe", the plain coverage resolve, no refinement, the lobe axis, K = 32), and none
    # of them on a GPU
    cpu = settings.camera_rate(CPU, 4)
    assert cpu.shading.specular_aa == SpecularAA.LOBE and not cpu.shading.visible_part
    assert cpu.shading.max_components == 32
    assert not cpu.sampling.occlusion_edges and cpu.sampling.refine == 0.0
    aliased = settings.camera_rate(CPU, 0)  # without anti-aliasing only the budget stays
    assert aliased.shading == Shading(max_components=32) and aliased.sampling.samples == 0
    gpu = settings.camera_rate(GPU, 4)
    assert gpu.shading == settings.STILL.shading and gpu.sampling == settings.STILL.sampling
    assert settings.interactive(CPU) is settings.CPU_INTERACTIVE
    assert settings.CPU_INTERACTIVE.shading.max_components == 24
    assert set(settings.PRESETS) >= {"still", "cpu-camera-rate", "gpu-camera-rate", "web"}


@pytest.mark.gl
def test_gl_renderer_takes_a_preset_or_the_same_keywords():
    # reference: the same renderer asked for by keyword (as the AR loop did) draws the same
    # pixels as the one given the preset
    from prtar.render.camera import Camera
    from prtar.render.gl import GLRenderer
    from tests.render.test_gl import _context_or_skip, _light, _materials, _scene

    ctx = _context_or_skip()
    scene, light, material = _scene(), _light(), _materials()["ggx"]
    lo, hi = scene.vertices.min(axis=0), scene.vertices.max(axis=0)
    camera = Camera.orbit(35, 30, 0.7, target=(lo + hi) / 2, width=48, height=36)
    preset = settings.CPU_CAMERA_RATE.replace(max_components=2)
    keywords = dict(
        specular_aa="lobe",
        occlusion_edges=False,
        refine=False,
        visible_part=False,
        max_components=2,
    )
    with (
        GLRenderer(
            scene,
            light,
            material,
            48,
            36,
            ctx=ctx,
            shading=preset.shading,
            sampling=preset.sampling,
        ) as a,
        GLRenderer(scene, light, material, 48, 36, ctx=ctx, **keywords) as b,
    ):
        assert a.shading == b.shading and a.sampling == b.sampling
        fa, fb = a.render(camera), b.render(camera)
    for key in ("color", "alpha", "floor_ratio"):
        np.testing.assert_array_equal(fa[key], fb[key])
    with pytest.raises(TypeError, match="no such setting: antialiasing"):
        GLRenderer(scene, light, material, 48, 36, ctx=ctx, antialiasing="msaa")
    ctx.release()
