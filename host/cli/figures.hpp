#pragma once
// Figures of a run directory: scripts/plot.py (embedded in the binary) run
// with python3. One figure per seed view method; figures a run cannot have
// are left out with a one-line reason.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "scenario/choices.hpp"

namespace semta::cli {

// plot.py's exit status: 0 done, 2 bad input or a corrupt file (it printed
// the one line), 1 a figure failed, 3 numpy/h5py/matplotlib missing; 127 and
// above: python3 could not run it. Throws Interrupted when the user
// interrupted semta or plot.py (SIGINT/SIGTERM, to semta or its group).
int make_figures(const std::filesystem::path& run_dir, const std::vector<std::string>& only,
                  const std::vector<std::string>& formats, std::ostream& log);

// The words of the scene's save_format, as plot.py --format takes them.
std::vector<std::string> format_words(const std::vector<scenario::FigureFormat>& formats);

}  // namespace semta::cli
