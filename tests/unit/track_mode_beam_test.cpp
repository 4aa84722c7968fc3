// Search / track mode (ModeCheck) and the beam scheduler
// (BeamSteeringUpdate).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "track/beam_scheduler.hpp"
#include "track/mode_control.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using semta::deg_to_rad;

constexpr double kAlt = 500, kDt = 0.1;

semta::sim::RadarUnit unit_west() { return checks::unit_west(0); }
TrackerConfig config() { return checks::position_tracker(kAlt, 2, 3); }

semta::measure::Measurement seen(int f) {
  return checks::exact_measurement(unit_west(), {0, 30 * f * kDt, kAlt}, 4.0, 1e-6, f, f * kDt);
}

SearchSector default_sector() { return search_sector(semta::scenario::RadarSetup{}); }

TEST(UnitTrackMode, SearchUntilADetectionTrackWhileATrackLivesSearchAfterDeletion) {
  const ModeController dwell;  // confirmation_dwell = true
  const ModeController strict({.confirmation_dwell = false});
  TrackManager tm(unit_west(), config());
  EXPECT_EQ(dwell.select(tm), RadarMode::search);
  EXPECT_EQ(dwell.steered_track(tm), nullptr);

  int f = 0;
  auto detect = [&] {
    const auto m = seen(f);
    tm.step(f, f * kDt, std::span(&m, 1));
    ++f;
  };
  auto miss = [&] {
    tm.step(f, f * kDt, {});
    ++f;
  };
  detect();  // a tentative track
  EXPECT_EQ(dwell.select(tm), RadarMode::track);
  ASSERT_NE(dwell.steered_track(tm), nullptr);
  EXPECT_EQ(dwell.steered_track(tm)->status, TrackStatus::tentative);
  EXPECT_EQ(strict.select(tm), RadarMode::search);
  detect();
  detect();  // second update: confirmed
  EXPECT_EQ(tm.primary_track()->status, TrackStatus::confirmed);
  EXPECT_EQ(dwell.select(tm), RadarMode::track);
  EXPECT_EQ(strict.select(tm), RadarMode::track);
  // Misses: track mode holds until the miss_max-th (3rd) deletes the track.
  miss();
  miss();
  EXPECT_EQ(dwell.select(tm), RadarMode::track);
  EXPECT_EQ(strict.select(tm), RadarMode::track);
  miss();
  EXPECT_TRUE(tm.active_tracks().empty());
  EXPECT_EQ(dwell.select(tm), RadarMode::search);
  EXPECT_EQ(strict.select(tm), RadarMode::search);
  EXPECT_EQ(to_string(RadarMode::track), "track");
  EXPECT_EQ(to_string(RadarMode::search), "search");
}

// The default scene: sector +-45 deg, beamwidth 12.8 deg. In sine space the
// sector is 2 sin(45 deg) = 1.41421 wide and a beam 2 sin(6.4 deg) = 0.22292,
// so n = ceil(6.344) = 7 cells of 0.20203, centres symmetric about 0.
TEST(UnitTrackBeam, SearchStepsAcrossTheSectorInSineSpaceAndWraps) {
  BeamScheduler beams(default_sector());
  ASSERT_EQ(beams.search_positions(), 7);
  const double cell = 2 * std::sin(deg_to_rad(45.0)) / 7;
  EXPECT_LE(cell, 2 * std::sin(deg_to_rad(6.4)));
  EXPECT_NEAR(std::sin(beams.search_angle(0)) - cell / 2, -std::sin(deg_to_rad(45.0)), 1e-15);
  EXPECT_NEAR(std::sin(beams.search_angle(6)) + cell / 2, std::sin(deg_to_rad(45.0)), 1e-15);
  EXPECT_NEAR(beams.search_angle(3), 0.0, 1e-15);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(beams.search_angle(i), -beams.search_angle(6 - i), 1e-15);
  for (int i = 0; i < 15; ++i) {
    const double a = beams.next_angle(RadarMode::search, std::nullopt);
    EXPECT_EQ(a, beams.search_angle(i % 7)) << i;
    if (i % 7 > 0) EXPECT_NEAR(std::sin(a) - std::sin(beams.search_angle(i % 7 - 1)), cell, 1e-15);
  }
  EXPECT_THROW(beams.search_angle(7), semta::InternalError);
}

TEST(UnitTrackBeam, TrackModeFollowsTheTrackAndSearchResumesWhereItLeftOff) {
  BeamScheduler beams(default_sector());
  EXPECT_EQ(beams.next_angle(RadarMode::search, std::nullopt), beams.search_angle(0));
  EXPECT_EQ(beams.next_angle(RadarMode::search, std::nullopt), beams.search_angle(1));
  EXPECT_EQ(beams.next_angle(RadarMode::track, 0.123), 0.123);
  EXPECT_EQ(beams.next_angle(RadarMode::track, -0.5), -0.5);
  EXPECT_EQ(beams.next_search_position(), 2);
  EXPECT_EQ(beams.next_angle(RadarMode::search, 0.9), beams.search_angle(2));  // a tracked angle is ignored
  EXPECT_THROW(beams.next_angle(RadarMode::track, std::nullopt), semta::InternalError);
}

TEST(UnitTrackBeam, SectorEdgeCasesAndBadSectors) {
  BeamScheduler one({deg_to_rad(10.0), deg_to_rad(10.0), deg_to_rad(5.0)});
  EXPECT_EQ(one.search_positions(), 1);
  EXPECT_NEAR(one.next_angle(RadarMode::search, std::nullopt), deg_to_rad(10.0), 1e-15);
  // A sector narrower than a beam: one position at its centre (in sine space).
  BeamScheduler narrow({deg_to_rad(-2.0), deg_to_rad(4.0), deg_to_rad(12.8)});
  EXPECT_EQ(narrow.search_positions(), 1);
  EXPECT_NEAR(std::sin(narrow.search_angle(0)), 0.5 * (std::sin(deg_to_rad(-2.0)) + std::sin(deg_to_rad(4.0))),
              1e-15);
  EXPECT_THROW(BeamScheduler({0.2, 0.1, 0.1}), semta::ConfigError);
  EXPECT_THROW(BeamScheduler({-semta::kPi / 2, 0.1, 0.1}), semta::ConfigError);
  EXPECT_THROW(BeamScheduler({-0.1, 0.1, 0.0}), semta::ConfigError);
  const SearchSector s = default_sector();
  EXPECT_DOUBLE_EQ(s.min_rad, deg_to_rad(-45.0));
  EXPECT_DOUBLE_EQ(s.max_rad, deg_to_rad(45.0));
  EXPECT_DOUBLE_EQ(s.beamwidth_rad, deg_to_rad(12.8));
}

// The frame-to-frame feedback: search positions while nothing is tracked,
// then the followed track's predicted angle at the next frame's time.
TEST(UnitTrackBeam, BeamCommandFollowsTheModeAndThePrediction) {
  TrackManager tm(unit_west(), config());
  const ModeController modes;
  BeamScheduler beams(default_sector());
  tm.step(0, 0, {});
  BeamCommand c = next_beam_command(tm, modes, beams, kDt);
  EXPECT_EQ(c.mode, RadarMode::search);
  EXPECT_EQ(c.steer_angle_rad, beams.search_angle(0));
  c = next_beam_command(tm, modes, beams, 2 * kDt);
  EXPECT_EQ(c.steer_angle_rad, beams.search_angle(1));

  for (int f = 2; f < 6; ++f) {
    const auto m = seen(f);
    tm.step(f, f * kDt, std::span(&m, 1));
    c = next_beam_command(tm, modes, beams, (f + 1) * kDt);
    EXPECT_EQ(c.mode, RadarMode::track);
    EXPECT_EQ(c.steer_angle_rad, tm.predicted_angle(*modes.steered_track(tm), (f + 1) * kDt)) << f;
  }
  EXPECT_EQ(c.steer_angle_rad, *tm.predicted_angle((5 + 1) * kDt));  // confirmed: the primary track
  EXPECT_NEAR(c.steer_angle_rad, semta::sim::line_of_sight(unit_west(), {0, 30 * 6 * kDt, kAlt}).angle_rad, 2e-3);
}

}  // namespace
