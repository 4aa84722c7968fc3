#pragma once
// Figures of a run or campaign directory: `python3 -m semta.plot`, the
// figures' Python package (python/semta/plot, embedded in the binary; see
// figures_package.hpp). One figure per view; figures a run cannot have are
// left out with a one-line reason.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "scenario/choices.hpp"

namespace semta::cli {

// semta.plot's exit status: 0 done, 2 bad input or a corrupt file (it printed
// the one line), 1 a figure failed, 3 numpy/h5py/matplotlib missing; 127 and
// above: python3 could not run it. Throws Interrupted when the user
// interrupted semta or semta.plot (SIGINT/SIGTERM, to semta or its group).
int make_figures(const std::filesystem::path& run_dir, const std::vector<std::string>& only,
                  const std::vector<std::string>& formats, std::ostream& log);

// The roofline of a `semta bench` report directory (its bench.json), beside
// the reports of `compare` (directories or bench.json files, from other
// devices or drivers); the same exit statuses.
int make_bench_figures(const std::filesystem::path& report_dir, const std::vector<std::string>& compare,
                       std::ostream& log);

// The words of the scene's save_format, as semta.plot --format takes them.
std::vector<std::string> format_words(const std::vector<scenario::FigureFormat>& formats);

}  // namespace semta::cli
