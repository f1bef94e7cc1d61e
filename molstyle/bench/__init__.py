"""Benchmarks: frame time per style x molecule (fps), against atom count (scaling),
and against VTK's molecule mapper (peers). Timing lives here, never in a test."""
