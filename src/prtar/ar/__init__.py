"""AR: camera calibration, marker detection and pose, scene files, compositing, video and
live loops, and the synthetic ground-truth sequence (docs/method.md §1 run time 4–5, §5, §6).

Modules: ``markers`` (dictionaries, targets, ``ArucoDetector``), ``pose`` (IPPE PnP, the
two-fold ambiguity, One-Euro filter, lost-marker policy, ``MarkerTracker``),
``calibration`` (ChArUco, ``calibrateCamera``, OpenCV YAML), ``scene`` (the TOML scene
file), ``synthetic`` (ground truth), ``evaluate`` (tracking accuracy against it),
``video`` and ``live`` (the loops), ``demo``.
"""
