#version 300 es
// c = c_s * ao^k in linear light (decode sRGB, multiply, encode); background untouched.
precision highp float;
#include "common/color.glsl"

uniform sampler2D t_color;
uniform sampler2D t_ao;
uniform sampler2D t_normal;
uniform float u_ssao_factor;          // k

out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(t_color, pixel, 0);
    if (u_ssao_factor == 0.0 || texelFetch(t_normal, pixel, 0).a == 0.0) {
        o_color = c;
        return;
    }
    float ao = texelFetch(t_ao, pixel, 0).r;
    o_color = vec4(linear_to_srgb(srgb_to_linear(c.rgb) * pow(max(ao, 0.0), u_ssao_factor)), c.a);
}
