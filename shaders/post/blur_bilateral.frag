#version 300 es
// One direction of the bilateral ("smart") Gaussian blur of the occlusion: a
// neighbour counts only if its depth and normal are close to the centre's, so
// occlusion never bleeds across a silhouette. Run twice (x, then y). The
// occlusion is half resolution (post/ssao.frag): its texel (x, y) stands for the
// full-resolution pixel (2x, 2y), whose depth and normal it is compared by.
precision highp float;
precision highp int;
#include "common/depth.glsl"

#define MAX_RADIUS 32
const float DEPTH_TOLERANCE = 0.03;   // of the molecule's depth extent
const float NORMAL_TOLERANCE = 0.8;   // least cosine between the normals

uniform sampler2D t_ao;
uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform vec2 u_depth_range;
uniform vec2 u_direction;             // (1, 0) or (0, 1)
uniform int u_blur_radius;            // texels of t_ao: the Gaussian's reach
uniform int u_noise_size;             // the SSAO noise tile, texels of t_ao

out vec4 o_ao;

// A Gaussian convolved with a box one noise tile wide (half weight at its ends):
// every phase of the tile counts equally, so the tile's period cancels exactly
// where no neighbour is rejected, which the Gaussian alone leaves at ~30 %.
float tile_weight(int i, float sigma) {
    int half_tile = u_noise_size / 2;
    float w = 0.0;
    for (int j = -MAX_RADIUS; j <= MAX_RADIUS; ++j) {
        if (j < -half_tile) continue;
        if (j > half_tile) break;
        float d = float(i - j);
        w += (abs(j) == half_tile ? 0.5 : 1.0) * exp(-d * d / (2.0 * sigma * sigma));
    }
    return w;
}

// The variance of tile_weight's box, in texels squared.
float tile_variance() {
    int half_tile = u_noise_size / 2;
    float v = 0.0;
    for (int j = 1; j <= MAX_RADIUS; ++j) {
        if (j > half_tile) break;
        v += 2.0 * (j == half_tile ? 0.5 : 1.0) * float(j * j);
    }
    return v / float(max(u_noise_size, 1));
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_ao, 0) - 1;
    ivec2 full_last = textureSize(t_depth, 0) - 1;
    vec4 centre_normal = texelFetch(t_normal, min(pixel * 2, full_last), 0);
    float centre_ao = texelFetch(t_ao, pixel, 0).r;
    if (centre_normal.a == 0.0) {
        o_ao = vec4(centre_ao);
        return;
    }
    vec3 n = centre_normal.xyz * 2.0 - 1.0;
    float z = linear_depth(texelFetch(t_depth, min(pixel * 2, full_last), 0).r);
    float tolerance = DEPTH_TOLERANCE * max(u_depth_range.y - u_depth_range.x, 1e-4);
    // the spread (variance) of the declared Gaussian, shared with the tile's box:
    // wider would spread the creases' darkness onto the lit surface around them
    float sigma = max(float(u_blur_radius) * 0.5, 0.5);
    sigma = sqrt(max(sigma * sigma - tile_variance(), 0.0625));
    ivec2 stride = ivec2(u_direction);
    float sum = 0.0;
    float weights = 0.0;
    int reach = u_blur_radius + u_noise_size / 2;
    for (int i = -MAX_RADIUS; i <= MAX_RADIUS; ++i) {
        if (i < -reach) continue;
        if (i > reach) break;
        ivec2 at = clamp(pixel + stride * i, ivec2(0), last);
        ivec2 full = min(at * 2, full_last);
        vec4 other = texelFetch(t_normal, full, 0);
        if (other.a == 0.0) continue;
        if (dot(other.xyz * 2.0 - 1.0, n) < NORMAL_TOLERANCE) continue;
        if (abs(linear_depth(texelFetch(t_depth, full, 0).r) - z) > tolerance) continue;
        float w = tile_weight(i, sigma);
        sum += w * texelFetch(t_ao, at, 0).r;
        weights += w;
    }
    o_ao = vec4(weights > 0.0 ? sum / weights : centre_ao);
}
