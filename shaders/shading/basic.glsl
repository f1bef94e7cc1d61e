// `basic`: metallic-roughness PBR: GGX distribution, Smith-Schlick geometry,
// Schlick Fresnel, as in common game engines. Light colour is radiance * pi, so a
// white Lambert surface facing a unit light shows its base colour.
//
// Two terms make it read as a studio render rather than a lit ball in the void:
// - the lights are softboxes, not points: their angular size widens the GGX lobe
//   (alpha + LIGHT_SIZE, as for Karis' sphere lights without the energy factor),
//   so smoothness 0.9 and 1 give a small bright highlight, not a sub-pixel one;
// - the ambient light comes from a studio environment, bright above and dark
//   below: diffuse surfaces take its irradiance, and every surface reflects it
//   by its base reflectance f0 (metals their colour, dielectrics 4 %), blurred by
//   roughness. No Fresnel rise toward the silhouette, which would hug every atom
//   with a rim; a metal reads as metal (a reflection of the studio) not black.
uniform float u_smoothness;
uniform float u_metallic;
uniform float u_ambient;

const float PI = 3.14159265;
const float LIGHT_SIZE = 0.07;        // the softbox's size, in GGX alpha
const float ENVIRONMENT_GAIN = 3.2;   // reflected environment per unit ambient

// Radiance of the studio seen along a view-space direction (mean about 1),
// a gradient from floor to ceiling, the softer the rougher the surface.
vec3 studio(vec3 direction, float roughness) {
    float width = 0.25 + roughness;
    float up = smoothstep(-width, width, direction.y + 0.15);
    return vec3(mix(0.18, 1.45, up));
}

vec3 shade(Surface s) {
    float roughness = clamp(1.0 - u_smoothness, 0.0, 1.0);
    float alpha = min(roughness * roughness + LIGHT_SIZE, 1.0);
    float a2 = alpha * alpha;
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    vec3 f0 = mix(vec3(0.04), s.base, u_metallic);
    float nv = max(dot(s.normal, s.to_eye), 1e-4);
    // ambient: the studio's irradiance (hemisphere) and its reflection
    vec3 irradiance = studio(s.normal, 1.0);
    vec3 reflection = studio(reflect(-s.to_eye, s.normal), roughness);
    vec3 color = u_ambient * ((1.0 - u_metallic) * s.base * irradiance
                              + ENVIRONMENT_GAIN * f0 * reflection);
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l = light_direction(i, s.position);
        float nl = max(dot(s.normal, l), 0.0);
        if (nl <= 0.0) continue;
        vec3 h = normalize(l + s.to_eye);
        float nh = max(dot(s.normal, h), 0.0);
        float d = a2 / (PI * pow(nh * nh * (a2 - 1.0) + 1.0, 2.0));
        float g = (nl / (nl * (1.0 - k) + k)) * (nv / (nv * (1.0 - k) + k));
        vec3 f = f0 + (1.0 - f0) * pow(1.0 - max(dot(h, s.to_eye), 0.0), 5.0);
        vec3 specular = d * g * f / (4.0 * nl * nv + 1e-4);
        vec3 diffuse = (1.0 - f) * (1.0 - u_metallic) * s.base / PI;
        color += light_visibility(i, s.position) * (diffuse + specular) * u_light_color[i] * PI * nl;
    }
    return color;
}
