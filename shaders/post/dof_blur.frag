#version 300 es
// One direction of the layered DoF blur, both layers at once (half resolution,
// packed: post/dof_pack.glsl). Each tap weighs by its layer coverage (a, from
// post/dof_split.frag or the previous direction). Output per layer: rgb the
// weighted mean colour, a the blurred coverage (weights over the Gaussian), so
// the two directions give exactly the 2-D coverage-weighted blur.
precision highp float;
precision highp int;
#include "post/dof_pack.glsl"

#define MAX_TAPS 64

uniform highp usampler2D t_layers;
uniform vec2 u_direction;
uniform int u_taps;                   // how many of the taps below
uniform vec2 u_kernel[MAX_TAPS];      // per tap: its offset in texels, its Gaussian weight (they sum to 1)

layout(location = 0) out uvec4 o_layers;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_layers, 0) - 1;
    ivec2 direction = ivec2(u_direction);
    // per layer: rgb the weighted colour sum, a the weight sum
    vec4 near = vec4(0.0), far = vec4(0.0);
    for (int k = 0; k < MAX_TAPS; ++k) {
        if (k >= u_taps) break;   // the same for every pixel: the loop really ends here
        ivec2 at = clamp(pixel + direction * int(u_kernel[k].x), ivec2(0), last);
        float g = u_kernel[k].y;
        uvec4 texel = texelFetch(t_layers, at, 0);
        // DOF_NO_NEAR / DOF_NO_FAR (effects/dof.py: layer_defines): no pixel is in
        // that layer this frame, so its half of the work is left out
#ifndef DOF_NO_NEAR
        vec4 n = unpack_near(texel);
        near += g * n.a * vec4(n.rgb, 1.0);
#endif
#ifndef DOF_NO_FAR
        vec4 f = unpack_far(texel);
        far += g * f.a * vec4(f.rgb, 1.0);
#endif
    }
    // the radius stays the texel's own (post/dof_split.frag), for the composition
    o_layers = pack_layers(mean_colour(near, 1.0), mean_colour(far, 1.0),
                           unpack_radius(texelFetch(t_layers, pixel, 0)));
}
