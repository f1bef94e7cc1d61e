#version 300 es
// `edgePost`, pass 1 of 3: where the lines start, at the resolution of the pixels
// (molstyle/render/effects/edge.py). Each pixel is compared with its four
// neighbours; both pixels across an edge start a line:
//  - a silhouette: the depth steps by more than u_depth_threshold of the nearer
//    depth, or the normal by more than u_normal_threshold over a quarter of that
//    depth step (an object just in front of another). Its ink lies on the far side (the
//    nearer object keeps its colour), so the pass keeps the nearer depth.
//  - a centred line: where an atom meets a bond (the kinds in the normal buffer's
//    alpha differ and the normal jumps by a quarter of the threshold), and with
//    u_creases every normal jump over the threshold.
// Comparing neighbours instead of samples a stride apart is what keeps the lines
// single and continuous: a window a stride wide reads steps it does not straddle
// (ghost lines beside thin bonds, hatching where a hydrogen meets a carbon).
// Out: r = 0 on a silhouette (else FAR), g = the nearer depth there (else FAR),
// b = 0 on a centred line (else FAR): squared distances, for the spread passes.
// With INK (a stride of one pixel: lines two pixels wide, nothing to spread) the
// pass draws the lines itself, on the pixels that start them; with TILED as points
// over the tiles where a line can start (edge_tiles.vert, which also encodes the
// line colour once a tile), else over the whole region.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/depth.glsl"

uniform sampler2D t_normal;
uniform sampler2D t_depth;
uniform float u_normal_threshold;
uniform float u_depth_threshold;
uniform bool u_creases;
#ifdef INK
uniform sampler2D t_color;
uniform float u_line_opacity;       // 0..1, from the atoms' size on screen
#ifdef TILED
flat in vec3 v_ink;                 // u_edge_color sRGB-encoded once a tile (edge_tiles.vert)
#else
uniform vec3 u_edge_color;          // linear RGB
#define v_ink linear_to_srgb(u_edge_color)
#endif
out vec4 o_color;
#else
out vec4 o_seed;
#endif

const float FAR = 1e30;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_normal, 0) - 1;
    vec4 here = texelFetch(t_normal, pixel, 0);
    float depth = linear_depth(texelFetch(t_depth, pixel, 0).r);
    vec3 normal = here.xyz * 2.0 - 1.0;
    float gradient = 0.0, turn = 0.0;   // the largest depth step and normal jump
    float nearer = depth;
    bool kinds = false;
    for (int k = 0; k < 4; ++k) {
        ivec2 step = k == 0 ? ivec2(1, 0) : k == 1 ? ivec2(-1, 0) : k == 2 ? ivec2(0, 1) : ivec2(0, -1);
        ivec2 at = clamp(pixel + step, ivec2(0), last);
        vec4 other = texelFetch(t_normal, at, 0);
        float other_depth = linear_depth(texelFetch(t_depth, at, 0).r);
        float near = min(depth, other_depth);
        // two background pixels are no edge
        float covered = here.a + other.a > 0.0 ? 1.0 : 0.0;
        float r = covered * abs(other_depth - depth) / max(near, 1e-6);
        float j = covered * length(other.xyz * 2.0 - 1.0 - normal);
        gradient = max(gradient, r);
        turn = max(turn, j);
        // the silhouette's nearer side: only across a step, not along a slope
        nearer = r > 0.25 * u_depth_threshold ? min(nearer, near) : nearer;
        kinds = kinds || (abs(here.a - other.a) > 0.25 && here.a * other.a > 0.0 &&
                          j > 0.25 * u_normal_threshold);
    }
    bool silhouette = gradient > u_depth_threshold ||
                      (turn > u_normal_threshold && gradient > 0.25 * u_depth_threshold);
    bool centred = kinds || (u_creases && turn > u_normal_threshold);
#ifdef INK
    float ink = float(silhouette || centred) * u_line_opacity;
    vec4 color = texelFetch(t_color, pixel, 0);
    o_color = vec4(mix(color.rgb, v_ink, ink), max(color.a, ink));
#else
    o_seed = vec4(silhouette ? 0.0 : FAR, silhouette ? nearer : FAR, centred ? 0.0 : FAR, 0.0);
#endif
}
