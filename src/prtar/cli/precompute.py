"""``prtar precompute MODEL... -o ASSET|FOLDER``: visibility → SSDF → PCA, one asset per model.

One model and ``-o file``: that asset. Several models (or ``-o`` an existing folder, or one
ending in ``/``): ``FOLDER/<model stem>.prtar`` each, one progress display over them all; a
model that fails is reported by name and the others go on (exit 2 at the end); an output that
is complete and current (its manifest records the same model file digest, the same options
and this asset version) is skipped unless ``--force``. ``--memory``, ``--cluster`` and
``--workers`` choose where the work runs (docs/scaling.md).
"""

from __future__ import annotations

import hashlib
import os
import sys
import time

from rich.console import Console
from rich.table import Table

from prtar.cli._parser import check_distinct, check_output, input_paths
from prtar.errors import PrtarError, warn
from prtar.progress import display
from prtar.visibility import asset, cluster, load_mesh, pca, precompute, store

#: Options that change an asset (recorded in its info, compared to skip current outputs).
RESULT_OPTIONS = (
    "resolution",
    "components",
    "error_target",
    "floor",
    "floor_extent",
    "floor_resolution",
    "up",
    "scale",
    "height",
    "place",
)
SUFFIX = ".prtar"


#: ``--workers`` at most this many per CPU: each worker is a single-threaded process, so more
#: than a few per core only adds start-up time and memory
WORKERS_PER_CPU = 4


def max_workers() -> int:
    """The most local Dask workers ``--workers`` may start on this machine."""
    return WORKERS_PER_CPU * (os.cpu_count() or 1)


def memory_needed(points: int, resolution: int) -> int:
    """Bytes the SSDF matrix of ``points`` points on the 6R² grid takes (float32), the part
    of an in-memory precompute that grows with both: a lower bound on its peak memory."""
    return 4 * int(points) * 6 * int(resolution) ** 2


def physical_memory() -> int:
    """This machine's memory in bytes (0 where the OS does not say)."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 0


def _check(args):
    if args.resolution < 1:
        raise PrtarError(f"--resolution must be ≥ 1, got {args.resolution}")
    if args.components is not None and not 0 <= args.components <= pca.MAX_COMPONENTS:
        raise PrtarError(f"--components must be in [0, {pca.MAX_COMPONENTS}]")
    if not args.error_target > 0:
        raise PrtarError(f"--error-target must be > 0 radians, got {args.error_target}")
    if args.floor_resolution < 1 or not 0 < args.floor_extent < float("inf"):
        raise PrtarError("--floor-resolution must be ≥ 1 and --floor-extent finite and > 0")
    if args.workers is not None and not 1 <= args.workers <= max_workers():
        raise PrtarError(
            f"--workers must be in 1 … {max_workers()} ({WORKERS_PER_CPU} per CPU of this "
            f"machine), got {args.workers}"
        )
    memory = None
    if args.memory is not None:
        try:
            memory = store.parse_bytes(args.memory)
        except ValueError as exc:
            raise PrtarError(f"--memory: {exc}") from None
        if memory < 1_000_000:
            raise PrtarError(f"--memory must be at least 1MB, got {args.memory}")
    if args.scratch is not None and not os.path.isdir(args.scratch):
        raise PrtarError("--scratch is not a folder", args.scratch)
    return memory


def outputs(models: list[str], output: str) -> list[str]:
    """The asset path of each model: ``output`` itself for one model unless it ends in a
    separator (a folder), else ``output/<stem>.prtar``. One model and an existing folder
    without the separator is refused: a file was meant, or the ``/`` forgotten."""
    folder = len(models) > 1 or output.endswith(os.sep)
    if not folder and os.path.isdir(output):
        raise PrtarError(
            "-o: this is a folder; give a file name (end it with / to write into it)", output
        )
    if not folder:
        return [output]
    stems = [os.path.splitext(os.path.basename(m))[0] for m in models]
    twice = sorted({s for s in stems if stems.count(s) > 1})
    if twice:
        raise PrtarError(f"two models would write {twice[0]}{SUFFIX}: rename one", output)
    return [os.path.join(output, s + SUFFIX) for s in stems]


def file_digest(path: str) -> str:
    """sha256 of a file's bytes (the model an asset was made from)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def is_current(output: str, digest: str, options: dict) -> bool:
    """The asset at ``output`` is whole, of this format version, and was made from a model
    with this digest and these options."""
    if not os.path.isfile(output):
        return False
    try:
        manifest = asset.read_manifest(output)
    except PrtarError:
        return False
    info = manifest.get("info", {})
    return (
        manifest["version"] == asset.VERSION
        and info.get("model_sha256") == digest
        and info.get("options") == options
    )


def _one(args, model, output, memory, client, advance, total):
    """Load, precompute and write one model's asset; ``total(points)`` is told the points
    to come once the mesh is loaded.  →  (asset, seconds to write)"""
    mesh = load_mesh(
        model, place_on_floor=args.place, up=args.up, scale=args.scale, height=args.height
    )
    total(len(mesh.vertices) + (args.floor_resolution**2 if args.floor else 0))
    if memory is None and client is None:
        # all SSDF rows in memory (the floor receivers keep no SSDF): refuse what cannot fit
        need = memory_needed(len(mesh.vertices), args.resolution)
        have = physical_memory()
        if have and need > 0.8 * have:
            raise PrtarError(
                f"--resolution {args.resolution} needs about {need / 2**30:,.1f} GiB "
                f"({len(mesh.vertices):,} vertices × {6 * args.resolution**2:,} directions × "
                f"4 bytes); this machine has {have / 2**30:.1f} GiB: lower --resolution or "
                "give --memory (rows then stream to disk)",
                model,
            )
    asset = precompute(
        mesh,
        resolution=args.resolution,
        components=args.components,
        error_target=args.error_target,
        floor=args.floor,
        floor_extent=args.floor_extent,
        floor_resolution=args.floor_resolution,
        progress=advance,
        memory=None if client is not None else memory,
        scratch=args.scratch,
        client=client,
    )
    asset.info["model_sha256"] = args.digests[model]
    asset.info["options"] = {k: getattr(args, k) for k in RESULT_OPTIONS}
    t = time.perf_counter()
    asset.save(output)
    return asset, time.perf_counter() - t


def _progress(enabled: bool):
    """The batch's one display (``prtar.progress``: a bar on a terminal, lines off one)."""
    return display("prtar precompute", enabled)


def run(args) -> int:
    memory = _check(args)
    paths = outputs(args.model, args.output)
    options = {k: getattr(args, k) for k in RESULT_OPTIONS}
    batch = len(paths) > 1 or paths[0] != args.output
    # before any work: the output folder (a batch) or file can be written, and no output is
    # an input
    check_output(args.output, "batch" if batch else "file")
    check_distinct(
        [("-o", path, "file") for path in paths], input_paths(args, ("output", "scratch"))
    )
    if batch:
        os.makedirs(args.output, exist_ok=True)
    args.digests = {}
    todo, skipped, failed = [], [], []
    for model, output in zip(args.model, paths, strict=True):
        if not os.path.isfile(model):
            if not batch:
                raise PrtarError("no such mesh file", model)
            failed.append((model, "no such file"))
            continue
        args.digests[model] = file_digest(model)
        if not args.force and is_current(output, args.digests[model], options):
            skipped.append((model, output))
        else:
            todo.append((model, output))
    console = Console(stderr=False)
    for model, output in skipped:
        console.print(f"{model}: {output} is current, skipped (--force recomputes)")
    done = []
    with (
        cluster.connect(args.cluster, args.workers, memory) as client,
        _progress(not args.quiet) as bar,
    ):
        models = bar.add_task("models", total=len(todo)) if batch else None
        for model, output in todo:
            points = bar.add_task(f"{os.path.basename(model)}", total=None)

            def advance(count, points=points):
                bar.advance(points, count)

            def total(count, points=points):
                bar.update(points, total=count)

            try:
                asset, write = _one(args, model, output, memory, client, advance, total)
            except PrtarError as exc:
                if not batch:
                    raise
                failed.append((model, exc.problem if exc.path == model else str(exc)))
            except Exception as exc:  # a bug on one model: reported by name, the rest go on
                if not batch:
                    raise
                failed.append((model, f"{type(exc).__name__}: {exc} (a bug: please report it)"))
            else:
                done.append((model, output, asset, write))
            bar.remove_task(points)
            if models is not None:
                bar.advance(models)
    for _model, output, asset, write in done:
        _summary(console, args, output, asset, write)
        _missed_target(args, output, asset)
    for model, problem in failed:
        print(f"prtar precompute: {model}: {problem}", file=sys.stderr)
    if batch:
        console.print(
            f"{len(done)} computed, {len(skipped)} current (skipped), {len(failed)} failed"
        )
    return 2 if failed else 0


def _missed_target(args, output, asset) -> None:
    """Warn (one line) where the PCA chose K by the error target and still misses it: the
    asset is then less exact than asked, which the summary's RMS alone does not flag."""
    info = asset.info
    target, rms = info.get("error_target_rad"), info.get("rms_error_rad")
    if args.components is not None or target is None or rms is None or not rms > target:
        return
    warn(
        f"the PCA misses its error target: RMS {rms:.4g} rad against {target:g} rad with "
        f"K = {asset.components} (a larger --error-target, or --components to "
        "choose K)",
        output,
    )


def _summary(console, args, output, asset, write) -> None:
    info, times = asset.info, asset.info["timings_s"]
    table = Table(title=f"prtar precompute → {output}", show_header=False)
    table.add_row("vertices", f"{len(asset.vertices):,} ({len(asset.faces):,} triangles)")
    lo, hi = asset.vertices.min(axis=0), asset.vertices.max(axis=0)
    table.add_row("size", " × ".join(f"{v:.3g}" for v in hi - lo) + " m (x × y × z)")
    table.add_row("directions", f"{asset.directions.shape[0]:,} (R = {asset.resolution})")
    table.add_row("rays cast", f"{info['rays']:,} of {info['directions_total']:,} directions")
    table.add_row(
        "K",
        f"{asset.components}"
        + (" (forced)" if args.components is not None else f" (target {args.error_target} rad)"),
    )
    table.add_row(
        "error",
        f"RMS {info['rms_error_rad']:.4f} rad, sign flips {100 * info['sign_flips']:.2f} %, "
        f"coefficients {info['coefficient_dtype']}",
    )
    if len(asset.floor_points):
        gy, gx = asset.floor_shape
        table.add_row(
            "floor",
            f"{gy}×{gx} points, exact occlusion ({len(asset.floor_runs):,} runs of blocked "
            "directions)",
        )
    where = (
        f"{info['workers']} Dask workers"
        if "workers" in info
        else ("out of core, " + f"{info['chunk_files']} chunk files")
        if info["out_of_core"]
        else "in memory"
    )
    table.add_row("ran", f"{where}; SSDF rows {info['ssdf_dtype']}")
    table.add_row(
        "time (s)",
        f"rays {times['rays']:.2f} (Embree {times['embree']:.2f}) / SSDF "
        f"{times['ssdf']:.2f} (worker threads, overlapping the rays) / PCA {times['pca']:.2f} / "
        f"write {write:.2f}; total {times['wall'] + write:.2f}",
    )
    table.add_row(
        "CPU (s)",
        f"rays {times['rays_cpu']:.2f} / SSDF {times['ssdf_cpu']:.2f} / PCA {times['pca_cpu']:.2f}",
    )
    console.print(table)
