// Up to MAX_LIGHTS lights in view space. u_light_vector[i].w is 0 for a directional
// light (xyz: unit vector toward the light) and 1 for a point light (xyz: position).
#define MAX_LIGHTS 8
uniform int u_light_count;
uniform vec4 u_light_vector[MAX_LIGHTS];
uniform vec3 u_light_color[MAX_LIGHTS];   // linear RGB times intensity

vec3 light_direction(int i, vec3 pos_view) {
    vec4 l = u_light_vector[i];
    return l.w == 0.0 ? l.xyz : normalize(l.xyz - pos_view);
}
