"""Views: a small JSON document (rotation, zoom, centre, extent, projection,
frame, size) shared by the window (key V saves one), `molview render
--view-file` and the Python API. docs/views.md describes the format."""
