#version 300 es
// `outlinePost`: lines where the object ID changes (shaders/common/object_id.glsl:
// rgb the atom, a the shader instance; 0 the background). A pixel is inked
// when a pixel of another object lies within u_width_px of it and that pixel is
// nearer (so the line lies on the farther object, and the nearer keeps its
// shape, as in Mol*'s illustrative outlines); the background counts as the
// farthest (ties: see inks()). The ink fades over the last pixel of the width: anti-aliased.
precision highp float;
precision highp int;
#include "common/color.glsl"

uniform sampler2D t_color;
uniform sampler2D t_id;
uniform sampler2D t_depth;
uniform float u_width_px;
uniform int u_reach;             // ceil(u_width_px + 0.5): the search window's radius
uniform int u_rings;             // ceil(u_width_px + 0.5) - 1: the rings with a sample that inks
uniform vec3 u_line_color;       // linear RGB
uniform int u_level;             // 0 atom, 1 selection (the declaration's order)
uniform bool u_background;

out vec4 o_color;

const ivec2 CORNERS[4] = ivec2[4](ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1), ivec2(1, 1));
const ivec2 AROUND[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1),
                                 ivec2(1, 1), ivec2(-1, 1), ivec2(1, -1), ivec2(-1, -1));

bool same(vec4 a, vec4 b) {
    return u_level == 0 ? all(equal(a, b)) : a.a == b.a;
}

// Does `other` (at depth d) ink a pixel of `here` (at depth here_depth)? Where
// the two are as near, as where a bond's halves meet, the larger ID inks the
// smaller, so the line is drawn once, on one side.
bool inks(vec4 here, float here_depth, vec4 other, float d) {
    if (abs(d - here_depth) > 1e-6) return d < here_depth;
    vec4 order = sign(other - here);
    float first = order.a != 0.0 ? order.a : order.b != 0.0 ? order.b : order.g != 0.0 ? order.g : order.r;
    return first > 0.0;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_id, 0) - 1;
    vec4 color = texelFetch(t_color, pixel, 0);
    vec4 here = texelFetch(t_id, pixel, 0);
    // most pixels lie inside one object or in the background: when the window's
    // four corners show this pixel's ID, skip the search. A straight border within
    // u_reach of the pixel always has a corner beyond it; an object under u_reach
    // pixels across, hidden between the corners, may go unlined.
    bool uniform_window = true;
    for (int k = 0; k < 4; ++k) {
        ivec2 at = clamp(pixel + CORNERS[k] * u_reach, ivec2(0), last);
        uniform_window = uniform_window && all(equal(texelFetch(t_id, at, 0), here));
    }
    if (uniform_window) {
        o_color = color;
        return;
    }
    bool here_empty = here.a == 0.0;
    float depth = here_empty ? 2.0 : texelFetch(t_depth, pixel, 0).r;
    // rings of 8 directions at 1, 2, ... pixels, nearest first: the first ring
    // that inks this pixel ends the search (a diagonal sample is sqrt 2 further).
    // Only the rings that can ink (one nearer than u_width_px + 0.5): llvmpipe
    // pays for a sample masked off as for any other (a 1.5-pixel line: 1 ring, not 2)
    float nearest = 1e9;
    for (int r = 1; r <= u_rings; ++r) {
        for (int k = 0; k < 8; ++k) {
            ivec2 offset = AROUND[k] * r;
            float distance = length(vec2(offset));
            if (distance >= nearest || distance > u_width_px + 0.5) continue;
            ivec2 at = clamp(pixel + offset, ivec2(0), last);
            vec4 other = texelFetch(t_id, at, 0);
            if (other.a == 0.0 || same(here, other)) continue;   // the background never inks
            if (here_empty && !u_background) continue;
            if (!here_empty && !inks(here, depth, other, texelFetch(t_depth, at, 0).r)) continue;
            nearest = distance;
        }
        if (nearest <= float(r)) break;
    }
    float ink = clamp(u_width_px + 0.5 - nearest, 0.0, 1.0);
    o_color = vec4(mix(color.rgb, linear_to_srgb(u_line_color), ink), max(color.a, ink));
}
