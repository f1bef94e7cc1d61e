#version 300 es
// SSAO's first pass: the surface at half resolution, one texel per read after it.
// Texel (x, y) holds the unit view normal and view z (negative) of full-resolution
// pixel (2x, 2y); z = 0 marks the background. The occlusion, its blur and the
// blend then fetch one float texel per tap instead of a normal, a depth and its
// linearisation (three reads and a division on llvmpipe, per tap). Its depth marks
// the background for the passes after it, which skip it.
precision highp float;
precision highp int;
#include "common/depth.glsl"

uniform highp sampler2D t_depth;
uniform sampler2D t_normal;

out vec4 o_surface;

void main() {
    ivec2 pixel = min(ivec2(gl_FragCoord.xy) * 2, textureSize(t_depth, 0) - 1);
    vec4 encoded = texelFetch(t_normal, pixel, 0);
    // the surface mask (render/effects/ssao.py: SurfaceMask): 1 on the background
    gl_FragDepth = encoded.a == 0.0 ? 1.0 : 0.0;
    if (encoded.a == 0.0) {
        o_surface = vec4(0.0, 0.0, 1.0, 0.0);
        return;
    }
    o_surface = vec4(normalize(encoded.xyz * 2.0 - 1.0), -linear_depth(texelFetch(t_depth, pixel, 0).r));
}
