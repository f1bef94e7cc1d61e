#version 300 es
// Image-space anti-aliasing, FXAA-class (after Lottes' FXAA 3.11 "quality"
// preset, simplified): find the local luma contrast, skip flat pixels, choose the
// edge's orientation, walk along the edge both ways to find its ends, and blend
// the pixel with its neighbour across the edge by how far it is from the nearer
// end (long shallow stair-steps become smooth ramps); a sub-pixel term softens
// single-pixel features. Works on the sRGB-encoded colour as displayed.
precision highp float;
precision highp int;

uniform sampler2D t_color;
uniform vec2 u_texel;                // 1 / size

in vec2 v_uv;
out vec4 o_color;

const float EDGE_THRESHOLD = 0.125;      // of the local maximum luma
const float EDGE_THRESHOLD_MIN = 0.0312;
const float SUBPIXEL = 0.75;
const int SEARCH_STEPS = 6;
const float STEP_SIZES[6] = float[6](1.0, 1.5, 2.0, 2.0, 4.0, 8.0);

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luma_at(vec2 uv) { return luma(textureLod(t_color, uv, 0.0).rgb); }
// the 3x3 neighbours by texel (no filtering: most pixels stop after these)
float luma_near(ivec2 pixel, ivec2 offset) {
    return luma(texelFetch(t_color, clamp(pixel + offset, ivec2(0), textureSize(t_color, 0) - 1), 0).rgb);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 center = texelFetch(t_color, pixel, 0);
    float m = luma(center.rgb);
    float n = luma_near(pixel, ivec2(0, 1));
    float s = luma_near(pixel, ivec2(0, -1));
    float e = luma_near(pixel, ivec2(1, 0));
    float w = luma_near(pixel, ivec2(-1, 0));
    float high = max(max(max(n, s), max(e, w)), m);
    float low = min(min(min(n, s), min(e, w)), m);
    float range = high - low;
    if (range < max(EDGE_THRESHOLD_MIN, high * EDGE_THRESHOLD)) {
        // flat: the target already holds this pixel (render/antialias.py copies the
        // input first). A discard, not a write: llvmpipe skips the rest of a block
        // whose fragments all discarded, where it would run a masked write's edge
        // search for every pixel
        discard;
    }
    float ne = luma_near(pixel, ivec2(1, 1));
    float sw = luma_near(pixel, ivec2(-1, -1));
    float nw = luma_near(pixel, ivec2(-1, 1));
    float se = luma_near(pixel, ivec2(1, -1));

    // sub-pixel aliasing: how much the pixel differs from its 3x3 neighbourhood
    float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
    float subpixel = clamp(abs(average - m) / range, 0.0, 1.0);
    subpixel = smoothstep(0.0, 1.0, subpixel);
    subpixel = subpixel * subpixel * SUBPIXEL;

    // orientation: a horizontal edge has its contrast across rows
    float horizontal = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
    float vertical = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
    bool is_horizontal = horizontal >= vertical;
    float positive = is_horizontal ? n : e;
    float negative = is_horizontal ? s : w;
    float gradient_p = abs(positive - m);
    float gradient_n = abs(negative - m);
    float step_length = is_horizontal ? u_texel.y : u_texel.x;
    float opposite = positive;
    float gradient = gradient_p;
    if (gradient_n > gradient_p) {
        step_length = -step_length;
        opposite = negative;
        gradient = gradient_n;
    }
    // walk along the edge, half a pixel toward the opposite side
    vec2 uv_edge = v_uv;
    vec2 along = is_horizontal ? vec2(u_texel.x, 0.0) : vec2(0.0, u_texel.y);
    if (is_horizontal) uv_edge.y += 0.5 * step_length; else uv_edge.x += 0.5 * step_length;
    float edge_luma = 0.5 * (m + opposite);
    float threshold = 0.25 * gradient;
    vec2 uv_p = uv_edge + along, uv_n = uv_edge - along;
    float end_p = luma_at(uv_p) - edge_luma, end_n = luma_at(uv_n) - edge_luma;
    bool done_p = abs(end_p) >= threshold, done_n = abs(end_n) >= threshold;
    for (int i = 1; i < SEARCH_STEPS; ++i) {
        if (done_p && done_n) break;
        if (!done_p) {
            uv_p += along * STEP_SIZES[i];
            end_p = luma_at(uv_p) - edge_luma;
            done_p = abs(end_p) >= threshold;
        }
        if (!done_n) {
            uv_n -= along * STEP_SIZES[i];
            end_n = luma_at(uv_n) - edge_luma;
            done_n = abs(end_n) >= threshold;
        }
    }
    float distance_p = is_horizontal ? uv_p.x - v_uv.x : uv_p.y - v_uv.y;
    float distance_n = is_horizontal ? v_uv.x - uv_n.x : v_uv.y - uv_n.y;
    bool nearer_p = distance_p <= distance_n;
    float nearest = min(distance_p, distance_n);
    float edge_length = distance_p + distance_n;
    // blend only where the nearer end bends toward the centre's side of the edge
    bool centre_below = m - edge_luma < 0.0;
    bool good = ((nearer_p ? end_p : end_n) < 0.0) != centre_below;
    float blend = good ? 0.5 - nearest / edge_length : 0.0;
    blend = max(blend, subpixel);
    vec2 uv = v_uv;
    if (is_horizontal) uv.y += blend * step_length; else uv.x += blend * step_length;
    o_color = vec4(textureLod(t_color, uv, 0.0).rgb, center.a);
}
