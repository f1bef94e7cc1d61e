#version 300 es
// One direction of the layered DoF blur, both layers at once (multiple render
// targets, half resolution). The layers are premultiplied by their coverage
// (post/dof_split.frag), so a plain Gaussian of RGBA is the coverage-weighted
// blur, and the bilinear filter halves the taps: two neighbouring taps are one
// fetch between them, placed by their weights (effects/dof.py: blur_kernel).
precision highp float;
precision highp int;
#include "post/dof_targets.glsl"

// DOF_TAPS: how many taps, a compile-time count (effects/dof.py sets it from the
// blur radius), so the loop is unrolled: llvmpipe ran a uniform-bounded loop over
// a 64-entry array half again as slow
#ifndef DOF_TAPS
#define DOF_TAPS 1
#endif

uniform sampler2D t_near;
uniform sampler2D t_far;
uniform vec2 u_direction;
uniform vec2 u_kernel[DOF_TAPS];      // per tap: its offset in texels, its weight (they sum to 1)

#ifndef DOF_NO_NEAR
layout(location = 0) out vec4 o_near;
#endif
#ifndef DOF_NO_FAR
layout(location = DOF_FAR_AT) out vec4 o_far;
#endif

void main() {
    vec2 texel = 1.0 / vec2(textureSize(DOF_A_LAYER, 0));
    vec2 at = gl_FragCoord.xy * texel;
    vec2 step = u_direction * texel;
    vec4 near = vec4(0.0), far = vec4(0.0);
    for (int k = 0; k < DOF_TAPS; ++k) {
        vec2 tap = at + step * u_kernel[k].x;
        // DOF_NO_NEAR / DOF_NO_FAR (effects/dof.py: layer_defines): no pixel is in
        // that layer this frame, so its half of the work is left out
#ifndef DOF_NO_NEAR
        near += u_kernel[k].y * texture(t_near, tap);
#endif
#ifndef DOF_NO_FAR
        far += u_kernel[k].y * texture(t_far, tap);
#endif
    }
#ifndef DOF_NO_NEAR
    o_near = near;
#endif
#ifndef DOF_NO_FAR
    o_far = far;
#endif
}
