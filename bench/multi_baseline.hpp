#pragma once
// The multistatic fusion and tracker before the information-form rewrite
// (commit a5d8998), kept only for bench/multi_bench.cpp's before/after in one
// run: the chain of two-filter fuses, Eigen's LLT and rcond estimate per
// usability check, std::map in the combination. The result types are the
// library's (host/multi); construct with a smoother whose updater options
// have exact_condition_first = false to measure the old updater too.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "multi/fusion.hpp"
#include "multi/multistatic.hpp"

namespace semta::bench_baseline {

class ChainFuser {
 public:
  ChainFuser(multi::FusionMethod method, const track::BidirectionalSmoother& two_filter);
  multi::FusedEstimate fuse(std::span<const multi::UnitEstimate> estimates) const;
  static std::optional<std::string> unusable(const track::GaussianState& state);

 private:
  multi::FusedEstimate fuse_chain(std::span<const multi::UnitEstimate> estimates, std::span<const double> weights) const;
  multi::FusedEstimate fuse_diagonal(std::span<const multi::UnitEstimate> estimates) const;

  multi::FusionMethod method_;
  track::BidirectionalSmoother two_filter_;
};

class MultistaticTrackerV1 {
 public:
  MultistaticTrackerV1(const track::ConstantVelocityPredictor& predictor, const track::BidirectionalSmoother& two_filter,
                       multi::MultistaticConfig config);
  std::vector<multi::FusedPoint> fuse_frames(std::span<const multi::UnitTracks> units, int frames) const;
  std::vector<multi::MultiTrackPoint> filter(std::span<const multi::FusedPoint> fused, bool backward) const;
  std::vector<multi::MultiTrackPoint> combine(std::span<const multi::MultiTrackPoint> forward,
                                              std::span<const multi::MultiTrackPoint> backward) const;
  multi::MultistaticResult run(std::span<const multi::UnitTracks> units, int frames) const;

 private:
  track::GaussianState update(const track::GaussianState& prediction, const track::GaussianState& fused) const;

  track::ConstantVelocityPredictor predictor_;
  track::BidirectionalSmoother two_filter_;
  ChainFuser fuser_;
  multi::MultistaticConfig config_;
};

}  // namespace semta::bench_baseline
