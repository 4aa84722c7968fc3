#include "multi/multistatic_setup.hpp"

#include "track/tracker_config.hpp"
#include "track/tracking_parts.hpp"

namespace semta::multi {

MultistaticTracker multistatic_tracker(const scenario::Scene& scene, const sim::RadarParameters& radar) {
  const auto c = track::tracker_config(scene, radar);
  // The units' own predictor and initiator, so the fused track moves and
  // starts as theirs do.
  const auto predictor = track::make_predictor(c);
  const track::BidirectionalSmoother two_filter(*predictor, *track::make_initiator(c), c.updater);
  MultistaticConfig config;
  config.fusion = scene.multi.fusion;
  config.bidirectional = scene.radar.bi_multi;
  config.miss_max = scene.radar.miss_max;
  return MultistaticTracker(*predictor, two_filter, config);
}

}  // namespace semta::multi
