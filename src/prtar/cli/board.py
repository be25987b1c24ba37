"""``prtar board``: write a ChArUco board or a single marker to print."""

from __future__ import annotations

from prtar.cli._common import add_command, declare_outputs


def register(sub) -> None:
    p = add_command(
        sub,
        "board",
        "write a ChArUco calibration board or a marker (PNG) to print",
        "Write a ChArUco calibration board (--board) or a single marker (--marker) as a "
        "PNG at --dpi. Print it at 100 % scale and measure the printed square to check.",
    )
    p.add_argument("-o", "--output", required=True, help="output PNG")
    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--board",
        default="charuco:7x5,0.04,0.03,4x4_50",
        help="charuco:COLSxROWS,SQUARE,MARKER,DICT (metres)",
    )
    g.add_argument("--marker", help="a single marker DICT:ID:SIZE instead (e.g. 4x4_50:0:0.15)")
    p.add_argument("--dpi", type=float, default=300.0, help="print resolution")
    declare_outputs(p, output="board")
    p.set_defaults(func=run)


def run(args) -> int:
    import numpy as np

    from prtar.ar import calibration, markers, video

    ppm = args.dpi / 0.0254
    if args.marker:
        t = markers.parse_target(args.marker)
        if t.grid is None:
            px = int(round(t.size * ppm))
            img = markers.marker_image(t.dictionary, t.marker_id, px)
            img = np.pad(img, max(px // 4, 8), constant_values=255)  # white quiet zone
            what = f"marker {t.spec()}: {px} px = {t.size * 1000:g} mm at {args.dpi:g} dpi"
        else:
            c, r = t.grid
            # whole pixels per marker and per gap, so OpenCV's layout fits exactly
            m, gap = int(round(t.size * ppm)), int(round(t.separation * ppm))
            w, h = c * m + (c - 1) * gap, r * m + (r - 1) * gap
            img = np.pad(t.board().generateImage((w, h)), 40, constant_values=255)
            what = f"grid board {t.spec()} at {args.dpi:g} dpi"
    else:
        spec = calibration.parse_board(args.board)
        img = calibration.board_image(spec, ppm)
        what = f"board {spec.spec()} at {args.dpi:g} dpi"
    video.write_image(args.output, np.repeat(img[..., None], 3, axis=2))
    print(f"wrote {args.output}: {what} ({img.shape[1]}×{img.shape[0]} px)")
    return 0
