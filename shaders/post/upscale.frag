#version 300 es
// Present a frame drawn at a reduced render scale: a depth-aware upscale.
// Bilinear filtering smears every silhouette over the width of a low-resolution
// texel (the blocky, blurred mosaic while dragging). Here each output pixel takes
// the 2x2 texels bilinear would, splits them by depth into the near surface and
// what lies behind it, and draws the silhouette where the bilinear coverage of
// the near surface crosses one half, one output pixel wide: the edge stays
// sharp (at sub-texel positions, not in steps), each side keeps its own colour
// interpolated bilinearly, and where the texels lie on one surface the result is
// bilinear itself. t_packed: colour and depth (upscale_pack.frag).
precision highp float;
precision highp int;

uniform sampler2D t_packed;
uniform vec2 u_scale;                // source texels per output pixel (< 1 upscales)
uniform float u_split;               // a depth step this large (of alpha's 0..1) splits

in vec2 v_uv;
out vec4 o_color;

void main() {
    ivec2 size = textureSize(t_packed, 0);
    vec2 t = v_uv * vec2(size) - 0.5;
    ivec2 base = ivec2(floor(t));
    vec2 f = t - vec2(base);
    vec4 c[4];
    for (int i = 0; i < 4; i++) {
        c[i] = texelFetch(t_packed, clamp(base + ivec2(i & 1, i >> 1), ivec2(0), size - 1), 0);
    }
    float weight[4] = float[4]((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
    float near_d = min(min(c[0].a, c[1].a), min(c[2].a, c[3].a));
    float far_d = max(max(c[0].a, c[1].a), max(c[2].a, c[3].a));
    // one surface (the mask all ones, the result bilinear): a small step, and
    // not the molecule against the background (alpha 1)
    bool background = far_d > 254.5 / 255.0 && near_d < 254.5 / 255.0;
    float split = (far_d - near_d <= u_split && !background) ? 2.0 : 0.5 * (near_d + far_d);
    vec3 front = vec3(0.0), back = vec3(0.0);
    float front_w = 0.0, back_w = 0.0, m[4];
    for (int i = 0; i < 4; i++) {
        m[i] = c[i].a < split ? 1.0 : 0.0;
        float w = weight[i] + 1e-4;   // a side this point hardly touches keeps its texels' mean
        front += m[i] * w * c[i].rgb;
        front_w += m[i] * w;
        back += (1.0 - m[i]) * w * c[i].rgb;
        back_w += (1.0 - m[i]) * w;
    }
    front /= max(front_w, 1e-8);
    back /= max(back_w, 1e-8);
    float coverage = mix(mix(m[0], m[1], f.x), mix(m[2], m[3], f.x), f.y);
    // the coverage's slope per output pixel: the edge is one pixel wide on screen
    vec2 slope = vec2(mix(m[1] - m[0], m[3] - m[2], f.y), mix(m[2] - m[0], m[3] - m[1], f.x)) * u_scale;
    float a = clamp((coverage - 0.5) / max(length(slope), 1e-4) + 0.5, 0.0, 1.0);
    o_color = vec4(mix(back, front, a), 1.0);
}
