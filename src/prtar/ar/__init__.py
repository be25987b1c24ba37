"""AR: camera calibration, marker detection and pose, scene files, the frame loop for files,
devices and a window, exposure from the marker's paper, lens distortion, compositing, and the
synthetic ground-truth sequence (docs/architecture.md).

Modules, bottom up: ``markers`` (dictionaries, targets, ``ArucoDetector``), ``pose`` (IPPE
PnP, the two-fold ambiguity, One-Euro filter, lost-marker policy, ``MarkerTracker``),
``calibration`` (ChArUco, ``calibrateCamera``, OpenCV YAML), ``scene`` (the TOML scene
file), ``video`` (frame I/O: files, folders, devices, streams; decode/encode threads),
``lightsource`` (the scene's light; ``LightFeed`` on its own thread), ``exposure``, ``lens``,
``compose`` (the compositor, the GL composite pass), ``session`` (``ARSession``: source →
tracker → light feed → renderer → compositor → sink, and ``run_ar``), ``live`` (the window
sink), ``synthetic`` (ground truth), ``evaluate`` (tracking accuracy against it), ``demo``.
"""
