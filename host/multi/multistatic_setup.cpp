#include "multi/multistatic_setup.hpp"

#include "track/initiator.hpp"
#include "track/tracker_config.hpp"

namespace semta::multi {

MultistaticTracker multistatic_tracker(const scenario::Scene& scene, const sim::RadarParameters& radar) {
  const auto c = track::tracker_config(scene, radar);
  const track::ConstantVelocityPredictor predictor(c.sigma_v);
  const track::BidirectionalSmoother two_filter(predictor, track::TentativeTrackInitiator(c.max_vel_mps), c.updater);
  MultistaticConfig config;
  config.fusion = scene.multi.fusion;
  config.bidirectional = scene.radar.bi_multi;
  config.miss_max = scene.radar.miss_max;
  return MultistaticTracker(predictor, two_filter, config);
}

}  // namespace semta::multi
