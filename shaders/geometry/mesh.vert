#version 300 es
// A whole triangle mesh in molecule coordinates (the cartoon): position, normal
// and colour per vertex, no instancing.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;
in vec3 a_normal;
in vec3 a_color;         // linear RGB

out vec3 v_position;     // view space
out vec3 v_normal;       // view space
out vec3 v_color;
// its object ID (common/object_id.glsl): the cartoon is one object per shader
// instance; the outline lines it where it meets atoms, other instances and the background
flat out vec3 v_object_key;

void main() {
    vec4 view_pos = u_view * vec4(a_position, 1.0);
    v_position = view_pos.xyz;
    v_normal = mat3(u_view) * a_normal;
    v_color = a_color;
    v_object_key = vec3(0.0);
    gl_Position = u_projection * view_pos;
}
