#version 300 es
// `edgePost`: Sobel over the view-space normals and the linear depth, with a
// stride of u_stride pixels (DESIGN.md §3). A pixel is an edge where the normal
// gradient exceeds u_normal_threshold, or the depth gradient exceeds
// u_depth_threshold times the pixel's own depth (so it holds in perspective).
// Both are normalised so that a hard step of d anywhere inside the window reads
// as d: the lines are about 2 * stride pixels wide. Objects under about 3 strides
// across keep their colour (tiny, thin: docs/styles.md). Each texel is fetched
// once; a window of background only reads no depth.
//
// Normal jumps ink only where an atom meets a bond (the window holds both kinds,
// told apart by the normal buffer's alpha): a continuous line of even width
// around every junction, not a dotted one that the normals' angle decides. Where
// two atoms merely intersect at similar depth (space-filling models), or across
// a bond's curvature at a wide stride, there is no line unless u_creases asks
// for every normal jump over the threshold; a normal jump over a small depth
// step (an atom just in front of another) stays a silhouette. u_line_opacity fades the lines with
// the atoms' size on screen (molstyle/render/effects/edge.py): a protein at
// gallery size is a picture, not a mat of ink.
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
uniform bool u_creases;         // every normal jump, not only atom-bond junctions
uniform float u_line_opacity;   // 0..1, from the atoms' size on screen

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

// Behind a silhouette: some pixel of the window is nearer by more than the threshold.
bool far_side(float d[9]) {
    float nearest = d[0];
    for (int k = 1; k < 9; ++k) nearest = min(nearest, d[k]);
    return d[4] - nearest > u_depth_threshold * d[4];
}

// On the near side of a silhouette, ink only objects at least 3 strides across:
// the pixel that far inward (away from the depth step) must still be the same
// surface. Small atoms and thin bonds then keep their colour, and a protein seen
// whole stays a picture of atoms instead of a sheet of ink.
bool thin(ivec2 pixel, ivec2 last, float d[9], float depth_column[3], float depth_row[3]) {
    vec2 toward_far = vec2(depth_column[2] - depth_column[0], depth_row[2] - depth_row[0]);
    vec2 inward = -normalize(toward_far + vec2(1e-12));
    ivec2 inside = clamp(pixel + ivec2(round(inward * 3.0 * float(u_stride))), ivec2(0), last);
    if (texelFetch(t_normal, inside, 0).a == 0.0) return true;
    float depth_inside = linear_depth(texelFetch(t_depth, inside, 0).r);
    return abs(depth_inside - d[4]) > u_depth_threshold * d[4];
}

// On a sphere or across a cylinder, n.xy changes by stride / R per stride (R the
// radius in pixels). The smaller of the two one-sided changes along an axis
// ignores a crease's jump on one side; when even that says the object is under
// about 3 strides in radius, its creases would only flood it with ink.
bool tiny(vec3 column[3], vec3 row[3]) {
    float across = min(length(column[1].xy - column[0].xy), length(column[2].xy - column[1].xy));
    float down = min(length(row[1].xy - row[0].xy), length(row[2].xy - row[1].xy));
    return max(across, down) > 1.0 / 3.0;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_normal, 0) - 1;
    ivec2 at[9];
    vec3 n[9];
    float covered = 0.0;                  // any atom or bond in the window
    bool atoms = false, bonds = false;    // which kinds the window holds
    for (int k = 0; k < 9; ++k) {
        at[k] = clamp(pixel + (ivec2(k % 3, k / 3) - 1) * u_stride, ivec2(0), last);
        vec4 encoded = texelFetch(t_normal, at[k], 0);
        n[k] = encoded.xyz * 2.0 - 1.0;
        covered += encoded.a;
        atoms = atoms || encoded.a > 0.75;
        bonds = bonds || (encoded.a > 0.25 && encoded.a < 0.75);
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
    bool depth_edge = depth_gradient > u_depth_threshold;
    if (depth_edge && !far_side(d) && thin(pixel, last, d, depth_column, depth_row)) {
        depth_edge = false;   // a small atom or thin bond keeps its colour; the ink goes outside it
    }
    bool crease = normal_gradient > u_normal_threshold && !tiny(column, row);
    bool junction = atoms && bonds && normal_gradient > 0.25 * u_normal_threshold;
    // a normal jump with a depth step (a quarter of the depth edge's) is one
    // object over another, nearer by less than the depth threshold: a silhouette;
    // without one it is where two surfaces merely meet (creases only)
    bool occluding = depth_gradient > 0.25 * u_depth_threshold;
    bool edge = depth_edge || junction || ((u_creases || occluding) && crease);
    vec3 ink = mix(color.rgb, linear_to_srgb(u_edge_color), u_line_opacity);
    o_color = edge ? vec4(ink, 1.0) : color;
}
