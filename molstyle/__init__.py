"""molstyle: molecules rendered in a style that a JSON stylesheet describes."""

__version__ = "0.1.0"
