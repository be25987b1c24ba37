"""prtar in the browser: the static site ``prtar export`` writes (``docs/web.md``).

``export_site(asset, {name: light}, material, out_dir)`` writes the page, the three.js bundle
(package data in ``prtar/web/static``, built from ``web/`` at ``make`` time), the asset as
glTF 2.0 binary with its SSDF coefficients as vertex attributes, its textures, the lights and
the GLSL ES 3.00 shaders generated from the GL renderer's sources.
"""

from prtar.web.export import export_site

__all__ = ["export_site"]
