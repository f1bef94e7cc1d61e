"""The passes of `ssaoPost` (declared in molstyle/shading/ssao.py): screen-space
ambient occlusion with a bilateral blur (DESIGN.md §3).

Three passes: occlusion from the depth and normal buffers (post/ssao.frag), a
two-pass bilateral blur that stops at silhouettes (post/blur_bilateral.frag), and
the blend `c = c_s * ao^k` in linear light (post/ssao_blend.frag). Occlusion and
blur run at half resolution (a quarter of the fill; occlusion is smooth); the
blend upsamples it depth-aware, so no occlusion crosses a silhouette.

The depth in `radius / (1 + depth)` is the linear depth normalised over the
molecule's own depth extent (u_depth_range: 0 at its front, 1 at its back), so
`radius` 0.03 reaches 3 % of the screen height on the molecule's front surface
and half that on its back, whatever the molecule's size or the zoom. Distances
between a pixel and its samples are measured in units of that reach in view
space, for the same reason.
"""
import numpy as np

from molstyle.render.effects import EffectPass, register_pass
from molstyle.render.targets import half_size
from molstyle.shading.ssao import MAX_SAMPLES

NOISE_SIZE = 4            # the tiled random-normal texture is NOISE_SIZE^2 texels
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


def random_normals(size: int = NOISE_SIZE, seed: int = SEED) -> np.ndarray:
    """(size, size, 3) float32 unit vectors in the screen plane: reflecting the kernel
    about them turns it per pixel and keeps every offset's length."""
    rng = np.random.default_rng(seed + 1)
    angles = rng.uniform(0.0, 2.0 * np.pi, (size, size))
    normals = np.stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)], axis=2)
    return normals.astype(np.float32)


@register_pass("ssaoPost")
class SSAOPass(EffectPass):
    glsl = ("post/ssao.frag", "post/blur_bilateral.frag", "post/ssao_blend.frag")
    internal_uniforms = frozenset({"u_kernel", "u_inverse_projection", "u_direction",
                                   "u_blur_radius", "u_noise_size"})

    def __init__(self):
        self._noise = None
        self._kernels = {}

    def reach(self, post, properties):
        return 2   # the blend darkens covered pixels only; 2 for the upsample's rounding

    def run(self, post, properties) -> None:
        ao = post.color  # unused by the blend when ssao_factor is 0
        if properties["ssao_factor"] > 0.0:
            blur = round(properties["blur_size"] * post.pixel_scale)
            # the first blur reads +-(blur + NOISE_SIZE) pixels around what it covers
            ao = self._occlusion(post, properties, grow=2 * (blur + NOISE_SIZE) + 8)
            ao = self._blur(post, ao, blur)
        blend = post.program("post/ssao_blend.frag")
        post.draw(blend, post.output, {"color": post.color, "ao": ao, "normal": post.normal,
                                       "depth": post.depth},
                  {"u_ssao_factor": float(properties["ssao_factor"])})

    def _occlusion(self, post, properties, grow):
        program = post.program("post/ssao.frag")
        samples = int(np.clip(properties["samples"], 1, MAX_SAMPLES))
        if samples not in self._kernels:
            self._kernels[samples] = sample_kernel(samples).tobytes()
        program["u_kernel"].write(self._kernels[samples])
        inverse = np.linalg.inv(post.camera.projection)
        texture, fbo = post.scratch.get("ssao", half_size(post.size), components=1)
        post.draw(program, fbo, {"depth": post.depth, "normal": post.normal,
                                 "noise": self._noise_texture(post.ctx)},
                  {**self.uniforms(properties), "u_samples": samples,
                   "u_inverse_projection": tuple(inverse.T.astype("f4").ravel())}, grow=grow)
        return texture

    def _blur(self, post, ao, full_radius: int):
        radius = (full_radius + 1) // 2 if full_radius > 0 else 0     # in half-resolution texels
        if radius <= 0:
            return ao
        program = post.program("post/blur_bilateral.frag")
        size = half_size(post.size)
        across, across_fbo = post.scratch.get("ssao-blur", size, components=1)
        _, back_fbo = post.scratch.get("ssao", size, components=1)
        # inside the region, each pass covers what the next reads (+-radius, then the blend)
        for direction, source, target, grow in (((1, 0), ao, across_fbo, full_radius + NOISE_SIZE + 6),
                                                ((0, 1), across, back_fbo, 4)):
            post.draw(program, target, {"ao": source, "depth": post.depth, "normal": post.normal},
                      {"u_direction": direction, "u_blur_radius": radius,
                       "u_noise_size": NOISE_SIZE}, grow=grow)
        return ao

    def _noise_texture(self, ctx):
        if self._noise is None:
            self._noise = ctx.texture((NOISE_SIZE, NOISE_SIZE), 3, random_normals().tobytes(), dtype="f4")
            self._noise.filter = (0x2600, 0x2600)  # GL_NEAREST: one normal per pixel
        return self._noise

    def release(self) -> None:
        if self._noise is not None:
            self._noise.release()
            self._noise = None
