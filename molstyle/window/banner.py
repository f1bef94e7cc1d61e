"""The stylesheet error on screen: a dark red strip along the window's bottom edge.

Text is drawn by Pillow's built-in bitmap font into a small texture, made again
only when the message changes, and put on screen by the renderer's own present
pass (as the FPS meter is), so it needs no font file and no extra shader.
"""
import textwrap
from typing import Optional, Tuple

import moderngl
import numpy as np
from PIL import Image, ImageDraw, ImageFont

INK, PAPER = (255, 240, 240), (120, 16, 16)
LINE_HEIGHT, CHAR_WIDTH, PAD = 12, 6, 6   # Pillow's default bitmap font, in its pixels


def banner_image(message: str, width_px: int, scale: int) -> np.ndarray:
    """(H, W, 3) uint8, top row first: the message wrapped to the window's width."""
    columns = max(20, (width_px // scale - 2 * PAD) // CHAR_WIDTH)
    lines = textwrap.wrap(message, columns)[:4] or [""]
    width, height = width_px // scale, 2 * PAD + LINE_HEIGHT * len(lines)
    image = Image.new("RGB", (width, height), PAPER)
    draw = ImageDraw.Draw(image)
    font = ImageFont.load_default()
    for i, line in enumerate(lines):
        draw.text((PAD, PAD + LINE_HEIGHT * i), line, fill=INK, font=font)
    if scale > 1:
        image = image.resize((width * scale, height * scale), Image.NEAREST)
    return np.asarray(image)


class ErrorBanner:
    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._texture: Optional[moderngl.Texture] = None
        self._key = None

    def draw(self, renderer, screen: moderngl.Framebuffer, fb_size: Tuple[int, int],
             message: str, pixel_ratio: float) -> None:
        scale = max(1, int(round(pixel_ratio)))
        key = (message, fb_size[0], scale)
        if key != self._key:
            self.release()
            image = banner_image(message, fb_size[0], scale)
            self._texture = self.ctx.texture((image.shape[1], image.shape[0]), 3,
                                             np.ascontiguousarray(image[::-1]).tobytes())
            self._texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._key = key
        renderer.present(self._texture, screen, viewport=(0, 0, *self._texture.size))

    def release(self) -> None:
        if self._texture is not None:
            self._texture.release()
            self._texture = None
            self._key = None
