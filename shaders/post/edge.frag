#version 300 es
// `edgePost`: Sobel over the view-space normals and the linear depth, with a
// stride of u_stride pixels (DESIGN.md §3). A pixel is an edge where the normal
// gradient exceeds u_normal_threshold, or the depth gradient exceeds
// u_depth_threshold times the pixel's own depth (so it holds in perspective).
// Both are normalised so that a hard step of d anywhere inside the window reads
// as d: the lines are about 2 * stride pixels wide. Each texel is fetched once;
// a window of background only reads no depth.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/depth.glsl"

uniform sampler2D t_color;
uniform sampler2D t_normal;
uniform sampler2D t_depth;
uniform int u_stride;
uniform float u_normal_threshold;
uniform float u_depth_threshold;
uniform vec3 u_edge_color;      // linear RGB

out vec4 o_color;

// The window's columns (x) and rows (y) at -stride, 0, +stride, each averaged
// with the Sobel weights 1, 2, 1. The depth test is the Sobel difference
// (after - before) over the local depth. The normal test takes the difference
// of the two half-window differences ((after - here) - (here - before)): a hard
// step reads as its full size as in Sobel, but the steady turn of the normals
// across a small sphere or a thin bond reads as ~0 instead of flooding it.
vec3 normal_jump(vec3 before, vec3 here, vec3 after) {
    return (after - here) - (here - before);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_normal, 0) - 1;
    ivec2 at[9];
    vec3 n[9];
    float covered = 0.0;                  // any atom or bond in the window
    for (int k = 0; k < 9; ++k) {
        at[k] = clamp(pixel + (ivec2(k % 3, k / 3) - 1) * u_stride, ivec2(0), last);
        vec4 encoded = texelFetch(t_normal, at[k], 0);
        n[k] = encoded.xyz * 2.0 - 1.0;
        covered += encoded.a;
    }
    vec4 color = texelFetch(t_color, pixel, 0);
    // all background: the normals and the depth are the same everywhere, no edge
    // (and no depth to read, which is most of the screen)
    if (covered == 0.0) {
        o_color = color;
        return;
    }
    float d[9];
    for (int k = 0; k < 9; ++k) {
        d[k] = linear_depth(texelFetch(t_depth, at[k], 0).r);
    }
    vec3 column[3], row[3];
    float depth_column[3], depth_row[3];
    for (int k = 0; k < 3; ++k) {
        column[k] = (n[k] + 2.0 * n[3 + k] + n[6 + k]) * 0.25;
        row[k] = (n[3 * k] + 2.0 * n[3 * k + 1] + n[3 * k + 2]) * 0.25;
        depth_column[k] = (d[k] + 2.0 * d[3 + k] + d[6 + k]) * 0.25;
        depth_row[k] = (d[3 * k] + 2.0 * d[3 * k + 1] + d[3 * k + 2]) * 0.25;
    }
    float normal_gradient = length(vec2(length(normal_jump(column[0], column[1], column[2])),
                                        length(normal_jump(row[0], row[1], row[2]))));
    float depth_gradient = length(vec2(depth_column[2] - depth_column[0], depth_row[2] - depth_row[0]))
                           / max(d[4], 1e-6);
    bool edge = normal_gradient > u_normal_threshold || depth_gradient > u_depth_threshold;
    o_color = edge ? vec4(linear_to_srgb(u_edge_color), 1.0) : color;
}
