"""The package itself: light to import, its extension and stubs present."""
import subprocess
import sys
from pathlib import Path

import semta


def test_import_semta_imports_no_numpy_pandas_or_matplotlib():
    code = ("import sys, semta; heavy = [m for m in ('numpy', 'pandas', 'matplotlib') if m in sys.modules]; "
            "assert not heavy, heavy; semta.Scene; assert 'matplotlib' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_extension_and_stub_are_found():
    from semta import _semta

    folder = Path(_semta.__file__).parent
    assert (folder / "_semta.pyi").is_file()
    assert "def load_default_scene" in (folder / "_semta.pyi").read_text()


def test_plot_is_part_of_the_package():
    import semta.plot.views as views

    assert "viewRDCube" in views.VIEWS or len(views.VIEWS) > 5


def test_public_names():
    for name in ("Scene", "SceneError", "run", "Session", "campaign", "process", "open", "Result"):
        assert hasattr(semta, name), name
    assert issubclass(semta.SceneError, ValueError)
