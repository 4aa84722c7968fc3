#pragma once
// A device buffer: RAII cl_mem plus its size, registered with the context's
// memory ledger. Typed transfers check sizes so an out-of-range copy is an
// error here, not a corrupted cube later.
#include <CL/cl.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "cl/cl_error.hpp"
#include "cl/context.hpp"
#include "cl/handles.hpp"

namespace semta::cl {

class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  // `label` names the buffer in errors and in the plan's memory table.
  DeviceBuffer(ClContext& ctx, std::size_t bytes, std::string label, cl_mem_flags flags = CL_MEM_READ_WRITE);
  DeviceBuffer(DeviceBuffer&& o) noexcept;
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer();

  // A region of `parent` (clCreateSubBuffer): the same memory, so it is not
  // counted in the context's ledger again. `offset` must be a multiple of the
  // device's base address alignment (region_alignment); the parent must
  // outlive the region.
  static DeviceBuffer region(const DeviceBuffer& parent, std::size_t offset, std::size_t bytes, std::string label);
  static std::size_t region_alignment(const ClContext& ctx);  // bytes

  cl_mem get() const { return mem_.get(); }
  std::size_t bytes() const { return bytes_; }
  const std::string& label() const { return label_; }
  explicit operator bool() const { return static_cast<bool>(mem_); }

  template <typename T>
  void write(cl_command_queue q, std::span<const T> data, std::size_t offset_elems = 0, bool blocking = true) const {
    write_bytes(q, data.data(), data.size_bytes(), offset_elems * sizeof(T), blocking);
  }
  template <typename T>
  void read(cl_command_queue q, std::span<T> data, std::size_t offset_elems = 0) const {
    read_bytes(q, data.data(), data.size_bytes(), offset_elems * sizeof(T));
  }
  template <typename T>
  std::vector<T> read_all(cl_command_queue q) const {
    std::vector<T> out(bytes_ / sizeof(T));
    read_bytes(q, out.data(), out.size() * sizeof(T), 0);
    return out;
  }
  void write_bytes(cl_command_queue q, const void* src, std::size_t n, std::size_t offset, bool blocking) const;
  void read_bytes(cl_command_queue q, void* dst, std::size_t n, std::size_t offset) const;
  void fill_zero(cl_command_queue q) const;

 private:
  ClContext* ctx_ = nullptr;
  MemHandle mem_;
  std::size_t bytes_ = 0;
  std::string label_;
};

}  // namespace semta::cl
