#pragma once
// What an associator decides for one frame: for every track, the terms it
// is updated with. Three shapes cover the association methods:
//   missed    no term: the track coasts on its prediction;
//   hard      one hypothesis (nearest neighbour, a global assignment):
//             the Kalman update with that measurement;
//   weighted  several hypotheses and the missed detection with their
//             probabilities (PDA / JPDA): each term's posterior, reduced to
//             one Gaussian by moment matching (mixture_reduction.hpp).
// The terms of every track sit in one array in track order, so a frame's
// association reuses its storage and costs no allocation once warm.
#include <cstddef>
#include <span>
#include <vector>

#include "track/hypothesis.hpp"
#include "track/linear_assignment.hpp"

namespace semta::track {

class Association {
 public:
  // Empties it for a frame; tracks are then added in index order 0, 1, ...
  void clear() {
    terms_.clear();
    first_.assign(1, 0);
  }
  void add_missed() { first_.push_back(terms_.size()); }
  void add_hard(int hypothesis) {
    terms_.push_back({hypothesis, 1.0});
    first_.push_back(terms_.size());
  }
  void add_weighted(std::span<const WeightedHypothesis> terms) {
    terms_.insert(terms_.end(), terms.begin(), terms.end());
    first_.push_back(terms_.size());
  }

  std::size_t track_count() const { return first_.empty() ? 0 : first_.size() - 1; }
  std::span<const WeightedHypothesis> terms(std::size_t track) const {
    return std::span(terms_).subspan(first_[track], first_[track + 1] - first_[track]);
  }
  // The hypothesis of a track with exactly one term (its normalised weight
  // is 1: a hard association), or -1 (missed, or several terms).
  int hard(std::size_t track) const {
    const auto t = terms(track);
    return t.size() == 1 ? t[0].hypothesis : WeightedHypothesis::kMissedDetection;
  }

  // Working storage for the associator while it decides, kept from frame to
  // frame with the association so that the associator itself stays
  // immutable (shareable) and a warm frame allocates nothing. Its contents
  // mean nothing outside Associator::associate.
  struct Workspace {
    std::vector<int> order;             // hypothesis indices, e.g. ranked
    std::vector<int> per_track;         // one entry per track
    std::vector<char> per_measurement;  // one flag per measurement
    // A global assignment's (gnn): its cost matrix, each cell's hypothesis,
    // each measurement's column, each row's non-assignment cost, the solver.
    std::vector<double> costs;
    std::vector<int> cell_hypothesis;
    std::vector<int> column_of_measurement;
    std::vector<double> non_assignment_costs;
    LinearAssignmentSolver assignment;
  };
  Workspace& workspace() { return workspace_; }

 private:
  Workspace workspace_;
  std::vector<WeightedHypothesis> terms_;
  std::vector<std::size_t> first_ = {0};  // track k's terms: [first_[k], first_[k + 1])
};

}  // namespace semta::track
