// What an object shader's shade() receives for one fragment, all in view space.
struct Surface {
    vec3 base;      // linear base colour of the atom or half-bond
    vec3 normal;    // unit normal
    vec3 to_eye;    // unit vector toward the viewer
    vec3 position;  // view-space position
};
