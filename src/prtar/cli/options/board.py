"""``prtar board``'s parser: its options, their defaults and help (the command's run is
:mod:`prtar.cli.board`, which loads only when the command runs)."""

from __future__ import annotations

from prtar.cli._common import FORCE_FILES, add_command, add_force, declare_outputs

#: The default board: 7 × 5 squares of 35 mm (245 × 175 mm) fit A4 and US Letter inside
#: their margins, turned a quarter turn. ``prtar calibrate`` takes the same default.
DEFAULT_BOARD = "charuco:7x5,0.035,0.026,4x4_50"


def register(sub) -> None:
    p = add_command(
        sub,
        "board",
        "write a ChArUco calibration board or a marker (PNG or PDF) to print",
        "Write a ChArUco calibration board (--board) or a single marker (--marker) on a page "
        "of --paper: a PDF whose page is the paper's true size, or a PNG of the page that "
        "carries its DPI (pHYs). The pattern sits inside a 10 mm margin (shrunk, with a "
        "warning, when it cannot fit at the size asked), and a caption in small print names "
        "the dictionary, ids and printed size. Print at 100 % scale (no 'fit to page') and "
        "measure the printed square to check.",
    )
    p.add_argument("-o", "--output", required=True, help="output file (.png or .pdf)")
    g = p.add_mutually_exclusive_group()
    g.add_argument(
        "--board",
        default=DEFAULT_BOARD,
        help="charuco:COLSxROWS,SQUARE,MARKER,DICT (metres)",
    )
    g.add_argument("--marker", help="a single marker DICT:ID:SIZE instead (e.g. 4x4_50:0:0.15)")
    p.add_argument("--paper", default="a4", help="paper: a4, letter or WxHmm (e.g. 200x250mm)")
    p.add_argument("--dpi", type=float, default=300.0, help="print resolution (dots per inch)")
    add_force(p, FORCE_FILES)
    declare_outputs(p, output="board")
