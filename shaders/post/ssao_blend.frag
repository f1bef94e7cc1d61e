#version 300 es
// c = c_s * ao^k in linear light (sRGB decoded, multiplied, encoded: `darkened`);
// background untouched.
// The occlusion is half resolution (texel (x, y) stands for pixel (2x, 2y), and
// holds (ao, view z) of that pixel: post/ssao.frag): it is
// upsampled bilinearly where the four texels around the pixel lie at its depth,
// and from the one nearest its depth where they do not (a silhouette), so no
// occlusion crosses from one surface to another.
precision highp float;
precision highp int;
#include "common/depth.glsl"

const float DEPTH_TOLERANCE = 0.03;   // of the molecule's depth extent, as in blur_bilateral.frag

uniform sampler2D t_color;
uniform highp sampler2D t_ao;
uniform highp sampler2D t_depth;
uniform vec2 u_depth_range;
uniform float u_ssao_factor;          // k

out vec4 o_color;

// Texel (x, y) sits on pixel (2x, 2y), so a pixel lies on a texel, halfway between
// two or amid four: the bilinear weights are 1 or halves, i.e. the mean of the
// four texels at lower + (0 or its odd offset), duplicates included. Straight-line
// code: llvmpipe runs every branch of a loop over weights anyway.
float upsampled_ao(ivec2 pixel, float depth) {
    ivec2 last = textureSize(t_ao, 0) - 1;
    float z = -linear_depth(depth);
    float tolerance = DEPTH_TOLERANCE * max(u_depth_range.y - u_depth_range.x, 1e-4);
    ivec2 lower = pixel >> 1;
    ivec2 odd = pixel & 1;
    vec2 a = texelFetch(t_ao, min(lower, last), 0).xy;
    vec2 b = texelFetch(t_ao, min(lower + ivec2(odd.x, 0), last), 0).xy;
    vec2 c = texelFetch(t_ao, min(lower + ivec2(0, odd.y), last), 0).xy;
    vec2 d = texelFetch(t_ao, min(lower + odd, last), 0).xy;
    vec4 gaps = abs(vec4(a.y, b.y, c.y, d.y) - z);   // the background's z = 0 is never near
    // selects, not branches (llvmpipe would run both sides under masks anyway)
    float nearest = a.x, gap = gaps.x;
    nearest = gaps.y < gap ? b.x : nearest; gap = min(gap, gaps.y);
    nearest = gaps.z < gap ? c.x : nearest; gap = min(gap, gaps.z);
    nearest = gaps.w < gap ? d.x : nearest;
    return all(lessThanEqual(gaps, vec4(tolerance))) ? (a.x + b.x + c.x + d.x) * 0.25 : nearest;
}

// encode(decode(c) * g) without decoding and encoding (six powers per pixel, a third
// of the pass on llvmpipe), g = ao^k: where c and the result lie on sRGB's power
// segment it is (c + 0.055) * g^(1/2.4) - 0.055; where c lies on its linear one
// (c < 0.04045, so does the result) c * g; where only the result does (darker than
// 0.04045), a quartic in (y + 0.055) of the power form y, within 0.02 of an 8-bit
// step of the exact 12.92 * ((y + 0.055) / 1.055)^2.4 (fitted by least squares).
vec3 darkened(vec3 c, float ao, float k) {
    float l = log2(max(ao, 1e-6));   // one logarithm for both powers
    float g = exp2(l * k), h = exp2(l * k / 2.4);
    vec3 y = (c + 0.055) * h - 0.055;
    vec3 x = y + 0.055;
    vec3 dark = x * x * (1.75002302 + x * (39.10860257 - x * 115.22179675));
    return clamp(mix(c * g, mix(dark, y, step(0.04045, y)), step(0.04045, c)), 0.0, 1.0);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(t_color, pixel, 0);
    float depth = texelFetch(t_depth, pixel, 0).r;
    float ao = upsampled_ao(pixel, depth);
    bool untouched = u_ssao_factor == 0.0 || depth >= 1.0;   // the background
    o_color = untouched ? c : vec4(darkened(c.rgb, clamp(ao, 0.0, 1.0), u_ssao_factor), c.a);
}
