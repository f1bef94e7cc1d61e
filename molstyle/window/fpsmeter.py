"""Frames per second of real renders, shown in the title and (F) on screen.

Only frames that rendered count: a window at rest presents its finished frame
again under the meter (and the accumulated mean, once done), which costs a copy
and says nothing about the style's speed. With no render for a while the meter
shows the last render's time instead ("at rest" in the title).

The on-screen meter is text drawn by numpy into a small texture with a 3x5 pixel
font, put in the window's top-left corner by the renderer's own present pass, so
it needs no font file and no extra shader.
"""
from collections import deque
from typing import Optional, Tuple

import moderngl
import numpy as np

GLYPHS = {  # 3x5, rows top first
    "0": "111101101101111", "1": "010110010010111", "2": "111001111100111",
    "3": "111001111001111", "4": "101101111001001", "5": "111100111001111",
    "6": "111100111101111", "7": "111001001001001", "8": "111101111101111",
    "9": "111101111001111", "f": "011100110100100", "p": "111101111100100",
    "s": "011100010001110", ".": "000000000000010", " ": "000000000000000",
    "m": "000111111101101",
}
SCALE = 3             # screen pixels per font pixel at pixel ratio 1
MARGIN = 8
INK, PAPER = (255, 255, 255), (32, 32, 32)


class FpsCounter:
    """Frames per second over the last `span` seconds, from each rendered frame's
    draw time (render + present + swap; the window calls `frame` only for frames
    that rendered). Idle time is left out, so a window that redraws only on
    change still reports what it can sustain.
    """

    def __init__(self, span: float = 1.0):
        self.span = span
        self._frames = deque()
        self.counted = 0          # frames counted so far (tests)

    def frame(self, start: float, end: float) -> None:
        self._frames.append((start, end))
        self.counted += 1
        while len(self._frames) > 1 and self._frames[0][1] < end - self.span:
            self._frames.popleft()

    def resting(self, now: float) -> bool:
        """No render for `span` seconds: the view rests on its last frame."""
        return bool(self._frames) and now - self._frames[-1][1] > self.span

    @property
    def last_ms(self) -> Optional[float]:
        if not self._frames:
            return None
        start, end = self._frames[-1]
        return (end - start) * 1000.0

    @property
    def fps(self) -> Optional[float]:
        if not self._frames:
            return None
        busy = sum(end - start for start, end in self._frames) / len(self._frames)
        return 1.0 / max(busy, 1e-6)


def text_image(text: str, scale: int) -> np.ndarray:
    """(H, W, 3) uint8, top row first: `text` in the 3x5 font on a dark box."""
    pad = scale
    height, width = 5 * scale + 2 * pad, 4 * scale * len(text) + pad
    image = np.empty((height, width, 3), np.uint8)
    image[:] = PAPER
    for i, char in enumerate(text):
        bits = np.array([c == "1" for c in GLYPHS.get(char, GLYPHS[" "])]).reshape(5, 3)
        glyph = np.kron(bits, np.ones((scale, scale), bool))
        x = pad + 4 * scale * i
        image[pad:pad + 5 * scale, x:x + 3 * scale][glyph] = INK
    return image


def fps_text(fps: Optional[float], rest_ms: Optional[float] = None) -> str:
    """"  42 fps" while rendering; at rest (`rest_ms`: the last render's time) "   24 ms"."""
    if rest_ms is not None:
        return f"{min(int(round(rest_ms)), 99999):>5} ms"
    number = "" if fps is None else str(min(int(round(fps)), 9999))
    return f"{number:>4} fps"   # fixed width, so the texture keeps its size


class FpsOverlay:
    """The meter's texture, made once per scale and rewritten only when the text changes."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._texture: Optional[moderngl.Texture] = None
        self._scale = 0
        self._text = ""

    def draw(self, renderer, screen: moderngl.Framebuffer, fb_size: Tuple[int, int],
             fps: Optional[float], pixel_ratio: float, rest_ms: Optional[float] = None) -> None:
        scale = max(1, int(round(SCALE * pixel_ratio)))
        text = fps_text(fps, rest_ms)
        if scale != self._scale:
            self.release()
            height, width = text_image(text, scale).shape[:2]
            self._texture = self.ctx.texture((width, height), 3)
            self._texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._scale, self._text = scale, ""
        if text != self._text:
            self._texture.write(np.ascontiguousarray(text_image(text, scale)[::-1]).tobytes())
            self._text = text
        width, height = self._texture.size
        margin = int(MARGIN * pixel_ratio)
        renderer.present(self._texture, screen, viewport=(margin, fb_size[1] - margin - height, width, height))

    def release(self) -> None:
        if self._texture is not None:
            self._texture.release()
            self._texture = None
