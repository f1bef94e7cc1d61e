#version 300 es
// `depthCuePost`: fog by the molecule's normalised linear depth (0 front, 1 back),
// 0 before u_start, rising linearly to u_strength at u_end. Mixed in linear light;
// background pixels (depth 1) are left as they are.
precision highp float;
#include "common/color.glsl"
#include "common/depth.glsl"

uniform sampler2D t_color;
uniform sampler2D t_depth;
uniform vec2 u_depth_range;     // the molecule's front and back, view distances
uniform float u_start;
uniform float u_end;
uniform float u_strength;
uniform vec3 u_fog_color;       // linear RGB

out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 color = texelFetch(t_color, pixel, 0);
    float d = texelFetch(t_depth, pixel, 0).r;
    if (d >= 1.0) {
        o_color = color;
        return;
    }
    float t = (linear_depth(d) - u_depth_range.x) / max(u_depth_range.y - u_depth_range.x, 1e-4);
    float rise = u_end > u_start ? clamp((t - u_start) / (u_end - u_start), 0.0, 1.0) : step(u_start, t);
    float fog = u_strength * rise;
    o_color = vec4(linear_to_srgb(mix(srgb_to_linear(color.rgb), u_fog_color, fog)), color.a);
}
