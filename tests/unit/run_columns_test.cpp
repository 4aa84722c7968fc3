// The upload's columns are the run directory's, with the angle in radians and
// the track status as its code (core/run_columns.hpp says why): a change to a
// run-directory list reaches the upload, and only those two columns differ.
#include <gtest/gtest.h>

#include "core/run_columns.hpp"

namespace {
using namespace semta::run_columns;

std::vector<std::size_t> differing(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) at.push_back(i);
  return at;
}

TEST(UnitRunColumns, UploadTruthIsTruthCsvWithTheAngleInRadians) {
  // The upload carries the unit's first target, so truth.csv's last column (`target`) is not in it.
  ASSERT_EQ(kUploadTruthCsv.size() + 1, kTruthCsv.size());
  EXPECT_EQ(kTruthCsv.back(), "target");
  const auto at = differing(kUploadTruthCsv, kTruthCsv);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(kTruthCsv[at[0]], "angle_deg");
  EXPECT_EQ(kUploadTruthCsv[at[0]], "angle_rad");
}

TEST(UnitRunColumns, UploadTracksAreTracksCsvWithTheStatusCode) {
  ASSERT_EQ(kUploadTracksCsv.size(), kTracksCsv.size());
  const auto at = differing(kTracksCsv, kUploadTracksCsv);
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(kTracksCsv[at[0]], "status");
  EXPECT_EQ(kUploadTracksCsv[at[0]], "status_code");
  EXPECT_EQ(kUploadUnitsCsv, kUnitsCsv);
}

}  // namespace
