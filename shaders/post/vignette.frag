#version 300 es
// `vignettePost`: the image goes toward u_vignette_color with the distance from
// its centre d (1 at the corners): by strength * smoothstep(radius, radius +
// softness, d). Mixed in linear light; the colour target holds sRGB.
precision highp float;
#include "common/color.glsl"

uniform sampler2D t_color;
uniform vec2 u_texel;
uniform float u_strength;
uniform float u_radius;
uniform float u_softness;
uniform vec3 u_vignette_color;   // linear RGB

out vec4 o_color;

void main() {
    vec4 color = texelFetch(t_color, ivec2(gl_FragCoord.xy), 0);
    vec2 from_centre = gl_FragCoord.xy * u_texel * 2.0 - 1.0;
    float d = length(from_centre) * 0.70710678;
    float amount = u_strength * smoothstep(u_radius, u_radius + u_softness, d);
    o_color = vec4(linear_to_srgb(mix(srgb_to_linear(color.rgb), u_vignette_color, amount)), color.a);
}
