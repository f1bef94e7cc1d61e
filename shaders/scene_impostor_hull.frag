#version 300 es
// Hull outline for impostors: the inflated sphere or cylinder (the vertex shader
// adds the hull width to the radius), its far side ray-cast for coverage and
// normal, in the outline colour. Its depth is the plane v_hull_gap behind the
// centre or the axis point (molstyle/render/hull.py), as the mesh hull's. Like
// hull.frag, the normal is the silhouette's turned toward the viewer, so edge and
// occlusion effects see the hull as a rim of the object.
precision highp float;
#include "common/color.glsl"
#include "geometry/impostor_raycast.glsl"
#include "common/hull.glsl"

uniform vec3 u_outline_color;   // linear RGB

flat in float v_hull_gap;

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // hulls are lines, no object: ID 0

void main() {
    Hit hit = cast_ray(true);
    if (!hit.found) discard;
    // the centre (or axis point) lies one inflated radius inside the hit, along its normal
    float plane = hit.position.z - hit.normal.z * v_axis_radius.w - v_hull_gap;
    float ndc = hull_plane_ndc(plane);
    if (ndc < -1.0) discard;      // in front of the near plane
    gl_FragDepth = ndc * 0.5 + 0.5;
    vec3 n = normalize(vec3(hit.normal.xy, abs(hit.normal.z)) + vec3(0.0, 0.0, 1e-4));
    o_color = vec4(linear_to_srgb(u_outline_color), 1.0);
    o_id = vec4(0.0);
#ifdef CONNECTOR
    o_normal = vec4(n * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(n * 0.5 + 0.5, 1.0);
#endif
}
