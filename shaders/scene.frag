#version 300 es
// Scene pass into the G-buffer: shaded colour (sRGB-encoded), view-space normal.
// The object shader's shading function comes in through the SHADING define.
precision highp float;
precision highp int;
#include "common/color.glsl"
#include "common/lights.glsl"
#include "common/shadows.glsl"
#include "common/surface.glsl"
#include "common/rim.glsl"
#include "common/object_id.glsl"
#include SHADING

uniform bool u_orthographic;

in vec3 v_position;
in vec3 v_normal;
in vec3 v_color;

layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_id;      // only where the G-buffer has an ID target
flat in vec3 v_object_key;

void main() {
    Surface s;
    s.base = v_color;
    s.normal = normalize(v_normal);
    s.to_eye = u_orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-v_position);
    s.position = v_position;
    o_color = vec4(linear_to_srgb(add_rim(s, shade(s))), 1.0);
    o_id = object_id(v_object_key);
    // alpha tells atoms (1) from connectors (0.5); the cleared background is 0
#ifdef CONNECTOR
    o_normal = vec4(s.normal * 0.5 + 0.5, 0.5);
#else
    o_normal = vec4(s.normal * 0.5 + 0.5, 1.0);
#endif
}
