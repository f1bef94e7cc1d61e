"""Geometry builders in numpy (no OpenGL): representations that become triangle meshes.

Below render/ in the layers: the renderer only uploads what these build.
"""
