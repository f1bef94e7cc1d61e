#version 300 es
// Hull outline of the atoms (DESIGN.md §3): the unit sphere again, drawn with
// front faces culled, each vertex pushed sideways along its view-space normal.
precision highp float;
#include "common/camera.glsl"
#include "common/hull.glsl"

in vec3 a_position;      // unit sphere vertex, also its normal
in vec3 a_center;        // per atom
in float a_radius;

uniform float u_hull_size;    // the push in clip space per unit w (1 = half the image height)
uniform vec2 u_hull_aspect;   // (height / width, 1): the same width in pixels across and up
uniform float u_hull_limit;   // the most it may push in clip space: a fraction of an atom
uniform float u_hull_gap;     // the hull stands this many radii behind the atom's centre

out vec3 v_normal;       // view space

void main() {
    vec3 normal = mat3(u_view) * a_position;
    vec4 pos = u_projection * u_view * vec4(a_center + a_position * a_radius, 1.0);
    // DESIGN.md writes pos.z; w is the view distance it stands for (with our
    // tight near/far planes clip z is negative at the molecule's front). The
    // limit keeps the line thinner than the atoms where they are small on
    // screen (a protein), so the hull does not bury the molecule in ink.
    pos.xy += normal.xy * u_hull_aspect * min(u_hull_size * pos.w, u_hull_limit)
              * hull_taper((u_view * vec4(a_center, 1.0)).z);
    // every vertex on one plane behind the centre (render/hull.py): the whole
    // width of the line covers what lies farther back, nothing nearer
    pos.z = hull_plane_ndc((u_view * vec4(a_center, 1.0)).z - u_hull_gap * a_radius) * pos.w;
    v_normal = normal;
    gl_Position = pos;
}
