#version 300 es
// One open unit-cylinder mesh (z from 0 to 1, radius 1) instanced per half-bond.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;      // (cos, sin, z) on the unit cylinder
in vec3 a_start;         // per half-bond: the atom end
in vec3 a_end;           // the bond's midpoint
in float a_radius;
in vec3 a_color;         // linear RGB

out vec3 v_position;
out vec3 v_normal;
out vec3 v_color;
flat out vec3 v_object_key;   // the atom's position: its object ID (common/object_id.glsl)

void main() {
    vec3 axis = a_end - a_start;
    vec3 w = normalize(axis);
    // any unit vector not parallel to the axis gives the cross-section basis
    vec3 helper = abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 u = normalize(cross(w, helper));
    vec3 v = cross(w, u);
    vec3 radial = u * a_position.x + v * a_position.y;
    vec4 view_pos = u_view * vec4(a_start + axis * a_position.z + radial * a_radius, 1.0);
    v_position = view_pos.xyz;
    v_normal = mat3(u_view) * radial;
    v_color = a_color;
    v_object_key = a_start;
    gl_Position = u_projection * view_pos;
}
