#version 300 es
// Closes the slits between hull outlines (molstyle/render/hull.py): a pixel of
// background in a gap of at most SLIT_PX pixels between the outline's ink on
// both sides, across, down or along a diagonal, takes the ink. A gap is closed
// whole or not at all (a three-pixel gap is not left as two one-pixel threads). Where two lines lie almost edge to edge
// (one layer of a lattice seen through the next), the hull leaves a one- or
// two-pixel thread of background between them, which reads as a hairline.
precision highp float;
#include "common/color.glsl"

uniform sampler2D t_color;         // a copy of the G-buffer colour after the hull pass
uniform highp sampler2D t_depth;   // the G-buffer depth: 1 where nothing was drawn
uniform vec3 u_outline_color;      // linear RGB, as the hull pass has it

out vec4 o_color;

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

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (texelFetch(t_depth, p, 0).r < 1.0) discard;   // something is drawn here
    last_pixel = textureSize(t_color, 0) - 1;
    ink_color = linear_to_srgb(u_outline_color);
    for (int i = 0; i < 4; i++) {
        // the gap through p is (steps one way) + (steps the other) - 1 pixels wide
        if (steps_to_ink(p, ACROSS[i]) + steps_to_ink(p, -ACROSS[i]) - 1 <= SLIT_PX) {
            o_color = vec4(ink_color, 1.0);
            return;
        }
    }
    discard;
}
