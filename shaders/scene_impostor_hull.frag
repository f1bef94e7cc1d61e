#version 300 es
// Hull outline for impostors: the inflated sphere or cylinder (the vertex shader
// adds the hull width to the radius), its far side ray-cast, in the outline
// colour. Like hull.frag, the normal is the silhouette's turned toward the viewer,
// so edge and occlusion effects see the hull as a rim of the object.
precision highp float;
#include "common/color.glsl"
#include "geometry/impostor_raycast.glsl"

uniform vec3 u_outline_color;   // linear RGB

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // hulls are lines, no object: ID 0

void main() {
    Hit hit = cast_ray(true);
    float depth;
    if (!hit.found || !hit_depth(hit.position, depth)) discard;
    gl_FragDepth = depth;
    vec3 n = normalize(vec3(hit.normal.xy, abs(hit.normal.z)) + vec3(0.0, 0.0, 1e-4));
    o_color = vec4(linear_to_srgb(u_outline_color), 1.0);
    o_id = vec4(0.0);
#ifdef CONNECTOR
    o_normal = vec4(n * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(n * 0.5 + 0.5, 1.0);
#endif
}
