#version 300 es
// One direction of the layered DoF blur, all three layers at once (multiple
// render targets, half resolution). Each tap weighs by its layer coverage (a, from
// post/dof_split.frag or the previous direction). Output per layer: rgb the
// weighted mean colour, a the blurred coverage (weights over the Gaussian), so
// the two directions give exactly the 2-D coverage-weighted blur.
precision highp float;
precision highp int;

#define MAX_TAPS 48

uniform sampler2D t_near;
uniform sampler2D t_far;
uniform sampler2D t_behind;
uniform vec2 u_direction;
uniform float u_blur_radius;          // pixels of this target

layout(location = 0) out vec4 o_near;
layout(location = 1) out vec4 o_far;
layout(location = 2) out vec4 o_behind;

vec4 mean(vec4 sum, float gauss) {
    return vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), sum.a / gauss);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(t_near, 0) - 1;
    float taps = min(ceil(u_blur_radius), float(MAX_TAPS));
    float stride = taps > 0.0 ? u_blur_radius / taps : 0.0;
    float sigma = max(u_blur_radius * 0.5, 0.5);
    // per layer: rgb the weighted colour sum, a the weight sum
    vec4 near = vec4(0.0), far = vec4(0.0), behind = vec4(0.0);
    float gauss = 0.0;
    int count = 2 * int(taps) + 1;
    for (int k = 0; k < 2 * MAX_TAPS + 1; ++k) {
        if (k >= count) break;   // the same for every pixel: the loop really ends here
        float offset = float(k - int(taps)) * stride;
        ivec2 at = clamp(pixel + ivec2(u_direction * floor(offset + 0.5)), ivec2(0), last);
        float g = exp(-offset * offset / (2.0 * sigma * sigma));
        vec4 n = texelFetch(t_near, at, 0);
        vec4 f = texelFetch(t_far, at, 0);
        vec4 b = texelFetch(t_behind, at, 0);
        near += g * n.a * vec4(n.rgb, 1.0);
        far += g * f.a * vec4(f.rgb, 1.0);
        behind += g * b.a * vec4(b.rgb, 1.0);
        gauss += g;
    }
    o_near = mean(near, gauss);
    o_far = mean(far, gauss);
    o_behind = mean(behind, gauss);
}
