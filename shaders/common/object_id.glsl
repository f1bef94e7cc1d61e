// The object ID the scene pass writes into the G-buffer's ID target (when an
// effect needs "id", render/targets.py): 24 bits hashed from the atom's
// position (a half-bond passes its atom's, so it shares the atom's ID) and
// 8 bits naming the shader instance that draws it (a stylesheet rule's
// selection), 1..255, so the cleared background (0) is no object.
uniform int u_object_group;

// One round of a 32-bit integer hash (the "lowbias32" mixer): every input bit
// moves about half the output bits.
uint mix_bits(uint h) {
    h ^= h >> 16u;
    h *= 0x7feb352du;
    h ^= h >> 15u;
    h *= 0x846ca68bu;
    h ^= h >> 16u;
    return h;
}

vec4 object_id(vec3 key) {
    // chained, not x ^ y ^ z: mirrored atoms (x, y) and (-x, -y) must differ
    uvec3 bits = floatBitsToUint(key);
    uint h = mix_bits(mix_bits(mix_bits(bits.x) ^ bits.y) ^ bits.z);
    return vec4(vec3(uvec3(h, h >> 8u, h >> 16u) & 255u), float(u_object_group)) / 255.0;
}
