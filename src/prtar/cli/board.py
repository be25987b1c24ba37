"""``prtar board``: write a ChArUco board or a single marker to print, at true scale, on a
page of real paper (:mod:`prtar.ar.prints`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, PngImagePlugin

from prtar.ar import calibration, markers, prints
from prtar.cli._common import finite
from prtar.cli._load import parse_marker
from prtar.errors import PrtarError, warn
from prtar.fileio import atomic_path

#: A side longer than this (pixels) is refused: 30,000 px is 2.5 m at 300 dpi, more than
#: any printer takes, and a mistaken size in metres (100 for 0.1) would need gigabytes.
MAX_SIDE_PX = 30000
#: Printers and PDF viewers that honour a resolution go up to here (dots per inch).
MAX_DPI = 4800.0


def _pixels(metres: float, ppm: float, what: str) -> int:
    """Whole pixels for a length in metres, PrtarError beyond :data:`MAX_SIDE_PX`."""
    px = metres * ppm
    if px > MAX_SIDE_PX:
        raise PrtarError(
            f"{what} of {metres:g} m is {px:,.0f} px at this --dpi, more than {MAX_SIDE_PX:,} "
            "a side: is the size in metres? (lower it or --dpi)"
        )
    px = int(round(px))
    if px < 8:
        raise PrtarError(f"{what} of {metres:g} m is only {px} px at this --dpi: raise --dpi")
    return px


def _mm(metres: float) -> str:
    return f"{metres * 1000:.4g} mm"


def render_board(args):
    """The pattern to print and its page: ``(paper, placement, image, caption lines, dpi)``,
    ``image`` (h, w) uint8 already turned as the placement says. A pattern that cannot fit
    the paper's printable area is shrunk (to a tenth of a millimetre) with a warning that
    names the size it has."""
    dpi = finite(args.dpi, "--dpi", 0.0, MAX_DPI)
    ppm = dpi / 0.0254
    paper = prints.parse_paper(args.paper)
    if not str(args.output).lower().endswith(".pdf"):  # a PNG holds the whole page's pixels
        _pixels(max(paper.width_mm, paper.height_mm) / 1000, ppm, f"the {paper.name} page")
    margin = f"{paper.name} inside its {prints.MARGIN_MM:g} mm margins"
    if args.marker:
        t = parse_marker(args.marker)
        if t.grid is None:
            _pixels(t.size, ppm, "the marker")  # a size in the wrong unit, before any fit
            place = prints.fit(paper, t.size * 1000, t.size * 1000)
            if place.scale < 1:
                size = prints.shrunk(t.size, place.scale)
                warn(
                    f"a {_mm(t.size)} marker does not fit {margin}: printed at {_mm(size)} "
                    f"(the scene's marker is then {t.dictionary}:{t.marker_id}:{size:g})"
                )
                t = markers.MarkerTarget(t.dictionary, t.marker_id, size)
            px = _pixels(t.size, ppm, "the marker")
            img = markers.marker_image(t.dictionary, t.marker_id, px)
            what = f"ArUco marker, dictionary {t.dictionary}, id {t.marker_id}"
            printed = f"black square {_mm(t.size)} a side"
            size_mm = (t.size * 1000, t.size * 1000)
        else:
            c, r = t.grid

            def extent(t):
                return c * t.size + (c - 1) * t.separation, r * t.size + (r - 1) * t.separation

            w_m, h_m = extent(t)
            _pixels(max(w_m, h_m), ppm, "the grid")
            place = prints.fit(paper, w_m * 1000, h_m * 1000)
            if place.scale < 1:
                size = prints.shrunk(t.size, place.scale)
                gap = prints.shrunk(t.separation, place.scale)
                t = markers.MarkerTarget(t.dictionary, t.marker_id, size, t.grid, gap)
                warn(
                    f"the {c}x{r} grid ({w_m * 1000:.4g} x {h_m * 1000:.4g} mm) does not fit "
                    f"{margin}: printed with {_mm(size)} markers and {_mm(gap)} gaps "
                    f"(the scene's marker is then {t.spec()})"
                )
            # whole pixels per marker and per gap, so OpenCV's layout fits exactly
            m = _pixels(t.size, ppm, "a grid marker")
            gap_px = int(round(t.separation * ppm))
            w, h = c * m + (c - 1) * gap_px, r * m + (r - 1) * gap_px
            _pixels(max(w, h) / ppm, ppm, "the grid")
            img = t.board().generateImage((w, h))
            what = (
                f"ArUco grid {c}x{r}, dictionary {t.dictionary}, ids {t.ids[0]}-{t.ids[-1]}"
                f": markers {_mm(t.size)}, gaps {_mm(t.separation)}"
            )
            w_m, h_m = extent(t)
            printed = f"{w_m * 1000:.4g} x {h_m * 1000:.4g} mm"
            size_mm = (w_m * 1000, h_m * 1000)
    else:
        spec = calibration.parse_board(args.board)
        _pixels(max(spec.cols, spec.rows) * spec.square, ppm, "the board")
        place = prints.fit(paper, spec.cols * spec.square * 1000, spec.rows * spec.square * 1000)
        if place.scale < 1:
            square = prints.shrunk(spec.square, place.scale)
            marker = prints.shrunk(spec.marker, place.scale)
            old = spec
            spec = calibration.BoardSpec(spec.cols, spec.rows, square, marker, spec.dictionary)
            warn(
                f"the {old.cols}x{old.rows} board of {_mm(old.square)} squares "
                f"({old.cols * old.square * 1000:.4g} x {old.rows * old.square * 1000:.4g} mm)"
                f" does not fit {margin}: printed with {_mm(square)} squares and "
                f"{_mm(marker)} markers (calibrate with --board {spec.spec()})"
            )
        square = _pixels(spec.square, ppm, "a board square")
        _pixels(max(spec.cols, spec.rows) * square / ppm, ppm, "the board")
        img = calibration.board_image(spec, ppm, margin=0)
        n = len(spec.board().getIds())
        what = (
            f"ChArUco board {spec.cols}x{spec.rows}, dictionary {spec.dictionary}, ids "
            f"0-{n - 1}: squares {_mm(spec.square)}, markers {_mm(spec.marker)}"
        )
        size_mm = (spec.cols * spec.square * 1000, spec.rows * spec.square * 1000)
        printed = f"{size_mm[0]:.4g} x {size_mm[1]:.4g} mm"
    # the (possibly shrunk) pattern placed at its exact size, whatever its pixels round to
    place = prints.fit(paper, *size_mm)
    if place.turned:
        img = np.ascontiguousarray(np.rot90(img))
    return paper, place, img, prints.caption_lines(what, printed, paper), dpi


def write_print_file(path, paper, place, img, lines, dpi: float) -> None:
    """A PDF of the page at the paper's true size, or a PNG of the page at ``dpi`` with pHYs
    and a Description text chunk (the caption); atomic."""
    with atomic_path(path) as tmp:
        if Path(path).suffix.lower() == ".pdf":
            Path(tmp).write_bytes(prints.pdf_bytes(paper, place, img, lines))
        else:
            page = prints.page_raster(paper, place, img, lines, dpi)
            info = PngImagePlugin.PngInfo()
            info.add_text("Description", " ".join(lines))
            Image.fromarray(page, mode="L").save(tmp, "PNG", dpi=(dpi, dpi), pnginfo=info)


def run(args) -> int:
    paper, place, img, lines, dpi = render_board(args)
    write_print_file(args.output, paper, place, img, lines, dpi)
    turned = ", turned a quarter turn" if place.turned else ""
    print(f"wrote {args.output}: {lines[0]}{turned}, on {paper.name} - print at 100 %")
    return 0
