#version 300 es
// Layered DoF composition (DESIGN.md §3): near / lerp / focus / lerp / far by the
// pixel's normalised depth. With u_soft_edges the far layer is mixed in by the
// pixel's far membership and the near layer laid over everything by its blurred
// coverage, which reaches past the near atoms' silhouettes. Under the near atoms
// what lies behind is unknown; the blur of the pixels around them that are not
// near (t_behind) stands in for it, so a near edge fades into its surroundings.
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"

uniform sampler2D t_color;            // the sharp image
uniform highp sampler2D t_depth;
uniform sampler2D t_near;             // rgb: near colour, a: its blurred coverage
uniform sampler2D t_far;
uniform sampler2D t_behind;           // all but the near layer (soft edges only)
uniform bool u_soft_edges;

out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 sharp = texelFetch(t_color, pixel, 0);
    vec4 near = texelFetch(t_near, pixel, 0);
    vec4 far = texelFetch(t_far, pixel, 0);
    float t = layer_depth(t_depth, pixel);
    float to_far = far.a > 0.0 ? far_weight(t) : 0.0;
    vec3 base = mix(sharp.rgb, far.rgb, to_far);
    float to_near = near_weight(t);
    if (u_soft_edges) {
        vec4 behind = texelFetch(t_behind, pixel, 0);
        base = mix(base, behind.rgb, behind.a > 0.0 ? to_near : 0.0);
        to_near = near.a;
    }
    o_color = vec4(mix(base, near.rgb, to_near), max(sharp.a, to_near));
}
