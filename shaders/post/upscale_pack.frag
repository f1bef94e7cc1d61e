#version 300 es
// Before the depth-aware upscale (upscale.frag), at the frame's own reduced size:
// colour and depth in one RGBA8 texel, so that the full-size pass reads four
// texels of one texture (llvmpipe reads a depth texture at twice the cost).
// Alpha: the view distance across the molecule's depth range in 254 steps, 1
// for the background. The depth-buffer value maps to it by one projective
// function, (a d + b) / (c d + e) (render/upscale.py: depth_map, for a
// perspective or an orthographic camera alike): no branch, one division, where
// linear_depth's branch on the projection costs both of its sides on llvmpipe
// (a third of this pass).
precision highp float;

uniform sampler2D t_color;
uniform sampler2D t_depth;
uniform vec4 u_depth_map;            // a, b, c, e

out vec4 o_color;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(t_depth, p, 0).r;
    float t = (u_depth_map.x * d + u_depth_map.y) / (u_depth_map.z * d + u_depth_map.w);
    o_color = vec4(texelFetch(t_color, p, 0).rgb, d >= 1.0 ? 1.0 : clamp(t, 0.0, 254.0 / 255.0));
}
