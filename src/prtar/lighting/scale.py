"""The scale of a light whose source has no absolute one: an 8-bit fisheye photo (display
values, sRGB-decoded) or bracketed exposures merged by Debevec's method (radiance up to the
camera's unknown response scale).

Such a light is scaled to a stated default, the convention of a hand-held incident-light
meter: a white diffuse card reads radiance 1 (an 18 % grey card reads 0.18), its reading
taken as the mean Rec. 709 luminance of E(n) / π over the card facing up and the four
horizontal directions (``CARD_NORMALS``, +Z up). True scale needs a reference of known
radiance in the same light: ``prtar ar`` meters the marker's white paper for its exposure
(``prtar.ar.exposure``), which makes the light's scale drop out of its composites.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from prtar.lighting.light import Light
from prtar.sg.core import SGArray

#: the card's orientations for the reading: up and the four horizontal directions (world frame)
CARD_NORMALS = np.array(
    [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]
)
#: Rec. 709 luminance weights (linear RGB)
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
#: what the white card reads under the default scale (radiance, the light's units)
WHITE_CARD = 1.0


def card_reading(light: Light) -> float:
    """The radiance of a white diffuse card in ``light``, averaged over ``CARD_NORMALS``.

    Parameters
    ----------
    light : Light

    Returns
    -------
    float
        Luminance (Rec. 709) of E/π, the light's units.
    """
    irradiance = light.irradiance(CARD_NORMALS)
    return float(np.mean(irradiance @ LUMINANCE) / np.pi)


def scaled(light: Light, factor: float) -> Light:
    """``light`` with its radiance × ``factor`` (every part of it is linear in the radiance).

    Parameters
    ----------
    light : Light
    factor : float
        A positive scale.

    Returns
    -------
    Light
        A new light; ``light`` is unchanged.
    """
    k = float(factor)
    if not (np.isfinite(k) and k > 0):
        raise ValueError(f"factor must be a positive number, got {factor}")
    lobes = SGArray(light.lobes.axes, light.lobes.sharpness, light.lobes.amplitude * k)
    return dataclasses.replace(
        light,
        lobes=lobes,
        prefiltered_levels=[
            np.asarray(level) * np.float32(k) for level in light.prefiltered_levels
        ],
        environment=None if light.environment is None else light.environment * np.float32(k),
        source=dict(light.source),
        residual_sh=None if light.residual_sh is None else light.residual_sh * k,
        _padded=None,
    )


def default_scale(light: Light) -> float:
    """The factor that makes a white card read ``WHITE_CARD``; 1 for a black light.

    Parameters
    ----------
    light : Light

    Returns
    -------
    float
    """
    reading = card_reading(light)
    return WHITE_CARD / reading if reading > 0 else 1.0
