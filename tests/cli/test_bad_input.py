"""Every command × every kind of bad input: exit 2, one line on stderr naming the file or the
option and the problem, no traceback, and the earlier output as it was (no temporary files).

The inputs are real files made here: a small box precomputed into an asset, a light fitted
to a constant map, a calibration, an image; the bad ones are missing files, folders, random
bytes, out-of-range numbers, and outputs that cannot be written.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from prtar.cli import main
from prtar.fileio import FOLDER_MARKER, FOLDER_MARKER_TEXT

OLD = b"the earlier output\n"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Good inputs (and garbage twins) shared by the matrix."""
    import cv2
    import trimesh

    from prtar import lighting, visibility
    from prtar.ar import calibration
    from prtar.lighting.envmap import write_environment
    from prtar.sg import SGArray

    d = tmp_path_factory.mktemp("inputs")
    box = trimesh.creation.box((0.1, 0.1, 0.1))
    box.export(d / "box.ply")
    mesh = visibility.load_mesh(d / "box.ply", up="+Z")
    asset = visibility.precompute(mesh, resolution=4, floor_resolution=4, components=2)
    asset.save(d / "asset.prtar")
    env = np.ones((16, 32, 3), np.float32)
    write_environment(d / "env.exr", env)
    write_environment(d / "huge.exr", np.full((16, 32, 3), 3e38, np.float32))
    for name in ("black1.jpg", "black2.jpg"):
        cv2.imwrite(str(d / name), np.zeros((48, 64, 3), np.uint8))
    light = lighting.from_environment(env)
    light.save(d / "room.light")
    amplitude = np.array(light.lobes.amplitude, dtype=float)
    amplitude[0] = np.nan
    light.lobes = SGArray(light.lobes.axes, light.lobes.sharpness, amplitude)
    light.save(d / "nan.light")
    calibration.save(
        d / "calib.yaml",
        calibration.Calibration(
            np.array([[60.0, 0, 31.5], [0, 60, 23.5], [0, 0, 1]]), np.zeros(5), (64, 48)
        ),
    )
    cv2.imwrite(str(d / "image.png"), np.full((48, 64, 3), 128, np.uint8))
    cv2.imwrite(str(d / "wide.png"), np.full((36, 64, 3), 128, np.uint8))  # 16:9
    (d / "views").mkdir()
    cv2.imwrite(str(d / "views" / "v0.png"), np.full((48, 64, 3), 128, np.uint8))
    main(["init-scene", str(d / "scene.toml")])  # names bunny.prtar, calib.yaml, fisheye.jpg
    (d / "bunny.prtar").write_bytes((d / "asset.prtar").read_bytes())
    cv2.imwrite(str(d / "fisheye.jpg"), np.full((64, 64, 3), 200, np.uint8))
    rng = np.random.default_rng(0)
    for name in (
        "garbage.glb",
        "garbage.obj",
        "garbage.prtar",
        "garbage.light",
        "garbage.yaml",
        "garbage.png",
        "garbage.exr",
        "garbage.mp4",
        "garbage.toml",
        "garbage.json",
    ):
        (d / name).write_bytes(rng.integers(0, 256, 4096, dtype=np.uint8).tobytes())
    (d / "afolder").mkdir()
    return d


def _run(argv, capsys, out: Path | None = None, folder_out: bool = False):
    """Run prtar in-process; check the contract; return stderr."""
    parent = out.parent if out is not None else None
    if out is not None and parent.is_dir():
        if folder_out:  # an earlier output of prtar's (it holds the marker)
            out.mkdir(exist_ok=True)
            (out / "old.txt").write_bytes(OLD)
            (out / FOLDER_MARKER).write_text(FOLDER_MARKER_TEXT)
        elif not out.exists():
            out.write_bytes(OLD)
        before = sorted(p.name for p in parent.iterdir())
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's own mistakes (one line too: OneLineParser)
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, (argv, code, err)
    assert err.count("\n") == 1 and err.startswith("prtar "), err
    assert "Traceback" not in err
    if out is not None and parent.is_dir():
        assert sorted(p.name for p in parent.iterdir()) == before, "temporary file left"
        if folder_out:
            assert (out / "old.txt").read_bytes() == OLD
        elif out.is_file():
            assert out.read_bytes() == OLD
    return err


# -- outputs that cannot be written, checked before any work ------------------------------

#: command → (argv with OUT where the output goes, the output's suffix, kind)
OUTPUT_COMMANDS = {
    "precompute": (["precompute", "{d}/box.ply", "--up", "+Z", "-o", "OUT"], ".prtar", "file"),
    "light": (["light", "{d}/env.exr", "-o", "OUT"], ".light", "file"),
    "light --preview": (
        ["light", "{d}/env.exr", "-o", "{o}/l.light", "--preview", "OUT"],
        ".png",
        "png",
    ),
    "render": (
        ["render", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"],
        ".png",
        "image",
    ),
    "inspect": (["inspect", "{d}/asset.prtar", "--vertex", "0", "--png", "OUT"], ".png", "png"),
    "board": (["board", "-o", "OUT"], ".png", "board"),
    "calibrate": (["calibrate", "{d}/views", "-o", "OUT"], ".yaml", "calibration"),
    "track": (
        ["track", "{d}/image.png", "--calib", "{d}/calib.yaml", "-o", "OUT"],
        ".json",
        "json",
    ),
    "ar": (
        ["ar", "--scene", "{d}/scene.toml", "--video", "{d}/image.png", "-o", "OUT"],
        ".mp4",
        "video",
    ),
    "ar --poses": (
        [
            "ar",
            "--scene",
            "{d}/scene.toml",
            "--video",
            "{d}/image.png",
            "-o",
            "{o}/a.mp4",
            "--poses",
            "OUT",
        ],
        ".json",
        "json",
    ),
    "init-scene": (["init-scene", "OUT"], ".toml", "toml"),
    "validate": (
        ["validate", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"],
        "",
        "folder",
    ),
    "demo": (["demo", "-o", "OUT"], "", "folder"),
    "export": (
        ["export", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"],
        "",
        "folder",
    ),
    "live --record": (
        ["live", "--scene", "{d}/scene.toml", "--camera", "{d}/image.png", "--record", "OUT"],
        ".mp4",
        "recording",
    ),
}


def _unwritable_folder(tmp_path) -> Path:
    """A folder this process cannot create files in (root ignores modes: use /sys)."""
    if os.geteuid() == 0:
        return Path("/sys")
    d = tmp_path / "readonly"
    d.mkdir()
    d.chmod(0o500)
    return d


def _fill(argv, d, o, out):
    return [
        str(a).replace("{d}", str(d)).replace("{o}", str(o)) if a != "OUT" else out for a in argv
    ]


@pytest.mark.parametrize("command", sorted(OUTPUT_COMMANDS))
@pytest.mark.parametrize("problem", ["unwritable", "parent is a file", "is a folder", "extension"])
def test_bad_outputs_are_refused_before_any_work(files, tmp_path, capsys, command, problem):
    argv, suffix, kind = OUTPUT_COMMANDS[command]
    if problem == "unwritable":
        out = _unwritable_folder(tmp_path) / f"sub/out{suffix}"
        expect = "cannot write in"
    elif problem == "parent is a file":
        (tmp_path / "plain").write_bytes(b"x")
        out = tmp_path / "plain" / f"out{suffix}"
        expect = "is a file, not a folder"
    elif problem == "is a folder":
        if kind == "folder":
            out = tmp_path / "plain.txt"  # a file where a folder belongs
            out.write_bytes(OLD)
            expect = "this is a file"
        else:
            out = tmp_path / f"folder{suffix}"
            out.mkdir()
            expect = "this is a folder"
    else:
        if kind in ("file", "folder"):
            pytest.skip(f"{command} writes any name")  # binary archives, folders
        out = tmp_path / "out.xyz"
        expect = "unknown extension '.xyz'"
    start = time.perf_counter()
    err = _run(_fill(argv, files, tmp_path, out), capsys)
    assert expect in err and str(out) in err, err
    assert time.perf_counter() - start < 5.0  # refused at the door, not after the work


@pytest.mark.parametrize("command", ["render", "track", "board", "calibrate"])
def test_an_output_without_extension_is_refused(files, tmp_path, capsys, command):
    # it once became ".out.XXXX" and OpenCV took the random part for the format
    argv, _, _ = OUTPUT_COMMANDS[command]
    out = tmp_path / "out"
    err = _run(_fill(argv, files, tmp_path, out), capsys)
    assert "no extension" in err


# -- inputs: missing, a folder, random bytes ------------------------------------------------

#: (argv with IN where the input goes, the garbage file standing in for it, what the line says)
INPUTS = [
    (["precompute", "IN", "-o", "{o}/a.prtar"], "garbage.glb", "mesh"),
    (["precompute", "IN", "-o", "{o}/a.prtar"], "garbage.obj", "mesh"),
    (["light", "IN", "-o", "{o}/a.light"], "garbage.exr", ""),
    (["light", "IN", "-o", "{o}/a.light"], "garbage.png", ""),
    (
        ["light", "{d}/image.png", "--fisheye-input", "--lens-model", "IN", "-o", "{o}/a.light"],
        "garbage.yaml",
        "calibration",
    ),
    (["render", "IN", "--light", "{d}/room.light", "-o", "{o}/a.png"], "garbage.prtar", "asset"),
    (["render", "{d}/asset.prtar", "--light", "IN", "-o", "{o}/a.png"], "garbage.light", "light"),
    (
        [
            "render",
            "{d}/asset.prtar",
            "--light",
            "{d}/room.light",
            "--background",
            "IN",
            "-o",
            "{o}/a.png",
        ],
        "garbage.png",
        "image",
    ),
    (
        [
            "render",
            "{d}/asset.prtar",
            "--light",
            "{d}/room.light",
            "--pose",
            "{d}/calib.yaml",
            "--calib",
            "IN",
            "-o",
            "{o}/a.png",
        ],
        "garbage.yaml",
        "calibration",
    ),
    (["inspect", "IN"], "garbage.prtar", "asset"),
    (["track", "IN", "--calib", "{d}/calib.yaml", "-o", "{o}/a.json"], "garbage.mp4", "video"),
    (
        ["track", "{d}/image.png", "--calib", "IN", "-o", "{o}/a.json"],
        "garbage.yaml",
        "calibration",
    ),
    (["calibrate", "IN", "-o", "{o}/a.yaml"], "garbage.png", "image"),
    (
        ["ar", "--scene", "IN", "--video", "{d}/image.png", "-o", "{o}/a.mp4"],
        "garbage.toml",
        "toml",
    ),
    (
        ["ar", "--scene", "{d}/scene.toml", "--video", "IN", "-o", "{o}/a.mp4"],
        "garbage.mp4",
        "video",
    ),
    (["validate", "IN", "--light", "{d}/room.light", "-o", "{o}/rep"], "garbage.prtar", "asset"),
    (["view", "IN", "--light", "{d}/room.light"], "garbage.prtar", "asset"),
    (["live", "--scene", "IN"], "garbage.toml", "toml"),
]


def _output_of(argv, o):
    for a in argv:
        if "{o}/" in a:
            return Path(a.replace("{o}", str(o)))
    return None


@pytest.mark.parametrize(
    "argv,garbage,what", INPUTS, ids=lambda v: v if isinstance(v, str) else None
)
@pytest.mark.parametrize("problem", ["missing", "folder", "garbage"])
def test_bad_inputs_are_one_line(files, tmp_path, capsys, argv, garbage, what, problem):
    if problem == "missing":
        path = files / f"none{Path(garbage).suffix}"
    elif problem == "folder":
        path = files / "afolder"
    else:
        path = files / garbage
    filled = [a.replace("{d}", str(files)).replace("{o}", str(tmp_path)) for a in argv]
    filled = [str(path) if a == "IN" else a for a in filled]
    out = _output_of(argv, tmp_path)
    err = _run(filled, capsys, out, folder_out=out is not None and out.suffix == "")
    assert str(path) in err, err
    if problem == "missing":
        assert "no such" in err or "not found" in err, err
    elif problem == "folder":
        assert "folder" in err or "no images" in err, err
    if what and problem == "garbage":
        assert what in err.lower(), err


# -- options out of range, and the runs that once exited 0 with wrong output ---------------

OPTIONS = [
    (["light", "{d}/huge.exr"], "beyond"),  # once a traceback from the fit
    (["render", "{d}/asset.prtar", "--light", "{d}/huge.exr"], "beyond"),
    # two black exposures once merged into a bright light, exit 0
    (
        [
            "light",
            "{d}/black1.jpg",
            "{d}/black2.jpg",
            "--exposures",
            "0.1",
            "0.01",
            "--fisheye-input",
        ],
        "black",
    ),
    (["light", "{d}/image.png", "--fisheye-input", "--fov", "400"], "--fov"),
    (["light", "{d}/image.png", "--fisheye-input", "--fov", "0"], "--fov"),
    (["light", "{d}/image.png", "--fisheye-input", "--fov", "nan"], "--fov"),
    (["light", "{d}/image.png", "--fisheye-input", "--radius", "0"], "--radius"),
    (["light", "{d}/image.png", "--fisheye-input", "--radius", "-50"], "--radius"),
    (
        ["light", "{d}/image.png", "--fisheye-input", "--lens-model", "{d}/missing.yaml"],
        "no such calibration",
    ),
    (
        [
            "light",
            "{d}/image.png",
            "--fisheye-input",
            "--rotation",
            "1",
            "2",
            "3",
            "4",
            "5",
            "6",
            "7",
            "8",
            "9",
        ],
        "--rotation",
    ),
    (["light", "{d}/env.exr", "--lobes", "0"], "--lobes"),
    (["precompute", "{d}/box.ply", "--scale", "inf"], "--scale"),
    (["precompute", "{d}/box.ply", "--scale", "-1"], "--scale"),
    (["precompute", "{d}/box.ply", "--height", "1e300"], "m across"),
    (["precompute", "{d}/box.ply", "--resolution", "100000"], "GiB"),
    (["precompute", "{d}/box.ply", "--resolution", "0"], "--resolution"),
    (["precompute", "{d}/box.ply", "--workers", "1000"], "--workers must be in 1 …"),
    (["render", "{d}/asset.prtar", "--light", "{d}/nan.light"], "NaN"),
    (["render", "{d}/asset.prtar", "--light", "{d}/asset.prtar"], "is an asset"),
    (["render", "{d}/room.light", "--light", "{d}/room.light"], "is a light file"),
    (["render", "{d}/box.ply", "--light", "{d}/room.light"], "is a mesh"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--exposure", "1e6"], "--exposure"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--fov", "0"], "--fov"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--fov", "nan"], "--fov"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--size", "0x0"], "--size"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--camera", "orbit:1"], "--camera"),
    (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "--fov", "abc"], "--fov"),
    (["view", "{d}/asset.prtar", "--light", "{d}/room.light", "--exposure", "inf"], "--exposure"),
    (["view", "{d}/asset.prtar", "--light", "{d}/room.light", "--still", "-1"], "--still"),
    (["board", "--dpi", "0"], "--dpi"),
    (["board", "--marker", "4x4_50:0:100"], "px"),
    (["board", "--marker", "4x4_50:0:inf"], "marker size"),
    (["board", "--marker", "4x4_50:grid:0x0:0.05:0.01"], "1×1"),
    (["board", "--marker", "4x4_50:99:0.1"], "marker id 99"),
    (["board", "--board", "charuco:2x2,0.04,0.03,4x4_50"], "bad board"),
    (["board", "--paper", "a5"], "--paper"),
    (["board", "--paper", "10x20mm"], "--paper"),
    (["board", "--paper", "nanxnanmm"], "--paper"),
    (
        ["track", "{d}/image.png", "--calib", "{d}/calib.yaml", "--marker", "4x4_50:0:inf"],
        "marker size",
    ),
    (["track", "{d}/wide.png", "--calib", "{d}/calib.yaml"], "64×48"),  # 16:9 with a 4:3 calib
    (["calibrate", "{d}/views", "--step", "0"], "--step"),
    (
        ["validate", "{d}/asset.prtar", "--light", "{d}/room.light", "--quadrature", "0", "0"],
        "--quadrature",
    ),
    (["validate", "{d}/asset.prtar", "--light", "{d}/room.light", "--aa-grid", "0"], "--aa-grid"),
    (["validate", "{d}/asset.prtar", "--light", "{d}/room.light", "--height", "nan"], "--height"),
    (["ar", "--scene", "{d}/scene.toml", "--video", "{d}/garbage.mp4"], "is a video"),
    (["live", "--scene", "{d}/scene.toml", "--camera", "-1"], "--camera"),
    (["inspect", "{d}/asset.prtar", "--vertex", "99999"], "--vertex"),
    (["inspect", "{d}/asset.prtar", "--png", "{o}/x.png"], "--png"),
]

#: the output each command of OPTIONS writes (left as it was)
OPTION_OUTPUTS = {
    "light": ["-o", "{o}/out.light"],
    "precompute": ["-o", "{o}/out.prtar"],
    "render": ["-o", "{o}/out.png"],
    "board": ["-o", "{o}/out.png"],
    "track": ["-o", "{o}/out.json"],
    "calibrate": ["-o", "{o}/out.yaml"],
    "validate": ["-o", "{o}/report"],
    "ar": ["-o", "{o}/out.png"],
}


@pytest.mark.parametrize("argv,expect", OPTIONS, ids=lambda v: v if isinstance(v, str) else None)
def test_bad_options_are_one_line(files, tmp_path, capsys, argv, expect):
    extra = OPTION_OUTPUTS.get(argv[0], [])
    filled = [a.replace("{d}", str(files)).replace("{o}", str(tmp_path)) for a in argv + extra]
    out = Path(filled[-1]) if extra else None
    err = _run(filled, capsys, out, folder_out=argv[0] == "validate")
    assert expect in err, err


# -- signals: Ctrl-C and SIGTERM leave the earlier output and no temporary file -------------


def _wait_until_loaded(pid: int, library: str, timeout: float = 60.0) -> None:
    """Wait until process ``pid`` has mapped a shared library whose path holds ``library``."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if library in Path(f"/proc/{pid}/maps").read_text():
                return
        except OSError:
            pass
        time.sleep(0.01)
    raise AssertionError(f"{library} never loaded in process {pid}")


@pytest.mark.slow
@pytest.mark.parametrize(
    "sig,after", [(signal.SIGINT, 0.0), (signal.SIGINT, 1.0), (signal.SIGTERM, 2.0)]
)
def test_a_signal_leaves_the_earlier_output(tmp_path, sig, after):
    from prtar import data

    out = tmp_path / "bunny.prtar"
    out.write_bytes(OLD)
    argv = ["precompute", str(data.path("bunny.glb")), "-o", str(out), "--quiet"]
    proc = subprocess.Popen(
        [sys.executable, "-m", "prtar", *argv],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    # numpy loads when the command starts its work, then trimesh, whose import once
    # swallowed Ctrl-C (after = 0: right then); later, the ray casting or the PCA
    _wait_until_loaded(proc.pid, "_multiarray_umath")
    time.sleep(after)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + sig, err
    assert err.strip().endswith("no output written") and "Traceback" not in err, err
    assert out.read_bytes() == OLD
    assert [p.name for p in tmp_path.iterdir()] == ["bunny.prtar"]


def test_a_closed_pipe_is_quiet(tmp_path):
    # `prtar track … | head -1`: the reader goes away before prtar prints; no BrokenPipeError
    read, write = os.pipe()
    os.close(read)
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "prtar", "board", "-o", str(tmp_path / "b.png")],
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60,
        )
    finally:
        os.close(write)
    assert proc.returncode == 141 and proc.stderr == "", proc.stderr


def test_a_truncated_video_warns(tmp_path, capsys):
    # reference: an MJPG AVI of 20 frames of a marker, cut in half: its header still says 20
    import cv2

    from prtar.ar import calibration, markers

    frame = np.full((480, 640), 200, np.uint8)
    frame[140:340, 220:420] = markers.marker_image("4x4_50", 0, 200)
    writer = cv2.VideoWriter(
        str(tmp_path / "full.avi"), cv2.VideoWriter_fourcc(*"MJPG"), 30, (640, 480)
    )
    for _ in range(20):
        writer.write(cv2.cvtColor(frame, cv2.COLOR_GRAY2BGR))
    writer.release()
    data = (tmp_path / "full.avi").read_bytes()
    (tmp_path / "cut.avi").write_bytes(data[: len(data) // 2])
    k = np.array([[500.0, 0, 319.5], [0, 500, 239.5], [0, 0, 1]])
    calibration.save(tmp_path / "c.yaml", calibration.Calibration(k, np.zeros(5), (640, 480)))
    argv = ["track", "--calib", str(tmp_path / "c.yaml"), "--marker", "4x4_50:0:0.1"]
    assert main([*argv, str(tmp_path / "full.avi")]) == 0
    assert "warning" not in capsys.readouterr().err
    assert main([*argv, str(tmp_path / "cut.avi")]) == 0
    warnings = [line for line in capsys.readouterr().err.splitlines() if "warning" in line]
    assert len(warnings) == 1 and "says 20 frames but only" in warnings[0], warnings


def _processes_naming(text: str) -> list[int]:
    """Pids whose command line holds ``text`` (Linux /proc)."""
    found = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                if text in (d / "cmdline").read_bytes().decode(errors="replace"):
                    found.append(int(d.name))
            except OSError:
                pass
    return found


@pytest.mark.slow
def test_sigterm_in_ar_leaves_no_ffmpeg_and_no_partial_video(files, tmp_path):
    # `prtar ar` writes through an ffmpeg child into a hidden temporary file; SIGTERM once
    # left the file and an orphan ffmpeg that kept writing it
    import cv2

    video = tmp_path / "in.avi"
    # long enough that the run is still going when the signal comes: 3,000 marker-less
    # frames once took seconds, and since the marker search got faster the whole run now
    # ended before it now and then (exit 2, "marker not found in any of 3000 frames")
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"MJPG"), 30, (64, 48))
    for i in range(12000):
        writer.write(np.full((48, 64, 3), i % 200, np.uint8))
    writer.release()
    out = tmp_path / "out.mp4"
    out.write_bytes(OLD)
    argv = ["ar", "--scene", str(files / "scene.toml"), "--video", str(video), "-o", str(out)]
    proc = subprocess.Popen(
        [sys.executable, "-m", "prtar", *argv], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if any(p.name.startswith(".out.") for p in tmp_path.iterdir()):
            break
        time.sleep(0.05)
    assert proc.poll() is None, proc.stderr.read().decode()
    time.sleep(0.5)  # frames are flowing into the encoder
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert out.read_bytes() == OLD
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.avi", "out.mp4"]
    assert _processes_naming(f"{tmp_path}/.out.") == []  # no encoder left behind


# -- writers that cannot lose data ----------------------------------------------------------


@pytest.fixture(scope="module")
def ar_files(files, tmp_path_factory):
    """A scene whose marker every frame shows: a 10-frame mp4 and one frame as a PNG."""
    import cv2

    from prtar.ar import calibration, markers
    from prtar.ar.video import VideoWriter

    d = tmp_path_factory.mktemp("ar")
    frame = np.full((240, 320), 200, np.uint8)
    frame[60:180, 100:220] = markers.marker_image("4x4_50", 0, 120)
    rgb = cv2.cvtColor(frame, cv2.COLOR_GRAY2RGB)
    with VideoWriter(d / "clip.mp4", 30.0, (320, 240)) as w:
        for _ in range(10):
            w.write(rgb)
    cv2.imwrite(str(d / "frame.png"), frame)
    k = np.array([[300.0, 0, 159.5], [0, 300, 119.5], [0, 0, 1]])
    calibration.save(d / "calib.yaml", calibration.Calibration(k, np.zeros(5), (320, 240)))
    (d / "scene.toml").write_text(f"""
[marker]
dictionary = "4x4_50"
id = 0
size = 0.15
[camera]
calibration = "calib.yaml"
exposure = 1.0
[asset]
path = "{files / "asset.prtar"}"
[light]
kind = "light"
path = "{files / "room.light"}"
""")
    return d


def _snapshot(folder: Path) -> dict:
    """Every file under ``folder`` → its bytes (what a refused run must leave as it was)."""
    return {p: p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _refused(argv, capsys, expect: str, folder: Path) -> str:
    """Run prtar; exit 2, one line holding ``expect``, and ``folder`` exactly as it was."""
    before = _snapshot(folder)
    dirs = sorted(p for p in folder.rglob("*") if p.is_dir())
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, (argv, code, err)
    assert err.count("\n") == 1 and err.startswith("prtar ") and "Traceback" not in err, err
    assert expect in err, err
    assert _snapshot(folder) == before
    assert sorted(p for p in folder.rglob("*") if p.is_dir()) == dirs
    return err


#: the commands that write a folder whole, with OUT for the folder
FOLDER_COMMANDS = {
    "export": ["export", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"],
    "validate": ["validate", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"],
    "demo": ["demo", "-o", "OUT"],
}


@pytest.mark.parametrize("command", sorted(FOLDER_COMMANDS))
def test_a_folder_output_never_replaces_a_users_folder(files, tmp_path, capsys, command):
    # export and demo once replaced the whole folder, the user's other files with it
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_bytes(OLD)
    (out / "sub").mkdir()
    (out / "sub" / "photo.jpg").write_bytes(OLD)
    start = time.perf_counter()
    err = _refused(
        _fill(FOLDER_COMMANDS[command], files, tmp_path, out), capsys, "prtar did not write", out
    )
    assert "--force" in err and str(out) in err
    assert time.perf_counter() - start < 5.0  # at the door


@pytest.mark.parametrize("command", ["export", "validate"])
def test_a_folder_output_never_holds_an_input(files, tmp_path, capsys, command):
    # -o the folder that holds the asset: replacing it would delete the input, --force or not
    (tmp_path / "asset.prtar").write_bytes((files / "asset.prtar").read_bytes())
    (tmp_path / "room.light").write_bytes((files / "room.light").read_bytes())
    argv = _fill(FOLDER_COMMANDS[command], tmp_path, tmp_path, tmp_path)
    _refused(argv, capsys, "holds the input", tmp_path)
    _refused([*argv, "--force"], capsys, "holds the input", tmp_path)


def test_a_folder_output_is_not_the_current_folder(tmp_path, capsys, monkeypatch):
    (tmp_path / "notes.txt").write_bytes(OLD)
    monkeypatch.chdir(tmp_path)
    _refused(["demo", "-o", ".", "--force"], capsys, "the current folder", tmp_path)
    _refused(["demo", "-o", "..", "--force"], capsys, "the current folder", tmp_path)


def test_export_replaces_its_own_folder_and_a_users_only_with_force(files, tmp_path, capsys):
    from prtar.fileio import FOLDER_MARKER

    site = tmp_path / "site"
    site.mkdir()  # an empty folder is fine
    argv = ["export", files / "asset.prtar", "--light", files / "room.light", "--quiet"]
    assert main([*map(str, argv), "-o", str(site)]) == 0
    assert (site / FOLDER_MARKER).is_file() and (site / "index.html").is_file()
    (site / "index.html").write_bytes(OLD)
    assert main([*map(str, argv), "-o", str(site)]) == 0  # prtar's own: replaced
    assert (site / "index.html").read_bytes() != OLD
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_bytes(OLD)
    assert main([*map(str, argv), "-o", str(mine), "--force"]) == 0
    assert not (mine / "notes.txt").exists() and (mine / FOLDER_MARKER).is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "site"]


#: an output that is an input, or two outputs that are one file: (argv, what the line says)
SAME_FILE = [
    (["light", "{o}/env.exr", "-o", "{o}/env.exr"], "-o is also an input"),
    (["light", "{o}/env.exr", "-o", "{o}/env-link.exr"], "-o is also an input"),  # a hard link
    (["light", "{o}/env.exr", "-o", "{o}/../{n}/env.exr"], "-o is also an input"),
    (["light", "{o}/env.exr", "-o", "{o}/a.png", "--preview", "{o}/a.png"], "the same file"),
    (["precompute", "{o}/box.ply", "--up", "+Z", "-o", "{o}/box.ply"], "-o is also an input"),
    (
        ["render", "{o}/asset.prtar", "--light", "{o}/room.light", "--background", "{o}/bg.png"]
        + ["-o", "{o}/bg.png"],
        "-o is also an input",
    ),
    (["ar", "--scene", "{o}/scene.toml", "--video", "{o}/v.mp4", "-o", "{o}/v.mp4"], "also an"),
    (
        ["ar", "--scene", "{o}/scene.toml", "--video", "{o}/v.mp4", "-o", "{o}/w.mp4"]
        + ["--fisheye-video", "{o}/w.mp4"],
        "-o is also an input",
    ),
    (
        ["ar", "--scene", "{o}/scene.toml", "--video", "{o}/v.mp4", "{o}/w.mp4", "-o", "{o}/"],
        "-o is also an input",
    ),
    (
        ["track", "{o}/bg.png", "--calib", "{o}/calib.json", "-o", "{o}/calib.json"],
        "-o is also an input",
    ),
]


@pytest.mark.parametrize("argv,expect", SAME_FILE, ids=lambda v: v if isinstance(v, str) else None)
def test_an_output_is_never_an_input(files, tmp_path, capsys, argv, expect):
    # `prtar light env.exr -o env.exr` once replaced the map by its light file, exit 0
    for name in ("env.exr", "box.ply", "asset.prtar", "room.light", "scene.toml"):
        (tmp_path / name).write_bytes((files / name).read_bytes())
    os.link(tmp_path / "env.exr", tmp_path / "env-link.exr")
    for name in ("bg.png", "v.mp4", "w.mp4", "calib.json"):
        (tmp_path / name).write_bytes((files / "image.png").read_bytes())
    filled = [
        a.replace("{o}", str(tmp_path)).replace("{n}", tmp_path.name).replace("{d}", str(files))
        for a in argv
    ]
    _refused(filled, capsys, expect, tmp_path)


def _limited_run(argv, limit_bytes: int, timeout: float = 120.0):
    """``python ARGV…`` in a child process whose files may not grow past ``limit_bytes``
    (RLIMIT_FSIZE, SIGXFSZ ignored): each write past it fails with EFBIG, as one on a full
    disk fails with ENOSPC; ffmpeg, its child, is killed by SIGXFSZ instead (Python's
    subprocess restores that signal), as it would stop on ENOSPC."""
    import resource

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

    return subprocess.run(
        [sys.executable, *map(str, argv)],
        preexec_fn=limit,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


#: command → (argv writing OUT: a file, or a folder for export; the file size limit, bytes)
FULL_DISK = {
    "ar": (["ar", "--scene", "{a}/scene.toml", "--video", "{a}/clip.mp4", "-o", "OUT.mp4"], 1024),
    "ar image": (
        ["ar", "--scene", "{a}/scene.toml", "--video", "{a}/frame.png", "-o", "OUT.png"],
        1024,
    ),
    "light": (["light", "{d}/env.exr", "-o", "OUT.light"], 1024),
    "render": (["render", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT.png"], 1024),
    "render exr": (
        ["render", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT.exr"],
        1024,
    ),
    "precompute": (
        ["precompute", "{d}/box.ply", "--up", "+Z", "--resolution", "4", "-o", "OUT"],
        1024,
    ),
    "inspect --png": (["inspect", "{d}/asset.prtar", "--vertex", "0", "--png", "OUT.png"], 1024),
    "board": (["board", "-o", "OUT.pdf"], 1024),
    "init-scene": (["init-scene", "OUT.toml"], 1024),  # it never replaces a file: none before
    "track": (
        ["track", "{a}/frame.png", "--calib", "{a}/calib.yaml", "--marker", "4x4_50:0:0.15"]
        + ["-o", "OUT.json"],
        128,
    ),
    "export": (["export", "{d}/asset.prtar", "--light", "{d}/room.light", "-o", "OUT"], 1024),
}


@pytest.mark.parametrize("command", sorted(FULL_DISK))
def test_a_full_disk_is_one_line_and_keeps_the_earlier_output(files, ar_files, tmp_path, command):
    # on a full disk `prtar ar` once replaced the video by a cut one, "wrote … 10 frames", exit 0
    argv, limit = FULL_DISK[command]
    out = tmp_path / argv[-1].replace("OUT", "out")
    argv = [a.replace("{d}", str(files)).replace("{a}", str(ar_files)) for a in argv[:-1]]
    argv.append(str(out))
    if command == "export":
        out.mkdir()
        (out / "old.txt").write_bytes(OLD)
        (out / FOLDER_MARKER).write_text(FOLDER_MARKER_TEXT)
    elif command != "init-scene":
        out.write_bytes(OLD)
    before, names = _snapshot(tmp_path), sorted(p.name for p in tmp_path.iterdir())
    proc = _limited_run(["-m", "prtar", *argv], limit)
    errors = [line for line in proc.stderr.splitlines() if "warning" not in line]
    assert proc.returncode == 2, proc.stderr
    assert len(errors) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert str(out) in errors[0], errors
    assert "file too large" in errors[0] or "file size limit" in errors[0].lower(), errors
    assert "wrote" not in proc.stdout
    assert _snapshot(tmp_path) == before  # the earlier output, and no temporary file
    assert sorted(p.name for p in tmp_path.iterdir()) == names


def test_a_full_disk_never_cuts_a_calibration_file(tmp_path):
    # cv2.FileStorage writing a file says nothing on a full disk and leaves it cut short
    out = tmp_path / "calib.yaml"
    out.write_bytes(OLD)
    code = (
        "import numpy as np\n"
        "from prtar import intrinsics\n"
        "from prtar.errors import PrtarError\n"
        "c = intrinsics.Calibration(np.eye(3), np.zeros(5), (64, 48))\n"
        "try:\n"
        f"    intrinsics.save({str(out)!r}, c)\n"
        "except PrtarError as exc:\n"
        "    print(exc)\n"
    )
    proc = _limited_run(["-c", code], 128)
    assert "file too large" in proc.stdout, (proc.stdout, proc.stderr)
    assert out.read_bytes() == OLD and [p.name for p in tmp_path.iterdir()] == ["calib.yaml"]


def test_a_full_disk_outside_the_writers_is_one_line(tmp_path, capsys, monkeypatch):
    # a scratch or cache file that finds no room: the CLI's last resort names it
    import errno

    from prtar.cli import init_scene

    def no_room(args):
        raise OSError(errno.ENOSPC, "No space left on device", "/scratch/chunk_3.npy")

    monkeypatch.setattr(init_scene, "run", no_room)
    err = _run(["init-scene", tmp_path / "s.toml"], capsys)
    assert "/scratch/chunk_3.npy: cannot write: no space left on device" in err, err


def test_the_video_writer_checks_the_encoder_and_the_frames(tmp_path):
    # ffmpeg's exit status and the file's own frame count decide, before the rename
    from prtar.ar.video import VideoWriter, decoded_frames
    from prtar.errors import PrtarError

    out = tmp_path / "v.mp4"
    out.write_bytes(OLD)
    frame = np.zeros((48, 64, 3), np.uint8)
    with VideoWriter(out, 30.0, (64, 48)) as w:
        for _ in range(5):
            w.write(frame)
    assert decoded_frames(out) == 5
    data = out.read_bytes()
    (tmp_path / "cut.mp4").write_bytes(data[: len(data) // 2])
    assert decoded_frames(tmp_path / "cut.mp4") == 0
    (tmp_path / "cut.mp4").unlink()
    with pytest.raises(PrtarError, match="ffmpeg"):
        with VideoWriter(out, 30.0, (64, 48)) as w:
            w.write(frame)
            w._ffmpeg._proc.kill()  # the encoder dies (as on a full disk)
            w._ffmpeg._proc.wait()
    assert out.read_bytes() == data and sorted(p.name for p in tmp_path.iterdir()) == ["v.mp4"]


def test_a_batch_redoes_a_damaged_earlier_output(ar_files, tmp_path, capsys):
    # "current" once meant newer and not empty: a cut video was skipped as current
    out = tmp_path / "composites"
    argv = ["ar", "--scene", ar_files / "scene.toml", "--video", ar_files / "clip.mp4"]
    argv = [*map(str, argv), "-o", f"{out}/"]
    assert main(argv) == 0
    assert "1 composited, 0 current" in capsys.readouterr().out
    assert main(argv) == 0
    assert "0 composited, 1 current" in capsys.readouterr().out
    video = out / "clip.mp4"
    data = video.read_bytes()
    video.write_bytes(data[: len(data) // 2])  # newer than its inputs, not empty, and cut
    assert main(argv) == 0
    assert "1 composited, 0 current" in capsys.readouterr().out
    from prtar.ar.video import decoded_frames

    assert decoded_frames(video) == 10


def test_an_image_input_to_an_image_output_is_an_image(ar_files, tmp_path, capsys):
    # `prtar ar --video frame.png -o out.png` once wrote H.264 bytes into out.png
    import cv2

    out = tmp_path / "out.png"
    argv = ["ar", "--scene", ar_files / "scene.toml", "--video", ar_files / "frame.png"]
    assert main([*map(str, argv), "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert cv2.imread(str(out)).shape == (240, 320, 3)
    assert [p.name for p in tmp_path.iterdir()] == ["out.png"]
    capsys.readouterr()
    # a video never goes to an image name: refused at the door, for ar and for live
    argv[-1] = ar_files / "clip.mp4"
    _refused([*argv, "-o", tmp_path / "out.png"], capsys, "is a video", tmp_path)
    live = ["live", "--scene", ar_files / "scene.toml", "--camera", ar_files / "clip.mp4"]
    _refused([*live, "--record", tmp_path / "rec.png"], capsys, "unknown extension", tmp_path)


def test_a_failed_validate_leaves_the_earlier_report_whole(files, tmp_path, capsys, monkeypatch):
    # the report was written file by file: a failure part-way mixed two runs
    from prtar.validate import report

    out = tmp_path / "report"
    argv = ["validate", files / "asset.prtar", "--light", files / "room.light", "-o", out]
    argv = [*map(str, argv), "--size", "16", "--spp", "2", "--no-gi", "--quadrature", "2", "4"]
    argv += ["--skip", "gl", "truth", "points", "sh"]
    assert main(argv) == 0
    capsys.readouterr()
    before = _snapshot(out)
    written = []
    real = report._write_png

    def fail_on_the_second(path, rgb):
        if written:
            raise OSError(5, "Input/output error", str(path))
        written.append(path)
        real(path, rgb)

    monkeypatch.setattr(report, "_write_png", fail_on_the_second)
    with pytest.raises(OSError):
        main(argv)
    assert _snapshot(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


def test_a_signal_just_after_the_rename_says_what_was_written(tmp_path, capsys, monkeypatch):
    # the new output was in place, and the line said "no output written"
    from prtar import fileio

    real = os.replace

    def replace_then_signal(src, dst):
        real(src, dst)
        raise KeyboardInterrupt  # the signal's exception, raised just after the rename

    monkeypatch.setattr(fileio.os, "replace", replace_then_signal)
    out = tmp_path / "scene.toml"
    assert main(["init-scene", str(out)]) == 130
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"written before the signal: {out}" in err, err
    assert "no output written" not in err and "[marker]" in out.read_text()

    def signal_then_replace(src, dst):
        raise KeyboardInterrupt  # just before the rename: nothing of this new run is written

    monkeypatch.setattr(fileio.os, "replace", signal_then_replace)
    assert main(["init-scene", str(tmp_path / "s.toml")]) == 130
    assert capsys.readouterr().err.endswith("interrupted; no output written\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scene.toml"]


def test_a_signal_between_the_folder_renames_keeps_the_earlier_folder(tmp_path):
    from prtar import fileio

    out = tmp_path / "site"
    out.mkdir()
    (out / "old.txt").write_bytes(OLD)
    real, calls = os.replace, []

    def second_is_interrupted(src, dst):
        calls.append(dst)
        if len(calls) == 2:
            raise KeyboardInterrupt  # after the earlier folder went aside, before the new one
        real(src, dst)

    fileio.os.replace = second_is_interrupted
    try:
        with pytest.raises(KeyboardInterrupt), fileio.atomic_folder(out) as tmp:
            (tmp / "new.txt").write_bytes(b"new")
    finally:
        fileio.os.replace = real
    assert sorted(p.name for p in tmp_path.iterdir()) == ["site"]
    assert sorted(p.name for p in out.iterdir()) == ["old.txt"]


def test_view_with_frames_ends_once_it_rests(display, files, tmp_path):
    # `prtar view --frames 3 --still 0.001` once waited at rest for ever
    argv = ["view", files / "asset.prtar", "--light", files / "room.light", "--size", "64x48"]
    proc = subprocess.run(
        [sys.executable, "-m", "prtar", *map(str, argv), "--frames", "3", "--still", "0.001"],
        env={**os.environ, "DISPLAY": display},
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr


#: background images the web page must not get: (file name, its bytes, what the line says)
BACKGROUNDS = [
    ("passwd", b"root:x:0:0:root:/root:/bin/bash\n", "PNG, JPEG or WebP"),
    ("page.html", b"<script>alert(document.cookie)</script>", "PNG, JPEG or WebP"),
    ("page.png", b"<script>alert(document.cookie)</script>", "that decodes"),
    ("cut.png", b"\x89PNG\r\n\x1a\n" + b"\x00" * 64, "that decodes"),
]


@pytest.mark.parametrize("name,data,expect", BACKGROUNDS, ids=[b[0] for b in BACKGROUNDS])
def test_export_takes_only_a_decodable_image_as_background(
    files, tmp_path, capsys, name, data, expect
):
    # `--background /etc/passwd` was copied into the site; an .html became site/background.html
    background = tmp_path / name
    background.write_bytes(data)
    argv = ["export", files / "asset.prtar", "--light", files / "room.light"]
    argv += ["--background", background, "-o", tmp_path / "site"]
    err = _refused(argv, capsys, expect, tmp_path)
    assert str(background) in err


def test_export_writes_the_background_under_its_formats_name(files, tmp_path):
    import cv2

    photo = tmp_path / "photo.png"  # a JPEG under a .png name
    ok, jpeg = cv2.imencode(".jpg", np.full((48, 64, 3), 90, np.uint8))
    photo.write_bytes(jpeg.tobytes())
    site = tmp_path / "site"
    argv = ["export", files / "asset.prtar", "--light", files / "room.light", "--quiet"]
    assert main([*map(str, argv), "--background", str(photo), "-o", str(site)]) == 0
    assert (site / "background.jpg").read_bytes() == jpeg.tobytes()
    assert not any(p.name.startswith("background.") and p.suffix != ".jpg" for p in site.iterdir())
