#version 300 es
// SSAO (DESIGN.md §3): kernel samples reflected about a tiled random normal, offset
// in texture space by radius / (1 + depth); ao = mean(max(0, n.(S-P)/|S-P|) / (1 + |S-P|)),
// scaled by `intensity` (1: the plain mean) and written as 1 - ao. Depth is normalised over the molecule (0 front, 1 back) and
// |S-P| is in units of the sample reach in view space, so neither depends on the
// molecule's size (see molstyle/shading/ssao.py). It runs at half resolution:
// each texel stands for the full-resolution pixel at twice its coordinates.
precision highp float;
precision highp int;

#define MAX_SAMPLES 32

uniform highp sampler2D t_depth;
uniform sampler2D t_normal;
uniform highp sampler2D t_noise;
uniform mat4 u_projection;
uniform mat4 u_inverse_projection;
uniform bool u_orthographic;
uniform vec2 u_depth_range;          // the molecule's front and back, view distances
uniform float u_radius;              // fraction of the screen height
uniform float u_intensity;           // scales the mean before it is stored
uniform int u_samples;
uniform vec3 u_kernel[MAX_SAMPLES];

out vec4 o_ao;

vec3 view_position(ivec2 pixel, vec2 size) {
    float d = texelFetch(t_depth, pixel, 0).r;
    vec2 uv = (vec2(pixel) + 0.5) / size;
    vec4 p = u_inverse_projection * vec4(vec3(uv, d) * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

// The view-space height that the screen shows at a position.
float view_height(vec3 p) {
    float h = 2.0 / u_projection[1][1];
    return u_orthographic ? h : h * -p.z;
}

void main() {
    ivec2 low = ivec2(gl_FragCoord.xy);
    ivec2 isize = textureSize(t_depth, 0);
    ivec2 pixel = min(low * 2, isize - 1);
    vec2 size = vec2(isize);
    vec4 encoded = texelFetch(t_normal, pixel, 0);
    if (encoded.a == 0.0) {          // background: nothing to occlude
        o_ao = vec4(1.0);
        return;
    }
    vec3 n = normalize(encoded.xyz * 2.0 - 1.0);
    vec3 p = view_position(pixel, size);
    float extent = max(u_depth_range.y - u_depth_range.x, 1e-4);
    float depth = clamp((-p.z - u_depth_range.x) / extent, 0.0, 1.0);
    float reach = u_radius / (1.0 + depth);              // of the screen height
    float reach_view = max(reach * view_height(p), 1e-6); // the same in ångström
    vec2 to_uv = vec2(size.y / size.x, 1.0) * reach;
    vec3 random_normal = texelFetch(t_noise, low % textureSize(t_noise, 0), 0).xyz;

    float ao = 0.0;
    for (int i = 0; i < MAX_SAMPLES; ++i) {
        if (i >= u_samples) break;
        vec2 offset = reflect(u_kernel[i], random_normal).xy * to_uv;
        ivec2 at = ivec2(vec2(pixel) + 0.5 + offset * size);
        if (any(lessThan(at, ivec2(0))) || any(greaterThanEqual(at, isize))) continue;
        if (texelFetch(t_normal, at, 0).a == 0.0) continue;   // background occludes nothing
        vec3 v = view_position(at, size) - p;
        float distance = length(v);
        if (distance < 1e-6) continue;
        float d = distance / reach_view;
        // an occluder several reaches away (across a depth gap) does not count
        float in_range = 1.0 - smoothstep(2.0, 4.0, d);
        ao += max(0.0, dot(n, v / distance)) / (1.0 + d) * in_range;
    }
    o_ao = vec4(1.0 - clamp(u_intensity * ao / float(u_samples), 0.0, 1.0));
}
