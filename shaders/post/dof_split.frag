#version 300 es
// Layered DoF, first pass: each texel of the half-resolution targets gathers its
// 2x2 full-resolution pixels once and splits them into the near and the far
// layer (both all pixels for the plain method). Per layer premultiplied: rgb the
// membership-weighted colour, a the mean membership (its coverage), so the blur
// and the upsample are plain bilinear filtering of RGBA (on llvmpipe a filtered
// 8-bit fetch costs about half a plain fetch and a division) and never look at
// the depth again. Per layer a target keeps the 2x2 pixels' own memberships for
// the composition, so it reads neither their depth nor their normal again
// (post/dof_targets.glsl).
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"
#include "post/dof_targets.glsl"

uniform sampler2D t_color;
uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform bool u_soft_edges;

#ifndef DOF_NO_NEAR
layout(location = 0) out vec4 o_near;
#endif
#ifndef DOF_NO_FAR
layout(location = DOF_FAR_AT) out vec4 o_far;
#endif
#ifndef DOF_NO_NEAR
layout(location = DOF_NEAR_WEIGHTS_AT) out vec4 o_near_weights;
#endif
#ifndef DOF_NO_FAR
layout(location = DOF_FAR_WEIGHTS_AT) out vec4 o_far_weights;
#endif

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * 2;
    ivec2 last = textureSize(t_color, 0) - 1;
    ivec2 at[4];
    float depth[4];
    vec4 normal[4];
    int inner = 0;            // the pixel most inside its atom: there the radius is measured
    for (int k = 0; k < 4; ++k) {
        at[k] = min(first + ivec2(k & 1, k >> 1), last);
        depth[k] = texelFetch(t_depth, at[k], 0).r;
        normal[k] = texelFetch(t_normal, at[k], 0);
        float facing = normal[k].a > 0.75 ? normal[k].z : -1.0;
        float best = normal[inner].a > 0.75 ? normal[inner].z : -1.0;
        if (facing > best) inner = k;
    }
    // one radius for the 2x2 pixels (mostly one atom; where two meet, the blur
    // that follows hides a pixel counted with the other's radius)
    float radius = radius_at(t_normal, at[inner], depth[inner]);
    vec4 near = vec4(0.0), far = vec4(0.0);
    vec4 near_weights, far_weights;           // per pixel k, for the composition
    for (int k = 0; k < 4; ++k) {
        vec4 c = vec4(texelFetch(t_color, at[k], 0).rgb, 1.0);
        float t = layer_depth_of(depth[k], normal[k], radius);
        near_weights[k] = near_weight(t);
        far_weights[k] = far_weight(t);
        vec2 w = u_soft_edges ? vec2(near_weights[k], far_weights[k]) : vec2(1.0);
        near += w.x * c;
        far += w.y * c;
    }
#ifndef DOF_NO_NEAR
    o_near = near * 0.25;
#endif
#ifndef DOF_NO_FAR
    o_far = far * 0.25;
#endif
#ifndef DOF_NO_NEAR
    o_near_weights = near_weights;
#endif
#ifndef DOF_NO_FAR
    o_far_weights = far_weights;
#endif
}
