"""The passes of `ssaoPost` (declared in molstyle/shading/ssao.py): screen-space
ambient occlusion with a bilateral blur (DESIGN.md §3).

Four passes: the surface (view normal and z) at half resolution
(post/ssao_geometry.frag), occlusion from it (post/ssao.frag), a two-pass
bilateral blur that stops at silhouettes (post/blur_bilateral.frag), and the
blend `c = c_s * ao^k` in linear light (post/ssao_blend.frag). All but the blend
run at half resolution (a quarter of the fill; occlusion is smooth) on float
texels that carry the surface along, so every tap is one read; the blend
upsamples depth-aware, so no occlusion crosses a silhouette.

Every pass after the first shades the molecule only (SurfaceMask, and the blend's
test against a copy of the scene's depth drawn by post/ssao_depth.frag): llvmpipe
pays for a branch's skipped side, not for a fragment that fails the early depth
test. While the view moves the
occlusion takes half the samples (moving_samples). Costs per pass, beside an
older commit's and the floors (a copy, a half-resolution depth read):
bench/ssao_cost.py.

The depth in `radius / (1 + depth)` is the linear depth normalised over the
molecule's own depth extent (u_depth_range: 0 at its front, 1 at its back), so
`radius` 0.03 reaches 3 % of the screen height on the molecule's front surface
and half that on its back, whatever the molecule's size or the zoom. Distances
between a pixel and its samples are measured in units of that reach in view
space, for the same reason.
"""
from typing import Optional

import moderngl
import numpy as np

from molstyle.render.effects import EffectPass, register_pass
from molstyle.render.region import grown, scaled
from molstyle.render.targets import half_size
from molstyle.shading.ssao import MAX_SAMPLES

NOISE_SIZE = 4            # the tiled random-normal texture is NOISE_SIZE^2 texels (as in post/ssao.frag)
MAX_BLUR_REACH = 32       # MAX_RADIUS in post/blur_bilateral.frag
NEGLIGIBLE = 1e-3         # a blur weight below this share of the centre's is not read
SEED = 1234               # fixed: the same image on every run and machine


def sample_kernel(count: int, seed: int = SEED) -> np.ndarray:
    """(MAX_SAMPLES, 3) float32: `count` offsets in the unit disk of the screen plane
    (z = 0), spread evenly over its area (stratified radii, random angles), zero-padded."""
    rng = np.random.default_rng(seed)
    angles = rng.uniform(0.0, 2.0 * np.pi, count)
    lengths = np.sqrt((np.arange(count) + rng.uniform(0.2, 0.8, count)) / count)
    kernel = np.zeros((MAX_SAMPLES, 3), np.float32)
    kernel[:count, 0] = np.cos(angles) * lengths
    kernel[:count, 1] = np.sin(angles) * lengths
    return kernel


def blur_weights(radius: int, noise_size: int = NOISE_SIZE) -> np.ndarray:
    """(MAX_BLUR_REACH + 1,) float32: the blur's weight at |i| texels from the centre.

    A Gaussian convolved with a box one noise tile wide (half weight at its ends),
    so every phase of the tile counts equally; the Gaussian's variance is what the
    declared radius gives less the box's, so the two together spread no wider
    (wider would spread the creases' darkness onto the lit surface around them)."""
    half = noise_size // 2
    box = np.arange(-half, half + 1)
    box_weight = np.where(np.abs(box) == half, 0.5, 1.0)
    variance = float((box_weight * box ** 2).sum()) / max(noise_size, 1)
    sigma = np.sqrt(max(max(radius * 0.5, 0.5) ** 2 - variance, 0.0625))
    offsets = np.arange(MAX_BLUR_REACH + 1)[:, None] - box[None, :]
    weights = (box_weight * np.exp(-offsets ** 2 / (2.0 * sigma ** 2))).sum(axis=1)
    weights[min(radius + half, MAX_BLUR_REACH) + 1:] = 0.0
    return weights.astype(np.float32)


def blur_reach(weights: np.ndarray) -> int:
    """Taps either side worth reading: the default blur's narrow Gaussian leaves the
    box's ends at 3e-4 of the centre, so reading them cost passes for nothing."""
    return int(np.nonzero(weights >= NEGLIGIBLE * weights[0])[0].max())


def random_normals(size: int = NOISE_SIZE, seed: int = SEED) -> np.ndarray:
    """(size, size, 3) float32 unit vectors in the screen plane: reflecting the kernel
    about them turns it per pixel and keeps every offset's length."""
    rng = np.random.default_rng(seed + 1)
    angles = rng.uniform(0.0, 2.0 * np.pi, (size, size))
    normals = np.stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)], axis=2)
    return normals.astype(np.float32)


class SurfaceMask:
    """A half-resolution depth buffer that marks the background, so that llvmpipe
    skips its texels in the occlusion and the blur.

    A branch does not: llvmpipe runs both sides of a branch under lane masks, so a
    background texel that returned at once cost a full one (water, a third of its
    region covered, cost as much as C60). A texel that fails the early depth test
    is never shaded. post/ssao_geometry.frag writes depth 0 on the surface and 1 on
    the background; the passes after it draw at depth 0.5 with the test `>` and no
    depth writes, into targets cleared to what the background texels held before."""

    def __init__(self):
        self._depth = {}          # size -> renderbuffer
        self._fbos = {}           # (texture glo, own mask) -> (texture, depth, framebuffer)
        self._copies = {}         # size -> framebuffer of a copy of the scene's depth
        self._frame_size = None   # the G-buffer size the objects above were made for

    def fit(self, size) -> None:
        """The G-buffer's size this frame: objects made for another (the other render
        scale of a drag) go, so that the steps of the adaptive scale do not pile up
        depth targets; they are made again on first use (a few per scale change)."""
        if size != self._frame_size:
            self.release()
            self._frame_size = size

    def target(self, ctx, texture, depth=None) -> moderngl.Framebuffer:
        """`texture` behind the mask (or behind `depth`: the scene's copy, for the blend).
        Cached by the objects themselves: GL reuses a released texture's name."""
        key = (texture.glo, depth is None)
        if depth is None:
            if texture.size not in self._depth:
                self._depth[texture.size] = ctx.depth_renderbuffer(texture.size)
            depth = self._depth[texture.size]
        cached = self._fbos.get(key)
        if cached is None or cached[0] is not texture or cached[1] is not depth:
            if cached is not None:
                cached[2].release()
            cached = self._fbos[key] = (texture, depth, ctx.framebuffer(color_attachments=[texture],
                                                                       depth_attachment=depth))
        return cached[2]

    def scene_depth(self, post) -> moderngl.Texture:
        """A copy of the scene's depth over the blend's area, for the blend to test
        against: it samples the scene's own, and GL leaves a texture sampled while
        attached undefined even with depth writes off (a feedback loop). One pass
        (post/ssao_depth.frag), not a blit: the chain makes no full-screen copies."""
        size = post.gbuffer.size
        copy = self._copies.get(size)
        if copy is None:
            copy = self._copies[size] = post.ctx.framebuffer(depth_attachment=post.ctx.depth_texture(size))
        self.write(post.ctx, copy)
        post.draw(post.program("post/ssao_depth.frag"), copy, {"depth": post.depth}, grow=0)
        return copy.depth_attachment

    @staticmethod
    def write(ctx, fbo) -> None:
        """State for the pass that lays the mask out: every texel writes its depth."""
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = "1"
        fbo.depth_mask = True

    @staticmethod
    def test(ctx, fbo) -> None:
        """State for a pass that shades the surface's texels only."""
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = ">"
        fbo.depth_mask = False

    @staticmethod
    def done(ctx) -> None:
        ctx.disable(moderngl.DEPTH_TEST)   # as the post chain runs (renderer._gl_state)
        ctx.depth_func = "<"               # the scene's default (impostors.py restores it too)

    def release(self) -> None:
        for _, _, fbo in self._fbos.values():
            fbo.release()
        for copy in self._copies.values():
            depth = copy.depth_attachment
            copy.release()
            depth.release()
        self._copies.clear()
        for depth in self._depth.values():
            depth.release()
        self._fbos.clear()
        self._depth.clear()


def moving_samples(samples: int) -> int:
    """The kernel's samples while the view moves: half, but no fewer than 4 (or the
    declared count, if that is fewer)."""
    return max(min(samples, 4), samples // 2)


@register_pass("ssaoPost")
class SSAOPass(EffectPass):
    glsl = ("post/ssao_geometry.frag", "post/ssao.frag", "post/blur_bilateral.frag",
            "post/ssao_depth.frag", "post/ssao_blend.frag")
    # the blend on the molecule only (_blend_target): the full-screen triangle at depth 1
    glsl_variants = (("post/ssao_blend.frag", {"FAR_PLANE": True}),)
    internal_uniforms = frozenset({"u_kernel", "u_full_size", "u_direction",
                                   "u_reach", "u_weights"})

    def __init__(self):
        self._noise = None
        self._mask = SurfaceMask()
        self._kernels = {}
        self._weights = {}

    def reach(self, post, properties):
        return 2   # the blend darkens covered pixels only; 2 for the upsample's rounding

    def run(self, post, properties) -> None:
        """Occlusion, blur, blend. While the view moves (the frame's `interacting`),
        the same with half the kernel's samples (moving_samples): a little noisier,
        never gone. Leaving out the blur shows the 4x4 noise tile; leaving out the
        per-pixel turn of the kernel with it (nothing left to blur) put black specks
        at every contact (neighbouring pixels' samples coincide, `intensity`
        saturates them)."""
        ao = post.color  # unused by the blend when ssao_factor is 0
        self._mask.fit(post.gbuffer.size)
        if properties["ssao_factor"] > 0.0:
            moving = bool(getattr(post.frame, "interacting", False))
            blur = round(properties["blur_size"] * post.pixel_scale)
            # the first blur reads +-(blur + NOISE_SIZE) pixels around what it covers
            try:
                ao = self._occlusion(post, properties, grow=2 * (blur + NOISE_SIZE) + 8, moving=moving)
                ao = self._blur(post, ao, blur)
            finally:
                self._mask.done(post.ctx)
        target = self._blend_target(post) if properties["ssao_factor"] > 0.0 else None
        try:
            blend = post.program("post/ssao_blend.frag", None if target is None else {"FAR_PLANE": True})
            post.draw(blend, target or post.output, {"color": post.color, "ao": ao, "depth": post.depth},
                      {"u_ssao_factor": float(properties["ssao_factor"])}, grow=0)
        finally:
            self._mask.done(post.ctx)

    def _blend_target(self, post) -> Optional[moderngl.Framebuffer]:
        """The output behind a copy of the scene's depth, tested so that the blend
        shades the molecule's pixels only, or None where that would change the picture.

        The blend leaves a background pixel (depth 1) as its input has it; skipped,
        it keeps what the output holds. That is the same where the output holds the
        background colour (the chain fills it outside a region; without one, a
        clear here) and this effect reads the scene's colour, which is that colour
        wherever the scene left depth at 1 (GBuffer.clear). After an effect that may
        have drawn on the background, the blend shades every pixel as before."""
        if post.color is not post.gbuffer.color:
            return None
        if post.region is None:
            r, g, b = (c / 255.0 for c in post.camera.bgcolor)
            post.output.clear(r, g, b, 0.0)   # as GBuffer.clear and the chain's fill
        fbo = self._mask.target(post.ctx, post.output.color_attachments[0], self._mask.scene_depth(post))
        self._mask.test(post.ctx, fbo)
        return fbo

    def _occlusion(self, post, properties, grow, moving=False):
        program = post.program("post/ssao.frag")
        samples = int(np.clip(properties["samples"], 1, MAX_SAMPLES))
        if moving:
            samples = moving_samples(samples)
        if samples not in self._kernels:
            self._kernels[samples] = sample_kernel(samples).tobytes()
        program["u_kernel"].write(self._kernels[samples])
        size = half_size(post.size)
        surface, _ = post.scratch.get("ssao-surface", size, components=4, dtype="f4")
        surface_fbo = self._mask.target(post.ctx, surface)
        # the occlusion's samples reach radius * the screen height past what it covers
        reach = float(properties["radius"]) * post.size[1] + 4
        self._mask.write(post.ctx, surface_fbo)
        post.draw(post.program("post/ssao_geometry.frag"), surface_fbo,
                  {"depth": post.depth, "normal": post.normal}, grow=grow + reach)
        fbo = self._masked(post, "ssao", size, 4, grow)
        texture = fbo.color_attachments[0]
        post.draw(program, fbo, {"surface": surface, "noise": self._noise_texture(post.ctx)},
                  {**self.uniforms(properties), "u_samples": samples,
                   "u_full_size": tuple(float(v) for v in post.size)}, grow=grow)
        return texture

    def _blur(self, post, ao, full_radius: int):
        radius = (full_radius + 1) // 2 if full_radius > 0 else 0     # in half-resolution texels
        if radius <= 0:
            return ao
        program = post.program("post/blur_bilateral.frag")
        size = half_size(post.size)
        # inside the region, each pass covers what the next reads (+-radius, then the blend)
        grows = (full_radius + NOISE_SIZE + 6, 4)
        across_fbo = self._masked(post, "ssao-blur", size, 4, grows[0])
        # the blend reads (ao, z) only
        blurred_fbo = self._masked(post, "ssao-blurred", size, 2, grows[1])
        across, blurred = across_fbo.color_attachments[0], blurred_fbo.color_attachments[0]
        if radius not in self._weights:
            weights = blur_weights(radius)
            self._weights[radius] = (weights.tobytes(), blur_reach(weights))
        data, reach = self._weights[radius]
        program["u_weights"].write(data)
        for direction, source, target, grow in (((1, 0), ao, across_fbo, grows[0]),
                                                ((0, 1), across, blurred_fbo, grows[1])):
            post.draw(program, target, {"ao": source},
                      {"u_direction": direction, "u_reach": reach}, grow=grow)
        return blurred

    def _masked(self, post, key, size, components, grow) -> moderngl.Framebuffer:
        """A scratch target behind the surface mask, holding what a background texel
        holds, (ao 1, z 0), wherever the pass that writes it next (inside the region
        grown by `grow`, as post.draw scissors it) skips."""
        texture, plain = post.scratch.get(key, size, components=components, dtype="f4")
        area = grown(post.region, grow, post.size)
        # colour only: this framebuffer has no depth; the pass's area only (a float
        # target's clear costs llvmpipe about a copy)
        plain.clear(1.0, 0.0, 0.0, 0.0, viewport=None if area is None else scaled(area, post.size, size))
        fbo = self._mask.target(post.ctx, texture)
        self._mask.test(post.ctx, fbo)
        return fbo

    def _noise_texture(self, ctx):
        if self._noise is None:
            self._noise = ctx.texture((NOISE_SIZE, NOISE_SIZE), 3, random_normals().tobytes(), dtype="f4")
            self._noise.filter = (0x2600, 0x2600)  # GL_NEAREST: one normal per pixel
        return self._noise

    def release(self) -> None:
        self._mask.release()
        if self._noise is not None:
            self._noise.release()
            self._noise = None
