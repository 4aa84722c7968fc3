"""Writing a figure: under a temporary name in figures/, then renamed, so a
figure is either all there or not there at all. WRITING holds the temporaries
being written, for the command line's signal handler to remove."""
import os
import tempfile

from .style import DPI

# Temporary figure files being written (save_atomic).
WRITING = set()

# The process umask, read once (os.umask can only be read by setting it).
UMASK = os.umask(0)
os.umask(UMASK)


def save_atomic(fig, figdir, name, fmt):
    final = figdir / f"{name}.{fmt}"
    fd, tmp = tempfile.mkstemp(dir=figdir, prefix=f".{name}.", suffix=f".{fmt}.tmp")
    WRITING.add(tmp)  # a signal from here on removes it (semta removes it too, should we die first)
    os.close(fd)
    metadata = {"png": {"Software": "semta.plot"}, "svg": {"Date": None, "Creator": "semta.plot"},
                "pdf": {"CreationDate": None, "ModDate": None, "Creator": "semta.plot"}}[fmt]
    try:
        fig.savefig(tmp, format=fmt, dpi=DPI, metadata=metadata)
        os.chmod(tmp, 0o666 & ~UMASK)  # mkstemp makes 0600; a figure is as readable as any other output
        os.replace(tmp, final)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        WRITING.discard(tmp)
    return final
