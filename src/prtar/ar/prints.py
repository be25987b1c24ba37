"""Pages to print: a pattern (ChArUco board, marker, marker grid) laid out on real paper.

A page is the paper's true size (A4, US Letter or any ``WxHmm``) with a :data:`MARGIN_MM`
margin on every side, which clears the unprintable edge of office printers. The pattern sits
inside it, turned a quarter turn where that fits better (a pattern is the same physical
object either way round), and shrunk when it cannot fit at the size asked. Below it a caption
in small print says what the pattern is and how to print it.

Two writers: :func:`write_pdf`, a one-page PDF whose MediaBox is the paper in points
(1 pt = 1/72 in) and whose image is placed at the pattern's exact size in points (so pixel
rounding never changes the printed size), its caption as text; and :func:`page_raster`, the
whole page as pixels at a DPI (for a PNG that carries it).
"""

from __future__ import annotations

import math
import re
import zlib
from dataclasses import dataclass

import cv2
import numpy as np

from prtar.errors import PrtarError

#: Margin on every side of the page, millimetres. Office printers leave 3-6 mm unprinted at
#: an edge; 10 mm clears them all, and the white paper there is the pattern's quiet zone.
MARGIN_MM = 10.0
#: Height kept at the bottom of the printable area for the caption, millimetres.
CAPTION_MM = 9.0
#: Caption font size, points (small print); lowered to fit a narrow page.
CAPTION_PT = 7.0
#: Paper sides accepted for ``WxHmm``, millimetres (a business card to an A0 roll).
PAPER_RANGE_MM = (50.0, 1200.0)
#: Named papers, (width, height) in millimetres, portrait.
PAPERS = {"a4": (210.0, 297.0), "letter": (215.9, 279.4)}

POINTS_PER_MM = 72.0 / 25.4


@dataclass(frozen=True)
class Paper:
    """A sheet: its name as printed in the caption and its portrait size in millimetres."""

    name: str
    width_mm: float
    height_mm: float

    @property
    def printable_mm(self) -> tuple[float, float]:
        """Width and height left for the pattern inside the margin and above the caption."""
        return self.width_mm - 2 * MARGIN_MM, self.height_mm - 2 * MARGIN_MM - CAPTION_MM


def parse_paper(text: str) -> Paper:
    """``a4``, ``letter`` or ``WxHmm`` (e.g. ``200x250mm``); PrtarError otherwise."""
    key = str(text).strip().lower()
    if key in PAPERS:
        return Paper("A4" if key == "a4" else "US Letter", *PAPERS[key])
    m = re.fullmatch(r"([0-9]+(?:\.[0-9]*)?)\s*x\s*([0-9]+(?:\.[0-9]*)?)\s*mm", key)
    if not m:
        raise PrtarError(f"bad --paper {text!r}: expected a4, letter or WxHmm (e.g. 200x250mm)")
    w, h = float(m.group(1)), float(m.group(2))
    low, high = PAPER_RANGE_MM
    if not (low <= w <= high and low <= h <= high):
        raise PrtarError(
            f"bad --paper {text!r}: each side must be {low:g}-{high:g} mm, got {w:g} x {h:g} mm"
        )
    w, h = min(w, h), max(w, h)  # pages are portrait; a pattern turns to fit instead
    return Paper(f"{w:g} x {h:g} mm paper", w, h)


@dataclass(frozen=True)
class Placement:
    """Where the pattern goes: ``scale`` (≤ 1) applied to its size, whether it is turned a
    quarter turn, and its printed width and height on the page in millimetres."""

    scale: float
    turned: bool
    width_mm: float
    height_mm: float


def fit(paper: Paper, width_mm: float, height_mm: float) -> Placement:
    """Place a ``width_mm`` × ``height_mm`` pattern in the paper's printable area: as asked
    when it fits either way round (unturned first), else shrunk by the larger of the two
    orientations' scales."""
    aw, ah = paper.printable_mm
    options = []
    for turned in (False, True):
        w, h = (height_mm, width_mm) if turned else (width_mm, height_mm)
        options.append((min(1.0, aw / w, ah / h), turned))
    best = max(options, key=lambda o: (o[0], not o[1]))
    scale, turned = best
    w, h = (height_mm, width_mm) if turned else (width_mm, height_mm)
    return Placement(scale, turned, w * scale, h * scale)


def shrunk(size_m: float, scale: float) -> float:
    """``size_m × scale`` rounded down to a tenth of a millimetre (a size one can measure)."""
    return math.floor(size_m * scale * 1e4 + 1e-6) / 1e4


def caption_lines(what: str, printed: str, paper: Paper) -> list[str]:
    """The caption: what the pattern is, its printed size, and how to print it."""
    sheet = paper.name
    if paper.name.upper() in ("A4", "US LETTER"):
        sheet += f" ({paper.width_mm:g} x {paper.height_mm:g} mm)"
    return [
        f"{what}; printed {printed}",
        f"Print at 100 % (actual size), no fit-to-page, on {sheet}. Measure it to check.",
    ]


def _origin_mm(paper: Paper, place: Placement) -> tuple[float, float]:
    """The pattern's top-left corner from the page's top-left, millimetres: centred across,
    centred down the space above the caption."""
    aw, ah = paper.printable_mm
    return MARGIN_MM + (aw - place.width_mm) / 2, MARGIN_MM + (ah - place.height_mm) / 2


def _caption_size(paper: Paper, lines: list[str]) -> float:
    """Font size (points) at which the longest line fits across the printable width, at most
    :data:`CAPTION_PT`; Helvetica's characters average under 0.56 em."""
    width_pt = (paper.width_mm - 2 * MARGIN_MM) * POINTS_PER_MM
    longest = max(len(line) for line in lines)
    return min(CAPTION_PT, width_pt / (0.56 * longest))


def _pdf_text(text: str) -> str:
    """A PDF literal string (parentheses and backslashes escaped, Latin-1 only)."""
    text = text.encode("latin-1", "replace").decode("latin-1")
    return "(" + text.replace("\\", "\\\\").replace("(", "\\(").replace(")", "\\)") + ")"


def pdf_bytes(paper: Paper, place: Placement, image: np.ndarray, lines: list[str]) -> bytes:
    """A one-page PDF: MediaBox the paper in points, ``image`` ((h, w) uint8, already turned
    as ``place`` says) drawn at ``place``'s size, ``lines`` in Helvetica below it."""
    if image.ndim != 2 or image.dtype != np.uint8:
        raise ValueError(f"image must be (h, w) uint8, got {image.shape} {image.dtype}")
    page_w, page_h = paper.width_mm * POINTS_PER_MM, paper.height_mm * POINTS_PER_MM
    x_mm, y_mm = _origin_mm(paper, place)
    w_pt, h_pt = place.width_mm * POINTS_PER_MM, place.height_mm * POINTS_PER_MM
    x_pt = x_mm * POINTS_PER_MM
    y_pt = page_h - y_mm * POINTS_PER_MM - h_pt  # PDF's y runs up from the bottom
    size = _caption_size(paper, lines)
    text_y = (MARGIN_MM + CAPTION_MM - 2.0) * POINTS_PER_MM
    content = [f"q {w_pt:.4f} 0 0 {h_pt:.4f} {x_pt:.4f} {y_pt:.4f} cm /Im0 Do Q"]
    content.append(f"BT /F1 {size:.2f} Tf {size * 1.3:.2f} TL {x_pt:.4f} {text_y:.4f} Td")
    content.extend(f"{_pdf_text(line)} Tj T*" for line in lines)
    content.append("ET")
    stream = "\n".join(content).encode("latin-1")
    h, w = image.shape
    pixels = zlib.compress(np.ascontiguousarray(image).tobytes(), 9)
    objects = [
        b"<< /Type /Catalog /Pages 2 0 R >>",
        b"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
        (
            f"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 {page_w:.2f} {page_h:.2f}] "
            "/Resources << /XObject << /Im0 4 0 R >> /Font << /F1 5 0 R >> >> "
            "/Contents 6 0 R >>"
        ).encode(),
        (
            f"<< /Type /XObject /Subtype /Image /Width {w} /Height {h} /ColorSpace /DeviceGray "
            f"/BitsPerComponent 8 /Filter /FlateDecode /Length {len(pixels)} >>\nstream\n"
        ).encode()
        + pixels
        + b"\nendstream",
        b"<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>",
        f"<< /Length {len(stream)} >>\nstream\n".encode() + stream + b"\nendstream",
        f"<< /Title {_pdf_text(lines[0])} /Creator (prtar board) >>".encode("latin-1"),
    ]
    out = bytearray(b"%PDF-1.4\n%\xe2\xe3\xcf\xd3\n")
    offsets = []
    for i, body in enumerate(objects, start=1):
        offsets.append(len(out))
        out += f"{i} 0 obj\n".encode() + body + b"\nendobj\n"
    xref = len(out)
    out += f"xref\n0 {len(objects) + 1}\n0000000000 65535 f \n".encode()
    out += b"".join(f"{o:010d} 00000 n \n".encode() for o in offsets)
    out += (
        f"trailer\n<< /Size {len(objects) + 1} /Root 1 0 R /Info 7 0 R >>\n"
        f"startxref\n{xref}\n%%EOF\n"
    ).encode()
    return bytes(out)


def page_raster(
    paper: Paper, place: Placement, image: np.ndarray, lines: list[str], dpi: float
) -> np.ndarray:
    """The whole page at ``dpi``: (h, w) uint8, ``image`` resized to ``place``'s size in
    whole pixels, the caption in OpenCV's Hershey font below it."""
    px = dpi / 25.4
    page = np.full((round(paper.height_mm * px), round(paper.width_mm * px)), 255, np.uint8)
    x_mm, y_mm = _origin_mm(paper, place)
    w, h = round(place.width_mm * px), round(place.height_mm * px)
    x, y = round(x_mm * px), round(y_mm * px)
    if image.shape != (h, w):
        image = cv2.resize(image, (w, h), interpolation=cv2.INTER_NEAREST)
    page[y : y + h, x : x + w] = image
    font = cv2.FONT_HERSHEY_SIMPLEX
    size_px = _caption_size(paper, lines) / 72.0 * dpi  # the font's cap height in pixels
    scale = size_px / cv2.getTextSize("H", font, 1.0, 1)[0][1] * 0.72
    thick = max(1, round(size_px / 12))
    base = round((paper.height_mm - MARGIN_MM - CAPTION_MM + 2.0) * px)
    for i, line in enumerate(lines):
        ty = base + round(i * size_px * 1.3)
        cv2.putText(page, line, (round(MARGIN_MM * px), ty), font, scale, 0, thick, cv2.LINE_AA)
    return page
