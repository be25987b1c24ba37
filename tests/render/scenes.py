"""Small synthetic scenes with known answers for the renderer tests.

Assets are built by the real offline pipeline (``prtar.visibility.precompute``: Embree ray
casting, exact SSDF, PCA) at a low cube resolution. Lights are real ``prtar.lighting.Light``s
of an SG world: the environment *is* the SG mixture L* (so the diffuse lobes are exact, not
fitted) and Γ_L comes from the real prefilter of that map; a PRT-vs-ground-truth difference
is then the visibility approximation (SSDF + PCA + the great-circle model) and the BRDF lobes,
not the light fit.
"""

from __future__ import annotations

import numpy as np

from prtar.sg import SGArray, grids


def build_asset(
    vertices, faces, normals, resolution=16, floor_extent=4.0, floor_count=32, components=None
):
    """The real offline pipeline (``prtar.visibility.precompute``) on a placed mesh."""
    from prtar.visibility import Mesh, precompute

    mesh = Mesh(
        np.asarray(vertices, float), np.asarray(faces, np.int64), np.asarray(normals, float)
    )
    return precompute(
        mesh,
        resolution=resolution,
        components=components,
        error_target=0.01,
        floor_extent=floor_extent,
        floor_resolution=floor_count,
        progress=False,
    )


def sphere_on_floor(radius=0.1, subdivisions=3, resolution=16, **kw):
    """An icosphere of ``radius`` metres resting on the floor at the origin."""
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    vertices = np.asarray(mesh.vertices) + [0.0, 0.0, radius]
    normals = np.asarray(mesh.vertices) / radius
    return build_asset(vertices, np.asarray(mesh.faces), normals, resolution, **kw)


def two_spheres() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A big sphere (r = 0.1) resting on the floor and a small one (r = 0.05) beside it, which
    shadows the big one and the floor and hides part of the floor from the big one's lower
    side.  →  vertices (n, 3), faces (f, 3) int64, normals (n, 3) unit"""
    import trimesh

    big = trimesh.creation.icosphere(subdivisions=3, radius=0.1)
    small = trimesh.creation.icosphere(subdivisions=2, radius=0.05)
    vertices = np.vstack(
        [np.asarray(big.vertices) + [0, 0, 0.1], np.asarray(small.vertices) + [0.13, 0.06, 0.05]]
    )
    normals = np.vstack([np.asarray(big.vertices) / 0.1, np.asarray(small.vertices) / 0.05])
    faces = np.vstack([big.faces, np.asarray(small.faces) + len(big.vertices)])
    return vertices, faces.astype(np.int64), normals


def flat_plate(half_size=0.3, count=9, height=1e-3, resolution=16):
    """A horizontal square plate just above the floor, facing up: nothing but its tangent
    plane (and the floor, the same plane) closes any vertex's sphere."""
    c = np.linspace(-half_size, half_size, count)
    y, x = np.meshgrid(c, c, indexing="ij")
    vertices = np.stack([x.ravel(), y.ravel(), np.full(x.size, height)], axis=-1)
    idx = np.arange(count * count).reshape(count, count)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c_, d = idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, b, c_], 1), np.stack([a, c_, d], 1)])
    normals = np.tile([0.0, 0.0, 1.0], (len(vertices), 1))
    return build_asset(vertices, faces, normals, resolution, floor_extent=1.0, floor_count=4)


def sg_world(lobes: SGArray, environment_size=(128, 256)):
    """A real :class:`prtar.lighting.Light` whose environment *is* the SG mixture ``lobes``:
    L* is known exactly (no fit), the specular levels are the real prefilter of that map."""
    from prtar.lighting import Light
    from prtar.lighting.prefilter import SHARPNESS_LEVELS, prefilter

    dirs = grids.equirect_directions(*environment_size)
    env = lobes.evaluate(dirs.reshape(-1, 3)).reshape(*environment_size, 3).astype(np.float32)
    return Light(lobes, prefilter(env), SHARPNESS_LEVELS.copy(), env, {"input": "sg world"})


def constant_light(radiance=1.0):
    """L = ``radiance`` everywhere, as one SG of vanishing sharpness (variation < 1e-6)."""
    return sg_world(SGArray([[0.0, 0.0, 1.0]], [1e-7], [[radiance] * 3]))


def sun_light(azimuth_deg=0.0, elevation_deg=45.0, sharpness=2000.0, power=3.0):
    """One sharp SG lobe toward (azimuth, elevation); ``power`` = its integral (W/m² at normal
    incidence, roughly), plus nothing else."""
    az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
    axis = [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
    amplitude = power * sharpness / (2 * np.pi)
    return sg_world(SGArray([axis], [sharpness], [[amplitude] * 3]))
