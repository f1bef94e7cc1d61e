#version 300 es
// `edgePost`: one point per 8x8 tile of the pass's area (molstyle/render/effects/edge.py),
// drawn where the tile's kind (edge_tiles.frag: 0, 1, 2 for texels 0, 0.5, 1) is
// u_kind, moved out of the clip volume elsewhere. A point covers whole 4x4 blocks, so llvmpipe shades them without
// a coverage mask; a fragment-level skip (discard, a branch) would not be cheaper.
precision highp float;
precision highp int;
#include "common/color.glsl"

uniform sampler2D t_tiles;
uniform ivec2 u_first_tile;   // the area's first tile
uniform int u_across;         // the area's tiles per row
uniform int u_kind;           // the tiles to draw: 2 seed, 1 copy
uniform vec2 u_texel;         // 1 / the target's size
uniform vec3 u_edge_color;    // linear RGB

flat out vec3 v_ink;          // u_edge_color sRGB-encoded: a point's, not each pixel's, work

const float TILE = 8.0;       // edge.py: TILE

void main() {
    ivec2 tile = u_first_tile + ivec2(gl_VertexID % u_across, gl_VertexID / u_across);
    int kind = int(texelFetch(t_tiles, tile, 0).r * 2.0 + 0.5);
    vec2 size = 1.0 / u_texel;
    // a point whose centre lies off the target is not drawn: a tile past its far
    // edge moves back inside (its pixels drawn twice, the same), a target smaller
    // than a tile gets one centred point
    vec2 centre = min(vec2(tile) * TILE + 0.5 * TILE, size - 0.5 * TILE);
    centre = mix(centre, 0.5 * size, lessThan(size, vec2(TILE)));
    gl_Position = kind == u_kind ? vec4(centre * u_texel * 2.0 - 1.0, 0.0, 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
    gl_PointSize = TILE;
    v_ink = linear_to_srgb(u_edge_color);
}
