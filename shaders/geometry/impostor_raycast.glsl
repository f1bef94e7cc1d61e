// Ray casting for the impostors (molstyle/render/impostors.py), in the space of
// u_view (the camera's view space, or a light's in the shadow pass).
//
// Each fragment of the proxy (a quad for an atom or a bond row) casts
// one ray: from the eye through the fragment in perspective, straight down -z in
// orthographic (told apart by the projection itself, so the light's projection
// works too). The ray starts at the fragment's point q on the proxy and the
// object is given relative to q (v_offset), so the arithmetic stays on lengths
// of an atom's size however far the molecule is: exact hits at any distance.
// POINT_SPRITE (an atom's point, geometry/sphere_impostor.vert): q is where the ray
// through gl_FragCoord's pixel centre meets the plane z = v_center.w in front of the
// sphere, by the inverse projection: the ray the quad's interpolated q gives.
uniform mat4 u_projection;

#ifdef POINT_SPRITE
uniform mat4 u_inverse_projection;
uniform vec2 u_viewport;         // the target's size, pixels
flat in vec4 v_center;           // the sphere's centre, view space; w: the plane's z
vec3 v_position;
vec3 v_offset;

void sprite_ray() {
    vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
    if (u_projection[2][3] == 0.0) {
        vec4 p = u_inverse_projection * vec4(ndc, 0.0, 1.0);
        v_position = vec3(p.xy / p.w, v_center.w);
    } else {
        vec4 p = u_inverse_projection * vec4(ndc, -1.0, 1.0);
        vec3 through = p.xyz / p.w;                      // on the near plane: eye to pixel
        v_position = through * (v_center.w / through.z);
    }
    v_offset = v_position - v_center.xyz;
}
#else
in vec3 v_position;              // q: the proxy's point, view space
in vec3 v_offset;                // q minus the sphere's centre / the bond row's start
#endif
flat in vec4 v_axis_radius;      // bond row's axis (start to end), and the radius
flat in vec3 v_color;

struct Hit {
    bool found;        // false: the ray misses (position and normal still finite)
    vec3 position;     // view space
    vec3 normal;       // unit, view space
    vec3 to_eye;       // unit, toward the viewer
    float along;       // connector: the hit's share of the axis from its start (0..1)
};

bool orthographic_projection() {
    return u_projection[2][3] == 0.0;
}

// The nearer (far_side false) or farther intersection of the ray with the sphere,
// or with the open cylinder's side between its two ends (no caps, as the mesh).
Hit cast_ray(bool far_side) {
#ifdef POINT_SPRITE
    sprite_ray();
#endif
    vec3 d = orthographic_projection() ? vec3(0.0, 0.0, -1.0) : normalize(v_position);
    vec3 oc = v_offset;
    float r = v_axis_radius.w;
    float side = far_side ? 1.0 : -1.0;
    Hit hit;
#ifdef CONNECTOR
    vec3 ba = v_axis_radius.xyz;
    float baba = dot(ba, ba);
    float bard = dot(ba, d);
    float baoc = dot(ba, oc);
    float k2 = baba - bard * bard;
    float k1 = baba * dot(oc, d) - baoc * bard;
    float k0 = baba * dot(oc, oc) - baoc * baoc - r * r * baba;
    float h = k1 * k1 - k2 * k0;
    // seen along its axis a cylinder shows no side: k2 is 0 there
    float t = (-k1 + side * sqrt(max(h, 0.0))) / max(k2, 1e-12);
    float y = baoc + t * bard;
    hit.found = h >= 0.0 && k2 > 1e-9 * baba && y >= 0.0 && y <= baba;
    hit.along = y / baba;
    hit.normal = normalize(oc + t * d - ba * clamp(hit.along, 0.0, 1.0) + vec3(0.0, 0.0, 1e-12));
#else
    hit.along = 0.0;
    float b = dot(oc, d);
    float h = b * b - (dot(oc, oc) - r * r);
    float t = -b + side * sqrt(max(h, 0.0));
    hit.found = h >= 0.0;
    hit.normal = normalize(oc + t * d + vec3(0.0, 0.0, 1e-12));
#endif
    hit.position = v_position + t * d;
    hit.to_eye = -d;
    return hit;
}

// The hit's depth-buffer value; false where the near or far plane clips it
// (gl_FragDepth would be clamped, not clipped).
bool hit_depth(vec3 position, out float depth) {
    vec4 clip = u_projection * vec4(position, 1.0);
    float ndc = clip.z / clip.w;
    depth = ndc * 0.5 + 0.5;
    return abs(ndc) <= 1.0;
}
