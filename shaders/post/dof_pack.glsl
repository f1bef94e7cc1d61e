// The layered DoF's two layers in one texel of an RGBA32UI target: near and far,
// each rgb a mean colour and a coverage in 8 bits a channel, and the radius of
// the texel's atom (post/dof_split.frag) for the composition. On a CPU
// rasteriser a fetch costs more than the packing: one fetch reads it all.

// A weighted colour sum (rgb: sum of weight * colour, a: sum of weights) as its
// mean colour and its weights over `total` (the coverage).
vec4 mean_colour(vec4 sum, float total) {
    return vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), sum.a / total);
}

uint pack8(vec4 v) {
    uvec4 u = uvec4(clamp(v, 0.0, 1.0) * 255.0 + 0.5);
    return u.x | (u.y << 8) | (u.z << 16) | (u.w << 24);
}

vec4 unpack8(uint p) {
    return vec4(uvec4(p, p >> 8, p >> 16, p >> 24) & 255u) / 255.0;
}

uvec4 pack_layers(vec4 near, vec4 far, float radius) {
    return uvec4(pack8(near), pack8(far), floatBitsToUint(radius), 0u);
}

vec4 unpack_near(uvec4 texel) { return unpack8(texel.x); }
vec4 unpack_far(uvec4 texel) { return unpack8(texel.y); }
float unpack_radius(uvec4 texel) { return uintBitsToFloat(texel.z); }
