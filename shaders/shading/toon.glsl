// `toon`: hard bands of a discretised modified Lambert term, and a dot-product
// outline (DESIGN.md §3). With a = scale, b = bias, g = exponent, s = steps:
//   diffuse = base * ((a+b)^g / s) * floor(s * max(a(n.l)+b, 0)^g / (a+b)^g)
// per light, times its colour and intensity and visibility, plus ambient.
uniform float u_scale;
uniform float u_bias;
uniform float u_exponent;
uniform int u_steps;
uniform float u_ambient;
uniform vec3 u_outline_color;
uniform float u_outline_bias;

// The banded light factor for one n.l. The band index stops at s-1: floor(...)
// reaches s only where n.l is exactly 1, a single point, not a band.
float toon_band(float nl) {
    float steps = float(u_steps);
    float top = pow(max(u_scale + u_bias, 1e-6), u_exponent);
    float term = pow(max(u_scale * nl + u_bias, 0.0), u_exponent);
    float band = clamp(floor(steps * term / top), 0.0, steps - 1.0);
    return top / steps * band;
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
        float band = toon_band(dot(s.normal, l));
        color += light_visibility(i, s.position) * u_light_color[i] * s.base * band;
    }
    return rim <= u_outline_bias ? u_outline_color : color;
}
