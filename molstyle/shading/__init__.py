"""Shaders: object shaders (atoms, connectors) and post effects, one module each."""
