#version 300 es
// Shadow pass: the half-bonds' unit cylinder seen from a light, position only.
// The same placement as geometry/cylinder.vert.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;
in vec3 a_start;
in vec3 a_end;
in float a_radius;

void main() {
    vec3 axis = a_end - a_start;
    vec3 w = normalize(axis);
    vec3 helper = abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 u = normalize(cross(w, helper));
    vec3 v = cross(w, u);
    vec3 radial = u * a_position.x + v * a_position.y;
    gl_Position = u_projection * u_view * vec4(a_start + axis * a_position.z + radial * a_radius, 1.0);
}
