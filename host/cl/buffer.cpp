#include "cl/buffer.hpp"

#include <algorithm>
#include <utility>

namespace semta::cl {

DeviceBuffer::DeviceBuffer(ClContext& ctx, std::size_t bytes, std::string label, cl_mem_flags flags)
    : ctx_(&ctx), bytes_(bytes), label_(std::move(label)) {
  cl_int err = CL_SUCCESS;
  // Zero-sized buffers are invalid in OpenCL; a stage with nothing to hold
  // gets one element's worth so kernels may still take the argument.
  const std::size_t alloc = bytes == 0 ? 16 : bytes;
  mem_ = MemHandle(clCreateBuffer(ctx.context(), flags, alloc, nullptr, &err));
  if (err != CL_SUCCESS) throw ClError("clCreateBuffer", err, {}, label_ + ", " + std::to_string(alloc) + " bytes");
  ctx.note_alloc(label_, bytes_);
}

DeviceBuffer DeviceBuffer::region(const DeviceBuffer& parent, std::size_t offset, std::size_t bytes, std::string label) {
  if (offset + bytes > parent.bytes_ || bytes == 0)
    throw Error("region of " + std::to_string(bytes) + " bytes at " + std::to_string(offset) + " outside buffer " +
                parent.label_ + " (" + std::to_string(parent.bytes_) + " bytes)");
  cl_buffer_region r{offset, bytes};
  cl_int err = CL_SUCCESS;
  DeviceBuffer out;
  out.mem_ = MemHandle(clCreateSubBuffer(parent.get(), 0, CL_BUFFER_CREATE_TYPE_REGION, &r, &err));
  if (err != CL_SUCCESS) throw ClError("clCreateSubBuffer", err, {}, label + ", " + std::to_string(bytes) + " bytes");
  out.bytes_ = bytes;
  out.label_ = std::move(label);
  return out;  // ctx_ stays null: the parent's allocation holds the ledger entry
}

std::size_t DeviceBuffer::region_alignment(const ClContext& ctx) {
  cl_uint bits = 0;
  check(clGetDeviceInfo(ctx.device().id, CL_DEVICE_MEM_BASE_ADDR_ALIGN, sizeof bits, &bits, nullptr),
        "clGetDeviceInfo(CL_DEVICE_MEM_BASE_ADDR_ALIGN)");
  return std::max<std::size_t>(bits / 8, 16);
}

DeviceBuffer::DeviceBuffer(DeviceBuffer&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)),
      mem_(std::move(o.mem_)),
      bytes_(std::exchange(o.bytes_, 0)),
      label_(std::move(o.label_)) {}

DeviceBuffer& DeviceBuffer::operator=(DeviceBuffer&& o) noexcept {
  if (this != &o) {
    if (ctx_ && mem_) ctx_->note_free(label_, bytes_);
    ctx_ = std::exchange(o.ctx_, nullptr);
    mem_ = std::move(o.mem_);
    bytes_ = std::exchange(o.bytes_, 0);
    label_ = std::move(o.label_);
  }
  return *this;
}

DeviceBuffer::~DeviceBuffer() {
  if (ctx_ && mem_) ctx_->note_free(label_, bytes_);
}

void DeviceBuffer::write_bytes(cl_command_queue q, const void* src, std::size_t n, std::size_t offset,
                               bool blocking) const {
  if (offset + n > bytes_)
    throw Error("write of " + std::to_string(n) + " bytes at " + std::to_string(offset) + " overruns buffer " +
                label_ + " (" + std::to_string(bytes_) + " bytes)");
  if (n == 0) return;
  check(clEnqueueWriteBuffer(q, mem_.get(), blocking ? CL_TRUE : CL_FALSE, offset, n, src, 0, nullptr, nullptr),
        "clEnqueueWriteBuffer", label_);
}

void DeviceBuffer::read_bytes(cl_command_queue q, void* dst, std::size_t n, std::size_t offset) const {
  if (offset + n > bytes_)
    throw Error("read of " + std::to_string(n) + " bytes at " + std::to_string(offset) + " overruns buffer " +
                label_ + " (" + std::to_string(bytes_) + " bytes)");
  if (n == 0) return;
  check(clEnqueueReadBuffer(q, mem_.get(), CL_TRUE, offset, n, dst, 0, nullptr, nullptr), "clEnqueueReadBuffer",
        label_);
}

void DeviceBuffer::fill_zero(cl_command_queue q) const {
  if (bytes_ == 0) return;
  const cl_uint zero = 0;
  const std::size_t pattern = (bytes_ % 4 == 0) ? 4 : 1;
  check(clEnqueueFillBuffer(q, mem_.get(), &zero, pattern, 0, bytes_, 0, nullptr, nullptr), "clEnqueueFillBuffer",
        label_);
}

}  // namespace semta::cl
