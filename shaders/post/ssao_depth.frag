#version 300 es
// The scene's depth copied over the blend's area, for the blend to test against
// (render/effects/ssao.py: SurfaceMask.scene_depth): it samples the scene's own.
precision highp float;

uniform highp sampler2D t_depth;

void main() {
    gl_FragDepth = texelFetch(t_depth, ivec2(gl_FragCoord.xy), 0).r;
}
