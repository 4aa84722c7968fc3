#pragma once
// The frame loop of one radar unit (the seed's Main.m): for each frame,
// simulate its CPIs, process them on the device, integrate, cluster,
// estimate, track, and steer the next frame.
#include <optional>

#include "measure/clustering.hpp"
#include "measure/estimator.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run_setup.hpp"
#include "engine/run_types.hpp"
#include "sim/echo_model.hpp"
#include "sim/range_offset_curve.hpp"

namespace semta::engine {

// The [radar] range_off curve the estimator applies, if the scene asks for it.
std::optional<sim::RangeOffsetCurve> range_offset_curve(const scenario::Scene& scene);

class UnitRunner {
 public:
  // `chain` is shared by the units of a run, which run one after another.
  UnitRunner(const RunSetup& setup, dsp::DeviceChain& chain, const sim::RadarUnit& unit);

  // saved: filled with the cubes of (saved_unit, saved_frame) when this is the saved unit.
  // recorder: receives every CPI's beams (save_sigmf), else nullptr.
  UnitResult run(const RunOptions& options, std::optional<SavedFrame>* saved, UnitRecorder* recorder = nullptr);

 private:
  dsp::FrameIntegration integration_for(bool track_mode) const;

  const RunSetup& setup_;
  dsp::DeviceChain& chain_;
  sim::RadarUnit unit_;
  sim::EchoModel echo_model_;
  measure::Clusterer clusterer_;
  measure::CentroidEstimator estimator_;
};

}  // namespace semta::engine
