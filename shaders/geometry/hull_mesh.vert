#version 300 es
// Hull outline of a whole mesh (the cartoon), as geometry/hull_sphere.vert does
// for atoms: back faces pushed sideways along their view-space normal.
precision highp float;
#include "common/camera.glsl"
#include "common/hull.glsl"

in vec3 a_position;
in vec3 a_normal;

uniform float u_hull_size;    // the push in clip space per unit w (1 = half the image height)
uniform vec2 u_hull_aspect;   // (height / width, 1): the same width in pixels across and up
uniform float u_hull_limit;   // the most it may push in clip space: a fraction of the tube

out vec3 v_normal;       // view space

void main() {
    vec3 normal = mat3(u_view) * a_normal;
    vec4 pos = u_projection * u_view * vec4(a_position, 1.0);
    pos.xy += normal.xy * u_hull_aspect * min(u_hull_size * pos.w, u_hull_limit)
              * hull_taper((u_view * vec4(a_position, 1.0)).z);
    v_normal = normal;
    gl_Position = pos;
}
