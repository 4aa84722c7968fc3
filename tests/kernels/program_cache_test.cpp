// Programs are built once per process and cached on disk: a second context
// with the same cache directory loads the binary instead of compiling.
#include <gtest/gtest.h>

#include "cl/cl_error.hpp"
#include "cl/context.hpp"
#include "support/device.hpp"

namespace {

TEST(KernelProgramCache, SecondContextLoadsFromDisk) {
  const auto dir = semta::test::fresh_temp_dir("program-cache");
  const auto device = semta::test::device_context().device();
  {
    semta::cl::ClContext first(device, dir);
    first.create_kernel("rng_test.cl", "philox_block");
    first.create_kernel("rng_test.cl", "normal_pairs");  // same program: memory hit
    EXPECT_EQ(first.programs().stats().builds, 1);
    EXPECT_EQ(first.programs().stats().memory_hits, 1);
  }
  {
    semta::cl::ClContext second(device, dir);
    second.create_kernel("rng_test.cl", "philox_block");
    EXPECT_EQ(second.programs().stats().builds, 0);
    EXPECT_EQ(second.programs().stats().disk_hits, 1);
  }
  {
    semta::cl::ClContext other_options(device, dir);
    other_options.create_kernel("rng_test.cl", "philox_block", "-DSEMTA_UNUSED_OPTION=1");
    EXPECT_EQ(other_options.programs().stats().builds, 1);  // options are part of the key
  }
  std::filesystem::remove_all(dir);
}

TEST(KernelProgramCache, BuildFailureCarriesTheLog) {
  auto& ctx = semta::test::device_context();
  try {
    ctx.create_kernel("rng_test.cl", "philox_block", "-DSEMTA_RNG_H -Dphilox4x32=not_a_function(");
    FAIL() << "expected a build failure";
  } catch (const semta::cl::ClError& e) {
    EXPECT_EQ(e.code(), CL_BUILD_PROGRAM_FAILURE);
    EXPECT_EQ(e.call(), "clBuildProgram");
    EXPECT_NE(std::string(e.what()).find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("build log"), std::string::npos);
  }
}

}  // namespace
