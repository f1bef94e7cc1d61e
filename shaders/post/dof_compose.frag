#version 300 es
// Layered DoF composition (DESIGN.md §3): near / lerp / focus / lerp / far by the
// pixel's normalised depth. The blurred layers are half resolution and
// premultiplied by their coverage, so the bilinear filter is the
// coverage-weighted upsample. With u_soft_edges the far layer is mixed in by the
// pixel's far membership and the near layer laid over everything: opaque where a
// near atom is (its own membership) and over its silhouette, where its blurred
// coverage is a half, fading to nothing a blur radius beyond. So a blurred near
// atom hides what lies behind it (no see-through, no sharp rim of an in-focus
// atom at its edge).
precision highp float;
precision highp int;
#include "post/dof_targets.glsl"

uniform sampler2D t_color;            // the sharp image
uniform sampler2D t_near;             // premultiplied near colour, a: its blurred coverage
uniform sampler2D t_far;
uniform sampler2D t_near_weights;     // post/dof_split.frag: each pixel's layer memberships
uniform sampler2D t_far_weights;
uniform bool u_soft_edges;

out vec4 o_color;

// rgb over a: the layer's colour (`otherwise` where it has no coverage).
vec3 colour_of(vec4 layer, vec3 otherwise) {
    return layer.a > 1.0 / 512.0 ? layer.rgb / layer.a : otherwise;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    // this pixel's centre on the half-resolution targets (texel j holds pixels 2j, 2j+1)
    vec2 at = gl_FragCoord.xy * 0.5 / vec2(textureSize(DOF_A_LAYER, 0));
    vec4 sharp = texelFetch(t_color, pixel, 0);
    vec4 near = vec4(0.0), far = vec4(0.0);
#ifndef DOF_NO_NEAR   // (effects/dof.py: layer_defines) no pixel in the layer: left out
    near = texture(t_near, at);
#endif
#ifndef DOF_NO_FAR
    far = texture(t_far, at);
#endif
    // this pixel's channel of its texel (post/dof_targets.glsl)
    int k = (pixel.x & 1) + 2 * (pixel.y & 1);
    float to_far = 0.0, to_near = 0.0;
#ifndef DOF_NO_FAR
    if (far.a > 1.0 / 512.0) to_far = texelFetch(t_far_weights, pixel / 2, 0)[k];
#endif
#ifndef DOF_NO_NEAR
    to_near = texelFetch(t_near_weights, pixel / 2, 0)[k];
#endif
    vec3 base = mix(sharp.rgb, colour_of(far, sharp.rgb), to_far);
    if (u_soft_edges) to_near = max(to_near, min(2.0 * near.a, 1.0));
    o_color = vec4(mix(base, colour_of(near, base), to_near), max(sharp.a, to_near));
}
