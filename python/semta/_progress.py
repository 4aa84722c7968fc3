"""The progress bar of a run or a campaign: tqdm's (tqdm.auto: a widget in
Jupyter, a line in a terminal) when tqdm is installed, else a line of text
redrawn in place on stderr. Off unless stderr is a terminal or this is a
Jupyter kernel, or `progress=True` asks for it."""
import sys
import time


def wanted(progress):
    if progress is not None:
        return bool(progress)
    if "ipykernel" in sys.modules:
        return True
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


class Bar:
    def __init__(self, what, unit):
        self._what, self._unit = what, unit
        self._done, self._total, self._last = 0, None, 0.0
        try:
            from tqdm.auto import tqdm
        except ImportError:
            tqdm = None
        self._tqdm = tqdm
        self._bar = None

    def update(self, done, total):
        if self._tqdm is not None:
            if self._bar is None:
                self._bar = self._tqdm(total=total, desc=self._what, unit=self._unit, leave=False)
            self._bar.update(done - self._bar.n)
            return
        now = time.monotonic()
        if now - self._last < 0.1 and done < total:
            return
        self._last = now
        print(f"\r{self._what}: {done}/{total} {self._unit}s", end="", file=sys.stderr, flush=True)
        self._drawn = True

    def close(self):
        if self._bar is not None:
            self._bar.close()
        elif getattr(self, "_drawn", False):
            print(file=sys.stderr, flush=True)


class FrameCounter:
    """run()'s callback: frames done over all units (units run side by side)."""

    def __init__(self, bar):
        self._bar, self._done = bar, 0

    def __call__(self, unit, units, frame, frames):
        self._done += 1
        self._bar.update(self._done, units * frames)
