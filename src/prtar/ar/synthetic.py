"""Synthetic ground truth: a camera moving over a textured floor with a marker on it.

Everything here has a known answer: the intrinsics, every frame's true ``marker_to_camera``,
which frames show the marker, and the light (a sample HDRI, in the world = marker frame).
Tests measure tracking against it and the demo composites into it.

How a frame is made (all vectorised, no per-pixel Python):

* The floor z = 0 carries a procedural wood-plank albedo texture (``floor_texture``) and a
  sheet of white paper with the marker printed on it, at a finer texel size
  (``paper_texture``). Texel (u, v) of a texture covering [x0, x0 + w] × [y0 − h, y0] has
  its centre at x = x0 + (u + ½)/ppm, y = y0 − (v + ½)/ppm (ppm: texels per metre), i.e.
  ``texture_to_floor`` S. The marker's edges fall on texel boundaries, so bilinear
  resampling leaves the true corners unbiased.
* A plane seen by a pinhole camera is a homography: image ∼ K [r₁ r₂ t] S (u, v, 1)ᵀ, which
  ``cv2.warpPerspective`` applies. The frame is rendered ``supersample`` times larger (with
  K scaled about pixel centres) and box-filtered down with ``INTER_AREA`` — anti-aliasing.
* The floor is Lambertian, lit by the HDRI: radiance = albedo · E / π with E the irradiance
  on an upward normal, E = ∫ L(ω) max(0, ω_z) dω, summed exactly over the equirectangular
  pixels (``prtar.sg.grids.equirect_solid_angles``). Pixels whose ray misses the floor
  patch (above the horizon, or beyond its edge) show the HDRI itself.
* ``exposure`` scales radiance to display-linear, times the frame's camera ``gains`` (an
  exposure and white-balance change, :func:`exposure_change`); then a mild lens blur, sRGB
  encoding and sensor noise, quantised to 8 bits.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import cv2
import numpy as np

from prtar import color, data
from prtar.ar.markers import MarkerTarget, dictionary, marker_image
from prtar.lighting.envmap import read_environment
from prtar.lighting.fisheye import environment_to_fisheye
from prtar.render.camera import look_at
from prtar.sg import grids

#: The synthetic user camera (a 640×480 webcam with ~56° horizontal field of view).
WIDTH, HEIGHT = 640, 480
FOCAL = 600.0


def default_camera_matrix(width: int = WIDTH, height: int = HEIGHT, focal: float = FOCAL):
    """Pinhole intrinsics (3, 3) with the principal point at the image centre."""
    return np.array(
        [[focal, 0.0, (width - 1) / 2.0], [0.0, focal, (height - 1) / 2.0], [0.0, 0.0, 1.0]]
    )


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """Linear [0, 1] → sRGB [0, 1] (IEC 61966-2-1), clipped.

    Parameters
    ----------
    linear : (...) float

    Returns
    -------
    (...) float32
    """
    return color.linear_to_srgb(linear, np.float32)


def srgb_decode(encoded: np.ndarray) -> np.ndarray:
    """sRGB [0, 1] → linear [0, 1] (not clipped).

    Parameters
    ----------
    encoded : (...) float

    Returns
    -------
    (...) float32
    """
    return color.srgb_to_linear(encoded, np.float32, clip=False)


def load_environment(name_or_path: str = "city") -> np.ndarray:
    """An equirectangular HDR map (H, W, 3) float32, linear; a sample name or an EXR path."""
    path = data.path(f"{name_or_path}.exr") if name_or_path in data.HDRIS else name_or_path

    return np.asarray(read_environment(path), dtype=np.float32)


def upward_irradiance(environment: np.ndarray) -> np.ndarray:
    """E = ∫ L(ω) max(0, ω_z) dω over an equirectangular map (piecewise constant per pixel).

    Each pixel's weight is its exact cosine-weighted solid angle,
    Δφ ∫ max(0, cos θ) sin θ dθ = Δφ (sin² θ₁ − sin² θ₀)/2 over its row's θ range (upper
    hemisphere), so a constant sky of 1 gives exactly π.

    Parameters
    ----------
    environment : (H, W, 3) float
        Equirectangular radiance, linear RGB.

    Returns
    -------
    (3,) float
        The irradiance E on an upward-facing surface, per channel.
    """
    h, w = environment.shape[:2]
    edges = np.minimum(np.pi * np.arange(h + 1) / h, np.pi / 2)
    rows = (2.0 * np.pi / w) * 0.5 * np.diff(np.sin(edges) ** 2)
    return np.einsum("h,hwc->c", rows, environment.astype(float))


def texture_to_floor(ppm: float, x0: float, y0: float) -> np.ndarray:
    """S: texel (u, v, 1) → floor (x, y, 1) metres for a texture whose top-left corner is at
    (x0, y0) (row 0 at the largest y, so it reads as seen from above).

    Parameters
    ----------
    ppm : float
        Texels per metre.
    x0, y0 : float
        The texture's top-left corner on the floor, metres.

    Returns
    -------
    (3, 3) float
        S.
    """
    return np.array(
        [[1.0 / ppm, 0.0, x0 + 0.5 / ppm], [0.0, -1.0 / ppm, y0 - 0.5 / ppm], [0.0, 0.0, 1.0]]
    )


@functools.lru_cache(maxsize=2)
def floor_texture(extent: float = 2.0, ppm: float = 400.0, seed: int = 7) -> np.ndarray:
    """Procedural wood planks over [−extent, extent]² as linear albedo.

    Planks 0.14 m wide along x, 1.1 m long with staggered joints, per-plank tone, grain from
    smoothed noise stretched along the plank, dark 2 mm gaps.

    Parameters
    ----------
    extent : float
        Half-width of the textured square, metres.
    ppm : float
        Texels per metre.
    seed : int
        Seed of the plank tones and the grain noise.

    Returns
    -------
    (n, n, 3) float32
        Linear albedo, n = 2 · extent · ppm texels a side.
    """
    rng = np.random.default_rng(seed)
    n = int(round(2 * extent * ppm))
    coords = -extent + (np.arange(n) + 0.5) / ppm
    x = coords[None, :]
    y = coords[::-1][:, None]
    width, length = 0.14, 1.1
    row = np.floor(y / width)
    offset = np.mod(row * 0.37, 1.0) * length
    col = np.floor((x + offset) / length)
    plank = (row * 7919 + col * 104729).astype(np.int64)
    tone = 0.75 + 0.5 * _hash01(plank)
    hue = 0.9 + 0.2 * _hash01(plank + 13)
    # Grain: noise at 2 cm along the plank, 2 mm across, resized (smooth), bent by a sine.
    coarse = rng.standard_normal((max(n // 5, 2), max(n // 60, 2))).astype(np.float32)
    noise = cv2.resize(coarse, (n, n), interpolation=cv2.INTER_CUBIC)
    grain = 0.88 + 0.12 * np.sin(2 * np.pi * (np.mod(y, width) / 0.011 + 1.5 * noise))
    base = np.array([0.42, 0.24, 0.12])
    albedo = base * (tone * grain)[..., None] * np.stack([hue, np.ones_like(hue), 2 - hue], -1)
    gap = (np.mod(y, width) < 0.002) | (np.mod(x + offset, length) < 0.002)
    albedo = np.where(gap[..., None], 0.03, albedo)
    out = np.clip(albedo, 0.0, 1.0).astype(np.float32)
    out.flags.writeable = False  # cached: callers copy
    return out


def _hash01(k: np.ndarray) -> np.ndarray:
    """Deterministic pseudo-random in [0, 1) per integer (a 32-bit integer hash)."""
    k = (np.asarray(k, dtype=np.int64) & 0xFFFFFFFF).astype(np.uint64)
    k = (k ^ (k >> np.uint64(16))) * np.uint64(0x45D9F3B) & np.uint64(0xFFFFFFFF)
    k = (k ^ (k >> np.uint64(16))) * np.uint64(0x45D9F3B) & np.uint64(0xFFFFFFFF)
    k = k ^ (k >> np.uint64(16))
    return (k & np.uint64(0xFFFFFF)).astype(np.float64) / float(1 << 24)


def paper_texture(target: MarkerTarget, ppm: float = 4000.0, margin: float = 0.25):
    """White paper (albedo 0.8) with the black marker (0.03) centred on it.

    Parameters
    ----------
    target : MarkerTarget
        The marker printed on the sheet.
    ppm : float
        Texels per metre (rounded so the marker's cell edges fall on texel boundaries).
    margin : float
        Paper border each side, as a fraction of the marker size.

    Returns
    -------
    albedo : (n, n, 3) float32
        Linear albedo of the sheet.
    corner : (2,) tuple of float
        Its top-left corner (x0, y0), metres.
    ppm : float
        The texels per metre actually used.
    """
    cells = dictionary(target.dictionary).markerSize + 2  # bits + one border cell each side
    cell_px = max(int(round(target.size * ppm / cells)), 1)
    marker_px = cell_px * cells
    bits = marker_image(target.dictionary, target.marker_id, cells)  # one pixel per cell
    ppm = marker_px / target.size
    margin_px = int(round(margin * marker_px))
    side = marker_px + 2 * margin_px
    paper = np.full((side, side), 0.8, dtype=np.float32)
    big = np.kron(bits > 127, np.ones((cell_px, cell_px), dtype=bool))
    paper[margin_px : margin_px + marker_px, margin_px : margin_px + marker_px] = np.where(
        big, 0.8, 0.03
    )
    half = side / ppm / 2.0
    return np.repeat(paper[..., None], 3, axis=2), (-half, half), ppm


@dataclass
class SyntheticSequence:
    """A rendered test sequence with its ground truth.

    Attributes
    ----------
    frames : list of (h, w, 3) uint8
        The sRGB RGB images.
    camera_matrix : (3, 3) float
        Pinhole intrinsics.
    distortion : (5,) float
        Lens distortion coefficients (zeros).
    marker_to_camera : (n, 4, 4) float
        True poses (world = marker frame, metres).
    timestamps : (n,) float
        Seconds.
    segments : (n,) str
        "orbit", "still" or "away".
    marker_visible : (n,) bool
        All four marker corners inside the image by ≥ 4 px.
    target : MarkerTarget
        The marker.
    environment : (H, W, 3) float32
        HDRI in the world frame.
    irradiance : (3,) float
        E on the floor.
    exposure : float
        Radiance → display-linear factor.
    gains : (n, 3) float
        The camera's per-frame gain on top of ``exposure`` (exposure and white balance;
        ones when it never changes): frame i shows radiance × exposure × gains[i].
    """

    frames: list
    camera_matrix: np.ndarray
    distortion: np.ndarray
    marker_to_camera: np.ndarray
    timestamps: np.ndarray
    segments: np.ndarray
    marker_visible: np.ndarray
    target: MarkerTarget
    environment: np.ndarray
    irradiance: np.ndarray
    exposure: float
    floor_albedo_mean: np.ndarray = field(default_factory=lambda: np.zeros(3))
    gains: np.ndarray | None = None

    @property
    def size(self) -> tuple[int, int]:
        h, w = self.frames[0].shape[:2]
        return w, h

    def __len__(self) -> int:
        return len(self.frames)


def exposure_change(
    count: int, at: int, stops: float = 1.0, white_balance=(1.0, 1.0, 1.0)
) -> np.ndarray:
    """Per-frame camera gains: ones, then from frame ``at`` on 2^stops times the per-channel
    ``white_balance`` (e.g. a camera that re-exposes and re-balances).

    Parameters
    ----------
    count : int
        Frames.
    at : int
        First frame with the new gain.
    stops : float
        Exposure change, in stops.
    white_balance : (3,) float
        Per-channel factor of the new gain.

    Returns
    -------
    (count, 3) float
        The gains.
    """
    gains = np.ones((int(count), 3))
    gains[int(at) :] = 2.0 ** float(stops) * np.asarray(white_balance, float)
    return gains


def trajectory(n_orbit: int = 48, n_still: int = 16, n_away: int = 24):
    """Camera poses: a smooth partial orbit (azimuth −50°…+50°, elevation 35°…70°,
    0.45…0.6 m from the marker), a still segment, then a pan that takes the marker out of
    view and back.

    Parameters
    ----------
    n_orbit, n_still, n_away : int
        Frames of each segment.

    Returns
    -------
    poses : (n, 4, 4) float
        world_to_camera of each frame, n = n_orbit + n_still + n_away.
    segments : (n,) str
        "orbit", "still" or "away".
    """
    poses, segments = [], []
    s = np.linspace(0.0, 1.0, n_orbit)
    for u in s:
        az = np.radians(-50 + 100 * u)
        el = np.radians(35 + 35 * np.sin(np.pi * u))
        r = 0.6 - 0.15 * np.sin(np.pi * u)
        centre = r * np.array(
            [np.cos(el) * np.cos(az - np.pi / 2), np.cos(el) * np.sin(az - np.pi / 2), np.sin(el)]
        )
        aim = 0.02 * np.array([np.sin(2 * np.pi * u), np.cos(2 * np.pi * u), 0.0])
        poses.append(look_at(centre, aim))
        segments.append("orbit")
    last_centre = -poses[-1][:3, :3].T @ poses[-1][:3, 3]
    last_aim = 0.02 * np.array([0.0, 1.0, 0.0])
    poses += [poses[-1].copy() for _ in range(n_still)]
    segments += ["still"] * n_still
    for u in np.linspace(0.0, 1.0, n_away):
        shift = 0.9 * np.sin(np.pi * u)  # out to 0.9 m aside and back
        poses.append(look_at(last_centre, last_aim + np.array([shift, 0.0, 0.0])))
        segments.append("away")
    return np.array(poses), np.array(segments)


def generate(
    environment: str | np.ndarray = "city",
    target: MarkerTarget | None = None,
    width: int = WIDTH,
    height: int = HEIGHT,
    camera_matrix: np.ndarray | None = None,
    poses: np.ndarray | None = None,
    segments: np.ndarray | None = None,
    fps: float = 30.0,
    supersample: int = 2,
    noise: float = 1.5,
    blur: float = 0.6,
    seed: int = 0,
    progress=None,
    gains: np.ndarray | None = None,
) -> SyntheticSequence:
    """Render the ground-truth marker sequence.

    Parameters
    ----------
    environment : str or (H, W, 3) float
        A sample HDRI name, or a map in the world frame.
    target : MarkerTarget, optional
        The marker (default ``MarkerTarget()``).
    width, height : int
        Image size, pixels.
    camera_matrix : (3, 3) float, optional
        Intrinsics, default :func:`default_camera_matrix`.
    poses : (n, 4, 4) float, optional
        marker_to_camera, default :func:`trajectory`.
    segments : (n,) str, optional
        Each frame's segment (default: all "orbit"; with the default poses, theirs).
    fps : float
        Frame rate of the timestamps.
    supersample : int
        Samples per pixel side.
    noise : float
        Sensor noise σ in 8-bit sRGB levels.
    blur : float
        Lens blur σ in pixels.
    seed : int
        Seed of the noise.
    progress : callable(i, n), optional
        Called after each frame.
    gains : (n, 3) float, optional
        Per-frame camera gains (:func:`exposure_change`), default ones.

    Returns
    -------
    SyntheticSequence
        The frames and their ground truth.
    """
    target = target or MarkerTarget()
    env = load_environment(environment) if isinstance(environment, str) else environment
    env = np.asarray(env, dtype=np.float32)
    k = default_camera_matrix(width, height) if camera_matrix is None else camera_matrix
    if poses is None:
        poses, segments = trajectory()
    if segments is None:
        segments = np.array(["orbit"] * len(poses))
    rng = np.random.default_rng(seed)
    gains = np.ones((len(poses), 3)) if gains is None else np.asarray(gains, float)
    if gains.shape != (len(poses), 3) or not np.all(gains > 0):
        raise ValueError(f"gains must be ({len(poses)}, 3) and > 0, got {gains.shape}")
    e = upward_irradiance(env)
    extent = 2.0
    floor = floor_texture(extent)  # read-only, cached; the concatenation copies
    floor = np.concatenate([floor, np.ones(floor.shape[:2] + (1,), np.float32)], axis=2)
    floor_s = texture_to_floor(floor.shape[0] / (2 * extent), -extent, extent)
    paper, (px0, py0), pppm = paper_texture(target)
    paper_s = texture_to_floor(pppm, px0, py0)
    paper_rgba = np.concatenate([paper, np.ones(paper.shape[:2] + (1,), np.float32)], axis=2)
    # Exposure: the white paper at display-linear 0.75.
    exposure = 0.75 / float(0.8 * e.mean() / np.pi)
    shade = np.append(e / np.pi * exposure, 1.0).astype(np.float32)
    floor *= shade
    paper_rgba *= shade
    scene = FloorScene(env, exposure, floor, floor_s, paper_rgba, paper_s)
    frames, visible = [], []
    for i, pose in enumerate(poses):
        frames.append(
            render_frame(pose, k, width, height, scene, supersample, blur, noise, rng, gains[i])
        )
        visible.append(_corners_visible(target, pose, k, width, height))
        if progress is not None:
            progress(i + 1, len(poses))
    return SyntheticSequence(
        frames=frames,
        camera_matrix=np.asarray(k, dtype=float),
        distortion=np.zeros(5),
        marker_to_camera=np.asarray(poses, dtype=float),
        timestamps=np.arange(len(poses)) / float(fps),
        segments=np.asarray(segments),
        marker_visible=np.array(visible),
        target=target,
        environment=env,
        irradiance=e,
        exposure=exposure,
        floor_albedo_mean=floor[..., :3].reshape(-1, 3).mean(axis=0) / shade[:3],
        gains=gains,
    )


def _corners_visible(target, pose, k, width, height, margin: float = 4.0) -> bool:
    pts = np.concatenate(list(target.object_points().values()))
    cam = pts @ pose[:3, :3].T + pose[:3, 3]
    if np.any(cam[:, 2] <= 0):
        return False
    uv = cam @ np.asarray(k).T
    uv = uv[:, :2] / uv[:, 2:]
    return bool(
        np.all((uv[:, 0] >= margin) & (uv[:, 0] <= width - 1 - margin))
        and np.all((uv[:, 1] >= margin) & (uv[:, 1] <= height - 1 - margin))
    )


def supersampled_matrix(camera_matrix: np.ndarray, factor: int) -> np.ndarray:
    """K for an image ``factor`` times larger whose pixel blocks average to the original's
    pixels (centres: x_big = f·x + (f − 1)/2)."""
    s = float(factor)
    m = np.diag([s, s, 1.0]) @ np.asarray(camera_matrix, dtype=float)
    m[0, 2] += (s - 1) / 2.0
    m[1, 2] += (s - 1) / 2.0
    return m


@dataclass(frozen=True)
class FloorScene:
    """What every frame of a sequence shares (textures premultiplied by E/π · exposure).

    Attributes
    ----------
    environment : (H, W, 3) float
        Linear radiance.
    exposure : float
        Display-linear value per unit radiance.
    floor : (h, w, 4) float
        RGBA floor texture.
    floor_s : (3, 3) float
        Its texture → floor map.
    paper : (h', w', 4) float
        RGBA marker sheet.
    paper_s : (3, 3) float
        Its texture → floor map.
    """

    environment: np.ndarray
    exposure: float
    floor: np.ndarray
    floor_s: np.ndarray
    paper: np.ndarray
    paper_s: np.ndarray


def render_frame(
    pose, k, width, height, scene: FloorScene, supersample, blur, noise, rng, gain=None
) -> np.ndarray:
    """One sRGB frame of the floor seen with ``pose``.

    Parameters
    ----------
    pose : (4, 4) float
        marker_to_camera.
    k : (3, 3) float
        Intrinsics.
    width, height : int
        Image size, pixels.
    scene : FloorScene
        The textures and exposure.
    supersample : int
        Samples per pixel side.
    blur : float
        Lens blur σ, pixels.
    noise : float
        Sensor noise σ, 8-bit levels.
    rng : numpy.random.Generator
        Source of the noise.
    gain : (3,) float, optional
        The camera's exposure × white balance on top of ``scene.exposure``.

    Returns
    -------
    (height, width, 3) uint8
        The frame, sRGB.
    """
    env, exposure = scene.environment, scene.exposure
    floor, floor_s, paper_rgba, paper_s = scene.floor, scene.floor_s, scene.paper, scene.paper_s

    f = int(supersample)
    kss = supersampled_matrix(k, f)
    w, h = width * f, height * f
    plane = kss @ pose[:3, [0, 1, 3]]  # floor (x, y, 1) → image
    # Textures arrive premultiplied by E/π · exposure: display-linear radiance.
    floor = cv2.warpPerspective(floor, plane @ floor_s, (w, h), flags=cv2.INTER_LINEAR)
    sheet = cv2.warpPerspective(paper_rgba, plane @ paper_s, (w, h), flags=cv2.INTER_LINEAR)
    display = floor[..., :3]
    display *= 1.0 - sheet[..., 3:]
    display += sheet[..., :3]
    # The homography also maps rays above the horizon onto the plane (behind the camera):
    # keep the floor only where the world ray goes down, z_w(u, v) = r₃ · K⁻¹ (u, v, 1) < 0
    # (linear in u, v: the image is all floor if its four corners are).
    kinv = np.linalg.inv(kss)
    dz = (pose[:3, 2] @ kinv).astype(np.float32)  # third row of Rᵀ K⁻¹
    corners = np.array([[0, 0, 1], [w - 1, 0, 1], [0, h - 1, 1], [w - 1, h - 1, 1]])
    coverage = floor[..., 3:]
    if np.any(corners @ dz >= 0):
        down = (
            dz[0] * np.arange(w, dtype=np.float32)[None, :]
            + dz[1] * np.arange(h, dtype=np.float32)[:, None]
            + dz[2]
        ) < 0
        coverage = np.where(down[..., None], coverage, 0.0)
    if np.any(coverage < 1.0):
        # Rays that miss the floor patch (or go up) see the environment itself.
        v, u = np.mgrid[0:h, 0:w].astype(np.float32)
        rays = np.stack([u, v, np.ones_like(u)], axis=-1) @ (pose[:3, :3].T @ kinv).T.astype(
            np.float32
        )
        d = rays / np.linalg.norm(rays, axis=-1, keepdims=True)
        mx, my = grids.equirect_pixel_coords(d, env.shape[0], env.shape[1])
        sky = cv2.remap(
            env,
            mx.astype(np.float32),
            my.astype(np.float32),
            cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_WRAP,
        )
        display = display * coverage + sky * np.float32(exposure) * (1.0 - coverage)
    small = cv2.resize(display, (width, height), interpolation=cv2.INTER_AREA)
    if gain is not None:
        small *= np.asarray(gain, np.float32)
    if blur > 0:
        small = cv2.GaussianBlur(small, (0, 0), blur)
    out = srgb_encode(small) * 255.0 + rng.normal(0.0, noise, small.shape)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def fisheye_view(
    sequence_or_environment, size: int = 640, fov: float = 185.0, fisheye_to_marker=None
) -> np.ndarray:
    """The matching upward fisheye photo (equidistant, ``fov`` degrees): what a room camera
    at the marker would see of the same light (``prtar.lighting.environment_to_fisheye``).

    Parameters
    ----------
    sequence_or_environment : SyntheticSequence or (H, W, 3) float
        A sequence (its ``environment``) or an equirectangular map.
    size : int
        Image side, pixels.
    fov : float
        Field of view, degrees.
    fisheye_to_marker : (4, 4) float, optional
        The fisheye's pose in the marker frame (default: at the marker, looking up).

    Returns
    -------
    (size, size, 3) float32
        Linear radiance (0 outside the image circle).
    """
    env = getattr(sequence_or_environment, "environment", sequence_or_environment)
    return environment_to_fisheye(
        env, fov=fov, fisheye_to_marker=fisheye_to_marker, size=(int(size), int(size))
    )
