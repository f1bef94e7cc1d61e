#version 300 es
// `edgePost`, pass 2 of 3: along the rows, the squared distance to the nearest
// start of a line within u_radius pixels (the first half of an exact Euclidean
// distance transform, molstyle/render/effects/edge.py), and the nearest depth
// of the silhouettes among them.
precision highp float;
precision highp int;

uniform sampler2D t_seed;
uniform int u_radius;

out vec4 o_spread;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int last = textureSize(t_seed, 0).x - 1;
    vec3 best = vec3(1e30);
    for (int dx = -u_radius; dx <= u_radius; ++dx) {
        vec4 seed = texelFetch(t_seed, ivec2(clamp(pixel.x + dx, 0, last), pixel.y), 0);
        float square = float(dx * dx);
        best = min(best, vec3(seed.r + square, seed.g, seed.b + square));
    }
    o_spread = vec4(best, 0.0);
}
