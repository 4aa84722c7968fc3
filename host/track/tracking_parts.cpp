#include "track/tracking_parts.hpp"

#include "core/errors.hpp"
#include "track/global_nearest_neighbour.hpp"
#include "track/measurement_model.hpp"
#include "track/radial_velocity_updater.hpp"

namespace semta::track {

KalmanUpdater position_filter(const TrackerConfig& config) {
  return KalmanUpdater(ConvertedMeasurementModel::measurement_matrix(), config.updater);
}

std::shared_ptr<const Predictor> make_predictor(const TrackerConfig& config) {
  switch (config.motion_model) {
    case scenario::MotionModel::constant_velocity:
      return std::make_shared<const ConstantVelocityPredictor>(config.sigma_v);
  }
  throw InternalError("track: unknown motion model");
}

std::shared_ptr<const Initiator> make_initiator(const TrackerConfig& config) {
  switch (config.initiation) {
    case scenario::InitiationMethod::single_point:
      return std::make_shared<const TentativeTrackInitiator>(config.max_vel_mps);
  }
  throw InternalError("track: unknown initiation method");
}

namespace {

std::shared_ptr<const Gater> make_gater(const TrackerConfig& config, const KalmanUpdater& filter) {
  switch (config.gating) {
    case scenario::GatingMethod::range_mahalanobis:
      return std::make_shared<const RangeMahalanobisGater>(
          GateParameters{config.max_vel_mps, config.dist_thresh, config.coarse_gate_sigmas}, filter);
    case scenario::GatingMethod::mahalanobis:
      return std::make_shared<const MahalanobisGater>(config.dist_thresh, filter);
  }
  throw InternalError("track: unknown gating method");
}

std::shared_ptr<const Associator> make_associator(const TrackerConfig& config) {
  switch (config.association) {
    case scenario::AssociationMethod::nearest:
      return std::make_shared<const NearestNeighbourAssociator>();
    case scenario::AssociationMethod::gnn:
      return std::make_shared<const GlobalNearestNeighbourAssociator>(config.dist_thresh);
  }
  throw InternalError("track: unknown association method");
}

std::shared_ptr<const TrackUpdater> make_updater(const sim::RadarUnit& unit, const TrackerConfig& config,
                                                 const KalmanUpdater& filter) {
  switch (config.update) {
    case scenario::UpdateMethod::position_radial_velocity:
      return std::make_shared<const PositionRadialVelocityUpdater>(
          filter, RadialVelocityUpdater(unit, config.target_altitude_m, config.unambiguous_velocity_mps,
                                        config.updater));
    case scenario::UpdateMethod::position:
      return std::make_shared<const PositionUpdater>(filter);
  }
  throw InternalError("track: unknown update method");
}

std::shared_ptr<const Deleter> make_deleter(const TrackerConfig& config) {
  switch (config.deletion) {
    case scenario::DeletionMethod::miss_count:
      return std::make_shared<const MissCountDeleter>(config.miss_max);
  }
  throw InternalError("track: unknown deletion method");
}

}  // namespace

TrackingParts make_tracking_parts(const sim::RadarUnit& unit, const TrackerConfig& config) {
  validate(config);
  const KalmanUpdater filter = position_filter(config);
  TrackingParts p;
  p.predictor = make_predictor(config);
  p.gater = make_gater(config, filter);
  p.associator = make_associator(config);
  p.updater = make_updater(unit, config, filter);
  p.initiator = make_initiator(config);
  p.deleter = make_deleter(config);
  return p;
}

}  // namespace semta::track
