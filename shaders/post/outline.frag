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
uniform vec3 u_line_color;       // linear RGB
uniform int u_level;             // 0 atom, 1 selection (the declaration's order)
uniform bool u_background;

out vec4 o_color;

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
    bool here_empty = here.a == 0.0;
    float depth = here_empty ? 2.0 : texelFetch(t_depth, pixel, 0).r;
    float nearest = 1e9;              // distance to the nearest pixel that inks this one
    for (int y = -u_reach; y <= u_reach; ++y) {
        for (int x = -u_reach; x <= u_reach; ++x) {
            float distance = length(vec2(x, y));
            if (distance >= nearest || distance > u_width_px + 0.5 || (x == 0 && y == 0)) continue;
            ivec2 at = clamp(pixel + ivec2(x, y), ivec2(0), last);
            vec4 other = texelFetch(t_id, at, 0);
            if (other.a == 0.0 || same(here, other)) continue;   // the background never inks
            if (here_empty && !u_background) continue;
            if (!here_empty && !inks(here, depth, other, texelFetch(t_depth, at, 0).r)) continue;
            nearest = distance;
        }
    }
    float ink = clamp(u_width_px + 0.5 - nearest, 0.0, 1.0);
    o_color = vec4(mix(color.rgb, linear_to_srgb(u_line_color), ink), max(color.a, ink));
}
