"""Limits of what the renderer draws, below every front end (no GL imported here)."""

MIN_SIDE, MAX_SIDE = 16, 8192     # pixels per image side, supersampling included
