// The camera: view includes the molecule's rotation; view space looks down -z.
uniform mat4 u_view;
uniform mat4 u_projection;
