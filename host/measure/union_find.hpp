#pragma once
// Union-find over run ids for the Clusterer (clustering.cpp), the forest kept
// with every link pointing to a smaller id: the root of a set is its smallest
// run, i.e. the one met first in list order. Internal to host/measure.
#include <cstdint>

namespace semta::measure::union_find {

// Root of r, halving the path on the way (Tarjan & van Leeuwen, "Worst-case
// analysis of set union algorithms", J. ACM 31, 1984). Halving keeps every
// link pointing to a smaller id.
inline std::uint32_t find(std::uint32_t* parent, std::uint32_t r) {
  while (parent[r] != r) {
    parent[r] = parent[parent[r]];
    r = parent[r];
  }
  return r;
}

// find for a run whose path is almost always 0 or 1 links long: the runs of
// the previous row, whose parent was set to a root when their own row was
// united and whose root has rarely been linked since (on random maps of
// density 0.3 and 0.6, 98% and 95% of these finds). Two dependent loads
// settle those behind one predictable branch, instead of a loop whose trip
// count the predictor keeps missing.
inline std::uint32_t find_shallow(std::uint32_t* parent, std::uint32_t r) {
  const std::uint32_t up = parent[r];
  return parent[up] == up ? up : find(parent, up);
}

// Unites the sets of a and b under the smaller root.
inline void unite(std::uint32_t* parent, std::uint32_t a, std::uint32_t b) {
  a = find(parent, a);
  b = find(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

}  // namespace semta::measure::union_find
