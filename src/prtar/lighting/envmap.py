"""Environment maps: file I/O, validation, and resampling between the shared grids.

Frames and layouts are those of :mod:`prtar.sg.grids` (world +Z up; equirectangular row 0
is straight up, azimuth from +X towards +Y; cube maps ``(6, R, R, 3)`` in OpenGL face order).
Everything here is linear RGB ``float32``; sRGB only at the PNG/JPEG boundary.

Negative radiance. Lossy EXR compression (Poly Haven's DWAB and PIZ files) rings around
bright lamps and leaves negative pixels, a small share of the positive energy (how much on
the sample maps: docs/accuracy.md, "Lighting"). Such ringing is clamped to zero with one
warning giving the clamped energy. Only what is clearly not radiance is refused: a map whose
energy is mostly negative (:data:`NEGATIVE_ENERGY_LIMIT`), an all-black map, NaN and Inf.
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path

import cv2
import numpy as np
import OpenEXR

from prtar import checks, color
from prtar.errors import PrtarError, warn
from prtar.fileio import atomic_path
from prtar.sg import grids

#: Largest share of a map's absolute energy that may be negative and still be clamped as
#: compression ringing: real ringing is far below it (docs/accuracy.md, "Lighting"), a map
#: past it is mostly not radiance.
NEGATIVE_ENERGY_LIMIT = 0.5
#: Below this share nothing is said (float noise in an exact file).
NEGATIVE_ENERGY_QUIET = 1e-6

_LDR_SUFFIXES = {".png", ".jpg", ".jpeg"}


def srgb_to_linear(values: np.ndarray) -> np.ndarray:
    """IEC 61966-2-1 sRGB decoding.

    Parameters
    ----------
    values : array
        sRGB-encoded values in [0, 1], any shape.

    Returns
    -------
    float32 array
        Linear values, the same shape.
    """
    return color.srgb_to_linear(values, np.float32, clip=False)


def linear_to_srgb(values: np.ndarray) -> np.ndarray:
    """sRGB encoding of linear values (clipped to [0, 1]).

    Parameters
    ----------
    values : array
        Linear values, any shape.

    Returns
    -------
    float32 array
        sRGB-encoded values in [0, 1], the same shape.
    """
    return color.linear_to_srgb(values, np.float32)


def validate_radiance(image: np.ndarray, path: str | os.PathLike | None = None) -> np.ndarray:
    """Check an ``(H, W, 3)`` radiance image; return it as float32 with ringing clamped.

    Raises PrtarError (naming ``path``) for a wrong shape, zero size, NaN/Inf, a map with no
    positive radiance, or a map whose energy is mostly negative; warns (one line, with the
    clamped share) when it clamps ringing, except for the package's own sample maps
    (:func:`_bundled`).

    Parameters
    ----------
    image : (H, W, 3) array
        Linear radiance.
    path : str or os.PathLike, optional
        Where it came from, for the messages.

    Returns
    -------
    (H, W, 3) float32
        The image, negative values clamped to 0.
    """
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3:
        raise PrtarError(f"expected an RGB image (H, W, 3), got shape {image.shape}", path)
    if image.shape[0] == 0 or image.shape[1] == 0:
        raise PrtarError("image has zero size", path)
    image = image.astype(np.float32, copy=False)
    if not np.all(np.isfinite(image)):
        raise PrtarError(f"{int(np.sum(~np.isfinite(image)))} NaN/Inf radiance values", path)
    negative = image < 0
    positive = float(np.sum(image, where=~negative, dtype=np.float64))
    if not positive > 0.0:
        raise PrtarError(
            "the map holds no light (all pixels black or negative); not a radiance map", path
        )
    if negative.any():
        clamped = float(-np.sum(image, where=negative, dtype=np.float64))
        if clamped / (clamped + positive) > NEGATIVE_ENERGY_LIMIT:
            raise PrtarError(
                f"most of the energy is negative ({clamped / (clamped + positive):.0%} of the "
                "absolute energy); not a radiance map",
                path,
            )
        if clamped / positive > NEGATIVE_ENERGY_QUIET and not _bundled(path):
            warn(
                f"clamped negative radiance (compression ringing) to zero: "
                f"{clamped / positive:.3%} of the positive energy",
                path,
            )
        image = np.maximum(image, 0.0)
    return image


#: The package's sample data (``prtar.data``): Poly Haven's CC0 maps as published, whose
#: lossy EXR compression rings below zero. They are clamped as any map, in silence: the
#: warning is for a user's own file, and on the bundled maps it reads as a fault in the
#: user's set-up. The files stay as published (their figures in docs/ come from them).
_DATA_FOLDER = Path(__file__).resolve().parent.parent / "data"


def _bundled(path: str | os.PathLike | None) -> bool:
    """Whether ``path`` is one of the package's own sample files."""
    if path is None:
        return False
    try:
        return Path(path).resolve().parent == _DATA_FOLDER
    except (OSError, RuntimeError):
        return False


@contextlib.contextmanager
def _quiet_c_output():
    """Silence C-level stdout/stderr (OpenEXR prints its own warnings before raising); the
    error is reported once, as a PrtarError."""
    fds = []
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
            fds.append(stream.fileno())
        except (AttributeError, OSError, ValueError):
            pass  # not a real file (pytest capture): nothing to silence
    saved = [os.dup(fd) for fd in fds]
    try:
        with open(os.devnull, "w") as null:
            for fd in fds:
                os.dup2(null.fileno(), fd)
            yield
    finally:
        for fd, old in zip(fds, saved, strict=True):
            os.dup2(old, fd)
            os.close(old)


def _read_exr(path: Path) -> np.ndarray:
    try:
        with _quiet_c_output(), OpenEXR.File(str(path)) as f:
            channels = {k: v.pixels for k, v in f.channels().items()}
    except Exception as exc:  # the binding raises plain RuntimeError/OSError on bad files
        raise PrtarError(f"cannot read OpenEXR file ({exc})", path) from None
    if "RGB" in channels:
        rgb = channels["RGB"]
    elif "RGBA" in channels:
        rgb = channels["RGBA"][..., :3]
    elif all(c in channels for c in "RGB"):
        rgb = np.stack([channels[c] for c in "RGB"], axis=-1)
    elif "Y" in channels:
        rgb = np.repeat(channels["Y"][..., None], 3, axis=-1)
    else:
        raise PrtarError(f"no RGB or Y channels (has {sorted(channels)})", path)
    return np.asarray(rgb, dtype=np.float32)


def _read_cv2(path: Path) -> np.ndarray:
    image = checks.read_image(path, cv2.IMREAD_ANYDEPTH | cv2.IMREAD_COLOR)
    rgb = image[..., ::-1]
    if path.suffix.lower() in _LDR_SUFFIXES:
        scale = 65535.0 if rgb.dtype == np.uint16 else 255.0
        return srgb_to_linear(rgb.astype(np.float32) / scale)
    return np.ascontiguousarray(rgb, dtype=np.float32)


def read_image(path: str | os.PathLike) -> np.ndarray:
    """Read a linear-light RGB image: OpenEXR (any compression), Radiance .hdr, PNG/JPEG (sRGB).

    Parameters
    ----------
    path : str or os.PathLike
        The image file.

    Returns
    -------
    (H, W, 3) float32
        Linear radiance, validated by :func:`validate_radiance`.
    """
    path = Path(path)
    if not path.is_file():
        raise PrtarError("no such file", path)
    suffix = path.suffix.lower()
    if suffix in {".exr", ".hdr", ".pic"} | _LDR_SUFFIXES:
        checks.check_image_size(path)
    if suffix == ".exr":
        image = _read_exr(path)
    elif suffix in {".hdr", ".pic"} | _LDR_SUFFIXES:
        image = _read_cv2(path)
    else:
        raise PrtarError(f"unsupported image type {suffix!r} (use .exr, .hdr, .png, .jpg)", path)
    return validate_radiance(image, path)


def read_environment(path: str | os.PathLike) -> np.ndarray:
    """Read an equirectangular environment map (width = 2 × height).

    Parameters
    ----------
    path : str or os.PathLike
        The map file (as :func:`read_image` reads).

    Returns
    -------
    (H, W, 3) float32
        Linear radiance, in the layout of :mod:`prtar.sg.grids`.
    """
    env = read_image(path)
    if env.shape[1] != 2 * env.shape[0]:
        raise PrtarError(
            f"an equirectangular map must be twice as wide as high, got {env.shape[1]}×"
            f"{env.shape[0]}",
            path,
        )
    return env


def write_environment(path: str | os.PathLike, env: np.ndarray) -> None:
    """Write a map as a float32 ZIP-compressed OpenEXR, atomically.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    env : (H, W, 3) array
        Linear radiance.
    """
    env = np.ascontiguousarray(env, dtype=np.float32)
    if env.ndim != 3 or env.shape[2] != 3:
        raise ValueError(f"env must be (H, W, 3), got {env.shape}")
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with atomic_path(path) as tmp:
        with OpenEXR.File(header, {"RGB": env}) as f:
            f.write(str(tmp))


# --------------------------------------------------------------------------- resampling


def downsample_equirect(env: np.ndarray, factor: int) -> np.ndarray:
    """Average ``factor × factor`` blocks weighted by solid angle (preserves ∫ L dω).

    Parameters
    ----------
    env : (H, W, C) array
        Equirectangular map, H and W divisible by ``factor``.
    factor : int
        f, the block size.

    Returns
    -------
    (H/f, W/f, C) float32
    """
    env = np.asarray(env, dtype=np.float32)
    f = int(factor)
    if f == 1:
        return env
    h, w = env.shape[:2]
    if h % f or w % f:
        raise ValueError(f"equirect {h}×{w} is not divisible by {f}")

    weights = grids.equirect_solid_angles(h, 1)[:, 0].astype(np.float32)  # (H,)
    weighted = env * weights.reshape(h, 1, *([1] * (env.ndim - 2)))
    # INTER_AREA with an integer factor is the exact block mean
    mean = cv2.resize(weighted, (w // f, h // f), interpolation=cv2.INTER_AREA)
    norm = weights.reshape(h // f, f).mean(axis=1)
    return (
        (mean.reshape(h // f, w // f, -1) / norm[:, None, None])
        .reshape((h // f, w // f) + env.shape[2:])
        .astype(np.float32)
    )


def _pad_equirect(env: np.ndarray) -> np.ndarray:
    """Pad by one pixel: wrap in azimuth, continue over the poles (row −1 = row 0 turned 180°)."""
    w = env.shape[1]
    rows = np.concatenate(
        [np.roll(env[:1], w // 2, axis=1), env, np.roll(env[-1:], w // 2, axis=1)], axis=0
    )
    return np.concatenate([rows[:, -1:], rows, rows[:, :1]], axis=1)


def sample_equirect(env: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """Bilinear lookup of an equirectangular map (wrapping in azimuth, across the poles).

    Parameters
    ----------
    env : (H, W, C) float
        Equirectangular map.
    directions : (..., 3) float
        Unit directions.

    Returns
    -------
    (..., C) float32
    """
    env = np.asarray(env, dtype=np.float32)
    h, w = env.shape[:2]
    d = np.asarray(directions, dtype=float)
    shape = d.shape[:-1]
    x, y = grids.equirect_pixel_coords(d.reshape(-1, 3), h, w)
    padded = _pad_equirect(env)
    n = x.size
    cols = 1024 if n > 1024 else max(n, 1)
    rows = -(-n // cols)
    mx = np.zeros(rows * cols, np.float32)
    my = np.zeros(rows * cols, np.float32)
    mx[:n] = x + 1.0
    my[:n] = y + 1.0
    out = cv2.remap(
        padded,
        mx.reshape(rows, cols),
        my.reshape(rows, cols),
        interpolation=cv2.INTER_LINEAR,
        borderMode=cv2.BORDER_REPLICATE,
    )
    channels = env.shape[2] if env.ndim == 3 else 1
    return out.reshape(rows * cols, channels)[:n].reshape(*shape, channels)


def resample_equirect(env: np.ndarray, height: int) -> np.ndarray:
    """Resample an equirect map: solid-angle averaging by 2 while that stays at or above
    ``height``, then bilinear.

    Parameters
    ----------
    env : (H, 2H, C) array
        Equirectangular map.
    height : int
        Rows of the result.

    Returns
    -------
    (height, 2·height, C) float32
    """
    env = np.asarray(env, dtype=np.float32)
    h = int(height)
    while env.shape[0] >= 2 * h and env.shape[0] % 2 == 0 and env.shape[1] % 2 == 0:
        env = downsample_equirect(env, 2)
    if env.shape[:2] == (h, 2 * h):
        return env
    return sample_equirect(env, grids.equirect_directions(h, 2 * h))


def equirect_to_cube(env: np.ndarray, resolution: int) -> np.ndarray:
    """Resample an equirectangular map to a cube map (area-averaged down, then bilinear).

    Parameters
    ----------
    env : (H, W, C) array
        Equirectangular map.
    resolution : int
        R, texels per face edge.

    Returns
    -------
    (6, R, R, C) float32
    """
    env = np.asarray(env, dtype=np.float32)
    r = int(resolution)
    # A cube texel at a face centre spans 2/R rad; the equirect pixel 2π/W. Average the
    # source down while its pixels stay at most that size, so bilinear lookup does not alias.
    while env.shape[1] >= 8 * r and env.shape[0] % 2 == 0 and env.shape[1] % 2 == 0:
        env = downsample_equirect(env, 2)
    return sample_equirect(env, grids.cube_directions(r))


def _pad_cube(cube: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """(6, R, R, C) → (6, R+2, R+2, C) float32: each face gets a one-texel border from its
    neighbours, so :func:`sample_cube` filters across face edges (written into ``out`` if given).

    A border texel is the *bilinear* value, inside the neighbouring face (clamped to its texel
    centres), at the border texel's centre direction: the prefiltered light is smooth, and
    this keeps lookups near a seam second-order accurate. ``prtar.render.shading.pad_cube``
    (the SSDF basis) differs on purpose: it copies the neighbour's containing texel, which is
    what GL's seamless cube sampling fetches. Both share the face adjacency
    (``prtar.sg.grids.cube_border``) and the corner rule (``grids.average_cube_corners``).
    """
    cube = np.asarray(cube, dtype=np.float32)
    r = cube.shape[1]
    n = r + 2
    padded = np.empty((6, n, n) + cube.shape[3:], np.float32) if out is None else out
    padded[:, 1:-1, 1:-1] = cube
    ring, faces, ss, ts = grids.cube_border(r)
    for face in range(6):
        f, s, t = faces[face], ss[face], ts[face]
        # bilinear inside the neighbouring face (clamped to its texel centres)
        x = np.clip(s * r - 0.5, 0.0, r - 1.0)
        y = np.clip(t * r - 0.5, 0.0, r - 1.0)
        x0 = np.minimum(np.floor(x).astype(int), r - 2) if r > 1 else np.zeros_like(x, int)
        y0 = np.minimum(np.floor(y).astype(int), r - 2) if r > 1 else np.zeros_like(y, int)
        x1, y1 = np.minimum(x0 + 1, r - 1), np.minimum(y0 + 1, r - 1)
        fx, fy = (x - x0)[:, None], (y - y0)[:, None]
        padded[face, ring[:, 0], ring[:, 1]] = (
            cube[f, y0, x0] * (1 - fx) * (1 - fy)
            + cube[f, y0, x1] * fx * (1 - fy)
            + cube[f, y1, x0] * (1 - fx) * fy
            + cube[f, y1, x1] * fx * fy
        )
    return grids.average_cube_corners(padded)


def sample_cube(cube: np.ndarray, directions: np.ndarray, padded: np.ndarray | None = None):
    """Bilinear lookup of a cube map, filtering across face edges (seamless, like the GPU).

    Parameters
    ----------
    cube : (6, R, R, C) array
        Cube map (``prtar.sg.grids`` layout).
    directions : (..., 3) float
        Directions.
    padded : (6, R + 2, R + 2, C) array, optional
        A cached :func:`_pad_cube` of ``cube``.

    Returns
    -------
    (..., C) float32
    """
    cube = np.asarray(cube, dtype=np.float32)
    r = cube.shape[1]
    if padded is None:
        padded = _pad_cube(cube)
    d = np.asarray(directions, dtype=float)
    shape = d.shape[:-1]
    face, s, t = grids.cube_face_coords(d.reshape(-1, 3))
    x = s * r + 0.5  # padded coordinates: texel centre j sits at x = j + 1
    y = t * r + 0.5
    x0 = np.clip(np.floor(x).astype(int), 0, r)
    y0 = np.clip(np.floor(y).astype(int), 0, r)
    fx = (x - x0)[:, None].astype(np.float32)
    fy = (y - y0)[:, None].astype(np.float32)
    p = padded
    out = (
        p[face, y0, x0] * (1 - fx) * (1 - fy)
        + p[face, y0, x0 + 1] * fx * (1 - fy)
        + p[face, y0 + 1, x0] * (1 - fx) * fy
        + p[face, y0 + 1, x0 + 1] * fx * fy
    )
    return out.reshape(*shape, cube.shape[3] if cube.ndim == 4 else 1)


def cube_to_equirect(cube: np.ndarray, height: int, width: int) -> np.ndarray:
    """Resample a cube map to an equirectangular map (bilinear).

    Parameters
    ----------
    cube : (6, R, R, C) array
        Cube map.
    height, width : int
        H rows and W columns of the result.

    Returns
    -------
    (H, W, C) float32
    """
    return sample_cube(cube, grids.equirect_directions(height, width))
