#version 300 es
// One direction of the layered DoF blur. First pass (u_from_depth): each tap
// weighs by its membership of layer u_layer (all 1 for the plain method). Second
// pass: the weight is the first pass's coverage. Output: rgb the weighted mean
// colour, a the blurred coverage (weights over the Gaussian), so the two passes
// give exactly the 2-D weighted blur.
precision highp float;
precision highp int;
#include "common/depth.glsl"
#include "post/dof_layers.glsl"

#define MAX_TAPS 48

uniform sampler2D t_color;
uniform highp sampler2D t_depth;
uniform vec2 u_direction;
uniform float u_blur_radius;          // pixels (device pixels already)
uniform int u_layer;                  // 0 near, 1 far, 2 all but near
uniform bool u_from_depth;
uniform bool u_soft_edges;

out vec4 o_color;

float membership(ivec2 at, vec4 c) {
    if (!u_from_depth) return c.a;
    if (!u_soft_edges) return 1.0;
    float t = layer_depth(t_depth, at);
    if (u_layer == 0) return near_weight(t);
    return u_layer == 1 ? far_weight(t) : 1.0 - near_weight(t);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_color, 0) - 1;
    float taps = min(ceil(u_blur_radius), float(MAX_TAPS));
    float stride = taps > 0.0 ? u_blur_radius / taps : 0.0;
    float sigma = max(u_blur_radius * 0.5, 0.5);
    vec3 colour = vec3(0.0);
    float weight = 0.0;
    float gauss = 0.0;
    int count = 2 * int(taps) + 1;
    for (int k = 0; k < 2 * MAX_TAPS + 1; ++k) {
        if (k >= count) break;   // the same for every pixel: the loop really ends here
        float offset = float(k - int(taps)) * stride;
        ivec2 at = clamp(pixel + ivec2(u_direction * floor(offset + 0.5)), ivec2(0), last);
        vec4 c = texelFetch(t_color, at, 0);
        float g = exp(-offset * offset / (2.0 * sigma * sigma));
        float w = g * membership(at, c);
        colour += w * c.rgb;
        weight += w;
        gauss += g;
    }
    o_color = vec4(weight > 0.0 ? colour / weight : vec3(0.0), weight / gauss);
}
