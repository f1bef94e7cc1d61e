// The rim light every object shader has (molstyle/shading/rim.py): added by the
// scene shaders to what shade() returns, a Fresnel-like band of u_rim_color
// where the surface turns away from the viewer. u_rim_width is the band's
// width as a fraction of the object's radius on screen (0: off); the light
// grows toward the silhouette as (1 - n.v) does in Schlick's Fresnel term.
uniform vec3 u_rim_color;     // linear RGB
uniform float u_rim_width;

// How far out toward the silhouette the fragment is, 0 at the centre and 1 at
// the edge (sin of the view-to-normal angle on a sphere). On a bond the normal
// also turns from the viewer as the axis does; dividing by the sine of the
// view-to-axis angle keeps a bond seen end-on from being all rim (as toon.glsl).
float rim_position(Surface s) {
    float facing = clamp(dot(s.to_eye, s.normal), 0.0, 1.0);
#ifdef CONNECTOR
    vec3 dx = dFdx(s.normal);
    vec3 dy = dFdy(s.normal);
    vec3 axis = cross(s.normal, dot(dx, dx) > dot(dy, dy) ? dx : dy);
    float axis_length = length(axis);
    if (axis_length > 1e-6) {
        axis /= axis_length;
        float across = length(s.to_eye - dot(s.to_eye, axis) * axis);
        facing = across > 1e-3 ? min(facing / across, 1.0) : 1.0;
    } else {
        facing = 1.0;
    }
#endif
    return sqrt(1.0 - facing * facing);
}

vec3 add_rim(Surface s, vec3 color) {
#ifdef NO_RIM
    return color;   // width 0 (render/scene.py: scene_defines): llvmpipe would run it all, masked
#endif
    float edge = rim_position(s);   // derivatives taken by every fragment of the quad
    if (u_rim_width <= 0.0) return color;
    float t = clamp((edge - (1.0 - u_rim_width)) / u_rim_width, 0.0, 1.0);
    return color + u_rim_color * t * t;
}
