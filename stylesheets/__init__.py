"""Package data: stylesheets."""
