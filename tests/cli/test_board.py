"""``prtar board``: pages of real paper at true scale, with their DPI and a caption.

The PDF checks read the file itself: the page's MediaBox, the image's placement (the ``cm``
matrix before ``/Im0 Do``), the image's own pixels (decoded from its stream, the pattern's
ink measured there) and the caption's text, and compare them with the paper's size in
points (1 pt = 1/72 in) and with the size the caption states.
"""

import re
import zlib

import numpy as np
import pytest
from PIL import Image

from prtar.ar import markers
from prtar.cli import main

MM = 72 / 25.4  # points per millimetre
#: reference: ISO 216 A4 is 210 × 297 mm, US Letter 8.5 × 11 in, in points
PAPER_PT = {"a4": (595.28, 841.89), "letter": (612.0, 792.0)}


def read_pdf(path):
    """MediaBox (w, h) pt, placement (x, y, w, h) pt, the image (h, w) uint8, the text."""
    data = path.read_bytes()
    box = re.search(rb"/MediaBox \[ *0 0 ([\d.]+) ([\d.]+) *\]", data)
    w, h = (int(v) for v in re.search(rb"/Width (\d+) /Height (\d+)", data).groups())
    streams = re.findall(rb"/Length (\d+) >>\nstream\n", data)
    chunks = []
    for m in re.finditer(rb"/Length (\d+)[^\n]*>>\nstream\n", data):
        start = m.end()
        chunks.append(data[start : start + int(m.group(1))])
    assert len(chunks) == len(streams) == 2
    image = np.frombuffer(zlib.decompress(chunks[0]), np.uint8).reshape(h, w)
    content = chunks[1].decode("latin-1")
    a, _, _, d, e, f = (
        float(v) for v in re.search(r"q ([-\d. ]+) cm /Im0 Do Q", content).group(1).split()
    )
    text = " ".join(re.findall(r"\((.*?)\) Tj", content))
    return (float(box.group(1)), float(box.group(2))), (e, f, a, d), image, text


def ink_mm(image, placement):
    """The printed width and height (mm) of the image's black pixels."""
    rows = np.flatnonzero((image < 128).any(axis=1))
    cols = np.flatnonzero((image < 128).any(axis=0))
    _, _, w_pt, h_pt = placement
    h, w = image.shape
    return (
        (cols[-1] - cols[0] + 1) * w_pt / w / MM,
        (rows[-1] - rows[0] + 1) * h_pt / h / MM,
    )


def inside_margins(media, placement, margin_mm=10.0):
    x, y, w, h = placement
    return (
        x >= margin_mm * MM - 1e-6
        and y >= margin_mm * MM - 1e-6
        and x + w <= media[0] - margin_mm * MM + 1e-6
        and y + h <= media[1] - margin_mm * MM + 1e-6
    )


@pytest.mark.parametrize("paper", ["a4", "letter"])
def test_board_pdf_is_the_paper_and_the_caption_is_the_print(tmp_path, paper):
    out = tmp_path / "board.pdf"
    assert main(["board", "-o", str(out), "--paper", paper, "--dpi", "150"]) == 0
    media, place, image, text = read_pdf(out)
    assert media == pytest.approx(PAPER_PT[paper], abs=0.01)
    assert inside_margins(media, place)
    assert "print at 100 %" in text.lower() and "no fit-to-page" in text
    assert ("A4" if paper == "a4" else "US Letter") in text
    assert "4x4_50" in text and "ids 0-16" in text
    # the caption's printed size is the ink measured in the PDF (either way round)
    w, h = (float(v) for v in re.search(r"printed ([\d.]+) x ([\d.]+) mm", text).groups())
    assert sorted(ink_mm(image, place)) == pytest.approx(sorted((w, h)), abs=0.3)
    # and one square (the image's side over 7 or 5 squares) is the caption's square
    square = float(re.search(r"squares ([\d.]+) mm", text).group(1))
    assert max(ink_mm(image, place)) / 7 == pytest.approx(square, abs=0.05)
    # the pattern is the board: its markers are found in the PDF's own pixels
    _, ids = markers.detect(np.pad(image, 40, constant_values=255), markers.make_detector("4x4_50"))
    assert sorted(ids) == list(range(17))


@pytest.mark.parametrize("paper", ["a4", "letter"])
def test_marker_pdf_is_the_paper_and_the_marker_its_size(tmp_path, paper):
    out = tmp_path / "marker.pdf"
    args = ["board", "-o", str(out), "--marker", "4x4_50:3:0.15", "--paper", paper]
    assert main(args) == 0
    media, place, image, text = read_pdf(out)
    assert media == pytest.approx(PAPER_PT[paper], abs=0.01)
    assert inside_margins(media, place)
    assert "id 3" in text and "150 mm" in text
    assert ink_mm(image, place) == pytest.approx((150, 150), abs=0.1)
    _, ids = markers.detect(np.pad(image, 60, constant_values=255), markers.make_detector("4x4_50"))
    assert list(ids) == [3]


def test_a_pattern_too_large_is_shrunk_to_fit_and_says_so(tmp_path, capsys):
    out = tmp_path / "big.pdf"
    assert main(["board", "-o", str(out), "--marker", "4x4_50:0:0.25", "--dpi", "100"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not fit A4" in err[0] and "4x4_50:0:0.19" in err[0]
    media, place, image, text = read_pdf(out)
    assert inside_margins(media, place)
    stated = float(re.search(r"black square ([\d.]+) mm", text).group(1))
    assert stated == pytest.approx(190)  # A4's 210 mm less two 10 mm margins
    assert ink_mm(image, place) == pytest.approx((stated, stated), abs=0.3)


def test_custom_paper(tmp_path):
    out = tmp_path / "b.pdf"
    assert main(["board", "-o", str(out), "--paper", "300x200mm", "--dpi", "100"]) == 0
    media, place, _, text = read_pdf(out)
    assert media == pytest.approx((200 * MM, 300 * MM), abs=0.01)  # portrait
    assert inside_margins(media, place) and "200 x 300 mm paper" in text


def test_png_is_the_page_with_its_dpi_and_a_caption(tmp_path):
    out = tmp_path / "marker.png"
    args = ["board", "-o", str(out), "--marker", "4x4_50:7:0.05", "--dpi", "200"]
    assert main(args + ["--paper", "letter"]) == 0
    im = Image.open(out)
    assert im.info["dpi"] == pytest.approx((200, 200), abs=0.01)  # pHYs, pixels per metre
    # reference: US Letter at 200 dpi is 1700 × 2200 px
    assert im.size == (1700, 2200)
    assert "4x4_50, id 7" in im.info["Description"] and "50 mm" in im.info["Description"]
    grey = np.asarray(im)
    _, ids = markers.detect(grey, markers.make_detector("4x4_50"))
    assert list(ids) == [7]
    # reference: 0.05 m at 200 dpi = 393.7 px; the marker's black square measured in the page
    # (above the caption, which is the only other ink)
    top = grey[: 2200 - round(19 / 25.4 * 200)]
    rows = np.flatnonzero((top < 128).any(axis=1))
    cols = np.flatnonzero((top < 128).any(axis=0))
    assert cols[-1] - cols[0] + 1 == 394 and rows[-1] - rows[0] + 1 == 394
