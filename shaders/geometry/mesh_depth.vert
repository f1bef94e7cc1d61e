#version 300 es
// Shadow pass: a whole mesh (the cartoon) seen from a light, position only.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;

void main() {
    gl_Position = u_projection * u_view * vec4(a_position, 1.0);
}
