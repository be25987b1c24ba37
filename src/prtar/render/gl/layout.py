"""Pure array work for the GL renderer: packing for upload, matrices, generated GLSL.

Nothing here touches OpenGL, so it is tested on any machine. Conventions:

- Cube maps follow ``prtar.sg.grids`` (faces +X −X +Y −Y +Z −Z, ``[face, row, col]``), which is
  exactly the order ``glTexImage2D`` uploads, so a ``(6, R, R, 4)`` array goes up as it is.
- Render targets hold image row 0 (the top row in OpenCV's y-down pixel frame) at framebuffer
  row 0, so ``glReadPixels`` returns rows in image order without a flip; the on-screen display
  pass flips instead. This keeps OpenCV pixel centres (integer coordinates) at GL fragment
  centres (half-integers): window x = u + ½, window y = v + ½.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from prtar.lighting.envmap import _pad_cube
from prtar.render.shading import SSDF_GRADIENT_COMPONENTS


def pack_rgba(channels: np.ndarray) -> np.ndarray:
    """Group channels four at a time for RGBA float textures, zero-padding the last group.

    Parameters
    ----------
    channels : (c, ...) float
        The channels, first axis.

    Returns
    -------
    (ceil(c / 4), ..., 4) float32
        The groups.
    """
    channels = np.asarray(channels, dtype=np.float32)
    c = channels.shape[0]
    groups = max(1, -(-c // 4))
    padded = np.zeros((groups * 4, *channels.shape[1:]), dtype=np.float32)
    padded[:c] = channels
    padded = padded.reshape(groups, 4, *channels.shape[1:])
    return np.ascontiguousarray(np.moveaxis(padded, 1, -1))


def cube_maps(values: np.ndarray, resolution: int) -> np.ndarray:
    """Flat direction-grid values → RGBA cube maps, four channels per map.

    Parameters
    ----------
    values : (c, 6R²) float
        Values on the direction grid (e.g. the SSDF basis).
    resolution : int
        The grid's R.

    Returns
    -------
    (ceil(c / 4), 6, R, R, 4) float32
        The cube maps.
    """
    values = np.asarray(values, dtype=np.float32)
    r = int(resolution)
    if values.ndim != 2 or values.shape[1] != 6 * r * r:
        raise ValueError(f"values must be (c, {6 * r * r}) for R = {r}, got {values.shape}")
    return pack_rgba(values.reshape(len(values), 6, r, r))


def basis_maps(basis: np.ndarray, resolution: int) -> np.ndarray:
    """An SSDF PCA basis (K, 6R²) as the cube maps the object programs read (``cube_maps``),
    at least one: K = 0 (an asset whose vertices all see alike) gets one map of zeros, since
    the programs declare ``ssdf_at_basis0`` for it too (``objects.coefficient_groups``) and a
    sampler left without a texture reads another unit's (WebGL then refuses the draw).

    Parameters
    ----------
    basis : (K, 6R²) float
        The basis.
    resolution : int
        The grid's R.

    Returns
    -------
    (max(1, ceil(K / 4)), 6, R, R, 4) float32
        The cube maps.
    """
    basis = np.asarray(basis, dtype=np.float32)
    if len(basis) == 0:
        basis = np.zeros((1, 6 * int(resolution) ** 2), np.float32)
    return cube_maps(basis, resolution)


def opencv_to_clip(
    K: np.ndarray,
    world_to_camera: np.ndarray,
    width: int,
    height: int,
    near: float,
    far: float,
) -> np.ndarray:
    """World → GL clip matrix for an OpenCV camera, rows in image order (see module docstring).

    With camera coordinates (x, y, z) (OpenCV: x right, y down, z forward) and pixel
    u = fx x/z + s y/z + cx, v = fy y/z + cy, clip w = z and

        ndc_x = 2 (u + ½) / W − 1,   ndc_y = 2 (v + ½) / H − 1,
        ndc_z = (f + n)/(f − n) − 2 f n / ((f − n) z)   (−1 at z = n, +1 at z = f).

    Parameters
    ----------
    K : (3, 3) float
        OpenCV intrinsics.
    world_to_camera : (4, 4) float
        The camera's pose.
    width, height : int
        Image size W, H, pixels.
    near, far : float
        Clip distances n, f.

    Returns
    -------
    (4, 4) float64
        World → clip, acting on column vectors.
    """
    K = np.asarray(K, dtype=float)
    fx, s, cx = K[0]
    fy, cy = K[1, 1], K[1, 2]
    w, h = float(width), float(height)
    projection = np.array(
        [
            [2 * fx / w, 2 * s / w, 2 * (cx + 0.5) / w - 1, 0],
            [0, 2 * fy / h, 2 * (cy + 0.5) / h - 1, 0],
            [0, 0, (far + near) / (far - near), -2 * far * near / (far - near)],
            [0, 0, 1, 0],
        ]
    )
    return projection @ np.asarray(world_to_camera, dtype=float)


def hull_vertices(points: np.ndarray) -> np.ndarray:
    """The points of ``points (n, 3)`` on their convex hull, (m, 3): a linear function (a
    camera's depth) and each axis's range take the same extremes on them as on all points.
    All the points when they do not span a volume."""
    points = np.asarray(points, dtype=float)
    if len(points) < 5:
        return points
    try:
        return points[ConvexHull(points).vertices]
    except (QhullError, ValueError):  # flat or degenerate: keep them all
        return points


def depth_range(points: np.ndarray, world_to_camera: np.ndarray) -> tuple[float, float]:
    """Near and far planes (metres) that enclose ``points (n, 3)`` seen from the camera."""
    points = np.asarray(points, dtype=float)
    cam = points @ np.asarray(world_to_camera, dtype=float)[:3, :3].T + world_to_camera[:3, 3]
    z = cam[:, 2]
    extent = float(np.ptp(points, axis=0).max()) if len(points) else 1.0
    far = max(float(z.max()), 1e-3) * 1.5 + 1e-3
    near = max(float(z.min()) * 0.5, far * 1e-5, 1e-4 * max(extent, 1e-3))
    return near, far


# ---- generated GLSL (sampler arrays may only be indexed by constants in GLSL 3.30) ----


def glsl_coefficients(groups: int) -> dict[str, str]:
    """Vertex inputs, varyings and copies for ``groups`` vec4s of PCA coefficients."""
    return {
        "//@COEFFICIENT_INPUTS": "\n".join(
            f"in vec4 in_c{i};\nPER_SAMPLE out vec4 v_c{i};" for i in range(groups)
        ),
        "//@COEFFICIENT_COPY": " ".join(f"v_c{i} = in_c{i};" for i in range(groups)),
        # PER_SAMPLE: the object program's interpolation qualifier (object_options.glsl)
        "//@COEFFICIENT_VARYINGS": "\n".join(f"PER_SAMPLE in vec4 v_c{i};" for i in range(groups)),
        "//@COEFFICIENT_ATTRIBUTES": "\n".join(f"in vec4 in_c{i};" for i in range(groups)),
    }


def glsl_ssdf(name: str, groups: int, coefficient: str, coarse_groups: int | None = None) -> str:
    """``float {name}(vec3 d)``: V^d(d) = mean(d) + Σ_i basis_i(d) · c_i (PCA reconstruction),
    and ``float {name}_coarse(vec3 d)``: the same from the first ``coarse_groups`` vec4s only
    (``shading.SSDF_GRADIENT_COMPONENTS`` / 4 unless given; the visible part's gradient)."""
    if coarse_groups is None:
        coarse_groups = SSDF_GRADIENT_COMPONENTS // 4
    lines = [f"uniform samplerCube {name}_mean;"]
    lines += [f"uniform samplerCube {name}_basis{i};" for i in range(groups)]
    for suffix, count in (("", groups), ("_coarse", min(groups, coarse_groups))):
        lines.append(f"float {name}{suffix}(vec3 d) {{")
        lines.append(f"    float v = texture({name}_mean, d).r;")
        lines += [
            f"    v += dot(texture({name}_basis{i}, d), {coefficient}{i});" for i in range(count)
        ]
        lines.append("    return v;\n}")
    return "\n".join(lines)


def pad_cube_border(cube: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """``prtar.lighting.envmap._pad_cube`` (the CPU lookup's seam padding), which computes
    only the one-texel border (~4R lookups per face), so a live light's update stays cheap.

    Parameters
    ----------
    cube : (6, R, R, C) float
        The faces.
    out : (6, R + 2, R + 2, C) float32, optional
        Written into if given.

    Returns
    -------
    (6, R + 2, R + 2, C) float32
        The padded faces.
    """
    return _pad_cube(cube, out)


def level_layers(
    levels, sharpness: np.ndarray, out: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The prefiltered levels as one 2-D array texture, seam-padded like the CPU lookup.

    Each level's faces get the one-texel border of ``prtar.lighting.prefilter.pad_levels``
    (:func:`pad_cube_border`, so hardware bilinear filtering inside a layer is exactly
    ``envmap.sample_cube``) and are stored in layers ``6 i + face`` of a (6L, P, P, 4) stack,
    level i = the i-th *smallest* sharpness, P = max R_l + 2; a level of resolution R uses the
    top-left (R + 2)² texels.

    Parameters
    ----------
    levels : list of (6, R_l, R_l, 3) float
        The prefiltered levels.
    sharpness : (L,) float
        Their sharpness.
    out : (6L, P, P, 4) float32, optional
        A stack to reuse.

    Returns
    -------
    stack : (6L, P, P, 4) float32
        The layers.
    order : (L,) int
        Stack level i = input level order[i].
    resolution : (L,) int
        R per stack level.
    """
    sharpness = np.asarray(sharpness, dtype=float)
    order = np.argsort(sharpness)
    resolution = np.array([np.shape(levels[i])[1] for i in order], dtype=float)
    size = int(resolution.max()) + 2
    shape = (6 * len(order), size, size, 4)
    stack = out if out is not None and out.shape == shape else np.zeros(shape, np.float32)
    for k, index in enumerate(order):
        level = np.asarray(levels[index], dtype=np.float32)
        n = level.shape[1] + 2
        stack[6 * k : 6 * k + 6, :n, :n, : level.shape[-1]] = pad_cube_border(level)
    return stack, order, resolution


def object_box(
    points: np.ndarray, world_to_clip: np.ndarray, width: int, height: int, margin: int = 2
) -> tuple[int, int, int, int]:
    """Framebuffer rectangle (x, y, w, h) pixels holding the projection of ``points (n, 3)``
    (world, metres) plus ``margin`` pixels; the whole image if a point is behind the camera."""
    h = np.c_[points, np.ones(len(points))] @ np.asarray(world_to_clip, dtype=float).T
    if np.any(h[:, 3] <= 1e-9):
        return (0, 0, int(width), int(height))
    ndc = h[:, :2] / h[:, 3:]
    size = np.array([width, height])
    lo = np.clip(np.floor((ndc.min(axis=0) + 1) / 2 * size) - margin, 0, size).astype(int)
    hi = np.clip(np.ceil((ndc.max(axis=0) + 1) / 2 * size) + margin, 0, size).astype(int)
    return (int(lo[0]), int(lo[1]), int(max(hi[0] - lo[0], 0)), int(max(hi[1] - lo[1], 0)))


def glsl_matrix(matrix: np.ndarray) -> tuple[float, ...]:
    """A (4, 4) matrix acting on column vectors as a ``mat4`` uniform's 16 floats (GLSL is
    column-major: the transpose, row by row)."""
    return tuple(np.asarray(matrix, dtype=np.float32).T.ravel())


def tile_clip(clip: np.ndarray, box, width: int, height: int) -> np.ndarray:
    """World → clip of the same camera for a viewport showing only ``box`` of the image.

    The returned matrix maps ``box`` onto the whole viewport, so a target of ``f·w`` ×
    ``f·h`` texels puts its texel centres at the image positions ``x + (i + ½)/f``,
    ``y + (j + ½)/f`` (an ``f × f`` regular grid in each pixel, the reference's
    ``sample_offsets(f)``).

    Parameters
    ----------
    clip : (4, 4) float
        World → clip of the whole ``width`` × ``height`` image.
    box : (4,) int
        (x, y, w, h), framebuffer pixels.
    width, height : int
        The image's size, pixels.

    Returns
    -------
    (4, 4) float64
        World → clip of the box's viewport.
    """
    x, y, w, h = (float(v) for v in box)
    cx, hx = (2.0 * x + w) / width - 1.0, w / width
    cy, hy = (2.0 * y + h) / height - 1.0, h / height
    crop = np.array(
        [[1 / hx, 0, 0, -cx / hx], [0, 1 / hy, 0, -cy / hy], [0, 0, 1, 0], [0, 0, 0, 1]]
    )
    return crop @ np.asarray(clip, dtype=float)


def tiles(box, factor: int, most: int) -> list[tuple[int, int, int, int]]:
    """``box`` (x, y, w, h) pixels cut into tiles of at most ``most // factor`` pixels a side
    (row-major, covering it exactly once)."""
    x, y, w, h = (int(v) for v in box)
    step = max(1, int(most) // int(factor))
    return [
        (x + i, y + j, min(step, w - i), min(step, h - j))
        for j in range(0, h, step)
        for i in range(0, w, step)
    ]
