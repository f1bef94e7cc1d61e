// Depth-buffer values back to view distances (positive, in ångström).
uniform float u_near;
uniform float u_far;
uniform bool u_orthographic;

float linear_depth(float d) {
    float z = d * 2.0 - 1.0;
    if (u_orthographic) {
        return 0.5 * (z * (u_far - u_near) + u_far + u_near);
    }
    return 2.0 * u_near * u_far / (u_far + u_near - z * (u_far - u_near));
}
