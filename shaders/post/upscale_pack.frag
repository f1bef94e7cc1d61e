#version 300 es
// Before the depth-aware upscale (upscale.frag), at the frame's own reduced size:
// colour and depth in one RGBA8 texel, so that the full-size pass reads four
// texels of one texture (llvmpipe reads a depth texture at twice the cost).
// Alpha: the view distance across the molecule's depth range in 254 steps, 1
// for the background.
precision highp float;

#include "common/depth.glsl"

uniform sampler2D t_color;
uniform sampler2D t_depth;
uniform vec2 u_depth_range;          // the molecule's front and back, view distances

out vec4 o_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(t_depth, p, 0).r;
    float span = max(u_depth_range.y - u_depth_range.x, 1e-3);
    float a = d >= 1.0 ? 1.0 : clamp((linear_depth(d) - u_depth_range.x) / span, 0.0, 1.0) * (254.0 / 255.0);
    o_color = vec4(texelFetch(t_color, p, 0).rgb, a);
}
