"""`python3 -m semta.plot`: the command line of cli.py with its signal handling.

The handlers are installed before numpy and matplotlib are imported, so a
SIGINT or SIGTERM at any point leaves no traceback and no half-written figure.
"""
import os
import signal
import sys

from . import EXIT_MISSING_MODULES, missing_module_line


def _interrupted(signum, frame):
    # SIGINT (a Ctrl-C to the group) or SIGTERM (semta forwards it): remove
    # the half-written figure and leave at once. Raising KeyboardInterrupt
    # instead can land in a weakref callback or finaliser, where Python prints
    # "Exception ignored in ..." with a traceback and carries on.
    output = sys.modules.get(f"{__package__}.output")  # not imported yet: nothing is being written
    for tmp in list(getattr(output, "WRITING", ())):
        try:
            os.unlink(tmp)
        except OSError:
            pass
    os._exit(130)


def main(argv):
    signal.signal(signal.SIGINT, _interrupted)
    signal.signal(signal.SIGTERM, _interrupted)
    try:
        import matplotlib

        matplotlib.use("Agg")
        from .cli import main as cli_main
    except ImportError as e:
        if (e.name or "").split(".")[0] == __package__.split(".")[0]:
            raise  # a module of this package itself: a bug, not a missing dependency
        print(missing_module_line(e), file=sys.stderr)
        return EXIT_MISSING_MODULES
    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
