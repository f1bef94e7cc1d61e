#version 300 es
// `edgePost` at a stride of one pixel: the tiles where no line can start
// (edge_tiles.frag) keep their colour, texel for texel.
precision highp float;

uniform sampler2D t_color;

out vec4 o_color;

void main() {
    o_color = texelFetch(t_color, ivec2(gl_FragCoord.xy), 0);
}
