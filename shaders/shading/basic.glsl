// `basic`: metallic-roughness PBR: GGX distribution, Smith-Schlick geometry,
// Schlick Fresnel, as in common game engines. Light colour is radiance * pi, so a
// white Lambert surface facing a unit light shows its base colour.
uniform float u_smoothness;
uniform float u_metallic;
uniform float u_ambient;

const float PI = 3.14159265;

vec3 shade(Surface s) {
    float roughness = clamp(1.0 - u_smoothness, 0.04, 1.0);
    float a2 = pow(roughness, 4.0);
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    vec3 f0 = mix(vec3(0.04), s.base, u_metallic);
    float nv = max(dot(s.normal, s.to_eye), 1e-4);
    vec3 color = u_ambient * s.base;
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
