#pragma once
// The `semta` Python package that draws the figures (python/semta/plot), as a
// directory python3 can import it from, so `semta plot` runs from any folder
// without a source tree.
#include <filesystem>

namespace semta::cli {

// $SEMTA_PYTHON_DIR when set (a folder holding semta/, e.g. the source tree's
// python/, for working on the figures without rebuilding); else the copy
// embedded in this binary, extracted into <cache>/python-<content hash>/ (the
// cache directory of the OpenCL programs, else a private folder under the
// temporary directory). The extracted folder appears by one rename, complete
// or not at all, so concurrent processes never see a half-written package;
// an existing one is used only if it holds exactly the embedded files.
std::filesystem::path figures_python_path();

}  // namespace semta::cli
