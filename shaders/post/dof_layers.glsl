// Layer membership for the layered depth of field (molstyle/shading/dof.py).
// u_layers = (TR0, TR1, TR2, TR3) over the molecule's normalised depth.
uniform vec4 u_layers;
uniform vec2 u_depth_range;           // the view distances of normalised depth 0 and 1
uniform float u_atom_radius;          // the median atom radius (view units)
uniform mat4 u_projection;

// 0 up to a, 1 from b, linear between; a step at a when a == b.
float ramp(float a, float b, float t) {
    return b > a ? clamp((t - a) / (b - a), 0.0, 1.0) : step(a, t);
}

// The radius of the sphere this atom pixel lies on. A sphere's normal.xy is
// (surface - centre) / radius, so across the screen it changes by one view unit
// per pixel over the radius, the same along x and along y; measured over 4
// pixels (8-bit normals), or 2 near a silhouette. Where the neighbours are not
// the same sphere (an edge, a crease, a bond) the two directions disagree: the
// median radius.
float atom_radius(sampler2D normal, ivec2 pixel, float distance) {
    ivec2 last = textureSize(normal, 0) - 1;
    for (int step = 2; step >= 1; --step) {
        ivec2 dx = ivec2(step, 0), dy = ivec2(0, step);
        vec4 l = texelFetch(normal, clamp(pixel - dx, ivec2(0), last), 0);
        vec4 r = texelFetch(normal, clamp(pixel + dx, ivec2(0), last), 0);
        vec4 d = texelFetch(normal, clamp(pixel - dy, ivec2(0), last), 0);
        vec4 u = texelFetch(normal, clamp(pixel + dy, ivec2(0), last), 0);
        if (min(min(l.a, r.a), min(d.a, u.a)) < 0.75) continue;
        float gx = (r.x - l.x) / float(step), gy = (u.y - d.y) / float(step);   // per pixel: n = 2 stored - 1
        if (min(gx, gy) <= 0.0 || abs(gx - gy) > 0.25 * (gx + gy)) continue;
        float per_pixel = (u_orthographic ? 2.0 : 2.0 * distance) / (u_projection[1][1] * float(last.y + 1));
        return clamp(2.0 * per_pixel / (gx + gy), 0.25 * u_atom_radius, 4.0 * u_atom_radius);
    }
    return u_atom_radius;
}

// Linear depth normalised over u_depth_range: 0 front, just under 1 back (so that
// layers [0, 0, 1, 1] keep every atom in focus); the background is 2. An atom's
// pixel counts at its centre's depth (surface depth + `radius` * normal z), so a
// whole atom falls in one layer. `d`: the pixel's depth-buffer value, `n`: its
// G-buffer normal.
float layer_depth_of(float d, vec4 n, float radius) {
    if (d >= 1.0) return 2.0;
    float centre = n.a > 0.75 ? radius * (n.z * 2.0 - 1.0) : 0.0;
    float t = (linear_depth(d) + centre - u_depth_range.x) / max(u_depth_range.y - u_depth_range.x, 1e-4);
    return clamp(t, 0.0, 0.99999);
}

// The radius of the atom at `pixel`, of depth-buffer value `d`: measured, or the
// median where every atom has it (DOF_ONE_RADIUS, effects/dof.py: layer_defines).
float radius_at(sampler2D normal, ivec2 pixel, float d) {
#ifdef DOF_ONE_RADIUS
    return u_atom_radius;
#else
    return atom_radius(normal, pixel, linear_depth(d));
#endif
}

float near_weight(float t) { return 1.0 - ramp(u_layers.x, u_layers.y, t); }
float far_weight(float t) { return ramp(u_layers.z, u_layers.w, t); }
