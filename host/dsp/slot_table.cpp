#include "dsp/slot_table.hpp"

#include <cstring>

#include "cl/cl_error.hpp"
#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"

namespace semta::dsp {

cl_ulong stride_elements(std::size_t bytes, std::size_t element_bytes) {
  if (bytes % element_bytes != 0)
    throw Error("batch stride of " + std::to_string(bytes) + " bytes for elements of " + std::to_string(element_bytes));
  return static_cast<cl_ulong>(bytes / element_bytes);
}

BufferSpec one_slot_table_spec(const std::string& stage) {
  return {buffer_names::kSlotTable, stage, "1 slot_entry (slot 0)", sizeof(slot_entry), CL_MEM_READ_ONLY};
}

cl::DeviceBuffer make_one_slot_table(cl::ClContext& ctx, const BufferList& specs) {
  auto table = allocate(ctx, specs, buffer_names::kSlotTable);
  const slot_entry zero{};
  table.write_bytes(ctx.queue(), &zero, sizeof zero, 0, true);
  return table;
}

SlotTable::SlotTable(cl::ClContext& ctx, std::size_t max_bytes, const std::string& label, std::size_t copies)
    : ctx_(ctx), max_bytes_(std::max<std::size_t>(max_bytes, 1)) {
  for (std::size_t i = 0; i < std::max<std::size_t>(copies, 1); ++i)
    copies_.push_back({cl::DeviceBuffer(ctx, max_bytes_, label, CL_MEM_READ_ONLY),
                       std::vector<unsigned char>(max_bytes_), {}});
}

SlotTable::~SlotTable() {
  for (auto& c : copies_)
    if (c.written) {
      const cl_event e = c.written.get();
      (void)clWaitForEvents(1, &e);  // destructors never throw
    }
}

const cl::DeviceBuffer& SlotTable::upload_bytes(const void* data, std::size_t bytes) {
  if (bytes == 0 || bytes > max_bytes_)
    throw Error("slot table of " + std::to_string(bytes) + " bytes for at most " + std::to_string(max_bytes_));
  std::memcpy(next_host(), data, bytes);
  return upload_next(bytes);
}

unsigned char* SlotTable::next_host() {
  Copy& c = copies_[next_];
  if (c.written) {
    const cl_event e = c.written.get();
    cl::check(clWaitForEvents(1, &e), "clWaitForEvents", "slot table upload");
    c.written = {};
  }
  return c.host.data();
}

const cl::DeviceBuffer& SlotTable::upload_next(std::size_t bytes) {
  if (bytes == 0 || bytes > max_bytes_)
    throw Error("slot table of " + std::to_string(bytes) + " bytes for at most " + std::to_string(max_bytes_));
  Copy& c = copies_[next_];
  next_ = (next_ + 1) % copies_.size();
  cl_event written = nullptr;
  cl::check(clEnqueueWriteBuffer(ctx_.queue(), c.buffer.get(), CL_FALSE, 0, bytes, c.host.data(), 0, nullptr,
                                 &written),
            "clEnqueueWriteBuffer", "slot table upload");
  c.written = cl::EventHandle(written);
  return c.buffer;
}

}  // namespace semta::dsp
