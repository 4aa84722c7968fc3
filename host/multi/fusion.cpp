#include "multi/fusion.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "track/spd_factor.hpp"
#include "track/updater.hpp"

namespace semta::multi {
namespace {

using track::GaussianState;
using track::MatrixN;
using track::kStateSize;

double position_trace(const GaussianState& s) { return s.covariance(0, 0) + s.covariance(1, 1); }

GaussianState scaled(const GaussianState& s, double weight) {
  GaussianState out = s;
  out.covariance /= weight;
  return out;
}

}  // namespace

TrackFuser::TrackFuser(FusionMethod method, const track::BidirectionalSmoother& two_filter)
    : method_(method), two_filter_(two_filter) {}

std::optional<std::string> TrackFuser::unusable(const GaussianState& s) {
  MatrixN<kStateSize> information;
  return judge(s, information);
}

// The fast path computes the exact reciprocal condition from its own
// factor's inverse (track/spd_factor.hpp) and, where that passes, keeps the
// inverse as the unit's information. Anything else asks Eigen's LLT and its
// rcond estimate, the test this function has always made: the estimate is
// never below the exact value, so the verdict is the same either way.
std::optional<std::string> TrackFuser::judge(const GaussianState& s, MatrixN<kStateSize>& information) {
  if (!s.mean.allFinite()) return "state mean is not finite";
  if (!s.covariance.allFinite()) return "covariance is not finite (an infinite variance carries no information)";
  const MatrixN<kStateSize> p = 0.5 * (s.covariance + s.covariance.transpose());
  if (!(p.diagonal().array() > 0).all()) return "covariance has a variance <= 0 (singular)";
  // Judged on the correlation form D^-1/2 P D^-1/2, free of units, as the
  // updater judges S (track/updater.hpp): variances of 1e-12 and 1e12 in one
  // covariance are fine, a rank-deficient one is not.
  const auto scale = p.diagonal().cwiseSqrt().cwiseInverse().eval();
  const MatrixN<kStateSize> c = scale.asDiagonal() * p * scale.asDiagonal();
  MatrixN<kStateSize> lower;
  if (track::cholesky_lower(c, lower)) {
    const MatrixN<kStateSize> c_inverse = track::inverse_from_cholesky(lower);
    if (track::exact_rcond(c, c_inverse) >= track::kMinInnovationRcond) {
      information = scale.asDiagonal() * c_inverse * scale.asDiagonal();  // P^-1 = D^-1/2 C^-1 D^-1/2
      return std::nullopt;
    }
  }
  const Eigen::LLT<MatrixN<kStateSize>> llt(c);
  if (llt.info() != Eigen::Success) return "covariance is singular or indefinite (not positive definite)";
  const double rcond = llt.rcond();
  if (!(rcond >= track::kMinInnovationRcond))
    return "covariance is singular (reciprocal condition " + std::to_string(rcond) + ")";
  const MatrixN<kStateSize> c_inverse = llt.solve(MatrixN<kStateSize>::Identity());
  information = scale.asDiagonal() * c_inverse * scale.asDiagonal();
  return std::nullopt;
}

FusedEstimate TrackFuser::fuse(std::span<const UnitEstimate> estimates) const {
  for (const auto& e : estimates)
    if (e.state.time_s != estimates.front().state.time_s)
      throw std::invalid_argument("multi: fusing estimates of different times");
  if (method_ == FusionMethod::diagonal) return fuse_diagonal(estimates);
  // The units' information matrices, in a buffer on the stack for the
  // usual few units (no allocation per fused step).
  constexpr std::size_t kInline = 8;
  std::array<Contribution, kInline> inline_buffer;
  std::vector<Contribution> heap_buffer;
  std::span<Contribution> usable;
  if (estimates.size() <= kInline) {
    usable = std::span<Contribution>(inline_buffer).first(estimates.size());
  } else {
    heap_buffer.resize(estimates.size());
    usable = heap_buffer;
  }
  FusedEstimate f;
  std::size_t n = 0;
  for (const auto& e : estimates) {
    if (auto why = judge(e.state, usable[n].information)) {
      f.refused.push_back({e.unit, std::move(*why)});
    } else {
      usable[n].estimate = &e;
      ++n;
    }
  }
  usable = usable.first(n);
  if (n == 0) return f;
  f.units.reserve(n);
  for (const auto& c : usable) f.units.push_back(c.estimate->unit);
  if (n == 1) {  // one unit is that unit, bit for bit
    f.state = usable.front().estimate->state;
    return f;
  }
  if (auto state = fuse_information(usable)) {
    f.state = std::move(state);
    return f;
  }
  // The information sum cannot be solved with: the two-filter chain finds
  // the unit to refuse and says why.
  std::vector<UnitEstimate> chain;
  chain.reserve(n);
  for (const auto& c : usable) chain.push_back(*c.estimate);
  FusedEstimate by_chain = fuse_by_chain(std::move(chain));
  f.state = by_chain.state;
  f.units = std::move(by_chain.units);
  f.refused.insert(f.refused.end(), by_chain.refused.begin(), by_chain.refused.end());
  return f;
}

// P = (sum_i w_i P_i^-1)^-1 and x = P sum_i w_i P_i^-1 x_i (w_i = 1 for the
// information fusion, the fast-CI weights for covariance intersection),
// written about the first unit's mean, x = x_1 + P sum_i w_i P_i^-1 (x_i - x_1)
// (equal, since P sum_i w_i P_i^-1 = I), so that metres-scale differences of
// kilometre-scale positions are not lost to rounding. The sum is judged as
// each unit is, on its correlation form, factored, and inverted from the
// factor; nullopt when it fails (then the caller falls back to the chain).
std::optional<GaussianState> TrackFuser::fuse_information(std::span<const Contribution> usable) const {
  double total_weight = 0;
  if (method_ == FusionMethod::covariance_intersection)
    for (const auto& c : usable) total_weight += 1.0 / position_trace(c.estimate->state);
  const track::VectorN<kStateSize> reference = usable.front().estimate->state.mean;
  MatrixN<kStateSize> y = MatrixN<kStateSize>::Zero();
  track::VectorN<kStateSize> v = track::VectorN<kStateSize>::Zero();
  for (const auto& c : usable) {
    const GaussianState& s = c.estimate->state;
    const double w =
        method_ == FusionMethod::covariance_intersection ? (1.0 / position_trace(s)) / total_weight : 1.0;
    y.noalias() += w * c.information;
    v.noalias() += w * (c.information * (s.mean - reference));
  }
  if (!y.allFinite() || !(y.diagonal().array() > 0).all()) return std::nullopt;
  const auto scale = y.diagonal().cwiseSqrt().cwiseInverse().eval();
  const MatrixN<kStateSize> c = scale.asDiagonal() * y * scale.asDiagonal();
  MatrixN<kStateSize> lower;
  if (!track::cholesky_lower(c, lower)) return std::nullopt;
  const MatrixN<kStateSize> c_inverse = track::inverse_from_cholesky(lower);
  if (!(track::exact_rcond(c, c_inverse) >= track::kMinInnovationRcond)) return std::nullopt;
  GaussianState out;
  out.time_s = usable.front().estimate->state.time_s;
  const MatrixN<kStateSize> p = scale.asDiagonal() * c_inverse * scale.asDiagonal();
  out.covariance = 0.5 * (p + p.transpose());
  out.mean = reference;
  out.mean.noalias() += out.covariance * v;
  if (!out.mean.allFinite() || !out.covariance.allFinite()) return std::nullopt;
  return out;
}

FusedEstimate TrackFuser::fuse_by_chain(std::vector<UnitEstimate> usable) const {
  FusedEstimate refused_only;
  // A unit the chain refuses (a combination too ill-conditioned to solve)
  // is dropped and the chain rerun, so the CI weights of the units used
  // always sum to one.
  for (;;) {
    std::vector<double> weights(usable.size(), 1.0);
    if (method_ == FusionMethod::covariance_intersection) {
      double total = 0;
      for (const auto& e : usable) total += 1.0 / position_trace(e.state);
      for (std::size_t i = 0; i < usable.size(); ++i) weights[i] = (1.0 / position_trace(usable[i].state)) / total;
    }
    FusedEstimate f = fuse_chain(usable, weights);
    if (f.refused.empty()) {
      f.refused = refused_only.refused;
      return f;
    }
    for (const auto& r : f.refused) {
      refused_only.refused.push_back(r);
      std::erase_if(usable, [&](const UnitEstimate& e) { return e.unit == r.unit; });
    }
  }
}

FusedEstimate TrackFuser::fuse_chain(std::span<const UnitEstimate> estimates, std::span<const double> weights) const {
  FusedEstimate f;
  if (estimates.empty()) return f;
  if (estimates.size() == 1) {  // one unit is that unit, bit for bit
    f.state = estimates.front().state;
    f.units.push_back(estimates.front().unit);
    return f;
  }
  GaussianState acc = scaled(estimates.front().state, weights.front());
  f.units.push_back(estimates.front().unit);
  for (std::size_t i = 1; i < estimates.size(); ++i) {
    try {
      acc = two_filter_.fuse(acc, scaled(estimates[i].state, weights[i]));
      f.units.push_back(estimates[i].unit);
    } catch (const NumericalError& e) {
      f.refused.push_back({estimates[i].unit, std::string("fusion with the other units is ill-conditioned: ") + e.what()});
    }
  }
  f.state = acc;
  return f;
}

FusedEstimate TrackFuser::fuse_diagonal(std::span<const UnitEstimate> estimates) const {
  FusedEstimate f;
  std::vector<const UnitEstimate*> usable;
  for (const auto& e : estimates) {
    const auto d = e.state.covariance.diagonal();
    if (!e.state.mean.allFinite()) f.refused.push_back({e.unit, "state mean is not finite"});
    else if (!d.allFinite()) f.refused.push_back({e.unit, "a variance is not finite (it carries no information)"});
    else if (!(d.array() > 0).all()) f.refused.push_back({e.unit, "a variance is <= 0"});
    else usable.push_back(&e);
  }
  if (usable.empty()) return f;
  if (usable.size() == 1) {
    f.state = usable.front()->state;
    f.units.push_back(usable.front()->unit);
    return f;
  }
  track::VectorN<kStateSize> information = track::VectorN<kStateSize>::Zero(), weighted = information;
  for (const auto* e : usable) {
    const auto w = e->state.covariance.diagonal().cwiseInverse().eval();
    information += w;
    weighted += w.cwiseProduct(e->state.mean);
    f.units.push_back(e->unit);
  }
  GaussianState s;
  s.time_s = usable.front()->state.time_s;
  s.covariance = information.cwiseInverse().asDiagonal();
  s.mean = weighted.cwiseQuotient(information);
  f.state = s;
  return f;
}

GaussianState intersect(const GaussianState& a, const GaussianState& b, const track::BidirectionalSmoother& two_filter) {
  const double ta = position_trace(a), tb = position_trace(b);
  const double w = tb / (ta + tb);
  // A weight that rounds to 0 or 1 leaves the other estimate alone (and
  // keeps the scaled covariances finite).
  if (!(w > 1e-12)) return b;
  if (!(w < 1 - 1e-12)) return a;
  return two_filter.fuse(scaled(a, w), scaled(b, 1.0 - w));
}

}  // namespace semta::multi
