"""Ground-truth validation (docs/method.md §7): prtar against Mitsuba 3 and the older methods.

Modules: ``mitsuba_scene`` (a prtar scene as a Mitsuba 3 scene: mesh, envmap, BSDF, camera,
floor receiver), ``baselines`` (local illumination with point lights and shadow rays;
order-3 SH PRT after Sloan et al. 2002), ``metrics`` (PSNR / SSIM / max error on the
object + floor region), ``report`` (the side-by-side HTML and JSON report).
Mitsuba is optional (the ``reference`` extra) and imported only where used.
"""
