#version 300 es
// A ray-cast open cylinder (geometry/impostor_raycast.glsl) on one quad per
// bond row (instances.BondInstances): a whole bond, atom to atom, whose fragments
// take the colour and object of the atom at their half (a_split), or a half-bond
// whose other half another instance draws. The quad is laid out on the image: a rectangle along the projected
// axis holding a circle around each end that bounds the end's disc, so it holds
// the cylinder's whole image in perspective and orthographic alike (two
// triangles, where a bounding box would take twelve). Its corners are put at the
// bond's own depth, so each fragment knows a point on its ray; FRONT_PLANE puts
// them in front of the bond's nearest depth instead, in front of every point of it
// (for the early depth test of scene_impostor.frag, DEPTH_TESTED), with a gap of
// FRONT_GAP radii: a plane touching the bond's ridge tied with its ray-cast depth
// there and rounding failed the test in rows along the bond (pinholes). HULL adds the hull
// width to the radius; FAR_SIDE turns the winding round for the passes that draw
// back faces only (hull, shadow).
precision highp float;
#include "common/camera.glsl"
#ifdef HULL
#include "common/hull.glsl"
#endif

// Every pass of the scene's near side (one pass, the depth pre-pass and the
// depth-tested shading) draws the front-plane quad: the same interpolated rays,
// so the shading's hit meets the pre-pass depth exactly and no pixel whose hit
// grazes an edge is lost between the two (pinholes, tests/render/test_pinholes.py).
#if !defined(FAR_SIDE) && !defined(HULL) && !defined(FRONT_PLANE)
#define FRONT_PLANE
#endif

in vec3 a_position;      // quad corner: x -1 at the start, +1 at the end; y across
in vec3 a_start;         // per row: an atom
in vec3 a_end;           // the other atom (a whole bond) or the bond's midpoint (a half)
in float a_radius;
in float a_split;        // the share of the axis in a_color: 0.5 whole, 1 half
in vec3 a_color;         // linear RGB, from the start to the split
in vec3 a_color_end;     // from the split to the end

#ifdef HULL
uniform float u_hull_size;    // as in geometry/hull_cylinder.vert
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

out vec3 v_position;
out vec3 v_offset;
flat out vec4 v_axis_radius;
flat out vec3 v_color;
flat out vec4 v_color_end;        // colour after the split, and the split
flat out vec3 v_object_key;       // the start atom's position: its object ID (common/object_id.glsl)
flat out vec3 v_object_key_end;   // after the split: the end atom's

// In perspective the image plane is "tan space" (x/depth, y/depth); in
// orthographic plain view-space x, y. A sphere of radius r around p stays within
// this radius of p's image there: (dx*Z - X*dz) / (Z * (Z+dz)) over |d| <= r.
float image_radius(vec3 p, float r, bool orthographic) {
    if (orthographic) return r;
    float depth = -p.z;
    return r * (depth + length(p.xy)) / (depth * max(depth - r, 1e-6 * depth));
}

vec2 image_of(vec3 p, bool orthographic) {
    return orthographic ? p.xy : p.xy / -p.z;
}

void main() {
    bool orthographic = u_projection[2][3] == 0.0;
    vec3 start = (u_view * vec4(a_start, 1.0)).xyz;
    vec3 end = (u_view * vec4(a_end, 1.0)).xyz;
    float radius = a_radius;
    float depth = -(start.z + end.z) * 0.5;
#ifdef HULL
    float w = orthographic ? 1.0 : depth;
    float push = min(u_hull_size * w, u_hull_limit) * hull_taper(-depth);
#ifdef HULL_GAPS
    push += u_hull_extra * w;
#endif
#ifdef HULL_GAPS
    float line = radius + (push - u_hull_extra * w) / u_projection[1][1];   // the line's own edge
#endif
    radius += push / u_projection[1][1];
    v_hull_gap = u_hull_gap * a_radius;   // of the radius before the push
#endif
#ifdef FRONT_PLANE
    depth = min(-start.z, -end.z) - radius * (1.0 + FRONT_GAP);
#endif
    // an end at or behind the eye: nothing sensible to draw (clipped for the mesh too)
    bool visible = orthographic || min(-start.z, -end.z) > radius;
    vec2 a = image_of(start, orthographic);
    vec2 b = image_of(end, orthographic);
    float reach = max(image_radius(start, radius, orthographic), image_radius(end, radius, orthographic));
    vec2 along = b - a;
    float half_length = 0.5 * length(along);
    along = half_length > 1e-12 ? along / (2.0 * half_length) : vec2(1.0, 0.0);
    vec2 across = vec2(-along.y, along.x);
    vec2 corner = a_position.xy;
#ifdef FAR_SIDE
    corner.y = -corner.y;
#endif
#ifdef HULL_GAPS
    // two strips along the sides, atom to atom (render/hull_gaps.py: strips()): from
    // inside the line's edge (its image at the farther end) out; the ends lie in the
    // atoms, whose own rings go round them
    float inner = orthographic ? line : line / (max(-start.z, -end.z) + line);
    float side = mix(inner, reach, a_position.z);
    float extent = half_length;
#else
    float side = reach;
    float extent = half_length + reach;
#endif
    vec2 image = 0.5 * (a + b) + along * corner.x * extent + across * corner.y * side;
    // the corner's point at the bond's depth (perspective: on the corner's ray)
    vec3 point = orthographic ? vec3(image, -depth) : vec3(image * depth, -depth);
    v_position = point;
    v_offset = point - start;
    v_axis_radius = vec4(end - start, radius);
    v_color = a_color;
    v_color_end = vec4(a_color_end, a_split);
    v_object_key = a_start;
    v_object_key_end = a_end;
    gl_Position = visible ? u_projection * vec4(point, 1.0) : vec4(0.0, 0.0, 2.0, 1.0);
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
