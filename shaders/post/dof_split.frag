#version 300 es
// Layered DoF, first pass: each texel of the half-resolution targets gathers its
// 2x2 full-resolution pixels once and splits them into the three layers (near,
// far, behind = all but near; every layer all pixels for the plain method). Per
// layer: rgb the membership-weighted mean colour, a the mean membership, so the
// blur passes never look at the depth again.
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
layout(location = 2) out vec4 o_behind;

vec4 layer(vec3 weighted, float weight) {
    return vec4(weight > 0.0 ? weighted / weight : vec3(0.0), weight * 0.25);
}

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * 2;
    ivec2 last = textureSize(t_color, 0) - 1;
    vec3 near = vec3(0.0), far = vec3(0.0), behind = vec3(0.0);
    vec3 weights = vec3(0.0);                 // near, far, behind
    for (int k = 0; k < 4; ++k) {
        ivec2 at = min(first + ivec2(k & 1, k >> 1), last);
        vec3 c = texelFetch(t_color, at, 0).rgb;
        vec3 w = vec3(1.0);
        if (u_soft_edges) {
            float t = layer_depth(t_depth, t_normal, at);
            w.x = near_weight(t);
            w.y = far_weight(t);
            w.z = 1.0 - w.x;
        }
        near += w.x * c;
        far += w.y * c;
        behind += w.z * c;
        weights += w;
    }
    o_near = layer(near, weights.x);
    o_far = layer(far, weights.y);
    o_behind = layer(behind, weights.z);
}
