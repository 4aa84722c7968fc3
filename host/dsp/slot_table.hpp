#pragma once
// The slot table (kernels/chain_abi.h slot_entry, beam_slot) of a batched
// launch (dsp/device_chain.hpp): which slots take part and their per-slot
// parameters, read by the kernel at get_global_id over the entries (B > 1
// slots; one slot's table is constant, make_one_slot_table). Uploaded without
// blocking, from a ring of host copies each refilled only once its last
// upload has finished: a blocking write would wait for the whole in-order
// queue and stop the host from preparing the next CPI while the device works.
#include <span>
#include <string>
#include <vector>

#include "chain_abi.h"
#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/handles.hpp"
#include "dsp/buffer_spec.hpp"

namespace semta::dsp {

// A batch's buffer as a batched launch sees it: each slot's region of one
// parent `stride` bytes after the previous slot's (dsp/device_chain.hpp).
struct SlotStrided {
  const cl::DeviceBuffer* buffer = nullptr;
  std::size_t stride = 0;  // bytes
};

// `bytes` in elements of `element_bytes` (kernels take strides in elements).
cl_ulong stride_elements(std::size_t bytes, std::size_t element_bytes);

// The dimensions of a batched launch whose grid is `cube_dims` dimensions per
// slot and one more over the slot table's entries: the last one only for
// more than one entry. A launch of one slot then has the grid its cube alone
// had (the kernel's get_global_id over the entries reads 0), which lets
// PoCL choose the work-groups it chose for one cube: with a third dimension
// of 1, power_cross took 1.6x the device time (default run, metrics.json).
inline int slot_grid_dims(int cube_dims, std::size_t entries) { return entries > 1 ? cube_dims + 1 : cube_dims; }

// A stage's launch on one cube is its batched kernel over a table of one
// entry, slot 0, at stride 0 (every kernel of the chain has one entry point,
// dsp/device_chain.hpp). The stage's table of that one entry, written once:
// its buffer-list entry and the buffer.
BufferSpec one_slot_table_spec(const std::string& stage);
cl::DeviceBuffer make_one_slot_table(cl::ClContext& ctx, const BufferList& specs);

class SlotTable {
 public:
  // copies: host/device pairs in the ring (fewer for large tables).
  SlotTable(cl::ClContext& ctx, std::size_t max_bytes, const std::string& label, std::size_t copies = 4);
  ~SlotTable();  // waits for uploads still reading the host copies
  SlotTable(const SlotTable&) = delete;
  SlotTable& operator=(const SlotTable&) = delete;

  // Enqueues the upload of `entries` and returns the device copy to bind;
  // the kernels enqueued after it read these entries (in-order queue).
  const cl::DeviceBuffer& upload_bytes(const void* data, std::size_t bytes);
  // The same without a copy: the next host copy to fill (once its last
  // upload has finished), then the upload of its first `bytes`.
  unsigned char* next_host();
  const cl::DeviceBuffer& upload_next(std::size_t bytes);
  template <typename T>
  const cl::DeviceBuffer& upload(const std::vector<T>& entries) {
    return upload_bytes(entries.data(), entries.size() * sizeof(T));
  }

 private:
  struct Copy {
    cl::DeviceBuffer buffer;
    std::vector<unsigned char> host;
    cl::EventHandle written;
  };
  cl::ClContext& ctx_;
  std::size_t max_bytes_;
  std::vector<Copy> copies_;
  std::size_t next_ = 0;
};

}  // namespace semta::dsp
