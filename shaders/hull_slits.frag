#version 300 es
// Closes the slits between hull outlines (molstyle/render/hull.py): a pixel of
// background in a gap of at most SLIT_PX pixels between the outline's ink on
// both sides, across, down or along a diagonal, takes the ink. A gap is closed
// whole or not at all (a three-pixel gap is not left as two one-pixel threads). Where two lines lie almost edge to edge
// (one layer of a lattice seen through the next), the hull leaves a one- or
// two-pixel thread of background between them, which reads as a hairline.
precision highp float;
#include "common/color.glsl"

uniform sampler2D t_color;         // a copy of the G-buffer colour after the hull pass (alpha: coverage)
uniform highp sampler2D t_depth;   // a copy of its depth
uniform vec3 u_outline_color;      // linear RGB, as the hull pass has it

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // hulls are lines, no object: ID 0

const int SLIT_PX = 2;
const ivec2 ACROSS[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(1, 1), ivec2(1, -1));

vec3 ink_color;
ivec2 last_pixel;

bool ink(ivec2 p) {
    vec4 c = texelFetch(t_color, clamp(p, ivec2(0), last_pixel), 0);
    return c.a > 0.5 && all(lessThan(abs(c.rgb - ink_color), vec3(1.5 / 255.0)));
}

// steps from p to the first ink along `step`; SLIT_PX + 1 where none is that near
int steps_to_ink(ivec2 p, ivec2 step) {
    for (int k = 1; k <= SLIT_PX; k++) {
        if (ink(p + k * step)) return k;
    }
    return SLIT_PX + 1;
}

float depth_at(ivec2 p) {
    return texelFetch(t_depth, clamp(p, ivec2(0), last_pixel), 0).r;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (texelFetch(t_color, p, 0).a > 0.0) discard;   // something is drawn here
    last_pixel = textureSize(t_color, 0) - 1;
    ink_color = linear_to_srgb(u_outline_color);
    for (int i = 0; i < 4; i++) {
        // the gap through p is (steps one way) + (steps the other) - 1 pixels wide
        int ahead = steps_to_ink(p, ACROSS[i]);
        int behind = steps_to_ink(p, -ACROSS[i]);
        if (ahead + behind - 1 <= SLIT_PX) {
            // on the farther of the two lines, facing the viewer like a rim
            gl_FragDepth = max(depth_at(p + ahead * ACROSS[i]), depth_at(p - behind * ACROSS[i]));
            o_color = vec4(ink_color, 1.0);
            o_normal = vec4(0.5, 0.5, 1.0, 1.0);
            o_id = vec4(0.0);
            return;
        }
    }
    discard;
}
