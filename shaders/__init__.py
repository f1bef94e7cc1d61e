"""Package data: shaders."""
