"""The style editor: a panel in the window that edits the stylesheet through its declarations.

model.py and friends are pure Python (declarations -> controls -> stylesheet
document); panel.py draws them with Dear ImGui (imgui-bundle, the `editor`
extra) over the window's own GL context (gl.py).
"""
