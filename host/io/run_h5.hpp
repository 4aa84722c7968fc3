#pragma once
// run.h5 (save_mat): the scene, axes, trajectory, RCS tables, truth,
// measurements, tracks, errors and, unless reduce_mat, the cubes of one
// frame (simulation.saved_unit, saved_frame). Layout in docs/run-directory.md, "run.h5".
// Complex data are a compound {r, i} of doubles, which h5py reads as complex
// and MATLAB's h5read as a struct with fields r and i. Written to a
// temporary name and renamed when complete.
#include <filesystem>

#include "engine/run.hpp"

namespace semta::io {

void write_run_h5(const std::filesystem::path& path, const engine::RunReport& report);

}  // namespace semta::io
