#pragma once
// Track-to-track fusion of the units' single-unit track states at one time
// (the seed's DataFusion). Each unit sees the target from its own
// direction: its converted-position error ellipse is long across the line
// of sight (angle) and short along it (range), so the full covariances,
// cross terms included, carry the gain of multistatic processing.
//
//   information              P = (sum_i P_i^-1)^-1, x = P sum_i P_i^-1 x_i: the
//                            optimal combination of independent estimates
//                            (Bar-Shalom, Willett and Tian 2011, "Tracking and
//                            Data Fusion", ch. 7, fusion without memory).
//                            Computed in information form: each unit's
//                            P_i^-1 comes from the factor its usability
//                            check already made (the inverse of its
//                            correlation form, track/spd_factor.hpp), and the
//                            sum is judged and inverted the same way. Where
//                            the sum cannot be solved with, the chain of
//                            two-filter fusions (the BidirectionalSmoother's
//                            fuse: a Kalman update with H = I, R = P_i, by
//                            Cholesky solve, Joseph form) decides which unit
//                            to refuse and why.
//   diagonal                 the seed's inverse-variance-weighted average, per
//                            state component, cross terms dropped: with
//                            sigma_j^-2 = sum_i sigma_ij^-2,
//                            x_j = sigma_j^2 sum_i sigma_ij^-2 x_ij.
//   covariance_intersection  P^-1 = sum_i w_i P_i^-1, x = P sum_i w_i P_i^-1 x_i,
//                            sum w_i = 1 (Julier and Uhlmann 1997): consistent
//                            whatever the correlation between the tracks
//                            (they share the target's motion). Fast CI weights
//                            w_i proportional to 1 / tr P_i (position block;
//                            Niehsen 2002, "Information fusion based on fast
//                            covariance intersection filtering", FUSION);
//                            computed as the information sum with the
//                            weights (the chain over P_i / w_i as fallback).
//
// A unit whose estimate cannot be used is refused with a stated reason
// (non-finite mean; a non-finite, singular or non-positive-definite
// covariance; for the chain, a combination too ill-conditioned to solve),
// and the others are fused. One usable unit is returned unchanged whatever
// the method; none gives no fused state (never a NaN).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/choices.hpp"
#include "track/smoother.hpp"
#include "track/state.hpp"

namespace semta::multi {

// [multi] fusion, parsed once by the scenario loader.
using FusionMethod = scenario::FusionMethod;
using scenario::to_string;

// One unit's estimate, already at the common time of the fusion.
struct UnitEstimate {
  int unit = 0;
  track::GaussianState state;
};

struct RefusedUnit {
  int unit = 0;
  std::string reason;
};

struct FusedEstimate {
  std::optional<track::GaussianState> state;  // absent when no unit could be used
  std::vector<int> units;                     // the units that contributed, in input order
  std::vector<RefusedUnit> refused;
};

class TrackFuser {
 public:
  // `two_filter` supplies the fusion of two estimates (its fuse); the units'
  // own smoother (TrackManager::smoother) is the natural one.
  TrackFuser(FusionMethod method, const track::BidirectionalSmoother& two_filter);

  // Every estimate must have the same time_s (std::invalid_argument).
  FusedEstimate fuse(std::span<const UnitEstimate> estimates) const;

  FusionMethod method() const { return method_; }
  const track::BidirectionalSmoother& two_filter() const { return two_filter_; }

  // Why a state cannot enter a fusion, or nullopt when it can: its mean or
  // covariance is not finite, or its covariance is not symmetric positive
  // definite to the resolution track::kMinInnovationRcond asks of a solve.
  static std::optional<std::string> unusable(const track::GaussianState& state);

 private:
  // One usable unit: its estimate and its information matrix P^-1.
  struct Contribution {
    const UnitEstimate* estimate = nullptr;
    track::MatrixN<track::kStateSize> information;
  };
  // unusable(), keeping P^-1 of a usable state.
  static std::optional<std::string> judge(const track::GaussianState& state,
                                          track::MatrixN<track::kStateSize>& information);
  std::optional<track::GaussianState> fuse_information(std::span<const Contribution> usable) const;
  FusedEstimate fuse_by_chain(std::vector<UnitEstimate> usable) const;
  FusedEstimate fuse_chain(std::span<const UnitEstimate> estimates, std::span<const double> weights) const;
  FusedEstimate fuse_diagonal(std::span<const UnitEstimate> estimates) const;

  FusionMethod method_;
  track::BidirectionalSmoother two_filter_;
};

// Covariance intersection of two estimates of one time with the fast-CI
// weight w = tr(B) / (tr(A) + tr(B)) on A (position blocks): P^-1 = w A^-1 +
// (1 - w) B^-1, through the two-filter fuse of A / w and B / (1 - w).
track::GaussianState intersect(const track::GaussianState& a, const track::GaussianState& b,
                               const track::BidirectionalSmoother& two_filter);

}  // namespace semta::multi
