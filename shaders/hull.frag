#version 300 es
// Hull outline into the G-buffer: the outline colour, and a normal that carries
// on the silhouette's (sideways, turned toward the viewer) so the edge and
// occlusion effects see the hull as a rim of the object it surrounds.
precision highp float;
#include "common/color.glsl"

uniform vec3 u_outline_color;   // linear RGB

in vec3 v_normal;

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // hulls are lines, no object: ID 0

void main() {
    vec3 n = normalize(vec3(v_normal.xy, abs(v_normal.z)) + vec3(0.0, 0.0, 1e-4));
    o_color = vec4(linear_to_srgb(u_outline_color), 1.0);
    o_id = vec4(0.0);
#ifdef CONNECTOR
    o_normal = vec4(n * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(n * 0.5 + 0.5, 1.0);
#endif
}
