#version 300 es
// `edgePost`, pass 3 of 3 (DESIGN.md §3; molstyle/render/effects/edge.py): the
// lines drawn. Down the columns of the row pass (edge_spread.frag), a pixel is
// ink where the Euclidean distance to a silhouette's start (edge_seed.frag) is
// at most u_silhouette_radius and the pixel is not nearer than that silhouette
// (its far side: an outline that never covers the object in front, so small
// atoms and thin bonds keep their colour), or where the distance to a centred
// line (a junction, a crease) is at most u_centred_radius. Lines are then as
// wide as the radii say all along, single and unbroken, at any stride.
// u_line_opacity fades them with the size on screen of what is drawn.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/depth.glsl"

uniform sampler2D t_color;
uniform sampler2D t_depth;
uniform sampler2D t_spread;
uniform int u_radius;
uniform float u_silhouette_radius;  // pixels beyond the seed, on the far side
uniform float u_centred_radius;     // pixels beyond the seed, either side
uniform vec3 u_edge_color;          // linear RGB
uniform float u_line_opacity;       // 0..1, from the atoms' size on screen

out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int last = textureSize(t_spread, 0).y - 1;
    float depth = linear_depth(texelFetch(t_depth, pixel, 0).r) * (1.0 + 1e-5);
    // rounded disks: d^2 <= r^2 + r is d <= r + 0.5 on the pixel grid, less its corners
    float silhouette = u_silhouette_radius * (u_silhouette_radius + 1.0);
    float centred = u_centred_radius * (u_centred_radius + 1.0);
    float ink = 0.0;
    for (int dy = -u_radius; dy <= u_radius; ++dy) {
        vec4 spread = texelFetch(t_spread, ivec2(pixel.x, clamp(pixel.y + dy, 0, last)), 0);
        float square = float(dy * dy);
        ink = max(ink, step(spread.r + square, silhouette) * step(spread.g, depth));
        ink = max(ink, step(spread.b + square, centred));
    }
    vec4 color = texelFetch(t_color, pixel, 0);
    o_color = vec4(mix(color.rgb, linear_to_srgb(u_edge_color), ink * u_line_opacity), max(color.a, ink));
}
