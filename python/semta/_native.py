"""The extension semta._semta, imported on first use with a line that says
how to get it when it is missing (the figures alone need no extension)."""


def native():
    try:
        from . import _semta
    except ImportError as e:
        raise ImportError(
            "semta: the extension semta._semta is not built (pip install . from the repository builds it; "
            f"in a build tree, PYTHONPATH=<build>/python:python): {e}") from e
    return _semta
