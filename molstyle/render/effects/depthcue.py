"""The pass of `depthCuePost` (declared in molstyle/shading/depthcue.py): one full-
screen pass that mixes each molecule pixel toward the fog colour by its
normalised depth (shaders/post/depth_cue.frag). The fog colour defaults to the
camera's background, converted to linear light here like every declared colour.
"""
from molstyle.render.effects import EffectPass, register_pass
from molstyle.shading.properties import srgb_to_linear

DEPTH_CUE_FRAGMENT = "post/depth_cue.frag"


@register_pass("depthCuePost")
class DepthCuePass(EffectPass):
    glsl = (DEPTH_CUE_FRAGMENT,)

    def reach(self, post, properties):
        return 0     # it changes molecule pixels only

    def run(self, post, properties) -> None:
        uniforms = self.uniforms(properties)
        if properties["use_background"]:
            uniforms["u_fog_color"] = tuple(srgb_to_linear(c) for c in post.camera.bgcolor)
        post.draw(post.program(DEPTH_CUE_FRAGMENT), post.output,
                  {"color": post.color, "depth": post.depth}, uniforms)
