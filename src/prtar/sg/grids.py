"""Direction grids over the sphere shared by every layer: cube maps and equirectangular maps.

World frame: right-handed, **+Z up** (docs/method.md §6: the marker frame, floor at z = 0).

Cube map (the layout the GPU samples, OpenGL's cube-map convention): faces in the order
+X, −X, +Y, −Y, +Z, −Z; an array ``(6, R, R, ...)`` indexed ``[face, row, col]`` where row
``i`` is the texture coordinate t = (i + ½)/R and column ``j`` is s = (j + ½)/R, exactly as
``glTexImage2D`` uploads it. With sc = 2s − 1 and tc = 2t − 1 (OpenGL spec, table 8.19):

    +X: ( 1, −tc, −sc)   −X: (−1, −tc,  sc)   +Y: ( sc,  1,  tc)
    −Y: ( sc, −1, −tc)   +Z: ( sc, −tc,  1)   −Z: (−sc, −tc, −1)

Flattened, direction index k = (face · R + row) · R + col.

Equirectangular ``(H, W, ...)``: Blender's (Cycles') convention, the one Poly Haven's HDRIs
are made in and Mitsuba 3's ``envmap`` shares up to a rotation (``docs/architecture.md``,
"Frames"). Row i has polar angle θ = π (i + ½)/H measured from +Z (row 0 is straight up);
column j has u = (j + ½)/W and direction

    (−sin θ cos 2πu, sin θ sin 2πu, cos θ),

so the image centre (u = ½) looks along +X and u = ¼ along +Y: the azimuth from +X towards
+Y is φ = π − 2πu. (φ = 2πu instead would mirror every HDRI, and its shadows would fall on
the wrong side of the object.)
"""

from __future__ import annotations

import numpy as np

FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")


def _face_directions(face: int, sc: np.ndarray, tc: np.ndarray) -> np.ndarray:
    one = np.ones_like(sc)
    return np.stack(
        [
            (one, -tc, -sc),
            (-one, -tc, sc),
            (sc, one, tc),
            (sc, -one, -tc),
            (sc, -tc, one),
            (-sc, -tc, -one),
        ][face],
        axis=-1,
    )


def cube_directions(resolution: int) -> np.ndarray:
    """Unit direction of every cube-map texel centre.

    Parameters
    ----------
    resolution : int
        R, texels per face edge (≥ 1).

    Returns
    -------
    (6, R, R, 3) float
        Indexed ``[face, row, col]`` (module docstring).
    """
    r = int(resolution)
    if r < 1:
        raise ValueError(f"cube-map resolution must be ≥ 1, got {resolution}")
    c = (np.arange(r) + 0.5) / r * 2.0 - 1.0
    tc, sc = np.meshgrid(c, c, indexing="ij")  # [row, col]
    dirs = np.stack([_face_directions(f, sc, tc) for f in range(6)])
    return dirs / np.linalg.norm(dirs, axis=-1, keepdims=True)


def _area_element(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.arctan2(x * y, np.sqrt(x * x + y * y + 1.0))


def cube_solid_angles(resolution: int) -> np.ndarray:
    """Exact solid angle of every cube-map texel; they sum to 4π.

    Parameters
    ----------
    resolution : int
        R, texels per face edge.

    Returns
    -------
    (6, R, R) float
        Steradians.
    """
    r = int(resolution)
    edges = np.linspace(-1.0, 1.0, r + 1)
    y0, x0 = np.meshgrid(edges[:-1], edges[:-1], indexing="ij")
    y1, x1 = np.meshgrid(edges[1:], edges[1:], indexing="ij")
    face = (
        _area_element(x0, y0)
        - _area_element(x0, y1)
        - _area_element(x1, y0)
        + _area_element(x1, y1)
    )
    return np.broadcast_to(face, (6, r, r)).copy()


def cube_face_coords(directions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Face index and continuous texture coordinates (s, t) ∈ [0, 1] of directions.

    Parameters
    ----------
    directions : (..., 3) float
        Directions (need not be unit).

    Returns
    -------
    face : (...) int
        Cube face, in the order of ``FACE_NAMES``.
    s, t : (...) float
        Texture coordinates on that face.
    """
    d = np.asarray(directions, dtype=float)
    x, y, z = d[..., 0], d[..., 1], d[..., 2]
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    major_x = (ax >= ay) & (ax >= az)
    major_y = ~major_x & (ay >= az)
    face = np.where(
        major_x,
        np.where(x >= 0, 0, 1),
        np.where(major_y, np.where(y >= 0, 2, 3), np.where(z >= 0, 4, 5)),
    )
    # (sc, tc, |ma|) per face, from the table in the module docstring.
    sc = np.choose(face, [-z, z, x, x, x, -x])
    tc = np.choose(face, [-y, -y, z, -z, -y, -y])
    ma = np.choose(face, [ax, ax, ay, ay, az, az])
    ma = np.where(ma == 0, 1.0, ma)
    return face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)


def cube_border(resolution: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Where the one-texel border of each face, padded to (R + 2)², falls on the cube.

    The face adjacency that seam padding needs: border texel (row, col) of the padded face
    has centre direction ``_face_directions(face, sc, tc)`` with sc, tc one texel beyond
    [−1, 1], which lies on a neighbouring face. How a padding reads that neighbour (bilinear
    in ``prtar.lighting.envmap``, the containing texel in ``prtar.render.shading``) is the
    caller's choice.

    Parameters
    ----------
    resolution : int
        R, texels per face edge.

    Returns
    -------
    ring : (m, 2) int
        (row, col) of each border texel in the padded face, m = 4R + 4, corners included.
    face : (6, m) int
        Per padded face, the face each border texel's direction falls on.
    s, t : (6, m) float
        Its texture coordinates there (:func:`cube_face_coords`).
    """
    r = int(resolution)
    n = r + 2
    ring = np.concatenate(
        [
            np.stack([np.zeros(n, int), np.arange(n)], 1),
            np.stack([np.full(n, n - 1), np.arange(n)], 1),
            np.stack([np.arange(1, n - 1), np.zeros(n - 2, int)], 1),
            np.stack([np.arange(1, n - 1), np.full(n - 2, n - 1)], 1),
        ]
    )
    c = (ring - 1 + 0.5) / r * 2.0 - 1.0
    tc, sc = c[:, 0], c[:, 1]
    face, s, t = cube_face_coords(np.stack([_face_directions(f, sc, tc) for f in range(6)]))
    return ring, face, s, t


def average_cube_corners(padded: np.ndarray) -> np.ndarray:
    """Set each face's four corner pads, in place, to the mean of the three texels around it.

    Three faces meet at a cube corner, so a corner pad has no single source texel; the mean
    of the face's own corner texel and the two edge pads beside it is the rule Mesa's
    seamless filtering uses.

    Parameters
    ----------
    padded : (6, R + 2, R + 2, ...) array
        Padded faces, their edge pads already filled.

    Returns
    -------
    (6, R + 2, R + 2, ...) array
        ``padded`` itself.
    """
    for row, col, dr, dc in ((0, 0, 1, 1), (0, -1, 1, -1), (-1, 0, -1, 1), (-1, -1, -1, -1)):
        padded[:, row, col] = (
            padded[:, row + dr, col] + padded[:, row, col + dc] + padded[:, row + dr, col + dc]
        ) / 3.0
    return padded


def cube_texel_index(directions: np.ndarray, resolution: int) -> np.ndarray:
    """Flat index k = (face · R + row) · R + col of the texel containing each direction.

    Parameters
    ----------
    directions : (..., 3) float
        Directions (need not be unit).
    resolution : int
        R, texels per face edge.

    Returns
    -------
    (...) int
    """
    r = int(resolution)
    face, s, t = cube_face_coords(directions)
    col = np.clip((s * r).astype(int), 0, r - 1)
    row = np.clip((t * r).astype(int), 0, r - 1)
    return (face * r + row) * r + col


def equirect_directions(height: int, width: int) -> np.ndarray:
    """Unit direction of every equirectangular pixel centre.

    Parameters
    ----------
    height, width : int
        H rows and W columns.

    Returns
    -------
    (H, W, 3) float
    """
    theta = np.pi * (np.arange(height) + 0.5) / height
    u = (np.arange(width) + 0.5) / width
    return equirect_direction(theta[:, None], u[None, :])


def equirect_direction(theta: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The direction at polar angle ``theta`` (radians from +Z) and horizontal image
    coordinate ``u`` ∈ [0, 1) of an equirectangular map (the module's convention).

    Parameters
    ----------
    theta : (...) float
        Polar angle, radians from +Z.
    u : (...) float
        Horizontal image coordinate (broadcast against ``theta``).

    Returns
    -------
    (..., 3) float
        Unit directions.
    """
    theta, u = np.broadcast_arrays(np.asarray(theta, float), np.asarray(u, float))
    st = np.sin(theta)
    return np.stack(
        [-st * np.cos(2.0 * np.pi * u), st * np.sin(2.0 * np.pi * u), np.cos(theta)], axis=-1
    )


def equirect_solid_angles(height: int, width: int) -> np.ndarray:
    """Exact solid angle of every equirectangular pixel; they sum to 4π.

    Parameters
    ----------
    height, width : int
        H rows and W columns.

    Returns
    -------
    (H, W) float
        Steradians.
    """
    edges = np.cos(np.pi * np.arange(height + 1) / height)
    rows = (2.0 * np.pi / width) * (edges[:-1] - edges[1:])
    return np.broadcast_to(rows[:, None], (height, width)).copy()


def equirect_pixel_coords(
    directions: np.ndarray, height: int, width: int
) -> tuple[np.ndarray, np.ndarray]:
    """Continuous pixel coordinates (x = column, y = row; pixel centres at integers).

    Parameters
    ----------
    directions : (..., 3) float
        Unit directions.
    height, width : int
        The map's H rows and W columns.

    Returns
    -------
    x, y : (...) float
        Column and row, for bilinear lookup.
    """
    d = np.asarray(directions, dtype=float)
    theta = np.arccos(np.clip(d[..., 2], -1.0, 1.0))
    # u = ½ − φ/2π with φ = atan2(y, x): the inverse of equirect_direction
    u = np.mod(0.5 - np.arctan2(d[..., 1], d[..., 0]) / (2.0 * np.pi), 1.0)
    return u * width - 0.5, theta / np.pi * height - 0.5


def fibonacci_directions(n: int) -> np.ndarray:
    """Near-uniform unit directions on the sphere (golden spiral).

    Parameters
    ----------
    n : int
        How many.

    Returns
    -------
    (n, 3) float
    """
    k = np.arange(int(n)) + 0.5
    z = 1.0 - 2.0 * k / n
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = np.pi * (3.0 - np.sqrt(5.0)) * k
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=-1)
