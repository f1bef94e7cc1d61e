#version 300 es
// The accumulated mean (half float) into an RGBA8 texture for the screen.
precision highp float;

uniform sampler2D t_color;
in vec2 v_uv;
out vec4 o_color;

void main() {
    o_color = vec4(texelFetch(t_color, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
