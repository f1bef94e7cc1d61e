#version 300 es
// Progressive accumulation (molstyle/render/accumulate.py): the running mean of
// jittered frames, history + (new - history) * weight with weight 1 / (n + 1),
// of the sRGB-encoded values, as `--supersample` averages its blocks.
precision highp float;

uniform sampler2D t_color;      // this frame
uniform sampler2D t_history;    // the mean so far
uniform float u_weight;

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 current = texelFetch(t_color, pixel, 0).rgb;
    vec3 history = texelFetch(t_history, pixel, 0).rgb;
    o_color = vec4(mix(history, current, u_weight), 1.0);
}
