// The hull outline's depth (molstyle/render/hull.py): the plane facing the viewer
// at view-space z `view_z`, as normalised device z. It is held just inside the far
// plane, so that the hull of an atom at the back of the molecule is not clipped.
// Needs u_projection (common/camera.glsl or geometry/impostor_raycast.glsl).
float hull_plane_ndc(float view_z) {
    vec4 clip = u_projection * vec4(0.0, 0.0, view_z, 1.0);
    return min(clip.z / clip.w, 1.0 - 1.0 / 65536.0);
}
