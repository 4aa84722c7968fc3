#pragma once
// A device buffer a chain class will allocate, as it reports it before
// allocating: each class of the chain has a static `buffers(...)` taking
// what its constructor takes, the constructor allocates exactly that list
// (through allocate() below, by label), and engine::Plan lists the same
// entries, so the plan and the allocation cannot drift apart.
#include <CL/cl.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "core/errors.hpp"

namespace semta::dsp {

struct BufferSpec {
  std::string name;   // the DeviceBuffer label (buffer_names.hpp)
  std::string stage;  // the plan stage that owns it
  std::string shape;  // e.g. "2 x 64 x 2240 complex"
  std::size_t bytes = 0;
  cl_mem_flags flags = CL_MEM_READ_WRITE;
};

using BufferList = std::vector<BufferSpec>;

// "2 x 64 x 2240 complex".
inline std::string shape_of(std::initializer_list<std::size_t> dims, const std::string& what) {
  std::string s;
  for (auto d : dims) s += (s.empty() ? "" : " x ") + std::to_string(d);
  return s + " " + what;
}

inline void append(BufferList& to, const BufferList& from) { to.insert(to.end(), from.begin(), from.end()); }

// Allocates the `index`-th entry labelled `name` of `list`; a name the list
// lacks is a programming error in the class (its buffers() and constructor
// disagree), reported as such.
inline cl::DeviceBuffer allocate(cl::ClContext& ctx, const BufferList& list, const char* name, int index = 0) {
  for (const auto& b : list)
    if (b.name == name && index-- == 0) return cl::DeviceBuffer(ctx, b.bytes, b.name, b.flags);
  throw Error(std::string("device buffer \"") + name + "\" is allocated but not in its class's buffer list");
}

}  // namespace semta::dsp
