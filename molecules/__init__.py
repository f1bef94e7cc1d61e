"""Package data: molecules."""
