"""Tone: the exposure (stops) and the tone-mapping operator that turn linear light into display
values in [0, 1] before sRGB encoding.

Operators (``OPERATORS``; the same curves in ``tone.glsl`` for the window, the page and the AR
composite pass):

* ``neutral`` (the default) — Khronos PBR Neutral (Khronos 3D Formats Working Group, "PBR
  Neutral Tone Mapping", 2024; three.js ``NeutralToneMapping``): identity up to 0.76 except a
  small toe offset, then a rational shoulder that reaches 1 only at infinity and desaturates
  what it compresses. Base colours under a white light stay the colours the material says.
* ``agx`` — AgX's base look in the minimal form of B. Wrensch ("Minimal AgX Implementation",
  iolite engine, 2023: Blender's AgX inset matrix, a log2 encoding over [−12.47, 4.03] EV,
  the 6th-order fit of its contrast curve, the inverse matrix, then a 2.2 power back to
  linear). three.js' ``AgXToneMapping`` adds Rec. 2020 conversions and differs slightly.
* ``clip`` — min(1, x);  ``reinhard`` — x / (1 + x).

Exposure ``auto`` meters the way a camera's average metering does: the log-average luminance
of what is metered is mapped to middle grey (``KEY``, ``stops_for``); what is metered is
``prtar.render.metering``'s choice.
"""

from __future__ import annotations

import numpy as np

#: the tone-mapping operators, the default first
OPERATORS = ("neutral", "agx", "clip", "reinhard")
DEFAULT_OPERATOR = "neutral"
#: the index of each operator in ``tone.glsl``'s ``tone_operator`` uniform
GLSL_INDEX = {"clip": 0, "reinhard": 1, "neutral": 2, "agx": 3}
#: middle grey: the display value the metered log-average luminance is exposed to
KEY = 0.18
#: luminance added before the logarithm (keeps black pixels finite), linear
LOG_FLOOR = 1e-4
#: Rec. 709 luminance weights (linear RGB)
LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
#: auto exposure is limited to ±this many stops (``check_exposure``'s range is ±64)
MAX_AUTO_STOPS = 24.0

# Khronos PBR Neutral's constants (its reference implementation)
_START_COMPRESSION = 0.8 - 0.04
_DESATURATION = 0.15


def neutral(linear: np.ndarray) -> np.ndarray:
    """Khronos PBR Neutral.

    Parameters
    ----------
    linear : (..., 3) float
        Linear light, ≥ 0.

    Returns
    -------
    (..., 3) float
        In [0, 1).
    """
    c = np.maximum(np.asarray(linear, dtype=float), 0.0)
    x = c.min(axis=-1, keepdims=True)
    offset = np.where(x < 0.08, x - 6.25 * x * x, 0.04)
    c = c - offset
    peak = c.max(axis=-1, keepdims=True)
    d = 1.0 - _START_COMPRESSION
    new_peak = 1.0 - d * d / (peak + d - _START_COMPRESSION)
    safe = np.where(peak > 0, peak, 1.0)
    scaled = c * (new_peak / safe)
    g = 1.0 - 1.0 / (_DESATURATION * (peak - new_peak) + 1.0)
    compressed = scaled * (1.0 - g) + new_peak * g
    return np.where(peak < _START_COMPRESSION, c, compressed)


# minimal AgX's constants, as GLSL writes them (mat3 column by column; M · v)
_AGX_INSET = np.array(
    [
        [0.842479062253094, 0.0423282422610123, 0.0423756549057051],
        [0.0784335999999992, 0.878468636469772, 0.0784336],
        [0.0792237451477643, 0.0791661274605434, 0.879142973793104],
    ]
).T
_AGX_OUTSET = np.array(
    [
        [1.19687900512017, -0.0528968517574562, -0.0529716355144438],
        [-0.0980208811401368, 1.15190312990417, -0.0980434501171241],
        [-0.0990297440797205, -0.0989611768448433, 1.15107367264116],
    ]
).T
_AGX_MIN_EV, _AGX_MAX_EV = -12.47393, 4.026069


def agx(linear: np.ndarray) -> np.ndarray:
    """AgX, minimal form (module docstring).

    Parameters
    ----------
    linear : (..., 3) float
        Linear light.

    Returns
    -------
    (..., 3) float
        In [0, 1].
    """
    c = np.maximum(np.asarray(linear, dtype=float), 0.0) @ _AGX_INSET.T
    c = np.clip(np.log2(np.maximum(c, 1e-10)), _AGX_MIN_EV, _AGX_MAX_EV)
    t = (c - _AGX_MIN_EV) / (_AGX_MAX_EV - _AGX_MIN_EV)
    t2 = t * t
    t4 = t2 * t2
    x = 15.5 * t4 * t2 - 40.14 * t4 * t + 31.96 * t4 - 6.868 * t2 * t + 0.4298 * t2 + 0.1191 * t
    x = x - 0.00232
    return np.clip(np.maximum(x @ _AGX_OUTSET.T, 0.0) ** 2.2, 0.0, 1.0)


def apply(linear: np.ndarray, operator: str = DEFAULT_OPERATOR) -> np.ndarray:
    """One operator on linear light.

    Parameters
    ----------
    linear : (..., 3) float
        Linear light.
    operator : str
        One of ``OPERATORS``.

    Returns
    -------
    (..., 3) float
        In [0, 1], linear.
    """
    x = np.asarray(linear, dtype=float)
    if operator == "clip":
        return np.clip(x, 0.0, 1.0)
    if operator == "reinhard":
        x = np.maximum(x, 0.0)
        return x / (1.0 + x)
    if operator == "neutral":
        return neutral(x)
    if operator == "agx":
        return agx(x)
    raise ValueError(f"unknown tone-mapping operator {operator!r} ({', '.join(OPERATORS)})")


def log_average(linear: np.ndarray, weight: np.ndarray | None = None) -> float:
    """exp(mean(log(δ + Y))) of the luminance Y, weighted.

    Parameters
    ----------
    linear : (h, w, 3) float
        Linear light.
    weight : (h, w) float, optional
        Per-pixel weight, e.g. α (None: all pixels alike).

    Returns
    -------
    float or None
        The log-average; None where nothing has weight.
    """
    y = np.asarray(linear, dtype=float)[..., :3] @ LUMINANCE
    w = np.ones_like(y) if weight is None else np.asarray(weight, dtype=float)
    if w.shape != y.shape:
        raise ValueError(f"weight must be {y.shape}, got {w.shape}")
    total = float(w.sum())
    if not total > 0:
        return None
    return float(np.exp((w * np.log(LOG_FLOOR + np.maximum(y, 0.0))).sum() / total))


def stops_for(linear: np.ndarray, weight: np.ndarray | None = None) -> float:
    """The exposure that shows the log-average luminance at ``KEY``.

    Parameters
    ----------
    linear : (h, w, 3) float
        Linear light.
    weight : (h, w) float, optional
        Per-pixel weight (:func:`log_average`).

    Returns
    -------
    float
        Stops, to 0.01; 0 where nothing is metered.
    """
    average = log_average(linear, weight)
    if average is None:
        return 0.0
    stops = float(np.log2(KEY / average))
    return round(float(np.clip(stops, -MAX_AUTO_STOPS, MAX_AUTO_STOPS)), 2)
