// `toon`: hard bands of a discretised modified Lambert term, and a dot-product
// outline (DESIGN.md §3). With a = scale, b = bias, g = exponent, s = steps:
//   band  = clamp(floor(s * (v * max(a(n.l)+b, 0)^g) / (a+b)^g), 0, s-1)
//   diffuse = base * (a+b)^g * ((band + 1) / s)^TOON_GAMMA
// per light, times its colour and intensity, plus ambient. v is the light's
// shadow visibility, taken inside the banding: a shadow (soft or not) drops the
// term by whole bands, so a toon style's shadows are banded too. Band k shows
// (k+1)/s of the light in display brightness (toon.py: TOON_GAMMA, 2.2, undoes the sRGB curve),
// so the s bands are evenly spaced on screen and the brightest band is the full
// colour: `steps` 1 is flat colour, not ambient only.
#define TOON_MAX_STEPS 32   // toon.py: steps' maximum
uniform float u_scale;
uniform float u_bias;
uniform float u_exponent;
uniform int u_steps;
uniform float u_ambient;
uniform vec3 u_outline_color;
uniform float u_outline_bias;
// Per draw (molstyle/shading/toon.py: Toon.derive): (a+b)^g, and each band's
// diffuse factor (a+b)^g ((k+1)/s)^TOON_GAMMA (TOON_GAMMA = 2.2), so a fragment
// computes one pow, not three.
uniform float u_toon_top;
uniform float u_toon_levels[TOON_MAX_STEPS];

float toon_band(float nl, float visibility) {
    float steps = float(u_steps);
    float term = visibility * pow(max(u_scale * nl + u_bias, 0.0), u_exponent);
    float band = clamp(floor(steps * term / u_toon_top), 0.0, steps - 1.0);
    return u_toon_levels[int(band)];
}

// How far the fragment is from its silhouette, as dot(view, normal) is for a
// sphere. On a cylinder dot(view, normal) also shrinks as the axis turns toward
// the viewer, so a bond seen end-on would be all rim; dividing by the sine of
// the angle between view and axis makes the rim a fixed fraction of the bond's
// projected width at every angle. The axis is cross(n, dn): the interpolated
// normal and its screen derivatives all lie in the plane across the axis.
float rim_measure(Surface s) {
    float facing = dot(s.to_eye, s.normal);
#ifdef CONNECTOR
    vec3 dx = dFdx(s.normal);
    vec3 dy = dFdy(s.normal);
    vec3 axis = cross(s.normal, dot(dx, dx) > dot(dy, dy) ? dx : dy);
    float axis_length = length(axis);
    if (axis_length < 1e-6) {
        return 1.0;  // no curvature on screen (sub-pixel bond): no rim
    }
    axis /= axis_length;
    float across = length(s.to_eye - dot(s.to_eye, axis) * axis);
    return across > 1e-3 ? facing / across : 1.0;
#else
    return facing;
#endif
}

vec3 shade(Surface s) {
    // derivatives first, while every fragment of the quad is still running
    float rim = rim_measure(s);
    vec3 color = u_ambient * s.base;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l = light_direction(i, s.position);
        float band = toon_band(dot(s.normal, l), light_visibility_banded(i, s.position));
        color += u_light_color[i] * s.base * band;
    }
    return rim <= u_outline_bias ? u_outline_color : color;
}
