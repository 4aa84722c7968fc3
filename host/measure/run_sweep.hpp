#pragma once
// The touching runs of two neighbouring rows, for the Clusterer
// (clustering.cpp). Internal to host/measure.
//
// A run is a maximal stretch of consecutive detected range bins of one row,
// held as its first and last bin in two arrays (index = run id). The sweep
// goes over two ascending run lists on neighbouring rows, a (row j) and b
// (row j - 1), and finds every pair that touches 8-connectedly: runs [b, e]
// and [b', e'] touch when [b - 1, e + 1] meets [b', e']. Each step advances
// whichever interval ends first (the interval-list intersection merge), so
// the work is linear in the runs of the two rows. On a tie (e + 1 == e') the
// a run advances: the next a run may still touch that b run, while the next
// b run (starting at >= e' + 2) cannot touch this a run.
//
// A step has no data-dependent branch (on random maps the advance is a coin
// flip the predictor cannot learn): it writes the pair, packed as a run |
// b run << 32, to the edge list and moves the end of the list by one when the
// runs touch. A single sweep is bound by the latency of its load-compare-
// advance chain, so independent sweeps (different row pairs) run four at a
// time, interleaved (run_four).
#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace semta::measure::run_sweep {

using RunEdge = std::uint64_t;  // run of row j | touching run of row j - 1 << 32

// The runs' first and last range bins (inclusive), indexed by run id.
struct RunBins {
  const std::uint32_t* first;
  const std::uint32_t* last;
};

inline RunEdge pack_edge(std::uint32_t a, std::uint32_t b) { return std::uint64_t{b} << 32 | a; }
inline std::uint32_t edge_a(RunEdge e) { return static_cast<std::uint32_t>(e); }
inline std::uint32_t edge_b(RunEdge e) { return static_cast<std::uint32_t>(e >> 32); }

// One sweep: a runs [i, a_last), b runs [t, b_last), edges written at out.
struct Sweep {
  std::uint32_t i = 0, a_last = 0;
  std::uint32_t t = 0, b_last = 0;
  RunEdge* out = nullptr;
  bool live() const { return (i < a_last) & (t < b_last); }
  // Steps that certainly keep the sweep live: each step advances i or t by one.
  std::uint32_t safe_steps() const { return std::min(a_last - i, b_last - t); }
};

inline void step(RunBins runs, std::uint32_t& i, std::uint32_t& t, RunEdge*& out) {
  const std::uint64_t a_reach = std::uint64_t{runs.last[i]} + 1;
  const std::uint32_t b_last = runs.last[t];
  const bool touches = (runs.first[t] <= a_reach) & (std::uint64_t{b_last} + 1 >= runs.first[i]);
  *out = pack_edge(i, t);
  out += touches ? 1 : 0;
  const auto a_advances = static_cast<std::uint32_t>(a_reach <= b_last);
  i += a_advances;
  t += 1 - a_advances;
}

inline void run_to_end(RunBins runs, Sweep& s) {
  while (s.live()) step(runs, s.i, s.t, s.out);
}

// `steps` steps of four independent sweeps, interleaved. The caller keeps
// steps <= every sweep's safe_steps(), so the loop checks nothing but its
// counter. The sweeps' state is held in named scalars rather than arrays:
// given arrays, GCC 12 packs the lanes into vector registers and spills them
// on every step.
inline void run_four(RunBins runs, Sweep& s0, Sweep& s1, Sweep& s2, Sweep& s3, std::uint32_t steps) {
  std::uint32_t i0 = s0.i, t0 = s0.t, i1 = s1.i, t1 = s1.t, i2 = s2.i, t2 = s2.t, i3 = s3.i, t3 = s3.t;
  RunEdge *o0 = s0.out, *o1 = s1.out, *o2 = s2.out, *o3 = s3.out;
  for (std::uint32_t n = 0; n < steps; ++n) {
    step(runs, i0, t0, o0);
    step(runs, i1, t1, o1);
    step(runs, i2, t2, o2);
    step(runs, i3, t3, o3);
  }
  s0.i = i0, s0.t = t0, s0.out = o0;
  s1.i = i1, s1.t = t1, s1.out = o1;
  s2.i = i2, s2.t = t2, s2.out = o2;
  s3.i = i3, s3.t = t3, s3.out = o3;
}

}  // namespace semta::measure::run_sweep
