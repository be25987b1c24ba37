"""The f_h table as texture data (``prtar.sg.visibility.FhTable``; layout in ``prtar.sg.table``).

fraction(θd, λ) = f_h(θd, λ) / ∫_S² G(·; p, λ, 1)      (SPEC §3, prtar's normalisation)
"""

from __future__ import annotations

import numpy as np


def fh_texture_data(table=None) -> dict:
    """What the shaders' ``fh_fraction`` needs.

    table : a ``prtar.sg.visibility.FhTable`` (default: ``default_table()``)
    returns : dict(values (n_θ, n_λ) float32 — upload as width n_λ, height n_θ;
              range (w_lo, w_hi, ln λ_lo, ln λ_hi); size (n_θ, n_λ, ε))
    """
    if table is None:
        from prtar.sg.visibility import default_table

        table = default_table()
    values = np.ascontiguousarray(table.values, dtype=np.float32)
    w_lo, w_hi = (float(table.warp(t)) for t in table.theta_range)
    a, b = table.log_sharpness_range
    n_theta, n_lambda = values.shape
    return {
        "values": values,
        "range": (w_lo, w_hi, float(a), float(b)),
        "size": (float(n_theta), float(n_lambda), float(table.warp_width)),
    }
