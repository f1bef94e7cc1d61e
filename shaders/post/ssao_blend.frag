#version 300 es
// c = c_s * ao^k in linear light (decode sRGB, multiply, encode); background untouched.
// The occlusion is half resolution (texel (x, y) stands for pixel (2x, 2y), and
// holds (ao, view z) of that pixel: post/ssao.frag): it is
// upsampled bilinearly where the four texels around the pixel lie at its depth,
// and from the one nearest its depth where they do not (a silhouette), so no
// occlusion crosses from one surface to another.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/depth.glsl"

const float DEPTH_TOLERANCE = 0.03;   // of the molecule's depth extent, as in blur_bilateral.frag

uniform sampler2D t_color;
uniform highp sampler2D t_ao;
uniform sampler2D t_normal;
uniform highp sampler2D t_depth;
uniform vec2 u_depth_range;
uniform float u_ssao_factor;          // k

out vec4 o_color;

float upsampled_ao(ivec2 pixel) {
    ivec2 last = textureSize(t_ao, 0) - 1;
    float z = -linear_depth(texelFetch(t_depth, pixel, 0).r);
    float tolerance = DEPTH_TOLERANCE * max(u_depth_range.y - u_depth_range.x, 1e-4);
    vec2 at = vec2(pixel) * 0.5;              // texel (x, y) sits on pixel (2x, 2y)
    vec2 lower = floor(at);
    vec2 f = at - lower;
    float sum = 0.0, weights = 0.0, nearest = 1.0, nearest_gap = 1e30;
    bool smooth_here = true;
    for (int k = 0; k < 4; ++k) {
        ivec2 step = ivec2(k & 1, k >> 1);
        vec2 w2 = mix(1.0 - f, f, vec2(step));
        float w = w2.x * w2.y;
        if (w == 0.0) continue;
        ivec2 texel = min(ivec2(lower) + step, last);
        vec2 ao_z = texelFetch(t_ao, texel, 0).xy;
        float ao = ao_z.x;
        float gap = abs(ao_z.y - z);   // the background's z = 0 is never near
        smooth_here = smooth_here && gap <= tolerance;
        if (gap < nearest_gap) {
            nearest_gap = gap;
            nearest = ao;
        }
        sum += w * ao;
        weights += w;
    }
    return smooth_here ? sum / weights : nearest;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(t_color, pixel, 0);
    if (u_ssao_factor == 0.0 || texelFetch(t_normal, pixel, 0).a == 0.0) {
        o_color = c;
        return;
    }
    float ao = upsampled_ao(pixel);
    o_color = vec4(linear_to_srgb(srgb_to_linear(c.rgb) * pow(max(ao, 0.0), u_ssao_factor)), c.a);
}
