#version 300 es
// Hull outline of the bonds: one open unit cylinder per bond, atom to atom (not
// two halves, so no seam at the midpoint), drawn with front faces culled and its
// side pushed sideways along the view-space normal. The mesh has no caps, so
// nothing but the sides is extruded.
precision highp float;
#include "common/camera.glsl"
#include "common/hull.glsl"

in vec3 a_position;      // (cos, sin, z) on the unit cylinder
in vec3 a_start;         // per bond: one atom
in vec3 a_end;           // the other atom
in float a_radius;

uniform float u_hull_size;    // the push in clip space per unit w (1 = half the image height)
uniform vec2 u_hull_aspect;   // (height / width, 1): the same width in pixels across and up
uniform float u_hull_limit;   // the most it may push in clip space: a fraction of an atom
uniform float u_hull_gap;     // the hull stands this many radii behind the bond's axis

out vec3 v_normal;       // view space

void main() {
    vec3 axis = a_end - a_start;
    vec3 w = normalize(axis);
    vec3 helper = abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 u = normalize(cross(w, helper));
    vec3 v = cross(w, u);
    vec3 radial = u * a_position.x + v * a_position.y;
    vec3 normal = mat3(u_view) * radial;
    vec3 on_axis = a_start + axis * a_position.z;
    vec4 pos = u_projection * u_view * vec4(on_axis + radial * a_radius, 1.0);
    pos.xy += normal.xy * u_hull_aspect * min(u_hull_size * pos.w, u_hull_limit)
              * hull_taper((u_view * vec4(on_axis, 1.0)).z);
    // on the plane behind the axis point, as geometry/hull_sphere.vert does
    pos.z = hull_plane_ndc((u_view * vec4(on_axis, 1.0)).z - u_hull_gap * a_radius) * pos.w;
    v_normal = normal;
    gl_Position = pos;
}
