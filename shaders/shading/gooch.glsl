// `gooch`: cool-to-warm shading for technical illustration (Gooch, Gooch,
// Shirley, Cohen, "A Non-Photorealistic Lighting Model for Automatic Technical
// Illustration", SIGGRAPH 1998, section 4.2). With k_d the atom colour:
//   k_cool = k_blue + alpha k_d,   k_warm = k_yellow + beta k_d
//   I = t k_warm + (1 - t) k_cool,  t = (1 + n.l) / 2
// so surfaces facing the light are warm, those facing away cool, and the hue
// shift, not darkening, shows the shape; then white Phong highlights. The paper
// mixes display colours, so this runs on sRGB values and returns linear light.
uniform vec3 u_cool_srgb;   // k_blue, display (sRGB) values (gooch.py: Gooch.derive)
uniform vec3 u_warm_srgb;   // k_yellow, display values
uniform float u_alpha;
uniform float u_beta;
uniform float u_specular;
uniform float u_shininess;

vec3 shade(Surface s) {
    vec3 kd = linear_to_srgb(s.base);
    vec3 k_cool = u_cool_srgb + u_alpha * kd;
    vec3 k_warm = u_warm_srgb + u_beta * kd;
    vec3 tone = vec3(0.0);
    vec3 highlight = vec3(0.0);
    float weight = 0.0;
    for (int i = 0; i < MAX_LIGHTS; ++i) {
        if (i >= u_light_count) break;
        vec3 l = light_direction(i, s.position);
        float nl = dot(s.normal, l);
        float visible = light_visibility(i, s.position);
        float share = dot(u_light_color[i], vec3(0.2126, 0.7152, 0.0722));
        // a shadowed point turns toward the cool side, as if facing away
        float t = (1.0 + nl) * 0.5 * mix(0.5, 1.0, visible);
        tone += share * mix(k_cool, k_warm, t);
        weight += share;
        vec3 h = normalize(l + s.to_eye);
        float shine = nl > 0.0 ? pow(max(dot(s.normal, h), 0.0), u_shininess) : 0.0;
        highlight += visible * u_light_color[i] * shine;
    }
    vec3 color = srgb_to_linear(clamp(tone / max(weight, 1e-6), 0.0, 1.0));
    return color + u_specular * highlight;
}
