#pragma once
// Track deletion: the tracking part that decides when a track is lost
// (Stone Soup's Deleter), chosen by the scene's radar.deletion. It is asked
// about every track after the frame's update or coast; a deleted track
// keeps its history and is no longer predicted or gated.
//
// Miss count (the seed's miss_max: "maximum number of missed detection
// before track is deactivated"): a track, tentative or confirmed, is deleted
// at its miss_max-th consecutive frame without an associated measurement.
#include "track/track.hpp"

namespace semta::track {

class Deleter {
 public:
  virtual ~Deleter() = default;
  virtual bool should_delete(const Track& track) const = 0;
};

class MissCountDeleter final : public Deleter {
 public:
  explicit MissCountDeleter(int miss_max) : miss_max_(miss_max) {}

  bool should_delete(const Track& track) const override { return track.consecutive_misses >= miss_max_; }
  int miss_max() const { return miss_max_; }

 private:
  int miss_max_;
};

}  // namespace semta::track
