#version 300 es
// One unit-sphere mesh instanced per atom.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;      // unit sphere vertex, also its normal
in vec3 a_center;        // per atom
in float a_radius;
in vec3 a_color;         // linear RGB

out vec3 v_position;     // view space
out vec3 v_normal;       // view space
out vec3 v_color;
flat out vec3 v_object_key;   // the atom's position: its object ID (common/object_id.glsl)

void main() {
    vec4 view_pos = u_view * vec4(a_center + a_position * a_radius, 1.0);
    v_position = view_pos.xyz;
    v_normal = mat3(u_view) * a_position;
    v_color = a_color;
    v_object_key = a_center;
    gl_Position = u_projection * view_pos;
}
