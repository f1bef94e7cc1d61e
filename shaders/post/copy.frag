#version 300 es
// Present: the finished colour target onto the screen or the output image.
precision highp float;
uniform sampler2D t_color;
in vec2 v_uv;
out vec4 o_color;

void main() {
    o_color = vec4(texture(t_color, v_uv).rgb, 1.0);
}
