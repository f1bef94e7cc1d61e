// How much of light i reaches a view-space position (1 = unshadowed), from the
// shadow maps of molstyle/render/shadows.py. The maps hold the depth of the back
// faces as seen from the light (plus a slope-scaled offset), so a lit surface
// never shadows itself (no acne) while anything behind an atom is in its shadow
// from the contact on (no detached shadows).
#define MAX_SHADOWS 4
#define PCF_TAPS 8
// SHADOW_MAPS: how many maps the style can cast (render/shadows.py: shadow_map_count);
// the code for the others is left out. llvmpipe runs both sides of a branch
// (masked), so an unused map's lookups would cost as much as used ones.
#ifndef SHADOW_MAPS
#define SHADOW_MAPS MAX_SHADOWS
#endif

uniform int u_shadow_index[MAX_LIGHTS];      // light i -> its shadow map + 1; 0: none
uniform mat4 u_shadow_matrix[MAX_SHADOWS];   // view space -> (shadow-map uv, depth, w)
uniform vec4 u_shadow_params[MAX_SHADOWS];   // strength, PCF radius in uv (0: hard), bias
uniform highp sampler2DShadow t_shadow0;
uniform highp sampler2DShadow t_shadow1;
uniform highp sampler2DShadow t_shadow2;
uniform highp sampler2DShadow t_shadow3;

// The soft shadow's PCF taps: a golden-angle (Vogel) disc, spread evenly along
// every direction, reaching a little past the unit circle so that the penumbra
// keeps the width of the 12-tap Poisson disc it replaced. Each tap is itself a
// 2x2 comparison filtered bilinearly (LINEAR on the map), which fills in between.
const vec2 PCF_DISC[PCF_TAPS] = vec2[PCF_TAPS](
    vec2(0.287, 0.089), vec2(-0.470, 0.222), vec2(0.254, -0.621), vec2(0.275, 0.744),
    vec2(-0.800, -0.412), vec2(0.960, -0.262), vec2(-0.577, 0.915), vec2(-0.207, -1.143));

// Samplers cannot be indexed by a variable in GLSL ES 3.00: one branch per map.
float shadow_test(int map, vec3 coord) {
#if SHADOW_MAPS >= 2
    if (map == 0) return textureLod(t_shadow0, coord, 0.0);
#endif
#if SHADOW_MAPS >= 3
    if (map == 1) return textureLod(t_shadow1, coord, 0.0);
#endif
#if SHADOW_MAPS >= 4
    if (map == 2) return textureLod(t_shadow2, coord, 0.0);
#endif
#if SHADOW_MAPS <= 1
    return textureLod(t_shadow0, coord, 0.0);
#elif SHADOW_MAPS == 2
    return textureLod(t_shadow1, coord, 0.0);
#elif SHADOW_MAPS == 3
    return textureLod(t_shadow2, coord, 0.0);
#else
    return textureLod(t_shadow3, coord, 0.0);
#endif
}

// The unshadowed fraction of light i's PCF disc at a view-space position (1: no
// shadow), and the light's shadow strength.
float shadow_lit(int i, vec3 pos_view, out float strength) {
    strength = 0.0;
#if SHADOW_MAPS == 0
    return 1.0;   // no light casts: u_shadow_index is all 0
#else
    int map = u_shadow_index[i] - 1;
    if (map < 0) return 1.0;
    vec4 p = u_shadow_matrix[map] * vec4(pos_view, 1.0);
    vec3 coord = p.xyz / p.w;
    if (any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)))) return 1.0;
    vec4 params = u_shadow_params[map];
    strength = params.x;
    coord.z -= params.z;
    if (params.y <= 0.0) return shadow_test(map, coord);
    float lit = 0.0;
    for (int k = 0; k < PCF_TAPS; ++k) {
        lit += shadow_test(map, vec3(coord.xy + PCF_DISC[k] * params.y, coord.z));
    }
    return lit / float(PCF_TAPS);
#endif
}

float light_visibility(int i, vec3 pos_view) {
    float strength;
    float lit = shadow_lit(i, pos_view, strength);
    return 1.0 - strength * (1.0 - lit);
}

// The same for banded (toon) shading: in shadow or not, split where half the PCF
// disc is lit. A fractional visibility would cut the penumbra's gradient into
// extra bands whose contours follow the taps' stepped sum (mottled islands on
// ribbons); the half-lit contour of the filtered map is one smooth edge instead.
float light_visibility_banded(int i, vec3 pos_view) {
    float strength;
    float lit = shadow_lit(i, pos_view, strength);
    return lit >= 0.5 ? 1.0 : 1.0 - strength;
}
