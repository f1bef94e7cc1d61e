#version 300 es
// A ray-cast sphere (geometry/impostor_raycast.glsl) on one quad per atom. The
// quad faces the eye through the atom's centre and is just big enough to hold
// the sphere's silhouette: in perspective that is the tangent cone's section,
// wider than the radius by d / sqrt(d^2 - r^2). HULL adds the hull width to the
// radius; FAR_SIDE turns the quad's winding round, so the passes that draw back
// faces only (hull, shadow) draw it. FRONT_PLANE moves the quad forward onto the
// plane that touches the sphere's nearest point: every point of the sphere is
// behind it, so the quad's own depth can be early-tested (scene_impostor.frag,
// DEPTH_TESTED) where a ray-cast depth cannot. It stands FRONT_GAP radii in front
// of that point: touching it, the rasterised plane depth and the ray-cast depth
// tie at the sphere's centre and rounding failed the test there (pinholes).
//
// POINT_SPRITE: one vertex an atom, drawn as a point (impostors.py, where spheres are
// a few pixels: llvmpipe's cost per primitive dominates there). The point is the
// screen square round the projected quad, so it holds the silhouette, jitter
// included (u_projection carries it); its constant depth is the view plane
// FRONT_GAP radii in front of the sphere's nearest point, in front of every point
// of the sphere as FRONT_PLANE's quad is. The fragment casts its ray through
// gl_FragCoord (geometry/impostor_raycast.glsl).
precision highp float;
#include "common/camera.glsl"
#ifdef HULL
#include "common/hull.glsl"
#endif

// Every pass of the scene's near side (one pass, the depth pre-pass and the
// depth-tested shading) draws the front-plane quad: the same interpolated rays,
// so the shading's hit meets the pre-pass depth exactly and no pixel whose hit
// grazes an edge is lost between the two (pinholes, tests/render/test_pinholes.py).
#if !defined(FAR_SIDE) && !defined(HULL) && !defined(FRONT_PLANE) && !defined(POINT_SPRITE)
#define FRONT_PLANE
#endif

#ifdef POINT_SPRITE
uniform vec2 u_viewport;      // the target's size, pixels
const float SPRITE_MARGIN = 0.05;  // pixels round the square: rounding at its edges
const float SPRITE_GAP = 0.02;     // radii in front of the sphere (FRONT_GAP)
flat out vec4 v_center;       // view space centre and front plane's z (the ray's start)
#else
in vec3 a_position;      // quad corner (+-1, +-1, 0)
#endif
in vec3 a_center;        // per atom
in float a_radius;
in vec3 a_color;         // linear RGB

#ifdef HULL
uniform float u_hull_size;    // as in geometry/hull_sphere.vert
uniform float u_hull_limit;
uniform float u_hull_gap;
flat out float v_hull_gap;    // how far behind the centre or axis the hull stands (view units)
#endif
#ifdef HULL_GAPS
uniform float u_hull_extra;      // the ring beyond the line (render/hull_gaps.py), clip space per unit w
#endif

#ifdef FRONT_PLANE
const float FRONT_GAP = 0.02;
#endif

#ifndef POINT_SPRITE
out vec3 v_position;
out vec3 v_offset;
#endif
flat out vec4 v_axis_radius;
flat out vec3 v_color;
flat out vec3 v_object_key;   // the atom's position: its object ID (common/object_id.glsl)

#ifdef POINT_SPRITE
// The point: centred on the projected quad's bounding box (corners center +- right
// +- up), as wide as its larger side; at the depth of the plane z = front.
void sprite(vec3 center, vec3 right, vec3 up, float radius, bool orthographic) {
    vec2 low = vec2(1e30), high = vec2(-1e30);
    for (int i = 0; i < 4; i++) {
        vec3 corner = center + right * (i % 2 == 0 ? -1.0 : 1.0) + up * (i < 2 ? -1.0 : 1.0);
        vec4 clip = u_projection * vec4(corner, 1.0);
        vec2 ndc = clip.xy / clip.w;
        low = min(low, ndc);
        high = max(high, ndc);
    }
    float front = center.z + radius * (1.0 + SPRITE_GAP);
    vec4 plane = u_projection * vec4(center.xy, front, 1.0);
    vec2 pixels = (high - low) * 0.5 * u_viewport;
    gl_PointSize = max(pixels.x, pixels.y) + 2.0 * SPRITE_MARGIN;
    // held on the near plane like FRONT_PLANE's quad (depth only moves toward the viewer)
    gl_Position = vec4((low + high) * 0.5, max(plane.z / plane.w, -1.0), 1.0);
    v_center = vec4(center, front);
}
#endif

void main() {
    vec3 center = (u_view * vec4(a_center, 1.0)).xyz;
    bool orthographic = u_projection[2][3] == 0.0;
    float radius = a_radius;
#ifdef HULL
    // the mesh hull pushes clip xy by min(size * w, limit): that is this many
    // world units at the atom's distance w
    float w = orthographic ? 1.0 : -center.z;
    float push = min(u_hull_size * w, u_hull_limit) * hull_taper(center.z);
#ifdef HULL_GAPS
    push += u_hull_extra * w;
#endif
#ifdef HULL_GAPS
    float line = radius + (push - u_hull_extra * w) / u_projection[1][1];   // the line's own edge
#endif
    radius += push / u_projection[1][1];
    v_hull_gap = u_hull_gap * a_radius;   // of the radius before the push
#endif
    vec3 to_eye = orthographic ? vec3(0.0, 0.0, 1.0) : -center / max(length(center), 1e-20);
    float d = length(center);
    // eye inside the sphere: nothing to see (the mesh is clipped away there too)
    float half_side = orthographic ? radius
                    : d > radius * 1.0001 ? radius * d / sqrt(d * d - radius * radius) : 0.0;
    vec3 helper = abs(to_eye.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 right = normalize(cross(helper, to_eye));
    vec3 up = cross(to_eye, right);
#ifdef POINT_SPRITE
    sprite(center, right * half_side, up * half_side, radius, orthographic);
    v_axis_radius = vec4(0.0, 0.0, 0.0, radius);
    v_color = a_color;
    v_object_key = a_center;
}
#else
    vec2 corner = a_position.xy;
#ifdef FAR_SIDE
    corner.x = -corner.x;
#endif
#ifdef HULL_GAPS
    // the ring only (render/hull_gaps.py: ring()): from the line's silhouette, inside
    // it, to a polygon of RING_SEGMENTS sides round the wider one
    float inner = orthographic ? line : line * d / sqrt(max(d * d - line * line, 1e-20));
    half_side = mix(inner, half_side / cos(3.14159265 / RING_SEGMENTS), a_position.z);
#endif
    v_offset = (right * corner.x + up * corner.y) * half_side;
#ifdef FRONT_PLANE
    float lift = radius * (1.0 + FRONT_GAP);
    v_offset = v_offset * (orthographic ? 1.0 : (d - lift) / d) + to_eye * lift;
#endif
    v_position = center + v_offset;
    v_axis_radius = vec4(0.0, 0.0, 0.0, radius);
    v_color = a_color;
    v_object_key = a_center;
    gl_Position = u_projection * vec4(v_position, 1.0);
#ifdef FRONT_PLANE
    // in front of the near plane the quad would be clipped away though its object
    // is not: hold it on the near plane (moving depth only toward the viewer keeps
    // it in front of its object; the ray-cast depth does not use it)
    gl_Position.z = max(gl_Position.z, -gl_Position.w);
#endif
#ifdef HULL_GAPS
    gl_Position.z = HULL_GAPS_NDC * gl_Position.w;
#endif
}
#endif
