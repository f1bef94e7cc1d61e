#version 300 es
// Depth only. With FAR_SIDE, the shadow pass: the far side as seen from the
// light (the mesh shadow map holds back faces, common/shadows.glsl says why).
// Without, the scene's depth pre-pass (impostors.py). The
// polygon offset does not reach gl_FragDepth; the receiver bias of
// common/shadows.glsl is enough for exact far-side depths.
precision highp float;
#include "geometry/impostor_raycast.glsl"

void main() {
#ifdef FAR_SIDE
    Hit hit = cast_ray(true);
#else
    Hit hit = cast_ray(false);   // the scene's depth pre-pass: the near side
#endif
    float depth;
    if (!hit.found || !hit_depth(hit.position, depth)) discard;
    gl_FragDepth = depth;
}
