#version 300 es
// One direction of the layered DoF blur, both layers at once (multiple render
// targets, half resolution). The layers are premultiplied by their coverage
// (post/dof_split.frag), so a plain Gaussian of RGBA is the coverage-weighted
// blur, and the bilinear filter halves the taps: two neighbouring taps become
// one fetch between them, placed by their Gaussian weights.
precision highp float;
precision highp int;

#define MAX_TAPS 48

uniform sampler2D t_near;
uniform sampler2D t_far;
uniform vec2 u_direction;
uniform float u_blur_radius;          // pixels of this target

layout(location = 0) out vec4 o_near;
layout(location = 1) out vec4 o_far;

void main() {
    vec2 texel = 1.0 / vec2(textureSize(t_near, 0));
    vec2 at = gl_FragCoord.xy * texel;
    float taps = min(ceil(u_blur_radius), float(MAX_TAPS));
    float stride = taps > 0.0 ? u_blur_radius / taps : 0.0;
    float sigma = max(u_blur_radius * 0.5, 0.5);
    float spread = 1.0 / (2.0 * sigma * sigma);
    vec4 near = texture(t_near, at), far = texture(t_far, at);
    float total = 1.0;
    int count = int(taps);
    for (int k = 1; k <= MAX_TAPS; k += 2) {
        if (k > count) break;    // the same for every pixel: the loop really ends here
        float a = float(k) * stride, b = float(k + 1) * stride;
        float ga = exp(-a * a * spread), gb = k < count ? exp(-b * b * spread) : 0.0;
        float g = ga + gb;
        vec2 offset = u_direction * texel * ((a * ga + b * gb) / g);
        near += g * (texture(t_near, at + offset) + texture(t_near, at - offset));
        far += g * (texture(t_far, at + offset) + texture(t_far, at - offset));
        total += 2.0 * g;
    }
    o_near = near / total;
    o_far = far / total;
}
