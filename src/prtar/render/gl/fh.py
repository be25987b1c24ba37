"""Lobe tables as texture data: the f_h table (``prtar.sg.visibility.FhTable``, the visible
fraction f_h / ∫G) and the cosine table (``prtar.sg.cosine.CosineTable``, E / ∫G); layout and
GPU convention in ``prtar.sg.table``.
"""

from __future__ import annotations

import numpy as np

from prtar.sg import cosine, visibility


def table_texture_data(table) -> dict:
    """What the shaders' ``table_lookup`` needs.

    table : a ``prtar.sg.table.LobeTable``
    returns : dict(values (n_θ, n_λ) float32 — upload as width n_λ, height n_θ;
              range (w(θ_lo), w(θ_hi), ln λ_lo, ln λ_hi); shape (n_θ, n_λ, ε, 1/δ))
    """
    values = np.ascontiguousarray(table.values, dtype=np.float32)
    w_lo, w_hi = (float(table.warp(t)) for t in table.theta_range)
    a, b = table.log_sharpness_range
    n_theta, n_lambda = values.shape
    delta = float(getattr(table, "warp_linear", np.inf))
    return {
        "values": values,
        "range": (w_lo, w_hi, float(a), float(b)),
        "shape": (float(n_theta), float(n_lambda), float(table.warp_width), 1.0 / delta),
    }


def fh_texture_data(table=None) -> dict:
    """The f_h table (default: ``prtar.sg.visibility.default_table()``)."""
    if table is None:
        table = visibility.default_table()
    return table_texture_data(table)


def cosine_texture_data(table=None) -> dict:
    """The cosine table (default: ``prtar.sg.cosine.default_table()``)."""
    if table is None:
        table = cosine.default_table()
    return table_texture_data(table)
