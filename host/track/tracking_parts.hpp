#pragma once
// The parts a single-unit tracker is composed of, as Stone Soup composes
// MultiTargetTracker(initiator, deleter, detector, data_associator, updater)
// (stonesoup/tracker/simple.py): each is a small interface with one verb,
// the implementation named by a scene word (TrackerConfig's choices), and
// TrackManager runs them in a short loop. A part is immutable once made,
// so one may be shared: the bidirectional pass and the multistatic tracker
// predict with the same predictor as the units.
//
// Parts are abstract classes rather than a std::variant of the concrete
// types so that a test or a tool can hand in its own (a fake gater, a fake
// initiator). The dispatch is paid once per track and frame (predict, gate a
// whole measurement list, update, delete) and once per frame (associate),
// never per track-measurement pair: the pairs are looped over inside the
// concrete gater, whose calls are direct.
#include <memory>

#include "sim/geometry.hpp"
#include "track/associator.hpp"
#include "track/deleter.hpp"
#include "track/gater.hpp"
#include "track/initiator.hpp"
#include "track/predictor.hpp"
#include "track/track_updater.hpp"
#include "track/tracker_config.hpp"

namespace semta::track {

struct TrackingParts {
  std::shared_ptr<const Predictor> predictor;
  std::shared_ptr<const Gater> gater;
  std::shared_ptr<const Associator> associator;
  std::shared_ptr<const TrackUpdater> updater;
  std::shared_ptr<const Initiator> initiator;
  std::shared_ptr<const Deleter> deleter;
};

// The Kalman update of the converted position (H = [I 0]) with the config's
// numerical options: what the gater predicts measurements with and the
// updater updates with.
KalmanUpdater position_filter(const TrackerConfig& config);

// Each part as the config's choices name it; `unit` for the parts that need
// its geometry (the radial-velocity update). Throws ConfigError for an
// out-of-range config (validate()).
std::shared_ptr<const Predictor> make_predictor(const TrackerConfig& config);
std::shared_ptr<const Initiator> make_initiator(const TrackerConfig& config);
TrackingParts make_tracking_parts(const sim::RadarUnit& unit, const TrackerConfig& config);

}  // namespace semta::track
