#version 300 es
// One direction of the bilateral ("smart") Gaussian blur of the occlusion: a
// neighbour counts only if its depth and normal are close to the centre's, so
// occlusion never bleeds across a silhouette. Run twice (x, then y). The
// occlusion is half resolution (post/ssao.frag) and carries, per texel, the view
// z and normal (x, y) of the full-resolution pixel it stands for: (ao, z, n.x,
// n.y), z = 0 for the background. One read per tap; the output has the same layout.
precision highp float;
precision highp int;

#define MAX_RADIUS 32
const float DEPTH_TOLERANCE = 0.03;   // of the molecule's depth extent
const float NORMAL_TOLERANCE = 0.8;   // least cosine between the normals

uniform highp sampler2D t_ao;
uniform vec2 u_depth_range;
uniform vec2 u_direction;             // (1, 0) or (0, 1)
uniform int u_reach;                  // texels of t_ao either side of the centre
// u_weights[|i|]: a Gaussian convolved with a box one noise tile wide (half weight
// at its ends), so every phase of the tile counts equally and the tile's period
// cancels exactly where no neighbour is rejected, which the Gaussian alone leaves
// at ~30 %. Computed once on the CPU (render/effects/ssao.py: blur_weights): a
// loop over the box per tap cost llvmpipe 80 ms a frame.
uniform float u_weights[MAX_RADIUS + 1];

out vec4 o_ao;

// A visible surface's view normal faces the eye: z from x and y.
vec3 unpacked_normal(vec2 xy) {
    return vec3(xy, sqrt(max(1.0 - dot(xy, xy), 0.0)));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_ao, 0) - 1;
    vec4 centre = texelFetch(t_ao, pixel, 0);
    if (centre.y == 0.0) {
        o_ao = centre;
        return;
    }
    vec3 n = unpacked_normal(centre.zw);
    float tolerance = DEPTH_TOLERANCE * max(u_depth_range.y - u_depth_range.x, 1e-4);
    ivec2 stride = ivec2(u_direction);
    float sum = 0.0;
    float weights = 0.0;
    for (int i = -u_reach; i <= u_reach; ++i) {
        vec4 other = texelFetch(t_ao, clamp(pixel + stride * i, ivec2(0), last), 0);
        // one test for the three rejections, no branch: llvmpipe masks a branch's
        // lanes rather than jumping, so each `continue` cost its mask bookkeeping
        bool near = other.y != 0.0 && abs(other.y - centre.y) <= tolerance
                    && dot(unpacked_normal(other.zw), n) >= NORMAL_TOLERANCE;
        float w = near ? u_weights[abs(i)] : 0.0;
        sum += w * other.x;
        weights += w;
    }
    o_ao = vec4(weights > 0.0 ? sum / weights : centre.x, centre.yzw);
}
