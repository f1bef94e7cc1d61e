"""The pass of `vignettePost` (declared in molstyle/shading/vignette.py): one
full-screen pass (shaders/post/vignette.frag) over the whole image, the
background too (no region: its reach is the whole screen).
"""
from molstyle.render.effects import EffectPass, register_pass

VIGNETTE_FRAGMENT = "post/vignette.frag"


@register_pass("vignettePost")
class VignettePass(EffectPass):
    glsl = (VIGNETTE_FRAGMENT,)

    def run(self, post, properties) -> None:
        post.draw(post.program(VIGNETTE_FRAGMENT), post.output, {"color": post.color},
                  self.uniforms(properties))
