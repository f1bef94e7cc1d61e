"""`ssaoPost`: screen-space ambient occlusion with a bilateral blur (DESIGN.md §3).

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

from molstyle.render.postchain import half_size
from molstyle.shading.properties import Float, Int
from molstyle.shading.registry import PostEffect, register_post

MAX_SAMPLES = 32          # the kernel array in post/ssao.frag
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


@register_post("ssaoPost")
class SSAOPost(PostEffect):
    summary = "ambient occlusion: darkens creases and contacts, blurred without crossing silhouettes"
    glsl = ("post/ssao.frag", "post/blur_bilateral.frag", "post/ssao_blend.frag")
    needs = frozenset({"depth", "normal"})
    internal_uniforms = frozenset({"u_kernel", "u_inverse_projection", "u_direction",
                                   "u_blur_radius"})

    radius = Float(0.03, min=0.0, max=1.0, help="sample radius, a fraction of the screen height, divided by 1 + depth (0 front, 1 back of the molecule)")
    ssao_factor = Float(1.0, min=0.0, max=8.0, help="exponent k in c * ao^k: 0 disables, higher is darker")
    intensity = Float(2.5, min=0.0, max=10.0, help="scales the mean occlusion before it is stored: 1 is DESIGN.md's plain mean, which alone barely shows on ball-and-stick")
    samples = Int(8, min=1, max=MAX_SAMPLES, help="kernel samples per pixel")
    blur_size = Int(4, min=0, max=16, uniform=False, help="bilateral blur radius in pixels (0: no blur)")

    def __init__(self):
        self._noise = None
        self._kernels = {}

    def reach(self, frame, properties):
        return 2   # the blend darkens covered pixels only; 2 for the upsample's rounding

    def run(self, frame, properties) -> None:
        ao = frame.color  # unused by the blend when ssao_factor is 0
        if properties["ssao_factor"] > 0.0:
            blur = round(properties["blur_size"] * frame.pixel_ratio)
            ao = self._occlusion(frame, properties, grow=2 * blur + 8)
            ao = self._blur(frame, ao, blur)
        blend = frame.program("post/ssao_blend.frag")
        frame.draw(blend, frame.output, {"color": frame.color, "ao": ao, "normal": frame.normal,
                                         "depth": frame.depth},
                   {"u_ssao_factor": float(properties["ssao_factor"])})

    def _occlusion(self, frame, properties, grow):
        program = frame.program("post/ssao.frag")
        samples = int(np.clip(properties["samples"], 1, MAX_SAMPLES))
        if samples not in self._kernels:
            self._kernels[samples] = sample_kernel(samples).tobytes()
        program["u_kernel"].write(self._kernels[samples])
        inverse = np.linalg.inv(frame.camera.projection)
        texture, fbo = frame.scratch.get("ssao", half_size(frame.size), components=1)
        frame.draw(program, fbo, {"depth": frame.depth, "normal": frame.normal,
                                  "noise": self._noise_texture(frame.ctx)},
                   {**self.uniforms(properties), "u_samples": samples,
                    "u_inverse_projection": tuple(inverse.T.astype("f4").ravel())}, grow=grow)
        return texture

    def _blur(self, frame, ao, full_radius: int):
        radius = (full_radius + 1) // 2 if full_radius > 0 else 0     # in half-resolution texels
        if radius <= 0:
            return ao
        program = frame.program("post/blur_bilateral.frag")
        size = half_size(frame.size)
        across, across_fbo = frame.scratch.get("ssao-blur", size, components=1)
        _, back_fbo = frame.scratch.get("ssao", size, components=1)
        # inside the region, each pass covers what the next reads (+-radius, then the blend)
        for direction, source, target, grow in (((1, 0), ao, across_fbo, full_radius + 6),
                                                ((0, 1), across, back_fbo, 4)):
            frame.draw(program, target, {"ao": source, "depth": frame.depth, "normal": frame.normal},
                       {"u_direction": direction, "u_blur_radius": radius}, grow=grow)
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
