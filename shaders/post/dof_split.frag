#version 300 es
// Layered DoF, first pass: each texel of the half-resolution targets gathers its
// 2x2 full-resolution pixels once and splits them into the near and the far
// layer (both all pixels for the plain method). Per layer premultiplied: rgb the
// membership-weighted colour, a the mean membership (the coverage), so the
// blur passes filter plain RGBA and never look at the depth again.
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"

uniform sampler2D t_color;
uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform bool u_soft_edges;

layout(location = 0) out vec4 o_near;
layout(location = 1) out vec4 o_far;

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * 2;
    ivec2 last = textureSize(t_color, 0) - 1;
    vec4 near = vec4(0.0), far = vec4(0.0);
    for (int k = 0; k < 4; ++k) {
        ivec2 at = min(first + ivec2(k & 1, k >> 1), last);
        vec4 c = vec4(texelFetch(t_color, at, 0).rgb, 1.0);
        vec2 w = vec2(1.0);                   // near, far
        if (u_soft_edges) {
            float t = layer_depth(t_depth, t_normal, at);
            w = vec2(near_weight(t), far_weight(t));
        }
        near += w.x * c;
        far += w.y * c;
    }
    o_near = near * 0.25;
    o_far = far * 0.25;
}
