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
#ifdef HULL_GAPS
// HULL_GAPS (render/hull_gaps.py): no depth of its own, so the quad's (behind
// everything) is tested before this shader runs. Mode 1 writes the line's depth
// level into the key target (blended by MIN); mode 2 inks the pixel where the
// one-pixel ring of a line more than a radius nearer or farther lies too.
uniform int u_hull_mode;
uniform highp sampler2D t_hull_keys;   // mode 2: mode 1's keys
uniform float u_hull_apart;            // how much nearer or farther the other line must be (view units)
#endif

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // hulls are lines, no object: ID 0

void main() {
#ifdef HULL_GAPS
    vec2 keys = vec2(2.0);
    if (u_hull_mode == 2) {          // test the pixel before the ray: most have no ring
        keys = texelFetch(t_hull_keys, ivec2(gl_FragCoord.xy), 0).xy * 255.0;
        if (keys.x > 254.5) discard;
    }
#endif
    Hit hit = cast_ray(true);
    if (!hit.found) discard;
    // the centre (or axis point) lies one inflated radius inside the hit, along its normal
    float center = hit.position.z - hit.normal.z * v_axis_radius.w;
#ifdef HULL_GAPS
    float level = hull_level(center, u_hull_depth_range);
    if (u_hull_mode == 1) {
        o_color = vec4(level, 254.0 - level, 0.0, 0.0) / 255.0;
        return;
    }
    float apart = u_hull_apart / max(u_hull_depth_range.y - u_hull_depth_range.x, 1e-6) * 254.0;
    if (keys.x > level - apart && 254.0 - keys.y < level + apart) discard;   // none far enough
#else
    float plane = center - v_hull_gap;
    float ndc = hull_plane_ndc(plane);
    if (ndc < -1.0) discard;      // in front of the near plane
    gl_FragDepth = ndc * 0.5 + 0.5;
#endif
    vec3 n = normalize(vec3(hit.normal.xy, abs(hit.normal.z)) + vec3(0.0, 0.0, 1e-4));
    o_color = vec4(linear_to_srgb(u_outline_color), 1.0);
    o_id = vec4(0.0);
#ifdef CONNECTOR
    o_normal = vec4(n * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(n * 0.5 + 0.5, 1.0);
#endif
}
