// `xtoon`: X-Toon (Barla, Thollot, Markosian, "X-Toon: An Extended Toon
// Shader", NPAR 2006). A 2D toon texture T(tone, D) is looked up with the
// tone n.l along one axis and a detail D along the other. Here the tone axis is
// the stylesheet's ramp of colour stops (times the atom colour) and the detail
// axis fades the ramp toward the background: D = 1 keeps it, D = 0 gives
// mix(ramp, background, fade). D is, as in the paper (section 3.1):
//   depth:       D = 1 - log(z / z_min) / log(z_max / z_min)
//                (z_min, z_max at `near`, `far` of the molecule's depth extent),
//                so far atoms lose detail: level of abstraction, aerial perspective;
//   orientation: D = |n.v|^r, so detail drops toward the silhouette.
uniform vec4 u_ramp[8];        // linear stop colours, w = 1 for the stops given
uniform int u_detail;          // 0 depth, 1 orientation (the declaration's order)
uniform float u_near;
uniform float u_far;
uniform float u_fade;
uniform float u_silhouette;    // r in |n.v|^r
uniform float u_softness;
uniform vec3 u_background;     // linear camera background
uniform vec2 u_depth_range;    // the molecule's front and back view distances

// The ramp at a tone in [0, 1]: the stops are equal bands; `softness` widens the
// step between neighbouring bands from a hard border (0) to a linear blend (1).
vec3 ramp(float tone) {
    int count = 0;
    for (int i = 0; i < 8; ++i) count += u_ramp[i].w > 0.5 ? 1 : 0;
    float x = clamp(tone, 0.0, 1.0) * float(count) - 0.5;   // band i's centre at i
    float first = floor(x);
    float blend = clamp((x - first - 0.5) / max(u_softness, 1e-4) + 0.5, 0.0, 1.0);
    int a = int(clamp(first, 0.0, float(count - 1)));
    int b = int(clamp(first + 1.0, 0.0, float(count - 1)));
    return mix(u_ramp[a].rgb, u_ramp[b].rgb, blend);
}

float detail(Surface s) {
    if (u_detail == 1) {
        return pow(abs(dot(s.normal, s.to_eye)), u_silhouette);
    }
    float extent = u_depth_range.y - u_depth_range.x;
    float z_min = max(u_depth_range.x + u_near * extent, 1e-3);
    float z_max = max(u_depth_range.x + u_far * extent, z_min * 1.0001);
    float z = max(-s.position.z, 1e-3);
    return 1.0 - clamp(log(z / z_min) / log(z_max / z_min), 0.0, 1.0);
}

vec3 shade(Surface s) {
    float tone = 0.0;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        float nl = max(dot(s.normal, light_direction(i, s.position)), 0.0);
        float share = dot(u_light_color[i], vec3(0.2126, 0.7152, 0.0722));
        tone += light_visibility(i, s.position) * share * nl;
    }
    vec3 color = ramp(tone) * s.base;
    return mix(color, u_background, u_fade * (1.0 - detail(s)));
}
