"""``prtar board``: print files at true scale, with their DPI and a caption."""

import re

import numpy as np
import pytest
from PIL import Image

from prtar.ar import markers
from prtar.cli import main


def test_png_carries_its_dpi_and_a_caption(tmp_path):
    out = tmp_path / "marker.png"
    assert main(["board", "-o", str(out), "--marker", "4x4_50:7:0.05", "--dpi", "200"]) == 0
    im = Image.open(out)
    assert im.info["dpi"] == pytest.approx((200, 200), abs=0.01)  # pHYs, pixels per metre
    assert "4x4_50 id 7" in im.info["Description"] and "50 mm" in im.info["Description"]
    # reference: 0.05 m at 200 dpi = 393.7 px; the marker's black square measured in the file
    grey = np.asarray(im)
    _, ids = markers.detect(grey, markers.make_detector("4x4_50"))
    assert list(ids) == [7]
    rows = np.flatnonzero((grey[: grey.shape[1]] < 128).any(axis=1))
    cols = np.flatnonzero((grey[: grey.shape[1]] < 128).any(axis=0))
    assert cols[-1] - cols[0] + 1 == 394 and rows[-1] - rows[0] + 1 == 394


def test_pdf_page_is_the_true_size(tmp_path):
    out = tmp_path / "board.pdf"
    assert main(["board", "-o", str(out), "--dpi", "100"]) == 0
    png = tmp_path / "board.png"
    assert main(["board", "-o", str(png), "--dpi", "100"]) == 0
    w, h = Image.open(png).size
    box = re.search(rb"MediaBox \[ *0 0 ([\d.]+) ([\d.]+) *\]", out.read_bytes())
    # reference: a PDF point is 1/72 inch, so the page is pixels / dpi × 72 points
    assert float(box.group(1)) == pytest.approx(w / 100 * 72, abs=0.01)
    assert float(box.group(2)) == pytest.approx(h / 100 * 72, abs=0.01)
