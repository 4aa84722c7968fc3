// RangeOffsetCurve: parsing, linear interpolation, constant ends, errors, and
// its application by the estimator, on a small synthetic curve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/errors.hpp"
#include "sim/range_offset_curve.hpp"

namespace {

using semta::sim::RangeOffsetCurve;

const char* kCurve =
    "# synthetic curve for the test\n"
    "range_m,offset_m\n"
    "1000, 2.0\n"
    "2000, 4.0\r\n"
    "\n"
    "  # an indented comment\n"
    "4000,-2\n";

TEST(UnitMeasureRangeOffset, InterpolatesLinearlyAndHoldsTheEnds) {
  const auto curve = RangeOffsetCurve::parse(kCurve, "inline");
  EXPECT_DOUBLE_EQ(curve.offset_m(1000), 2.0);
  EXPECT_DOUBLE_EQ(curve.offset_m(1500), 3.0);
  EXPECT_DOUBLE_EQ(curve.offset_m(2000), 4.0);
  EXPECT_DOUBLE_EQ(curve.offset_m(3000), 1.0);
  EXPECT_DOUBLE_EQ(curve.offset_m(3500), -0.5);
  EXPECT_DOUBLE_EQ(curve.offset_m(10.0), 2.0);
  EXPECT_DOUBLE_EQ(curve.offset_m(1e6), -2.0);
  EXPECT_DOUBLE_EQ(curve.corrected_range_m(1500), 1497.0);
  EXPECT_DOUBLE_EQ(curve.corrected_range_m(5000), 5002.0);
}

TEST(UnitMeasureRangeOffset, SinglePointIsConstant) {
  const auto curve = RangeOffsetCurve::parse("range_m,offset_m\n500,0.25\n", "inline");
  EXPECT_DOUBLE_EQ(curve.offset_m(0), 0.25);
  EXPECT_DOUBLE_EQ(curve.offset_m(9000), 0.25);
}

TEST(UnitMeasureRangeOffset, ColumnsFoundByName) {
  const auto curve = RangeOffsetCurve::parse("offset_m,range_m\n1,100\n3,300\n", "inline");
  EXPECT_DOUBLE_EQ(curve.offset_m(200), 2.0);
}

TEST(UnitMeasureRangeOffset, MalformedFilesAreInputErrors) {
  EXPECT_THROW(RangeOffsetCurve::parse("range,offset_m\n1,2\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n2000,1\n1000,1\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n1000,1\n1000,2\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n1000,1m\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n1000,inf\n", "x"), semta::InputError);
  EXPECT_THROW(RangeOffsetCurve::parse("range_m,offset_m\n1000\n", "x"), semta::InputError);
  try {
    RangeOffsetCurve::parse("range_m,offset_m\n1000,1\n2000,?\n", "offsets.csv");
    FAIL() << "expected an InputError";
  } catch (const semta::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("offsets.csv:3"), std::string::npos) << e.what();
  }
}

TEST(UnitMeasureRangeOffset, LoadsFromFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("semta_unit_detect_range_offset_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << kCurve;
  }
  const auto curve = RangeOffsetCurve::load(path);
  std::filesystem::remove(path);
  EXPECT_DOUBLE_EQ(curve.offset_m(1500), 3.0);
  EXPECT_THROW(RangeOffsetCurve::load(path), semta::IoError);
}

}  // namespace
