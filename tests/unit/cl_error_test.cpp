// An OpenCL failure names the call, the error code and the kernel.
#include <gtest/gtest.h>

#include <string>

#include "cl/cl_error.hpp"

namespace {

TEST(UnitClError, NamesTheError) {
  semta::cl::ClError e("clEnqueueNDRangeKernel", CL_INVALID_WORK_GROUP_SIZE, "cfar_detect");
  EXPECT_NE(std::string(e.what()).find("CL_INVALID_WORK_GROUP_SIZE"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("cfar_detect"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("clEnqueueNDRangeKernel"), std::string::npos);
}

}  // namespace
