// `default`: Phong (Blinn half-vector form) with an ambient term.
uniform float u_ambient;
uniform float u_specular;
uniform float u_shininess;

vec3 shade(Surface s) {
    vec3 color = u_ambient * s.base;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l = light_direction(i, s.position);
        float diffuse = max(dot(s.normal, l), 0.0);
        vec3 h = normalize(l + s.to_eye);
        float highlight = diffuse > 0.0 ? pow(max(dot(s.normal, h), 0.0), u_shininess) : 0.0;
        color += light_visibility(i, s.position) * u_light_color[i] * (s.base * diffuse + vec3(u_specular * highlight));
    }
    return color;
}
