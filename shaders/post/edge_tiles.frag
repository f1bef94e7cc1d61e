#version 300 es
// `edgePost` at a stride of one pixel: what each 8x8 tile of pixels needs
// (molstyle/render/effects/edge.py). Texel (x, y) stands for pixels 8x..8x+7,
// 8y..8y+7:
//   1    a pixel of the tile or of the ring one pixel around it is covered (the
//        normal buffer's alpha), the crosses that edge_seed.frag compares: the seed;
//   0.5  none is (two background pixels are no edge, so no line starts there) but
//        a pixel's colour is not the background the output was filled with: a copy
//        (edge_keep.frag);
//   0    neither: the output already holds the tile, nothing is drawn there.
// edge_tiles.vert draws a point per tile of one kind.
precision highp float;
precision highp int;

uniform sampler2D t_normal;
uniform sampler2D t_color;
uniform vec4 u_background;   // what the output holds before the pass

out vec4 o_tiles;

const int TILE = 8;   // edge.py: TILE

void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * TILE;
    ivec2 last = textureSize(t_normal, 0) - 1;
    float covered = 0.0, differs = 0.0;
    for (int y = -1; y <= TILE; ++y) {
        for (int x = -1; x <= TILE; ++x) {
            covered = max(covered, texelFetch(t_normal, clamp(first + ivec2(x, y), ivec2(0), last), 0).a);
        }
    }
    for (int y = 0; y < TILE; ++y) {
        for (int x = 0; x < TILE; ++x) {
            // the same byte, kept or written: within half an 8-bit step
            vec4 step = abs(texelFetch(t_color, min(first + ivec2(x, y), last), 0) - u_background);
            differs = max(differs, max(max(step.r, step.g), max(step.b, step.a)));
        }
    }
    o_tiles = vec4(covered > 0.0 ? 1.0 : differs >= 0.5 / 255.0 ? 0.5 : 0.0);
}
