"""semta, the radar simulation and processing engine, from Python.

The same C++ library as the `semta` program, in this process (the extension
semta._semta; `pip install .` from the repository builds it):

    import semta
    result = semta.run(semta.Scene.default().set("multi.simulation_time", 2.0))
    result.detections      # pandas DataFrames with the columns of the CSV files
    result.metrics         # metrics.json as a dict

semta.Scene (scenes, `--set`, the plan), semta.run and semta.Session (runs),
semta.campaign, semta.process, semta.open (run and campaign directories),
semta.stonesoup (Stone Soup detections, truths and tracks), semta.plot (the
figures, the code behind `semta plot`). Importing semta imports nothing
beyond the standard library; each name is imported when first used
(docs/python.md).
"""
# The build tree keeps the extension in <build>/python/semta, beside no
# sources: the package's path takes in every semta/ folder on sys.path, so
# PYTHONPATH=<build>/python:python runs these sources with that extension.
__path__ = __import__("pkgutil").extend_path(__path__, __name__)

_LAZY = {
    "Scene": "_scene",
    "Plan": "_scene",
    "SceneError": "_errors",
    "run": "_run",
    "process": "_run",
    "Session": "_run",
    "Result": "_result",
    "open": "_open",
    "campaign": "_campaign",
    "CampaignResult": "_campaign",
}

__all__ = sorted(_LAZY)


def __getattr__(name):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'semta' has no attribute {name!r}")
    import importlib

    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
