"""Error of interpolating the prefiltered specular levels between their sharpnesses.

The 7 levels are 4× apart in λ; a lookup at λ between two levels interpolates the normalised
Γ̄ linearly in ln λ (the Light contract). This measures that, and the alternative of
interpolating ln Γ̄, against ``prefilter.brute_force`` at λ halfway between levels, on 300
random directions per sample HDRI; errors of the luminance, relative to the mean (and the max
relative to the peak).

    .venv/bin/python benchmarks/accuracy_level_interpolation.py
"""

from __future__ import annotations

import numpy as np

from prtar import data
from prtar.lighting import envmap, prefilter
from prtar.lighting.light import from_environment

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])
HALFWAY = (10.0, 40.0, 160.0, 640.0)  # ≈ geometric midpoints of 5–20, 20–82, 82–328, 328–1312


def main() -> int:
    rng = np.random.default_rng(1)
    print("| HDRI | λ | linear in ln λ: mean / max | ln Γ̄ linear in ln λ: mean / max |")
    print("|---|---|---|---|")
    for name in data.HDRIS:
        light = from_environment(envmap.read_environment(data.path(f"{name}.exr")))
        levels, lv = light.prefiltered_levels, np.asarray(light.sharpness_levels, float)
        d = rng.normal(size=(300, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        for lam in HALFWAY:
            ref = prefilter.brute_force(light.environment, d, lam) @ LUMINANCE
            lo, hi = lv[lv <= lam].max(), lv[lv >= lam].min()
            a = prefilter.lookup(levels, d, np.full(len(d), lo), lv) @ LUMINANCE
            b = prefilter.lookup(levels, d, np.full(len(d), hi), lv) @ LUMINANCE
            f = (np.log(lam) - np.log(lo)) / (np.log(hi) - np.log(lo))
            linear = a * (1 - f) + b * f
            tiny = 1e-6
            geometric = np.exp(
                np.log(np.maximum(a, tiny)) * (1 - f) + np.log(np.maximum(b, tiny)) * f
            )
            cells = []
            for guess in (linear, geometric):
                err = np.abs(guess - ref)
                cells.append(f"{err.mean() / ref.mean():.1%} / {err.max() / ref.max():.1%}")
            print(f"| {name} | {lam:g} | {cells[0]} | {cells[1]} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
