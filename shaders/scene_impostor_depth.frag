#version 300 es
// Shadow pass for impostors: depth only, of the far side as seen from the light
// (the mesh shadow map holds back faces, common/shadows.glsl says why). The
// polygon offset does not reach gl_FragDepth; the receiver bias of
// common/shadows.glsl is enough for exact far-side depths.
precision highp float;
#include "geometry/impostor_raycast.glsl"

void main() {
    Hit hit = cast_ray(true);
    float depth;
    if (!hit.found || !hit_depth(hit.position, depth)) discard;
    gl_FragDepth = depth;
}
