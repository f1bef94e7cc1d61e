// The hull outline's depth (molstyle/render/hull.py): the plane facing the viewer
// at view-space z `view_z`, as normalised device z. It is held just inside the far
// plane, so that the hull of an atom at the back of the molecule is not clipped.
// Needs u_projection (common/camera.glsl or geometry/impostor_raycast.glsl).
float hull_plane_ndc(float view_z) {
    vec4 clip = u_projection * vec4(0.0, 0.0, view_z, 1.0);
    return min(clip.z / clip.w, 1.0 - 1.0 / 65536.0);
}

uniform vec2 u_hull_depth_range;   // the molecule's front and back, view distances
uniform float u_hull_taper;        // hull_depth_taper: the share the line loses front to back

// The line's width as a share of hull_size's at view-space z: 1 at the molecule's
// front, 1 - taper at its back, so back layers of a crystal are not cut to pieces
// by the same thick lines as the front (illustrators thin lines with depth).
float hull_taper(float view_z) {
    vec2 range = u_hull_depth_range;
    float t = clamp((-view_z - range.x) / max(range.y - range.x, 1e-6), 0.0, 1.0);
    return 1.0 - u_hull_taper * t;
}

#ifdef HULL_GAPS
// The gap passes (render/hull_gaps.py) draw every line again a pixel or two wider,
// on the background only: their quads stand here, behind every hull (above) and
// every object, so the depth test drops the rest before the fragment shader.
const float HULL_GAPS_NDC = 1.0 - 1.0 / 262144.0;
const float RING_SEGMENTS = 16.0;   // render/hull_gaps.py: RING_SEGMENTS

// A line's key is its depth: 0 at the molecule's front to 254 at its back (view
// distances u_hull_depth_range), kept by a MIN blend as (least, 254 - greatest).
float hull_level(float view_z, vec2 range) {
    return floor(clamp((-view_z - range.x) / max(range.y - range.x, 1e-6), 0.0, 1.0) * 254.0 + 0.5);
}
#endif
