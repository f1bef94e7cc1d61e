#version 300 es
// Shadow pass: the atoms' unit sphere mesh seen from a light, position only.
// The same placement as geometry/sphere.vert, so shadows fall where atoms are.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;
in vec3 a_center;
in float a_radius;

void main() {
    gl_Position = u_projection * u_view * vec4(a_center + a_position * a_radius, 1.0);
}
