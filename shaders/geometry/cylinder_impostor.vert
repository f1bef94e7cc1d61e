#version 300 es
// A ray-cast open cylinder (geometry/impostor_raycast.glsl) in its bounding box,
// one box per half-bond: its front faces cover the cylinder's whole image in
// perspective and orthographic alike, and its back faces do for the passes that
// draw back faces only (hull, shadow). HULL adds the hull width to the radius.
precision highp float;
#include "common/camera.glsl"

in vec3 a_position;      // box corner: (+-1, +-1) across the axis, 0 or 1 along it
in vec3 a_start;         // per half-bond: the atom end (the whole bond for the hull)
in vec3 a_end;           // the bond's midpoint (the other atom for the hull)
in float a_radius;
in vec3 a_color;         // linear RGB

#ifdef HULL
uniform float u_hull_size;    // as in geometry/hull_cylinder.vert
uniform float u_hull_limit;
#endif

out vec3 v_position;
out vec3 v_offset;
flat out vec4 v_axis_radius;
flat out vec3 v_color;

void main() {
    vec3 start = (u_view * vec4(a_start, 1.0)).xyz;
    vec3 axis = mat3(u_view) * (a_end - a_start);
    float radius = a_radius;
#ifdef HULL
    bool orthographic = u_projection[2][3] == 0.0;
    float w = orthographic ? 1.0 : -(start.z + 0.5 * axis.z);
    radius += min(u_hull_size * w, u_hull_limit) / u_projection[1][1];
#endif
    vec3 along = normalize(axis);
    vec3 helper = abs(along.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    vec3 u = normalize(cross(along, helper));
    vec3 v = cross(along, u);
    v_offset = (u * a_position.x + v * a_position.y) * radius + axis * a_position.z;
    v_position = start + v_offset;
    v_axis_radius = vec4(axis, radius);
    v_color = a_color;
    gl_Position = u_projection * vec4(v_position, 1.0);
}
