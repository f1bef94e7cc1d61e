// Layer membership for the layered depth of field (molstyle/shading/dof.py).
// u_layers = (TR0, TR1, TR2, TR3) over the molecule's normalised depth.
uniform vec4 u_layers;
uniform vec2 u_depth_range;           // the view distances of normalised depth 0 and 1
uniform float u_atom_radius;          // the median atom radius (view units)

// 0 up to a, 1 from b, linear between; a step at a when a == b.
float ramp(float a, float b, float t) {
    return b > a ? clamp((t - a) / (b - a), 0.0, 1.0) : step(a, t);
}

// Linear depth normalised over u_depth_range: 0 front, just under 1 back (so that
// layers [0, 0, 1, 1] keep every atom in focus); the background is 2. An atom's
// pixel counts at its centre's depth (surface depth + radius * normal z, with
// the median radius), so a whole atom falls in one layer.
float layer_depth(highp sampler2D depth, sampler2D normal, ivec2 pixel) {
    float d = texelFetch(depth, pixel, 0).r;
    if (d >= 1.0) return 2.0;
    vec4 n = texelFetch(normal, pixel, 0);
    float centre = n.a > 0.75 ? u_atom_radius * (n.z * 2.0 - 1.0) : 0.0;
    float t = (linear_depth(d) + centre - u_depth_range.x) / max(u_depth_range.y - u_depth_range.x, 1e-4);
    return clamp(t, 0.0, 0.99999);
}

float near_weight(float t) { return 1.0 - ramp(u_layers.x, u_layers.y, t); }
float far_weight(float t) { return ramp(u_layers.z, u_layers.w, t); }
