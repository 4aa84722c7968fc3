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


# Whether this process has run anything on an OpenCL device (a run, a
# recording, a campaign in this process). A process-wide fact, as the device
# state it stands for: a campaign's forked workers (jobs > 1) cannot use the
# parent's PoCL/OpenCL state and hang, so semta.campaign refuses them after it.
_device_used = False


def mark_device_used():
    global _device_used
    _device_used = True


def device_used():
    return _device_used
