// Where the layered DoF passes write (post/dof_split.frag, post/dof_blur.frag):
// per layer that is there (DOF_NO_NEAR, DOF_NO_FAR leave one out: effects/dof.py:
// layer_defines) its colour, then per layer the membership of each of the 2x2
// pixels a texel stands for (channel k: pixel 2j + (k & 1, k >> 1)), which is all
// the composition needs of their depth, normal and radius. A layer left out gets
// no render target at all. Numbered from 0: near, far, near weights, far weights.
#ifdef DOF_NO_NEAR
#define DOF_FAR_AT 0
#define DOF_FAR_WEIGHTS_AT 1
#define DOF_A_LAYER t_far    // a half-resolution layer that is there (for its size)
#else
#define DOF_FAR_AT 1
#define DOF_A_LAYER t_near
#endif
#ifdef DOF_NO_FAR
#define DOF_NEAR_WEIGHTS_AT 1
#else
#define DOF_NEAR_WEIGHTS_AT 2
#ifndef DOF_NO_NEAR
#define DOF_FAR_WEIGHTS_AT 3
#endif
#endif
