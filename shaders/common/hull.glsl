// The hull outline's depth (molstyle/render/hull.py): the plane facing the viewer
// at view-space z `view_z`, as normalised device z. It is held just inside the far
// plane, so that the hull of an atom at the back of the molecule is not clipped.
// Needs u_projection (common/camera.glsl or geometry/impostor_raycast.glsl).
float hull_plane_ndc(float view_z) {
    vec4 clip = u_projection * vec4(0.0, 0.0, view_z, 1.0);
    return min(clip.z / clip.w, 1.0 - 1.0 / 65536.0);
}

#ifdef HULL_GAPS
// The gap passes (render/hull_gaps.py) draw every line again a pixel or two wider,
// on the background only: their quads stand here, behind every hull (above) and
// every object, so the depth test drops the rest before the fragment shader.
const float HULL_GAPS_NDC = 1.0 - 1.0 / 262144.0;

// A line's key, to tell it from its neighbours: (k mod 255, k / 255 mod 255) for
// the k-th line of the frame, each also as 254 - k, so one minimum blend (MIN)
// of many keys keeps their least and greatest in the two 8-bit halves.
vec4 hull_key(float base, int instance) {
    float k = base + float(instance);
    vec2 low_high = mod(vec2(k, floor((k + 0.5) / 255.0)), 255.0);
    return vec4(low_high.x, 254.0 - low_high.x, low_high.y, 254.0 - low_high.y);
}
#endif
