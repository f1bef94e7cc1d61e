// Up to MAX_LIGHTS lights in view space. u_light_vector[i].w is 0 for a directional
// light (xyz: unit vector toward the light) and 1 for a point light (xyz: position).
// LIGHT_COUNT: how many lights the style has (render/scene.py: scene_defines). The
// loops over lights then run a constant count with constant indices: llvmpipe
// otherwise gathers u_light_vector[i] lane by lane and keeps a loop (0.85x of
// water's frame, bench/frame_floor.py). The arrays shrink to that many.
#ifdef LIGHT_COUNT
#define MAX_LIGHTS LIGHT_COUNT
#else
#define MAX_LIGHTS 8
#endif
uniform int u_light_count;
uniform vec4 u_light_vector[MAX_LIGHTS];
uniform vec3 u_light_color[MAX_LIGHTS];   // linear RGB times intensity

// DIRECTIONAL_LIGHTS: every light is directional (render/scene.py), so the point
// lights' normalize, which llvmpipe would run beside the other side, is left out.
vec3 light_direction(int i, vec3 pos_view) {
    vec4 l = u_light_vector[i];
#ifdef DIRECTIONAL_LIGHTS
    return l.xyz;
#else
    return l.w == 0.0 ? l.xyz : normalize(l.xyz - pos_view);
#endif
}
