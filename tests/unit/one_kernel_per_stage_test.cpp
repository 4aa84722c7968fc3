// The chain has one kernel per stage (dsp/device_chain.hpp): a single run is
// a batch of one and launches the stage's batched `_slots` kernel over one
// slot, so no kernel file may keep a one-cube twin `X` beside `X_slots`.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

#include "cl/kernel_source.hpp"

namespace {

std::set<std::string> kernels_in(const std::string& source) {
  std::set<std::string> names;
  const std::regex kernel(R"(__kernel\s+void\s+([A-Za-z_0-9]+)\s*\()");
  for (auto it = std::sregex_iterator(source.begin(), source.end(), kernel); it != std::sregex_iterator(); ++it)
    names.insert((*it)[1].str());
  return names;
}

TEST(UnitOneKernelPerStage, NoKernelHasAOneCubeTwinOfItsSlotsKernel) {
  const std::string suffix = "_slots";
  std::set<std::string> batched;
  for (const char* file : {"echo_synthesis.cl", "beamform.cl", "range_doppler.cl", "cfar.cl", "threshold.cl"}) {
    const auto names = kernels_in(semta::cl::assemble_kernel_source(file));
    for (const auto& n : names) {
      if (n.size() <= suffix.size() || n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      batched.insert(n);
      EXPECT_FALSE(names.count(n.substr(0, n.size() - suffix.size()))) << file << ": " << n << " has a twin";
    }
  }
  // Every per-CPI stage of the float chain that batches (the CFAR's CA, GO and OS variants each one kernel).
  const std::set<std::string> want = {"synthesize_echo_slots", "beamform_factorised_slots", "power_cross_slots",
                                      "cfar_row_prefix_slots", "cfar_detect_slots", "cfar_go_slots", "cfar_os_slots",
                                      "noise_histogram_slots", "noise_floor_slots", "threshold_detect_slots"};
  EXPECT_EQ(batched, want);
}

}  // namespace
