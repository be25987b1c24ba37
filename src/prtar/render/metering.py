"""``--exposure auto``: what is metered for ``prtar.render.tone.stops_for``.

The object seen from its default framing (``prtar render``'s orbit:30,25), whatever the view:
camera-independent, so ``render``, ``view`` and the page (metered once by ``prtar export``)
choose the same stops at every view; or the background photo when there is one.
"""

from __future__ import annotations

import numpy as np

from prtar.render import picture
from prtar.render.gl import GLRenderer
from prtar.render.tone import stops_for

#: the metering picture: size in pixels (width, height) at the default framing
METER_SIZE = (128, 96)


def meter(
    asset,
    light,
    material,
    background: np.ndarray | None = None,
    ctx=None,
    floor_albedo=None,
    bounces: int | None = None,
) -> float:
    """Stops from the background photo (linear (h, w, 3)) when there is
    one, else from the object alone (its pixels of α ≥ ½) drawn at its default framing
    (``prtar render``'s orbit:30,25 at ``METER_SIZE``), whatever the view.

    ctx : a moderngl context to draw in (a window's), else ``picture``'s choice of renderer
    floor_albedo, bounces : the global illumination the picture is drawn with
    (``prtar.render.indirect``; bounces None: the default count)
    """
    if background is not None:
        return stops_for(background)

    width, height = METER_SIZE
    camera = picture.frame(asset, azimuth=30.0, elevation=25.0, width=width, height=height)
    if ctx is None:
        shot = picture.picture(
            asset, light, material, camera, background=None, samples=1,
            floor_albedo=floor_albedo, bounces=bounces,
        )  # fmt: skip
        colour, alpha = shot.image, shot.alpha
    else:
        extra = {} if bounces is None else {"bounces": int(bounces)}
        with GLRenderer(
            asset, light, material, width, height, ctx=ctx, samples=1,
            floor_albedo=floor_albedo, **extra,
        ) as renderer:  # fmt: skip
            out = renderer.render(camera)
        colour, alpha = out["color"], out["alpha"]
    alpha = np.asarray(alpha, dtype=float)
    inside = alpha >= 0.5  # the colour is premultiplied: metered where the object covers
    colour = np.asarray(colour, dtype=float) / np.where(inside, alpha, 1.0)[..., None]
    return stops_for(colour, inside.astype(float))
