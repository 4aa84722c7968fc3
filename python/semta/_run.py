"""semta.run, semta.Session and semta.process: runs in this process on the
library's engine::Session (the GIL released while it computes; Ctrl-C stops
a run between frames and raises KeyboardInterrupt)."""
import threading

from . import _progress
from ._native import mark_device_used, native
from ._result import Result
from ._scene import scene_of


def _main_thread():
    return threading.current_thread() is threading.main_thread()


def _call(fn, progress, what, unit):
    """fn(bar, callback) with the progress `progress` asks for: None (a bar
    in a terminal or Jupyter), True, False, or a callable of its own, called
    after every frame as progress(unit, units, frame, frames)."""
    if callable(progress):
        return fn(None, progress)
    if not _progress.wanted(progress):
        return fn(None, None)
    bar = _progress.Bar(what, unit)
    try:
        return fn(bar, _progress.FrameCounter(bar))
    finally:
        bar.close()


class Session:
    """A device session kept across runs: the OpenCL context, compiled
    programs, the FFT backend choice and plans, and the device chain's
    buffers of each scene shape (engine::Session, what a campaign worker
    keeps). For loops that call run many times (an optimiser, a Monte Carlo
    of your own): the first run of a shape builds, the next ones start at
    once (Result.setup_s is 0).

    device: "" (the default device), "cpu", "gpu" or an index from
    `semta devices`; fft: None (the cached or default choice), "auto",
    "vkfft", "clfft" or "fftw".
    """

    def __init__(self, device="", fft=None):
        self.device, self.fft = device, fft
        self._native = native().Session(device, fft)

    def run(self, scene=None, *, set=None, out=None, progress=None):
        """One run of `scene` (a semta.Scene, a scene file, or None: the
        default scene; `set` overrides as Scene.set takes them). Returns a
        semta.Result; with `out`, also writes the run directory under it (as
        `semta run --out OUT`; no directory at all by default)."""
        s = scene_of(scene, set)
        mark_device_used()
        report = _call(lambda bar, cb: self._native.run(s._native, cb, _main_thread()), progress,
                       "semta run", "frame")
        result = Result(_report=report)
        if out is not None:
            result.save(out)
        return result

    @property
    def chains_built(self):
        """Device chains built so far (one per scene shape run)."""
        return self._native.chains_built

    def close(self):
        """Releases the device session now (else when the object goes)."""
        self._native = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def run(scene=None, *, set=None, device="", fft=None, out=None, progress=None):
    """Simulates and processes a scene in this process, as `semta run` does.

    scene: a semta.Scene, a scene file, or None (the built-in default);
    set: overrides ({"multi.simulation_time": 2.0} or ["radar.prf=5000"]);
    device, fft: as `--device`, `--fft`; out: a folder to write the run
    directory under (none by default); progress: None (a bar in a terminal
    or Jupyter), True or False. Returns a semta.Result.
    """
    return Session(device, fft).run(scene, set=set, out=out, progress=progress)


def process(recordings, *, set=None, device="", fft=None, out=None):
    """`semta process`: SigMF recordings (.sigmf-meta paths) of one run,
    through the same chain from range processing on. Returns a semta.Result
    (detections, tracks; truth, errors and metrics when the recordings carry
    truth); with `out`, also writes its run directory."""
    if isinstance(recordings, (str, bytes)) or hasattr(recordings, "__fspath__"):
        recordings = [recordings]
    from ._scene import _overrides_of

    mark_device_used()
    report = native().process([str(r) for r in recordings], list(_overrides_of(set)), device, fft, _main_thread())
    result = Result(_report=report, _processed=True)
    if out is not None:
        result.save(out)
    return result
