// `hatch`: pen-and-ink hatching from a procedural tonal art map (after Praun,
// Hoppe, Webb, Finkelstein, "Real-Time Hatching", SIGGRAPH 2001; Winkenbach &
// Salesin 1994). The tone (the light, times the atom's lightness as much as
// `albedo` says) picks how much ink: each of `layers` hatching directions
// comes in over its share of the darkness and its strokes thicken with it, so
// light areas get a few thin strokes, dark ones dense cross-hatching; each
// lighter tone's strokes are part of every darker one's (the TAM's nesting).
// The strokes are parallel lines in screen space, or planes through the
// molecule in object space (they curve over each atom and turn with it).
uniform int u_space;           // 0 screen, 1 object (the declaration's order)
uniform float u_spacing;       // pixels between strokes (screen)
uniform float u_object_spacing;// ångström between strokes (object)
uniform float u_line_width;    // stroke width at full darkness, a fraction of the spacing
uniform int u_layers;
uniform float u_angle;         // degrees: the first direction
uniform vec3 u_ink;            // linear RGB
uniform vec3 u_paper;
uniform float u_albedo;
uniform float u_ambient;
uniform mat4 u_view;
uniform float u_pixel_scale;   // device pixels per style pixel (pixel ratio x render scale)

const float HATCH_TURNS[4] = float[4](0.0, 90.0, 45.0, 135.0);   // degrees after u_angle

float hatch_tone(Surface s) {
    float lit = 0.0;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        float nl = max(dot(s.normal, light_direction(i, s.position)), 0.0);
        lit += light_visibility(i, s.position) * dot(u_light_color[i], vec3(0.2126, 0.7152, 0.0722)) * nl;
    }
    float lightness = dot(linear_to_srgb(s.base), vec3(0.2126, 0.7152, 0.0722));
    float tone = u_ambient + (1.0 - u_ambient) * clamp(lit, 0.0, 1.0);
    return clamp(tone * mix(1.0, lightness, u_albedo), 0.0, 1.0);
}

// The hatching coordinate across direction `degrees`, in strokes (one a unit).
// Object space keeps strokes at least u_spacing pixels apart as a TAM's mip
// levels do: where they crowd, every second stroke goes (the strokes of a
// coarser level are a subset of a finer one's), thinning away over a level.
float stroke_coordinate(Surface s, float degrees, out float level_blend) {
    float a = radians(degrees);
    vec2 d = vec2(cos(a), sin(a));
    level_blend = 0.0;
    if (u_space == 0) {
        return dot(gl_FragCoord.xy, vec2(-d.y, d.x)) / (u_spacing * u_pixel_scale);
    }
    vec3 q = transpose(mat3(u_view)) * (s.position - u_view[3].xyz);   // molecule frame
    float c = dot(q, vec3(-d.y, d.x, 0.0)) / u_object_spacing;
    float level = max(log2(u_spacing * u_pixel_scale * max(fwidth(c), 1e-6)), 0.0);
    level_blend = fract(level);
    return c / exp2(floor(level));
}

// Ink of strokes of half-width h (in strokes) centred on the whole numbers of c,
// box-filtered over 3/4 of a pixel: crisp edges, and strokes thinner than that
// get lighter instead of a whole pixel of ink. The odd strokes, which the next
// coarser level has not, thin away as `coarser` goes to 1.
float strokes(float c, float h, float coarser) {
    float k = floor(c + 0.5);
    float x = abs(c - k);                          // from the nearest stroke's centre
    h *= mod(k, 2.0) > 0.5 ? 1.0 - coarser : 1.0;
    float b = max(0.75 * fwidth(c), 1e-4);
    return clamp(min(x + 0.5 * b, h) - max(x - 0.5 * b, -h), 0.0, b) / b;
}

vec3 shade(Surface s) {
    float darkness = 1.0 - hatch_tone(s);
    float layers = float(u_layers);
    float ink = 0.0;
    for (int k = 0; k < 4; ++k) {
        if (k >= u_layers) break;
        float amount = clamp(darkness * layers - float(k), 0.0, 1.0);
        float coarser;
        float c = stroke_coordinate(s, u_angle + HATCH_TURNS[k], coarser);
        float cover = strokes(c, 0.5 * u_line_width * amount, coarser);
        ink = 1.0 - (1.0 - ink) * (1.0 - cover);
    }
    return mix(u_paper, u_ink, ink);
}
