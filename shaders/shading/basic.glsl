// `basic`: metallic-roughness PBR: GGX distribution, Smith-Schlick geometry,
// Schlick Fresnel, as in common game engines. Light colour is radiance * pi, so a
// white Lambert surface facing a unit light shows its base colour.
//
// Two terms make it read as a studio render rather than a lit ball in the void:
// - the lights are softboxes, not points: their angular size widens the GGX lobe
//   (alpha + LIGHT_SIZE, as for Karis' sphere lights without the energy factor;
//   basic.py adds it in Basic.derive),
//   so smoothness 0.9 and 1 give a small bright highlight, not a sub-pixel one;
// - the ambient light comes from a studio environment, bright above and dark
//   below: diffuse surfaces take its irradiance, and every surface reflects it
//   by its base reflectance f0 (metals their colour, dielectrics 4 %), blurred by
//   roughness. No Fresnel rise toward the silhouette, which would hug every atom
//   with a rim; a metal reads as metal (a reflection of the studio) not black.
uniform float u_metallic;
uniform float u_ambient;
// Per draw, from smoothness and metallic (molstyle/shading/basic.py: Basic.derive):
// alpha^2, Smith-Schlick k, the studio reflection's half-width, 1 - metallic.
uniform vec4 u_basic_terms;

const float PI = 3.14159265;
const float ENVIRONMENT_GAIN = 3.2;   // reflected environment per unit ambient

// Radiance of the studio seen along a view-space direction (mean about 1),
// a gradient from floor to ceiling over +-width (0.25 + roughness): the softer
// the rougher the surface.
vec3 studio(vec3 direction, float width) {
    float up = smoothstep(-width, width, direction.y + 0.15);
    return vec3(mix(0.18, 1.45, up));
}

vec3 shade(Surface s) {
    float a2 = u_basic_terms.x;
    float k = u_basic_terms.y;
    float dielectric = u_basic_terms.w;
    vec3 f0 = mix(vec3(0.04), s.base, u_metallic);
    float nv = max(dot(s.normal, s.to_eye), 1e-4);
    // ambient: the studio's irradiance (hemisphere, roughness 1) and its reflection
    vec3 irradiance = studio(s.normal, 1.25);
    vec3 reflection = studio(reflect(-s.to_eye, s.normal), u_basic_terms.z);
    vec3 color = u_ambient * (dielectric * s.base * irradiance
                              + ENVIRONMENT_GAIN * f0 * reflection);
    float gv = nv / (nv * (1.0 - k) + k);
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l = light_direction(i, s.position);
        float nl = max(dot(s.normal, l), 0.0);
        if (nl <= 0.0) continue;
        vec3 h = normalize(l + s.to_eye);
        float nh = max(dot(s.normal, h), 0.0);
        // pi D G / (4 n.l n.v) in one division: the light's pi cancels D's and the
        // diffuse 1/pi (radiance * pi, see the top)
        float q = nh * nh * (a2 - 1.0) + 1.0;
        float lobe = a2 * nl * gv / (q * q * (nl * (1.0 - k) + k) * (4.0 * nl * nv + 1e-4));
        // Schlick's (1 - h.v)^5 as products: pow() is an exp2 and a log2 per fragment
        float m = 1.0 - max(dot(h, s.to_eye), 0.0);
        float m2 = m * m;
        vec3 f = f0 + (1.0 - f0) * (m2 * m2 * m);
        vec3 lit = (1.0 - f) * dielectric * s.base + lobe * f;
        color += light_visibility(i, s.position) * lit * u_light_color[i] * nl;
    }
    return color;
}
