#version 300 es
// One triangle that covers the screen; no vertex buffer needed.
precision highp float;
out vec2 v_uv;

void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = p;
#ifdef FAR_PLANE
    // at depth 1: tested `>` against the scene's depth, it passes on the molecule
    // only, and llvmpipe skips the background's fragments (render/effects/ssao.py)
    gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
#else
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
#endif
}
