"""The renderers' settings, typed: what the rendering equation evaluates (:class:`Shading`,
both renderers) and how a rasteriser samples it (:class:`Sampling`, the GL renderer only).

Both are frozen dataclasses of enums, numbers and flags, so they are hashable: a shader
program is cached by the settings it was made for. ``AUTO`` fields are decided in one place,
:func:`resolve`, from the :class:`Device` that draws; the object program's ``#define``s come
from one place, :func:`glsl_defines`. The commands pick one of the named presets
(:data:`STILL`, :data:`CPU_CAMERA_RATE`, :data:`GPU_CAMERA_RATE`, :data:`CPU_INTERACTIVE`,
:data:`WEB`) and override single fields with :func:`dataclasses.replace`. What each setting
costs and buys is measured in docs/accuracy.md and docs/benchmarks.md.

Example::

    from prtar.render import settings
    still = settings.STILL
    fast = settings.camera_rate(device)  # CPU_CAMERA_RATE on llvmpipe, GPU_CAMERA_RATE else
    GLRenderer(asset, light, material, 640, 480, shading=fast.shading, sampling=fast.sampling)
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from enum import StrEnum

from prtar.errors import PrtarError
from prtar.render import indirect as indirect_
from prtar.render import shading as shading_

#: The adaptive supersampling's threshold when it is on: a pixel is refined where its colour
#: differs from a neighbour's by more than this × the RMS colour of the object's pixels
#: (``prtar.render.gl.refine``; how it was chosen: docs/accuracy.md).
REFINE_THRESHOLD = 0.5


class Cosine(StrEnum):
    """The diffuse cosine: one SG (``sg``, the thesis's) or the accurate lobe table."""

    SG = "sg"
    ACCURATE = "accurate"


class SpecularAA(StrEnum):
    """Geometric specular anti-aliasing: each BRDF lobe widened by the normal's spread over
    the pixel's footprint, so that one shading stands for the footprint."""

    AUTO = "auto"  #: on (TAPS) whenever one shading per pixel is anti-aliased, else off
    OFF = "off"
    TAPS = "taps"  #: four taps of the specular term sharing the centre's SSDF lookup
    FULL = "full"  #: four taps, each with its own SSDF lookup
    LOBE = "lobe"  #: one lobe widened by the whole footprint's spread (the cheapest)


class Antialias(StrEnum):
    """How a rasteriser anti-aliases (with more than one sample)."""

    AUTO = "auto"  #: COVERAGE on a CPU rasteriser, MSAA on a GPU
    NONE = "none"  #: one sample (what AUTO resolves to with samples ≤ 1)
    MSAA = "msaa"  #: GL multisampling of everything
    COVERAGE = "coverage"  #: one shading per pixel centre, multisampled coverage and floor
    SAMPLE = "sample"  #: the object shaded at every sample (needs per-sample shading)


class Diffuse(StrEnum):
    """Where the diffuse transfer is evaluated."""

    AUTO = "auto"  #: VERTEX on a CPU rasteriser unless a normal map needs PIXEL
    PIXEL = "pixel"  #: per pixel, the reference's definition
    VERTEX = "vertex"  #: once per light at the vertices, interpolated


def _enum(kind, value, name: str):
    try:
        return kind(value)
    except ValueError:
        raise PrtarError(
            f"{name} must be one of {', '.join(v.value for v in kind)}, got {value!r}"
        ) from None


def _budget(value, name: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise PrtarError(f"{name} must be a count ≥ 0 or None, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class Shading:
    """What the rendering equation evaluates, the same in the numpy and the GL renderer.

    Parameters
    ----------
    cosine : Cosine
        The diffuse cosine's treatment (``prtar.render.shading``).
    specular_aa : SpecularAA
        Geometric specular anti-aliasing over one shading's footprint.
    visible_part : bool
        Read each specular lobe's light at the axis of the part its SSDF leaves open
        (``shading.lobe_visibility``); False: at the lobe's own axis (the thesis's form).
    hybrid : bool
        Add the light's SH residual through the asset's SH transfer (``prtar.render.hybrid``).
    max_lobes : int or None
        A frame budget in light lobes (``Light.limited``); None: every lobe.
    max_components : int or None
        A frame budget in SSDF PCA components (the first ones, the best smaller PCA);
        None: all.
    bounces : int
        Bounces of indirect light gathered when the floor has an albedo
        (``prtar.render.indirect``; 0: the direct light alone).
    """

    cosine: Cosine = Cosine(shading_.DEFAULT_COSINE)
    specular_aa: SpecularAA = SpecularAA.AUTO
    visible_part: bool = shading_.DEFAULT_VISIBLE_SHIFT
    hybrid: bool = shading_.DEFAULT_HYBRID
    max_lobes: int | None = None
    max_components: int | None = None
    bounces: int = indirect_.DEFAULT_BOUNCES

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "cosine", _enum(Cosine, self.cosine, "cosine"))
        aa = {True: "taps", False: "off", None: "auto"}.get(self.specular_aa, self.specular_aa)
        set_(self, "specular_aa", _enum(SpecularAA, aa, "specular_aa"))
        set_(self, "visible_part", bool(self.visible_part))
        set_(self, "hybrid", bool(self.hybrid))
        set_(self, "max_lobes", _budget(self.max_lobes, "max_lobes"))
        set_(self, "max_components", _budget(self.max_components, "max_components"))
        if isinstance(self.bounces, bool) or int(self.bounces) != self.bounces or self.bounces < 0:
            raise ValueError(f"bounces must be an integer ≥ 0, got {self.bounces!r}")
        set_(self, "bounces", int(self.bounces))


@dataclass(frozen=True)
class Sampling:
    """How the GL renderer samples the shading over each pixel.

    Parameters
    ----------
    samples : int
        Multisamples (clamped to what the driver allows; ≤ 1: no anti-aliasing).
    antialias : Antialias
        The anti-aliasing method with samples > 1.
    diffuse : Diffuse
        Where the diffuse transfer is evaluated.
    occlusion_edges : bool
        With coverage AA, resolve the object's own occlusion edges (each covered sample takes
        the shading of the surface its depth puts it on); False: the plain resolve.
    refine : float or None
        The adaptive supersampling's threshold (0: off); None: :data:`REFINE_THRESHOLD`
        whenever the pixel is anti-aliased, off otherwise.
    """

    samples: int = 4
    antialias: Antialias = Antialias.AUTO
    diffuse: Diffuse = Diffuse.PIXEL
    occlusion_edges: bool = True
    refine: float | None = None

    def __post_init__(self):
        set_ = object.__setattr__
        if isinstance(self.samples, bool) or not isinstance(self.samples, int):
            raise PrtarError(f"samples must be an integer, got {self.samples!r}")
        set_(self, "antialias", _enum(Antialias, self.antialias, "antialias"))
        set_(self, "diffuse", _enum(Diffuse, self.diffuse, "diffuse"))
        set_(self, "occlusion_edges", bool(self.occlusion_edges))
        refine = self.refine
        if isinstance(refine, bool):
            refine = REFINE_THRESHOLD if refine else 0.0
        if refine is not None:
            if not isinstance(refine, int | float) or not refine >= 0:
                raise PrtarError(f"refine must be a threshold ≥ 0, True or False, got {refine!r}")
            refine = float(refine)
        set_(self, "refine", refine)


@dataclass(frozen=True)
class Device:
    """What a rasteriser can do, as :func:`resolve` needs it.

    Attributes
    ----------
    software : bool
        A CPU rasteriser (Mesa llvmpipe), not a GPU.
    max_samples : int
        The most multisamples it allows.
    sample_shading : bool
        Per-sample shading (GL_ARB_gpu_shader5).
    """

    software: bool
    max_samples: int = 16
    sample_shading: bool = False

    @classmethod
    def of_context(cls, ctx) -> Device:
        """The device behind a moderngl context."""
        name = ctx.info.get("GL_RENDERER", "").lower()
        software = any(k in name for k in ("llvmpipe", "softpipe", "swrast", "software"))
        return cls(software, int(ctx.max_samples), "GL_ARB_gpu_shader5" in ctx.extensions)


def resolve(
    shading: Shading, sampling: Sampling, device: Device, normal_map: bool = False
) -> tuple[Shading, Sampling]:
    """Every ``AUTO`` (and the refinement's None) decided for ``device``: the one place where
    the CPU-rasteriser policy lives. ``normal_map``: the material has one (per-vertex diffuse
    cannot follow it). PrtarError when the device cannot do what is asked."""
    samples = min(max(int(sampling.samples), 0), int(device.max_samples))
    antialias = sampling.antialias
    if samples <= 1:
        antialias = Antialias.NONE
    elif antialias == Antialias.AUTO:
        antialias = Antialias.COVERAGE if device.software else Antialias.MSAA
    if antialias == Antialias.SAMPLE and not device.sample_shading:
        raise PrtarError(
            "antialias='sample' needs per-sample shading (GL_ARB_gpu_shader5), which this "
            "driver lacks"
        )
    once_per_pixel = antialias in (Antialias.MSAA, Antialias.COVERAGE)
    specular_aa = shading.specular_aa
    if specular_aa == SpecularAA.AUTO:
        specular_aa = SpecularAA.TAPS if once_per_pixel else SpecularAA.OFF
    refine = sampling.refine
    if refine is None:
        refine = REFINE_THRESHOLD if once_per_pixel else 0.0
    diffuse = sampling.diffuse
    if diffuse == Diffuse.AUTO:
        diffuse = Diffuse.VERTEX if device.software and not normal_map else Diffuse.PIXEL
    return (
        replace(shading, specular_aa=specular_aa),
        replace(sampling, samples=samples, antialias=antialias, diffuse=diffuse, refine=refine),
    )


def glsl_defines(shading: Shading, sampling: Sampling, max_lobes: int, levels: int) -> dict:
    """The object and transfer programs' ``#define``s for resolved settings (the only producer
    of them).

    Parameters
    ----------
    shading, sampling : Shading, Sampling
        Resolved (:func:`resolve`).
    max_lobes : int
        The light lobes the program's arrays hold.
    levels : int
        The light's prefiltered levels.

    Returns
    -------
    dict
        Define name → value.
    """
    if shading.specular_aa == SpecularAA.AUTO or sampling.diffuse == Diffuse.AUTO:
        raise ValueError("glsl_defines needs resolved settings (settings.resolve)")
    aa = shading.specular_aa
    return {
        "MAX_LOBES": int(max_lobes),
        "LEVELS": int(levels),
        "COSINE_ACCURATE": int(shading.cosine == Cosine.ACCURATE),
        "DIFFUSE_PER_VERTEX": int(sampling.diffuse == Diffuse.VERTEX),
        "SPECULAR_AA": int(aa != SpecularAA.OFF),
        "SPECULAR_AA_SHARED": int(aa != SpecularAA.FULL),
        "SPECULAR_AA_TAP_COUNT": 1 if aa == SpecularAA.LOBE else len(shading_.SPECULAR_AA_TAPS),
        # the specular lobes' visible part (shading.lobe_visibility), floats
        "VISIBLE_PART": int(shading.visible_part),
        "VISIBLE_SHIFT_RANGE": float(shading_.VISIBLE_SHIFT_RANGE),
        "VISIBLE_SHIFT_MAX": float(shading_.VISIBLE_SHIFT_MAX),
        "SSDF_GRADIENT_STEP": float(shading_.SSDF_GRADIENT_STEP),
        "SAMPLE_SHADING": int(sampling.antialias == Antialias.SAMPLE),
    }


@dataclass(frozen=True)
class Preset:
    """A named pair of settings a command draws with."""

    name: str
    shading: Shading
    sampling: Sampling

    def replace(self, **overrides) -> Preset:
        """The preset with single fields of either part replaced (by field name)."""
        names = {f.name for f in fields(Shading)}
        ours = {k: v for k, v in overrides.items() if k in names}
        theirs = {k: v for k, v in overrides.items() if k not in names}
        unknown = set(theirs) - {f.name for f in fields(Sampling)}
        if unknown:
            raise TypeError(f"no such setting: {', '.join(sorted(unknown))}")
        return Preset(self.name, replace(self.shading, **ours), replace(self.sampling, **theirs))


#: ``prtar render``, ``GLRenderer``'s defaults and a paused live frame: coverage or MSAA with
#: specular AA and the adaptive supersampling, per-pixel diffuse, every component and lobe.
STILL = Preset("still", Shading(), Sampling())
#: ``prtar ar`` / ``live`` on a CPU rasteriser: still coverage AA and specular AA, but one
#: widened lobe instead of four taps, the plain coverage resolve, no adaptive supersampling,
#: the specular light at each lobe's own axis, and the first 32 SSDF components.
CPU_CAMERA_RATE = Preset(
    "cpu-camera-rate",
    Shading(specular_aa=SpecularAA.LOBE, visible_part=False, max_components=32),
    Sampling(occlusion_edges=False, refine=0.0),
)
#: ``prtar ar`` / ``live`` on a CPU rasteriser without anti-aliasing (``--samples`` ≤ 1):
#: the still's shading, the first 32 SSDF components.
CPU_CAMERA_RATE_ALIASED = Preset(
    "cpu-camera-rate-aliased", Shading(max_components=32), Sampling(samples=0)
)
#: ``prtar ar`` / ``live`` on a GPU: the still's settings.
GPU_CAMERA_RATE = Preset("gpu-camera-rate", Shading(), Sampling())
#: ``prtar view`` moving, on a CPU rasteriser: no anti-aliasing, per-vertex diffuse (unless a
#: normal map needs it per pixel), the first 24 SSDF components.
CPU_INTERACTIVE = Preset(
    "cpu-interactive",
    Shading(max_components=24),
    Sampling(samples=0, diffuse=Diffuse.AUTO),
)
#: The web page: four samples (the browser's own MSAA or coverage resolve), specular AA taps,
#: per-pixel diffuse, the plain resolve (WebGL2 has no multisampled depth lookup).
WEB = Preset(
    "web", Shading(specular_aa=SpecularAA.TAPS), Sampling(samples=4, occlusion_edges=False)
)


#: Every preset by name.
PRESETS = {
    p.name: p
    for p in (
        STILL,
        CPU_CAMERA_RATE,
        CPU_CAMERA_RATE_ALIASED,
        GPU_CAMERA_RATE,
        CPU_INTERACTIVE,
        WEB,
    )
}


def camera_rate(device: Device, samples: int = 4) -> Preset:
    """The AR loop's preset for ``device`` drawing ``samples`` multisamples."""
    if not device.software:
        preset = GPU_CAMERA_RATE
    else:
        preset = CPU_CAMERA_RATE if samples > 1 else CPU_CAMERA_RATE_ALIASED
    return preset.replace(samples=samples)


def interactive(device: Device) -> Preset:
    """``prtar view``'s preset while the view moves on ``device``."""
    return CPU_INTERACTIVE if device.software else STILL
