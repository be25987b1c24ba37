"""Scenes for the validation tests, built by the real pipeline.

The asset comes from ``prtar.visibility.precompute`` (Embree, exact SSDF, PCA) on an
icosphere resting on the floor; the light is an *SG world*: its environment map is the SG
mixture itself and its specular levels the real ``prtar.lighting.prefilter`` of that map, so
prtar's diffuse light is exact and a difference to Mitsuba is visibility, cosine and BRDF
approximation (the SG fit of a real map is the lighting layer's, measured there).
"""

from __future__ import annotations

import numpy as np


def sphere_asset(radius=0.1, subdivisions=3, resolution=16):
    import trimesh

    from prtar.visibility import Mesh, precompute

    mesh = trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius)
    vertices = np.asarray(mesh.vertices) + [0.0, 0.0, radius]
    normals = np.asarray(mesh.vertices) / radius
    return precompute(
        Mesh(vertices, np.asarray(mesh.faces, np.int64), normals),
        resolution=resolution,
        error_target=0.01,
        floor_extent=4.0,
        floor_resolution=32,
        progress=False,
    )


def sg_world(axes, sharpness, amplitude, size=(64, 128)):
    """A Light whose environment is exactly the SG mixture (equirect ``size``)."""
    from prtar.lighting import Light
    from prtar.lighting.prefilter import SHARPNESS_LEVELS, prefilter
    from prtar.sg import SGArray, grids

    lobes = SGArray(
        np.asarray(axes, float), np.asarray(sharpness, float), np.asarray(amplitude, float)
    )
    dirs = grids.equirect_directions(*size).reshape(-1, 3)
    env = lobes.evaluate(dirs).reshape(*size, 3).astype(np.float32)
    return Light(lobes, prefilter(env), SHARPNESS_LEVELS.copy(), env, {})
