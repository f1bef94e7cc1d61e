#version 300 es
// Layered DoF composition (DESIGN.md §3): near / lerp / focus / lerp / far by the
// pixel's normalised depth. With u_soft_edges the far layer is mixed in by the
// pixel's far membership and the near layer laid over everything by its blurred
// coverage, which reaches past the near atoms' silhouettes. Under the near atoms
// what lies behind is unknown; the blur of the pixels around them that are not
// near (t_behind) stands in for it, so a near edge fades into its surroundings.
// The blurred layers are half resolution: each is upsampled bilinearly weighted
// by its coverage, so a texel that holds none of a layer lends it no colour.
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"

uniform sampler2D t_color;            // the sharp image
uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform sampler2D t_near;             // rgb: near colour, a: its blurred coverage
uniform sampler2D t_far;
uniform sampler2D t_behind;           // all but the near layer (soft edges only)
uniform bool u_soft_edges;

out vec4 o_color;

// The 2x2 half-resolution texels around this pixel and their bilinear weights.
ivec2 g_base[4];
float g_bilinear[4];

void neighbours(ivec2 pixel, ivec2 last) {
    vec2 at = vec2(pixel) * 0.5 - 0.25;      // this pixel's centre in texel units
    vec2 lower = floor(at);
    vec2 f = at - lower;
    ivec2 origin = ivec2(lower);
    for (int k = 0; k < 4; ++k) {
        ivec2 step = ivec2(k & 1, k >> 1);
        g_base[k] = clamp(origin + step, ivec2(0), last);
        vec2 w = mix(1.0 - f, f, vec2(step));
        g_bilinear[k] = w.x * w.y;
    }
}

// rgb: the coverage-weighted colour, a: the coverage.
vec4 upsample(sampler2D layer) {
    vec4 sum = vec4(0.0);
    for (int k = 0; k < 4; ++k) {
        vec4 c = texelFetch(layer, g_base[k], 0);
        sum += g_bilinear[k] * c.a * vec4(c.rgb, 1.0);
    }
    return vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), sum.a);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    neighbours(pixel, textureSize(t_near, 0) - 1);
    vec4 sharp = texelFetch(t_color, pixel, 0);
    vec4 near = upsample(t_near);
    vec4 far = u_soft_edges ? upsample(t_far) : near;
    float t = layer_depth(t_depth, t_normal, pixel);
    float to_far = far.a > 0.0 ? far_weight(t) : 0.0;
    vec3 base = mix(sharp.rgb, far.rgb, to_far);
    float to_near = near_weight(t);
    if (u_soft_edges) {
        vec4 behind = upsample(t_behind);
        base = mix(base, behind.rgb, behind.a > 0.0 ? to_near : 0.0);
        to_near = near.a;
    }
    o_color = vec4(mix(base, near.rgb, to_near), max(sharp.a, to_near));
}
