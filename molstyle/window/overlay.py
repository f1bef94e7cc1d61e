"""Text over the picture: the picked atom's label and the key list (H).

Drawn like the error strip (banner.py): Pillow's built-in font into a small
texture, made again only when the text changes, put on screen by the renderer's
own present pass, so no font file and no extra shader. Boxes are opaque, so a
test can find them by their colour.
"""
from typing import Optional, Sequence, Tuple

import moderngl
import numpy as np
from PIL import Image, ImageDraw, ImageFont

LABEL_INK, LABEL_PAPER = (255, 255, 255), (24, 24, 48)
HELP_INK, HELP_PAPER = (235, 235, 235), (16, 40, 32)
FONT_SIZE, LINE_HEIGHT, PAD, MARGIN, GAP = 12, 15, 6, 8, 14   # in the font's pixels

TOP_LEFT, TOP_RIGHT, CENTER = "top-left", "top-right", "center"


def _font():
    try:
        return ImageFont.load_default(FONT_SIZE)   # Pillow >= 10.1 (FreeType)
    except TypeError:
        return ImageFont.load_default()


def text_box(lines: Sequence, scale: int, ink, paper, max_width_px: int) -> np.ndarray:
    """(H, W, 3) uint8, top row first: the lines on an opaque box, cut to fit the width.
    A line is a string, or a tuple of cells set in aligned columns (the font is proportional)."""
    font = _font()
    measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    rows = [(line,) if isinstance(line, str) else tuple(line) for line in lines] or [("",)]
    columns = max(len(row) for row in rows)
    widths = [max((measure.textlength(row[i], font=font) for row in rows if len(row) > i and len(row) > 1),
                  default=0) for i in range(columns)]
    starts = [PAD + sum(widths[:i]) + GAP * i for i in range(columns)]
    limit = max(1, max_width_px // scale - PAD)
    natural = max(starts[len(row) - 1] + measure.textlength(row[-1], font=font) for row in rows) + PAD
    image = Image.new("RGB", (int(min(natural, limit + PAD)), 2 * PAD + LINE_HEIGHT * len(rows)), paper)
    draw = ImageDraw.Draw(image)
    for i, row in enumerate(rows):
        for start, cell in zip(starts, row):
            draw.text((start, PAD + LINE_HEIGHT * i), _fit(measure, font, cell, limit - start), fill=ink, font=font)
    if scale > 1:
        image = image.resize((image.width * scale, image.height * scale), Image.NEAREST)
    return np.asarray(image)


def _fit(measure, font, line: str, limit: float) -> str:
    while line and measure.textlength(line, font=font) > limit:
        line = line[:-2] + "\u2026" if len(line) > 1 else ""
    return line


def placement(anchor: str, box: Tuple[int, int], fb_size: Tuple[int, int], margin: int):
    """The GL viewport (x, y from the bottom, w, h) for a box of (w, h) at `anchor`."""
    w, h = box
    if anchor == CENTER:   # taller than the window: its top shows, the rest is cut
        return (max(0, (fb_size[0] - w) // 2), (fb_size[1] - h) // 2 if h <= fb_size[1] else fb_size[1] - h, w, h)
    x = margin if anchor == TOP_LEFT else max(0, fb_size[0] - margin - w)
    return (x, max(0, fb_size[1] - margin - h), w, h)


class TextOverlay:
    """One box of text at one anchor; its texture is kept while the text stays."""

    def __init__(self, ctx: moderngl.Context, anchor: str, ink, paper):
        self.ctx, self.anchor, self.ink, self.paper = ctx, anchor, ink, paper
        self._texture: Optional[moderngl.Texture] = None
        self._key = None
        self.viewport = None   # where it was last drawn (GL coordinates), for tests

    def draw(self, renderer, screen: moderngl.Framebuffer, fb_size: Tuple[int, int],
             lines: Sequence[str], pixel_ratio: float) -> None:
        scale = max(1, int(round(pixel_ratio)))
        key = (tuple(lines), fb_size, scale)
        if key != self._key:
            self.release()
            image = text_box(lines, scale, self.ink, self.paper, fb_size[0] - 2 * MARGIN * scale)
            self._texture = self.ctx.texture((image.shape[1], image.shape[0]), 3,
                                             np.ascontiguousarray(image[::-1]).tobytes())
            self._texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._key = key
        self.viewport = placement(self.anchor, self._texture.size, fb_size, int(MARGIN * pixel_ratio))
        renderer.present(self._texture, screen, viewport=self.viewport)

    def release(self) -> None:
        if self._texture is not None:
            self._texture.release()
            self._texture = None
            self._key = None


class TextOverlays:
    """The window's two boxes: the picked atom's label (top right) and the key list (centre)."""

    def __init__(self, ctx: moderngl.Context):
        self.label = TextOverlay(ctx, TOP_RIGHT, LABEL_INK, LABEL_PAPER)
        self.help = TextOverlay(ctx, CENTER, HELP_INK, HELP_PAPER)

    def draw(self, renderer, screen, fb_size, pixel_ratio: float, label: Optional[str], keys=None) -> None:
        """`keys`: (input, action) pairs to list, or None for no list."""
        if label:
            self.label.draw(renderer, screen, fb_size, [label], pixel_ratio)
        if keys is not None:
            self.help.draw(renderer, screen, fb_size,
                           ["Keys and mouse (H or Esc closes this)", "", *keys], pixel_ratio)

    def release(self) -> None:
        self.label.release()
        self.help.release()
