"""The interactive window (glfw): the renderer's frame on screen, live stylesheets.

app.Window is the window and its loop; controls turns input into View changes,
watcher and styles keep the stylesheets live; display opens glfw; fpsmeter counts.
"""
