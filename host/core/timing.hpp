#pragma once
// Wall-clock timing of host stages and accumulation of per-stage seconds
// (host and device) for metrics.json.
#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace semta {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

// Seconds spent per named stage; merged across units and frames.
class StageTimes {
 public:
  void add(const std::string& stage, double seconds) { seconds_[stage] += seconds; }
  void merge(const StageTimes& other) {
    for (const auto& [k, v] : other.seconds_) seconds_[k] += v;
  }
  const std::map<std::string, double>& all() const { return seconds_; }
  double get(const std::string& stage) const {
    auto it = seconds_.find(stage);
    return it == seconds_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> seconds_;
};

// Adds the lifetime of the scope to a stage.
class ScopedStage {
 public:
  ScopedStage(StageTimes& times, std::string stage) : times_(times), stage_(std::move(stage)) {}
  ~ScopedStage() { times_.add(stage_, watch_.seconds()); }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  StageTimes& times_;
  std::string stage_;
  Stopwatch watch_;
};

// The median of repeated timings (of a copy: the caller's order is kept); the
// figure the FFT backend choice and the launch tuner compare, so that one
// slow repetition under load does not decide. `v` must not be empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace semta
