// The layered DoF's two layers in one texel of an RGBA32UI target: near and far,
// each rgb a mean colour and a coverage, 16 bits a channel (packUnorm2x16). On a
// CPU rasteriser a fetch costs more than the packing: one fetch reads both.

// A weighted colour sum (rgb: sum of weight * colour, a: sum of weights) as its
// mean colour and its weights over `total` (the coverage).
vec4 mean_colour(vec4 sum, float total) {
    return vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), sum.a / total);
}

uvec4 pack_layers(vec4 near, vec4 far) {
    return uvec4(packUnorm2x16(near.rg), packUnorm2x16(near.ba), packUnorm2x16(far.rg), packUnorm2x16(far.ba));
}

vec4 unpack_near(uvec4 texel) { return vec4(unpackUnorm2x16(texel.x), unpackUnorm2x16(texel.y)); }
vec4 unpack_far(uvec4 texel) { return vec4(unpackUnorm2x16(texel.z), unpackUnorm2x16(texel.w)); }
