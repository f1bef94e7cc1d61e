"""The editor's GL programs, listed for the GLSL ES validation test (no imgui import)."""

PROGRAM = ("editor/imgui.vert", "editor/imgui.frag", {})
PROGRAMS = (PROGRAM,)
