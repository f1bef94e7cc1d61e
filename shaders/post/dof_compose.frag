#version 300 es
// Layered DoF composition (DESIGN.md §3): near / lerp / focus / lerp / far by the
// pixel's normalised depth. With u_soft_edges the far layer is mixed in by the
// pixel's far membership and the near layer laid over everything: opaque where a
// near atom is (its own membership) and over its silhouette, where its blurred
// coverage is a half, fading to nothing a blur radius beyond. So a blurred near
// atom hides what lies behind it (no see-through, no sharp rim of an in-focus
// atom at its edge). The blurred layers are half resolution: each is upsampled
// bilinearly weighted by its coverage, so a texel that holds none of a layer
// lends it no colour.
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"
#include "post/dof_pack.glsl"

uniform sampler2D t_color;            // the sharp image
uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform highp usampler2D t_layers;    // near and far (post/dof_pack.glsl): rgb colour, a blurred coverage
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

// Both layers, each rgb the coverage-weighted colour, a the coverage, and the
// radius of the atom at `pixel` (its texel's, post/dof_split.frag).
float upsample(ivec2 pixel, out vec4 near, out vec4 far) {
    vec4 n = vec4(0.0), f = vec4(0.0);
    float radius = u_atom_radius;
    for (int k = 0; k < 4; ++k) {
        uvec4 texel = texelFetch(t_layers, g_base[k], 0);
        if (g_base[k] == pixel / 2) radius = unpack_radius(texel);
#ifndef DOF_NO_NEAR   // (effects/dof.py: layer_defines) no pixel in the layer: left out
        vec4 a = unpack_near(texel);
        n += g_bilinear[k] * a.a * vec4(a.rgb, 1.0);
#endif
#ifndef DOF_NO_FAR
        vec4 b = unpack_far(texel);
        f += g_bilinear[k] * b.a * vec4(b.rgb, 1.0);
#endif
    }
    near = mean_colour(n, 1.0);
    far = mean_colour(f, 1.0);
    return radius;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    neighbours(pixel, textureSize(t_layers, 0) - 1);
    vec4 sharp = texelFetch(t_color, pixel, 0);
    vec4 near, far;
    float radius = upsample(pixel, near, far);
    float t = layer_depth_of(texelFetch(t_depth, pixel, 0).r, texelFetch(t_normal, pixel, 0), radius);
    vec3 base = mix(sharp.rgb, far.rgb, far.a > 0.0 ? far_weight(t) : 0.0);
    float to_near = near_weight(t);
    if (u_soft_edges) to_near = max(to_near, min(2.0 * near.a, 1.0));
    o_color = vec4(mix(base, near.rgb, to_near), max(sharp.a, to_near));
}
