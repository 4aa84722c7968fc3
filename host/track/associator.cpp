#include "track/associator.hpp"

#include <algorithm>
#include <numeric>

namespace semta::track {

void NearestNeighbourAssociator::associate(const FrameHypotheses& frame, Association& out) const {
  const std::span<const Hypothesis> hypotheses = frame.hypotheses;
  Association::Workspace& w = out.workspace();
  std::vector<int>& order = w.order;
  order.resize(hypotheses.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Hypothesis& ha = hypotheses[a];
    const Hypothesis& hb = hypotheses[b];
    if (ha.distance != hb.distance) return ha.distance < hb.distance;
    if (ha.track != hb.track) return ha.track < hb.track;
    return ha.measurement < hb.measurement;
  });
  std::vector<int>& chosen = w.per_track;
  chosen.assign(frame.track_count, WeightedHypothesis::kMissedDetection);
  std::vector<char>& used = w.per_measurement;
  used.assign(frame.measurement_count, 0);
  for (int i : order) {
    const Hypothesis& h = hypotheses[i];
    if (chosen[h.track] >= 0 || used[h.measurement]) continue;
    chosen[h.track] = i;
    used[h.measurement] = 1;
  }
  out.clear();
  for (int c : chosen) {
    if (c >= 0)
      out.add_hard(c);
    else
      out.add_missed();
  }
}

}  // namespace semta::track
