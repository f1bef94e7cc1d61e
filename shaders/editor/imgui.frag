#version 300 es
// The editor panel: vertex colour times ImGui's texture (the font atlas, mostly).
precision highp float;
uniform sampler2D t_texture;
in vec2 v_uv;
in vec4 v_color;
out vec4 o_color;

void main() {
    o_color = v_color * texture(t_texture, v_uv);
}
