#version 300 es
// Scene pass for ray-cast impostors: the same G-buffer as scene.frag (sRGB colour,
// view-space normal with alpha 1 atom / 0.5 connector) and the exact depth of the
// hit through gl_FragDepth. The object shader's shade() comes in through SHADING.
//
// DEPTH_TESTED: the second pass after a depth pre-pass (impostors.py). The quad
// sits in front of its object (FRONT_PLANE), so the early depth test drops the
// fragments of hidden objects before they are shaded; a fragment that passes is
// kept only where its hit is the pre-pass's depth. No gl_FragDepth, which would
// turn the early test off.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/lights.glsl"
#include "common/shadows.glsl"
#include "common/surface.glsl"
#include "common/rim.glsl"
#include "common/object_id.glsl"
#include "geometry/impostor_raycast.glsl"
#include SHADING

#ifdef DEPTH_TESTED
uniform highp sampler2D t_scene_depth;   // the pre-pass depth (a copy: the target's own is bound)
const float DEPTH_EPSILON = 2e-5;        // depth units: both passes cast the same ray
#endif

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // only where the G-buffer has an ID target
flat in vec3 v_object_key;
#ifdef CONNECTOR
flat in vec4 v_color_end;         // a bond row past its split: the end atom's colour and object
flat in vec3 v_object_key_end;
#endif

void main() {
    Hit hit = cast_ray(false);
    float depth;
    bool inside = hit_depth(hit.position, depth);
#ifdef DEPTH_TESTED
    inside = inside && abs(depth - texelFetch(t_scene_depth, ivec2(gl_FragCoord.xy), 0).r) <= DEPTH_EPSILON;
#endif
#ifndef CONNECTOR
    if (!hit.found || !inside) discard;   // atoms' shading takes no derivatives
#endif
    Surface s;
    vec3 key = v_object_key;
    s.base = v_color;
#ifdef CONNECTOR
    if (hit.along > v_color_end.w) {   // the end atom's half of a whole bond
        key = v_object_key_end;
        s.base = v_color_end.rgb;
    }
#endif
    s.normal = hit.normal;
    s.to_eye = hit.to_eye;
    s.position = hit.position;
    // shade before discarding: shaders may take derivatives (toon's rim on bonds),
    // which need every fragment of the 2x2 quad still running
    vec3 color = add_rim(s, shade(s));
    if (!hit.found || !inside) discard;
#ifndef DEPTH_TESTED
    gl_FragDepth = depth;
#endif
    o_color = vec4(linear_to_srgb(color), 1.0);
    o_id = object_id(key);
#ifdef CONNECTOR
    o_normal = vec4(s.normal * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(s.normal * 0.5 + 0.5, 1.0);
#endif
}
