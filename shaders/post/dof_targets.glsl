// Where the layered DoF passes write (post/dof_split.frag, post/dof_blur.frag):
// a layer left out (DOF_NO_NEAR, DOF_NO_FAR: effects/dof.py: layer_defines) and
// the radius where every atom has the one (DOF_ONE_RADIUS) get no render target
// at all, so the passes write only what is read after them; the targets that
// stay are numbered from 0 in this order: near, far, radius.
#ifdef DOF_NO_NEAR
#define DOF_FAR_AT 0
#define DOF_A_LAYER t_far    // a half-resolution layer that is there (for its size)
#else
#define DOF_FAR_AT 1
#define DOF_A_LAYER t_near
#endif
#if defined(DOF_NO_NEAR) || defined(DOF_NO_FAR)
#define DOF_RADIUS_AT 1
#else
#define DOF_RADIUS_AT 2
#endif
