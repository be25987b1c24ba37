"""``prtar board``: write a ChArUco board or a single marker to print, at true scale."""

from __future__ import annotations

from prtar.cli._common import add_command, declare_outputs, finite, parse_marker

#: A side longer than this (pixels) is refused: 30,000 px is 2.5 m at 300 dpi, more than
#: any printer takes, and a mistaken size in metres (100 for 0.1) would need gigabytes.
MAX_SIDE_PX = 30000
#: Printers and PDF viewers that honour a resolution go up to here (dots per inch).
MAX_DPI = 4800.0


def register(sub) -> None:
    p = add_command(
        sub,
        "board",
        "write a ChArUco calibration board or a marker (PNG or PDF) to print",
        "Write a ChArUco calibration board (--board) or a single marker (--marker) as a "
        "PNG that carries its DPI (pHYs) or a PDF whose page is the board's true size, with "
        "a caption naming the dictionary, ids and printed size. Print at 100 % scale (no "
        "'fit to page') and measure the printed square to check.",
    )
    p.add_argument("-o", "--output", required=True, help="output file (.png or .pdf)")
    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--board",
        default="charuco:7x5,0.04,0.03,4x4_50",
        help="charuco:COLSxROWS,SQUARE,MARKER,DICT (metres)",
    )
    g.add_argument("--marker", help="a single marker DICT:ID:SIZE instead (e.g. 4x4_50:0:0.15)")
    p.add_argument("--dpi", type=float, default=300.0, help="print resolution (dots per inch)")
    declare_outputs(p, output="board")
    p.set_defaults(func=run)


def _pixels(metres: float, ppm: float, what: str) -> int:
    """Whole pixels for a length in metres, PrtarError beyond :data:`MAX_SIDE_PX`."""
    from prtar.errors import PrtarError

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


def render_board(args):
    """The image to print ((h, w) uint8, white margins) and its caption."""
    import numpy as np

    from prtar.ar import calibration, markers

    dpi = finite(args.dpi, "--dpi", 0.0, MAX_DPI)
    ppm = dpi / 0.0254
    if args.marker:
        t = parse_marker(args.marker)
        if t.grid is None:
            px = _pixels(t.size, ppm, "the marker")
            img = markers.marker_image(t.dictionary, t.marker_id, px)
            img = np.pad(img, max(px // 4, 8), constant_values=255)  # white quiet zone
            caption = (
                f"{t.dictionary} id {t.marker_id}: black square {t.size * 1000:g} mm at {dpi:g} dpi"
            )
        else:
            c, r = t.grid
            # whole pixels per marker and per gap, so OpenCV's layout fits exactly
            m = _pixels(t.size, ppm, "a grid marker")
            gap = int(round(t.separation * ppm))
            w, h = c * m + (c - 1) * gap, r * m + (r - 1) * gap
            _pixels(max(w, h) / ppm, ppm, "the grid")
            img = np.pad(t.board().generateImage((w, h)), 40, constant_values=255)
            caption = (
                f"{t.dictionary} grid {c}x{r}, ids {t.ids[0]}-{t.ids[-1]}: markers "
                f"{t.size * 1000:g} mm, gaps {t.separation * 1000:g} mm at {dpi:g} dpi"
            )
    else:
        spec = calibration.parse_board(args.board)
        square = _pixels(spec.square, ppm, "a board square")
        _pixels(max(spec.cols, spec.rows) * square / ppm, ppm, "the board")
        img = calibration.board_image(spec, ppm)
        caption = (
            f"ChArUco {spec.cols}x{spec.rows} {spec.dictionary}: squares "
            f"{spec.square * 1000:g} mm, markers {spec.marker * 1000:g} mm at {dpi:g} dpi"
        )
    return img, caption + " - print at 100 %, measure to check", dpi


def with_caption(img, caption: str):
    """``img`` with a white band below holding ``caption`` (OpenCV's Hershey font, sized to
    the image width); the band keeps clear of the board's quiet zone."""
    import cv2
    import numpy as np

    h, w = img.shape
    font = cv2.FONT_HERSHEY_SIMPLEX
    (tw, th), _ = cv2.getTextSize(caption, font, 1.0, 1)
    scale = max(0.3, min(2.0, 0.9 * w / tw))
    (tw, th), base = cv2.getTextSize(caption, font, scale, 1)
    band = np.full((th + base + 2 * max(8, th // 2), w), 255, np.uint8)
    x = max(0, (w - tw) // 2)
    cv2.putText(
        band,
        caption,
        (x, band.shape[0] - base - max(8, th // 2)),
        font,
        scale,
        0,
        1,
        cv2.LINE_AA,
    )
    return np.vstack([img, band])


def write_print_file(path, img, caption: str, dpi: float) -> None:
    """PNG with pHYs (its DPI) and a Description text chunk, or a PDF whose page is the
    image's true size at ``dpi`` (Pillow's writers); atomic."""
    from pathlib import Path

    from PIL import Image, PngImagePlugin

    from prtar.fileio import atomic_path

    page = Image.fromarray(img, mode="L")
    with atomic_path(path) as tmp:
        if Path(path).suffix.lower() == ".pdf":
            page.save(tmp, "PDF", resolution=dpi, title=caption)
        else:
            info = PngImagePlugin.PngInfo()
            info.add_text("Description", caption)
            page.save(tmp, "PNG", dpi=(dpi, dpi), pnginfo=info)


def run(args) -> int:
    img, caption, dpi = render_board(args)
    img = with_caption(img, caption)
    write_print_file(args.output, img, caption, dpi)
    h, w = img.shape
    print(
        f"wrote {args.output}: {caption} ({w}×{h} px = {w / dpi * 25.4:.0f}×"
        f"{h / dpi * 25.4:.0f} mm)"
    )
    return 0
