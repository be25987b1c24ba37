"""The scene file (TOML): what to track, what to draw, where, lit by what.

Frames (docs/architecture.md): marker m, world w, object local l, fisheye camera f, user camera c.
``marker_to_camera`` (M_cm) comes from tracking each frame; the file gives
``local_to_world`` (M_lw), ``world_to_marker`` (M_wm) and ``fisheye_to_marker`` (M_fm), 4×4
row-major, metres. The asset is drawn with

    local_to_camera = M_cm · M_wm · M_lw

and the light is taken into the asset's local frame with
``fisheye_to_local = (M_wm · M_lw)⁻¹ · M_fm``. The asset's floor receiver (its cast shadow)
is the plane z = 0 of the local frame, so M_wm · M_lw must keep that plane on the marker's:
a turn about +Z and a shift along the floor only (checked on load).

Relative paths are relative to the scene file. ``TEMPLATE`` is the commented file
``prtar init-scene`` writes.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

import msgspec
import numpy as np
from msgspec import Meta

from prtar import checks
from prtar.ar.markers import DEFAULT_DICTIONARY, DEFAULT_REFINEMENT, REFINEMENTS, MarkerTarget
from prtar.ar.pose import HOLD_FRAMES
from prtar.errors import PrtarError
from prtar.fileio import atomic_write_bytes
from prtar.render.indirect import DEFAULT_BOUNCES

LIGHT_KINDS = ("environment", "image", "bracketed", "video", "camera", "light")
#: Largest departure (metres, radians) of M_wm · M_lw from a floor-preserving transform.
FLOOR_TOLERANCE = 1e-6

TEMPLATE = """\
# prtar scene file (TOML). Paths are relative to this file; lengths in metres.
# Frames (docs/architecture.md): marker m, world w, object local l, fisheye camera f, user camera c.

[marker]
# Dictionary: 4x4_50 … 7x7_1000, aruco_original, apriltag_36h11, …  (print one: prtar board)
dictionary = "4x4_50"
id = 0
size = 0.15              # side of the black square, metres
# grid = [3, 2]          # a cv2.aruco GridBoard instead: columns, rows (id = its first id)
# separation = 0.01      # gap between grid markers, metres
refinement = "subpix"    # corner refinement: none | subpix | contour | apriltag
hold_frames = 5          # frames drawn at the pose the last motion predicts once the marker is lost
paper_albedo = 0.8       # albedo of the white paper around the marker (exposure = "auto")

[camera]
calibration = "calib.yaml"   # the user camera, from `prtar calibrate`
# display-linear value = scene radiance × exposure. "auto": measured every frame on the
# marker's white paper (scale and white balance); a number (or [r, g, b]) fixes it.
exposure = "auto"

[transforms]
# 4×4, row-major, column vectors. local_to_world places the object (M_lw); world_to_marker
# (M_wm) relates your world to the marker; together they may only turn about +Z and slide
# along the floor (the precomputed cast shadow lies on the floor z = 0).
local_to_world = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
world_to_marker = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
# fisheye_to_marker (M_fm): the upward fisheye's OpenCV frame (z = optical axis) in marker
# coordinates. Identity = lens pointing straight up, its image x along the marker's +X.
fisheye_to_marker = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]

[floor]
# The real floor's albedo, for global illumination (the floor's and the object's bounce
# light, and the object's light on the floor): "auto" measures it on the camera image against
# the marker's paper (prtar.ar.floor); a number or [r, g, b] fixes it; 0 = the direct light
# alone.
albedo = "auto"
bounces = 2              # bounces of indirect light gathered (0: the direct light alone)

[asset]
path = "bunny.prtar"     # from `prtar precompute`

[material]
# Overrides of the asset's glTF metallic-roughness factors (delete to keep the asset's).
# base_color = [0.8, 0.8, 0.8]
# roughness = 0.5
# metallic = 0.0

[light]
# kind: environment (an equirectangular HDR map in the marker frame, +Z up)
#     | image (one fisheye photo) | bracketed (fisheye photos at several exposures, merged
#       to radiance with Debevec's method) | video (a fisheye video, the light follows it)
#     | camera (a live fisheye camera device)
#     | light (a saved prtar light file, already in the marker frame; no fit at start-up)
kind = "image"
path = "fisheye.jpg"
# images = ["fisheye_1-250.jpg", "fisheye_1-60.jpg", "fisheye_1-15.jpg"]   # bracketed
# exposure_times = [0.004, 0.0167, 0.0667]                               # seconds
# device = 1                                                             # camera
lobes = 8                # SG lobes in the diffuse light fit (≤ 10)

[light.lens]
# The fisheye lens, mapped by the angle θ from its axis (cv2.fisheye cannot describe 185°).
model = "equidistant"    # r = f·θ
fov_deg = 185.0          # full field of view across the image circle
# centre = [959.5, 539.5]  # image-circle centre, pixels (default: the image centre)
# radius = 540.0           # image-circle radius, pixels (default: half the shorter side)
"""


@dataclass
class LightSource:
    """Where the light comes from (``kind`` in ``LIGHT_KINDS``) and the fisheye lens."""

    kind: str = "environment"
    path: Path | None = None
    images: list[Path] = field(default_factory=list)
    exposure_times: list[float] = field(default_factory=list)
    device: int | None = None
    lobes: int = 8
    lens: dict = field(default_factory=lambda: {"model": "equidistant", "fov_deg": 185.0})


@dataclass
class Scene:
    """A parsed scene file (module docstring for the frames)."""

    target: MarkerTarget = field(default_factory=MarkerTarget)
    refinement: str = DEFAULT_REFINEMENT
    hold_frames: int = HOLD_FRAMES
    calibration: Path | None = None
    #: the manual exposure (scalar or (3,)), or the starting value when ``auto_exposure``
    exposure: float | np.ndarray = 1.0
    auto_exposure: bool = False
    paper_albedo: float = 0.8
    #: the floor's albedo, (3,) or a scalar; None: measured (``[floor] albedo = "auto"``)
    floor_albedo: float | np.ndarray | None = None
    bounces: int = DEFAULT_BOUNCES
    local_to_world: np.ndarray = field(default_factory=lambda: np.eye(4))
    world_to_marker: np.ndarray = field(default_factory=lambda: np.eye(4))
    fisheye_to_marker: np.ndarray = field(default_factory=lambda: np.eye(4))
    asset: Path | None = None
    material: dict = field(default_factory=dict)
    light: LightSource = field(default_factory=LightSource)
    path: Path | None = None

    @property
    def local_to_marker(self) -> np.ndarray:
        return self.world_to_marker @ self.local_to_world

    def local_to_camera(self, marker_to_camera: np.ndarray) -> np.ndarray:
        """M_cm · M_wm · M_lw (4, 4): the renderer's ``world_to_camera`` for the asset."""
        return np.asarray(marker_to_camera, float) @ self.local_to_marker

    @property
    def fisheye_to_local(self) -> np.ndarray:
        """(M_wm · M_lw)⁻¹ · M_fm (4, 4): the light's frame change into the asset's frame."""
        return np.linalg.inv(self.local_to_marker) @ self.fisheye_to_marker


def write_template(path) -> None:
    """Write the commented template (atomically); refuses to overwrite an existing file."""
    path = Path(path)
    if path.exists():
        raise PrtarError("exists; not overwriting it (remove it first)", path)
    atomic_write_bytes(path, TEMPLATE.encode())


def _matrix(value, name: str, path) -> np.ndarray:
    try:
        m = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise PrtarError(f"[transforms] {name} must be a 4×4 array of numbers", path) from None
    if m.shape != (4, 4) or not np.all(np.isfinite(m)):
        raise PrtarError(f"[transforms] {name} must be a 4×4 array of numbers", path)
    r = m[:3, :3]
    if not np.allclose(m[3], [0, 0, 0, 1]) or not np.allclose(r @ r.T, np.eye(3), atol=1e-6):
        raise PrtarError(f"[transforms] {name} must be rigid (a rotation and a shift)", path)
    if np.linalg.det(r) < 0:
        raise PrtarError(f"[transforms] {name} is a reflection, not a rotation", path)
    return m


def _resolve(base: Path, value, what: str, path) -> Path:
    if not isinstance(value, str) or not value:
        raise PrtarError(f"{what} must be a path string", path)
    p = Path(value).expanduser()
    return p if p.is_absolute() else base / p


_Unit = Annotated[float, Meta(ge=0.0, le=1.0)]
_Matrix = list[list[checks.Finite]]


class _Marker(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    dictionary: str = DEFAULT_DICTIONARY
    id: Annotated[int, Meta(ge=0, le=2**31 - 1)] = 0
    size: checks.Positive = 0.15
    grid: tuple[Annotated[int, Meta(ge=1, le=1000)], Annotated[int, Meta(ge=1, le=1000)]] | None = (
        None
    )
    separation: checks.NonNegative = 0.0
    refinement: str = DEFAULT_REFINEMENT
    hold_frames: Annotated[int, Meta(ge=0, le=10**6)] = HOLD_FRAMES
    paper_albedo: Annotated[float, Meta(gt=0.0, le=1.0)] = 0.8


class _Camera(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    calibration: str | None = None
    exposure: str | checks.Positive | list[checks.Positive] = 1.0


class _Transforms(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    local_to_world: _Matrix | None = None
    world_to_marker: _Matrix | None = None
    fisheye_to_marker: _Matrix | None = None


class _Asset(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    path: str | None = None


class _Material(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """Overrides of the asset's glTF factors (``prtar.ar.session.load_material``)."""

    base_color: Annotated[list[_Unit], Meta(min_length=3, max_length=4)] | None = None
    roughness: _Unit | None = None
    metallic: _Unit | None = None


class _Lens(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    model: str = "equidistant"
    fov_deg: Annotated[float, Meta(gt=0.0, le=360.0)] = 185.0
    centre: tuple[checks.Finite, checks.Finite] | None = None
    radius: checks.Positive | None = None


class _Light(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    kind: Literal[LIGHT_KINDS] = "environment"
    path: str | None = None
    images: list[str] = []
    exposure_times: list[checks.Positive] = []
    device: Annotated[int, Meta(ge=0, le=1000)] = 1
    lobes: Annotated[int, Meta(ge=1, le=10)] = 8
    lens: _Lens = msgspec.field(default_factory=_Lens)


class _Floor(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    albedo: Literal["auto"] | _Unit | Annotated[list[_Unit], Meta(min_length=3, max_length=3)] = (
        "auto"
    )
    bounces: Annotated[int, Meta(ge=0, le=64)] = DEFAULT_BOUNCES


class _Scene(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """The scene file's schema (``TEMPLATE``): every key typed and ranged, unknown keys
    refused with the nearest known one."""

    marker: _Marker = msgspec.field(default_factory=_Marker)
    camera: _Camera = msgspec.field(default_factory=_Camera)
    floor: _Floor = msgspec.field(default_factory=_Floor)
    transforms: _Transforms = msgspec.field(default_factory=_Transforms)
    asset: _Asset = msgspec.field(default_factory=_Asset)
    material: _Material = msgspec.field(default_factory=_Material)
    light: _Light = msgspec.field(default_factory=_Light)


def _given(struct) -> dict:
    """A schema section's keys that the file gave (None: left out), as plain values."""
    return {k: v for k, v in msgspec.to_builtins(struct).items() if v is not None}


def load(path) -> Scene:
    """Parse and check a scene file against its schema. Missing keys take the template's
    defaults; an unknown key, a value of the wrong type or out of range is one PrtarError
    line naming it."""
    path = Path(path)
    if not path.is_file():
        raise PrtarError("scene file not found (prtar init-scene writes a template)", path)
    try:
        doc = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise PrtarError(f"not valid TOML: {exc}", path) from None
    base = path.parent
    spec = checks.decode(doc, _Scene, path, "", style="toml")
    m = spec.marker
    try:
        target = MarkerTarget(m.dictionary, m.id, m.size, m.grid, m.separation)
    except PrtarError as exc:
        raise PrtarError(f"[marker] {exc}", path) from None
    if m.refinement not in REFINEMENTS:
        raise PrtarError(f"[marker] refinement must be one of {sorted(REFINEMENTS)}", path)
    calibration = spec.camera.calibration
    scene = Scene(
        target=target,
        refinement=m.refinement,
        hold_frames=m.hold_frames,
        calibration=None
        if calibration is None
        else _resolve(base, calibration, "[camera] calibration", path),
        path=path,
    )
    scene.exposure, scene.auto_exposure = _exposure(spec.camera.exposure, path)
    scene.paper_albedo = m.paper_albedo
    albedo = spec.floor.albedo
    scene.floor_albedo = None if albedo == "auto" else np.asarray(albedo, float)
    scene.bounces = spec.floor.bounces
    for name, value in _given(spec.transforms).items():
        setattr(scene, name, _matrix(value, name, path))
    lm = scene.local_to_marker
    if abs(lm[2, 3]) > FLOOR_TOLERANCE or not np.allclose(lm[:3, 2], [0, 0, 1], atol=1e-6):
        raise PrtarError(
            "[transforms] world_to_marker · local_to_world must keep the floor z = 0 "
            "(turn about +Z and slide along the floor only)",
            path,
        )
    if spec.asset.path is not None:
        scene.asset = _resolve(base, spec.asset.path, "[asset] path", path)
    scene.material = _given(spec.material)
    scene.light = _light(spec.light, base, path)
    return scene


def _exposure(value, path) -> tuple[float | np.ndarray, bool]:
    """``[camera] exposure``: "auto", a number, or [r, g, b] (all > 0; the schema checks
    the numbers)."""
    if isinstance(value, str):
        if value != "auto":
            raise PrtarError(f"[camera] exposure must be 'auto' or a number, got {value!r}", path)
        return 1.0, True
    e = np.asarray(value, dtype=float)
    if e.shape not in ((), (3,)):
        raise PrtarError("[camera] exposure must be 'auto', a number or [r, g, b]", path)
    return (float(e) if e.shape == () else e), False


def _light(d: _Light, base: Path, path) -> LightSource:
    src = LightSource(kind=d.kind, lobes=d.lobes)
    src.lens = _given(d.lens)
    if src.lens.get("centre") is not None:
        src.lens["centre"] = list(src.lens["centre"])
    if d.kind in ("environment", "image", "video", "light"):
        if d.path is None:
            raise PrtarError(f"[light] kind = {d.kind!r} needs a path", path)
        src.path = _resolve(base, d.path, "[light] path", path)
    elif d.kind == "bracketed":
        if len(d.images) < 2 or len(d.images) != len(d.exposure_times):
            raise PrtarError(
                "[light] bracketed needs ≥ 2 images and one exposure time (s) for each", path
            )
        src.images = [_resolve(base, p, "[light] images", path) for p in d.images]
        src.exposure_times = list(d.exposure_times)
    elif d.kind == "camera":
        src.device = d.device
    return src
