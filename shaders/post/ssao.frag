#version 300 es
// SSAO (DESIGN.md §3): kernel samples reflected about a tiled random normal, offset
// in texture space by radius / (1 + depth); ao = mean(max(0, n.(S-P)/|S-P|) / (1 + |S-P|)),
// scaled by `intensity` (1: the plain mean) and written as 1 - ao. Depth is normalised over the molecule (0 front, 1 back) and
// |S-P| is in units of the sample reach in view space, so neither depends on the
// molecule's size (see molstyle/shading/ssao.py). It runs at half resolution:
// each texel stands for the full-resolution pixel at twice its coordinates, whose
// normal and view z post/ssao_geometry.frag laid out (samples land on those texels).
// It writes (1 - ao, z, n.x, n.y) for the blur and the blend, which compare by them.
precision highp float;
precision highp int;

#define MAX_SAMPLES 32
#define NOISE_SIZE 4      // t_noise's side, a power of two (render/effects/ssao.py)

uniform highp sampler2D t_surface;  // post/ssao_geometry.frag: normal, view z (0: background)
uniform highp sampler2D t_noise;
uniform mat4 u_projection;
uniform vec2 u_full_size;            // the full-resolution image, pixels
uniform bool u_orthographic;
uniform vec2 u_depth_range;          // the molecule's front and back, view distances
uniform float u_radius;              // fraction of the screen height
uniform float u_intensity;           // scales the mean before it is stored
uniform int u_samples;
uniform vec3 u_kernel[MAX_SAMPLES];

out vec4 o_ao;

// Per pixel, once: the reciprocals view_position multiplies by (a division per
// tap and coordinate cost llvmpipe more than the rest of a tap's arithmetic).
vec2 to_ndc;          // 2 / u_full_size
vec2 inverse_focal;   // 1 / (projection[0][0], projection[1][1])

// The view position at full-resolution pixel `pixel` with view z `z`, inverting
// the projection (no skew: x and y depend on x, y, z; a jitter sits in [2] and [3]).
vec3 view_position(ivec2 pixel, float z) {
    vec2 ndc = (vec2(pixel) + 0.5) * to_ndc - 1.0;
    float w = u_projection[2][3] * z + u_projection[3][3];
    vec2 xy = (ndc * w - u_projection[2].xy * z - u_projection[3].xy) * inverse_focal;
    return vec3(xy, z);
}

// The view-space height that the screen shows at a position.
float view_height(vec3 p) {
    float h = 2.0 / u_projection[1][1];
    return u_orthographic ? h : h * -p.z;
}

void main() {
    ivec2 low = ivec2(gl_FragCoord.xy);
    ivec2 isize = textureSize(t_surface, 0);
    ivec2 full_last = ivec2(u_full_size) - 1;
    vec4 surface = texelFetch(t_surface, low, 0);
    if (surface.w == 0.0) {          // background: nothing to occlude
        o_ao = vec4(1.0, 0.0, 0.0, 0.0);
        return;
    }
    to_ndc = 2.0 / u_full_size;
    inverse_focal = 1.0 / vec2(u_projection[0][0], u_projection[1][1]);
    vec3 n = surface.xyz;
    vec3 p = view_position(min(low * 2, full_last), surface.w);
    float extent = max(u_depth_range.y - u_depth_range.x, 1e-4);
    float depth = clamp((-p.z - u_depth_range.x) / extent, 0.0, 1.0);
    float reach = u_radius / (1.0 + depth);              // of the screen height
    float per_reach = 1.0 / max(reach * view_height(p), 1e-6); // 1 / the same in ångström
    vec2 size = vec2(isize);
    vec2 to_uv = vec2(size.y / size.x, 1.0) * reach;
    vec3 random_normal = texelFetch(t_noise, low & (NOISE_SIZE - 1), 0).xyz;

    float ao = 0.0;
    for (int i = 0; i < MAX_SAMPLES; ++i) {
        if (i >= u_samples) break;
        vec2 offset = reflect(u_kernel[i], random_normal).xy * to_uv;
        ivec2 at = ivec2(vec2(low) + 0.5 + offset * size);
        float z = texelFetch(t_surface, clamp(at, ivec2(0), isize - 1), 0).w;
        vec3 v = view_position(min(at * 2, full_last), z) - p;
        float square = dot(v, v);
        float per_distance = inversesqrt(max(square, 1e-12));
        float d = square * per_distance * per_reach;
        // an occluder several reaches away (across a depth gap) does not count
        float in_range = 1.0 - smoothstep(2.0, 4.0, d);
        float occluded = max(0.0, dot(n, v) * per_distance) / (1.0 + d) * in_range;
        // off the texture, on the background (z = 0) or on the pixel itself: nothing.
        // A select, not a branch: llvmpipe runs a branch's both sides under masks anyway
        bool counts = all(greaterThanEqual(at, ivec2(0))) && all(lessThan(at, isize))
                      && z != 0.0 && square >= 1e-12;
        ao += counts ? occluded : 0.0;
    }
    o_ao = vec4(1.0 - clamp(u_intensity * ao / float(u_samples), 0.0, 1.0), p.z, n.xy);
}
