// A catalogue of malformed and inconsistent scenes. Each must be rejected
// with one line that names where (file:line or the --set flag), the key, and
// what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "dsp/cfar_threshold.hpp"
#include "engine/plan.hpp"
#include "scenario/schema.hpp"
#include "scenario/loader.hpp"

namespace {

struct BadScene {
  const char* name;
  std::string toml;
  std::vector<std::string> overrides;
  std::vector<std::string> expected;  // substrings of the message
};

const std::vector<BadScene>& catalogue() {
  static const std::vector<BadScene> c = {
      {"misspelt_key", "[radar]\npfr = 5000\n", {}, {"bad.toml:2", "unknown key [radar] pfr", "did you mean prf?"}},
      {"misspelt_section", "[radr]\nprf = 5000\n", {}, {"bad.toml:1", "unknown section [radr]", "did you mean [radar]?"}},
      {"misspelt_target_subsection", "[target.rsc]\nave_rcs = 5\n", {}, {"unknown section [target.rsc]", "[target.rcs]"}},
      {"key_in_wrong_section", "[simulation]\nprf = 5000\n", {}, {"unknown key [simulation] prf", "[radar] prf"}},
      {"obsolete_ekf", "[radar]\nEKF = true\n", {}, {"bad.toml:2", "[radar] EKF", "OBSOLETE"}},
      {"obsolete_sigma_v_multi", "[radar]\nsigma_v_multi = 1.0\n", {}, {"[radar] sigma_v_multi", "OBSOLETE"}},
      {"obsolete_limit_sensor_fusion", "[radar]\nlimitSensorFusion = false\n", {}, {"limitSensorFusion", "OBSOLETE"}},
      {"obsolete_clear_cube", "[simulation]\nclear_cube = true\n", {}, {"[simulation] clear_cube", "OBSOLETE"}},
      {"not_toml", "[radar\nprf = 1\n", {}, {"bad.toml:1", "not valid TOML"}},
      {"string_for_number", "[radar]\nprf = \"fast\"\n", {}, {"[radar] prf", "expected a number > 0", "got \"fast\""}},
      {"float_for_integer", "[radar]\nn_p = 64.5\n", {}, {"[radar] n_p", "expected an integer", "got 64.5"}},
      {"number_for_bool", "[simulation]\nsave_mat = 1\n", {}, {"[simulation] save_mat", "true or false"}},
      {"negative_prf_override", "", {"radar.prf=-5"}, {"--set radar.prf=-5", "[radar] prf", "> 0", "got -5"}},
      {"zero_pulses", "[radar]\nn_p = 0\n", {}, {"[radar] n_p", "in [2, 2147483647]", "got 0"}},
      {"nan_frequency", "[radar]\nf_c = nan\n", {}, {"[radar] f_c", "got nan"}},
      {"inf_bandwidth", "[radar]\nbw = inf\n", {}, {"[radar] bw", "got inf"}},
      {"pfa_one", "[radar]\nPfa = 1.0\n", {}, {"[radar] Pfa", "(0, 0.367879441171)", "got 1"}},
      {"unknown_window", "[radar]\nr_win = \"kaiser\"\n", {}, {"[radar] r_win", "one of none, hamming", "\"kaiser\""}},
      {"unknown_detector", "[radar]\ndetect_type = \"ml\"\n", {}, {"[radar] detect_type", "CFAR, threshold"}},
      {"guard_wrong_length", "[radar]\nnum_guard = [2]\n", {}, {"[radar] num_guard", "an array of 2 integers"}},
      {"negative_train", "[radar]\nnum_train = [8, -1]\n", {}, {"[radar] num_train", "in [0, 2147483647]", "got -1"}},
      {"sampling_below_bandwidth", "[radar]\nf_s = 5e6\n", {}, {"[radar] f_s", ">= bw", "got 5000000"}},
      {"pulse_longer_than_pri", "[radar]\nt_p = 2e-4\n", {}, {"[radar] t_p", "< 1/prf", "got 0.0002"}},
      {"range_beyond_unambiguous", "[radar]\nrng_limits = [500.0, 20000.0]\n", {}, {"[radar] rng_limits", "unambiguous range", "got 20000"}},
      {"range_limits_reversed", "[radar]\nrng_limits = [9000.0, 500.0]\n", {}, {"[radar] rng_limits", "min < max"}},
      {"cfar_window_too_wide_doppler", "[radar]\nn_p = 16\nnum_train = [8, 8]\n", {}, {"[radar] num_train", "at most n_p = 16 Doppler cells", "21 Doppler cells"}},
      {"cfar_window_too_wide_range", "[radar]\nnum_train = [2000, 4]\n", {}, {"[radar] num_train", "range cells"}},
      {"m_greater_than_n", "[radar]\ndet_m = 5\ncpi_per_frame = 4\n", {}, {"[radar] det_m", "<= cpi_per_frame = 4", "got 5"}},
      {"too_many_cpis", "[radar]\ncpi_per_frame = 40\n", {}, {"[radar] cpi_per_frame", "[1, 32]", "got 40"}},
      {"no_receivers", "[multi]\nnum_receivers = 0\n", {}, {"[multi] num_receivers", "got 0"}},
      {"negative_simulation_time", "[multi]\nsimulation_time = -1.0\n", {}, {"[multi] simulation_time", "> 0"}},
      {"beamwidth_inconsistent", "[radar]\nbeamwidth = 3.0\n", {}, {"[radar] beamwidth", "within 25%", "n_ant = 8"}},
      {"grating_lobes", "[radar]\nelement_spacing = 0.05\n", {}, {"[radar] element_spacing", "<= one wavelength"}},
      {"specular_angles_reversed", "[target.rcs]\ntheta_ave = 9.0\ntheta_zero = 4.0\n", {}, {"[target.rcs] theta_ave", "< theta_zero"}},
      {"specular_peak_below_average", "[target.rcs]\npeak_rcs = 5.0\n", {}, {"[target.rcs] peak_rcs", "> ave_rcs"}},
      {"rcs_freq_reversed", "[target.rcs]\nfreq = [11e9, 9e9]\n", {}, {"[target.rcs] freq", "min < max"}},
      {"bad_save_format", "[simulation]\nsave_format = [\"png\", \"bmp\"]\n", {}, {"[simulation] save_format", "png, svg, pdf", "\"bmp\""}},
      {"alert_without_address", "[simulation]\nsend_alert = true\n", {}, {"[simulation] alert_address", "e-mail address"}},
      {"bad_filename", "[simulation]\nfilename = \"a/b\"\n", {}, {"[simulation] filename", "letters, digits"}},
      {"bad_server", "[simulation]\nserver_IP = \"localhost\"\n", {}, {"[simulation] server_IP", "host:port"}},
      {"server_port_zero", "[simulation]\nserver_IP = \"127.0.0.1:0\"\n", {}, {"[simulation] server_IP", "1 to 65535"}},
      {"server_port_too_large", "", {"simulation.server_IP=\"h:99999\""}, {"[simulation] server_IP", "1 to 65535"}},
      {"saved_unit_out_of_range", "[simulation]\nsaved_unit = 3\n", {}, {"[simulation] saved_unit", "< num_receivers = 3"}},
      {"frame_time_too_short", "[simulation]\nframe_time = 0.001\n", {}, {"[simulation] frame_time", ">= cpi_per_frame"}},
      {"unsupported_mode", "[simulation]\nmode = \"no_simulation\"\n", {}, {"[simulation] mode", "one of full"}},
      {"seed_too_large", "[simulation]\nseed = 5000000000\n", {}, {"[simulation] seed", "got 5000000000"}},
      {"override_unknown_key", "", {"radar.pfa=1e-3"}, {"--set radar.pfa=1e-3", "unknown key [radar] pfa", "did you mean Pfa?"}},
      {"override_without_section", "", {"prf=1000"}, {"--set prf=1000", "section.key=value"}},
      {"override_without_value", "", {"radar.prf"}, {"--set radar.prf", "section.key=value"}},
      {"section_not_table", "radar = 5\n", {}, {"[radar] must be a table"}},
      // Bad input, by class. Integers are range-checked in 64 bits before narrowing.
      {"integer_wraps_32_bits", "[radar]\nn_p = 4294967360\n", {}, {"bad.toml:2", "[radar] n_p", "2147483647", "got 4294967360"}},
      {"integer_wraps_32_bits_override", "", {"radar.n_p=4294967360"}, {"--set radar.n_p=4294967360", "got 4294967360"}},
      {"integer_array_element_wraps", "[radar]\nnum_guard = [2, 4294967298]\n", {}, {"[radar] num_guard", "got 4294967298"}},
      {"integer_wraps_negative", "[multi]\nnum_receivers = -4294967295\n", {}, {"[multi] num_receivers", "got -4294967295"}},
      // A --set value is one TOML value on one line.
      {"override_newline", "", {"radar.prf=5000\nn_p = 3"}, {"--set radar.prf=5000\\nn_p = 3", "on one line"}},
      {"override_carriage_return", "", {"radar.prf=5000\r"}, {"on one line"}},
      {"override_two_values", "", {"radar.prf=5000 6000"}, {"[radar] prf", "got \"5000 6000\""}},
      // OBSOLETE keys are called obsolete whichever way they come.
      {"obsolete_override", "", {"radar.EKF=true"}, {"--set radar.EKF=true", "OBSOLETE"}},
      {"obsolete_override_clear_cube", "", {"simulation.clear_cube=false"}, {"[simulation] clear_cube", "OBSOLETE"}},
      // Messages stay one line, whatever the value.
      {"huge_array_value", "[radar]\nnum_guard = [" + [] { std::string s; for (int i = 0; i < 500; ++i) s += (i ? "," : "") + std::to_string(i); return s; }() + "]\n", {},
       {"[radar] num_guard", "(500 elements)"}},
      {"multiline_string_value", "[radar]\nr_win = \"\"\"\nhamming\nx\"\"\"\n", {}, {"[radar] r_win", "\\n"}},
      // Cross-key checks name the key the user gave, where it was given.
      {"guard_blamed_not_train", "", {"radar.num_guard=[2, 200]"}, {"--set radar.num_guard=[2, 200]", "[radar] num_guard", "Doppler cells"}},
      {"bandwidth_blamed_not_sampling", "", {"radar.bw=5e7"}, {"--set radar.bw=5e7", "[radar] bw", "<= f_s"}},
      {"prf_blamed_not_pulses", "[radar]\nprf = 5\n", {}, {"bad.toml:2", "[radar] prf", "2^28"}},
      {"cpi_per_frame_blamed", "", {"radar.cpi_per_frame=1"}, {"--set radar.cpi_per_frame=1", "[radar] cpi_per_frame", ">= det_m"}},
      // Consistency found only mid-run before: now before the first frame.
      {"jitter_reorders_frames", "[multi]\ntiming_jitter = 0.02\n", {}, {"bad.toml:2", "[multi] timing_jitter", "time order"}},
      {"jitter_reorders_frames_override", "", {"multi.timing_jitter=0.013"}, {"--set multi.timing_jitter=0.013", "time order"}},
      {"too_many_frames", "[multi]\nsimulation_time = 1e9\n", {}, {"[multi] simulation_time", "at most 1000000 frames"}},
      // Physical keys bounded to what the models are valid for.
      {"carrier_16_hz", "[radar]\nf_c = 16.0\n", {}, {"[radar] f_c", "in [3000000, 300000000000]", "got 16"}},
      {"carrier_1e308", "", {"radar.f_c=1e308"}, {"--set radar.f_c=1e308", "[radar] f_c", "got 1e+308"}},
      {"fractional_bandwidth", "[radar]\nf_c = 1.5e7\n", {}, {"[radar] f_c", ">= 2 bw", "narrowband"}},
      {"transmit_power_huge", "[radar]\ntx_pow = 1e300\n", {}, {"[radar] tx_pow", "(0, 1000000000]"}},
      {"position_huge", "[target.trajectory]\npos_st = [1e308, 0.0, 500.0]\n", {}, {"[target.trajectory] pos_st", "got 1e+308"}},
      {"velocity_beyond_model", "[target.trajectory]\nyvel = 3e8\n", {}, {"[target.trajectory] yvel", "100000"}},
      {"excursion_too_fast", "[target.trajectory]\nper = 1e-6\n", {}, {"[target.trajectory] per", "peak speed"}},
      {"rcs_table_frequency", "[target.rcs]\nfreq = [1.0, 2.0]\n", {}, {"[target.rcs] freq", "in [3000000"}},
      {"pfa_half_loses_monopulse", "[radar]\nPfa = 0.5\n", {}, {"[radar] Pfa", "0.367879", "got 0.5"}},
      {"threshold_below_noise", "[radar]\nthresh = -3.0\n", {}, {"[radar] thresh", "in [0, 200]"}},
      {"rcs_tables_too_large", "[target.rcs]\nres_a = 1e-6\n", {}, {"bad.toml:2", "[target.rcs] res_a", "at most 1e7 values"}},
      // Promises the run cannot keep.
      {"single_element_beamwidth", "[radar]\nn_ant = 1\n", {}, {"bad.toml:2", "[radar] n_ant", "within 25%", "n_ant = 1"}},
      {"saved_frame_past_last", "[simulation]\nsave_mat = true\nsaved_frame = 5000\n", {}, {"[simulation] saved_frame", "frames of the run", "got 5000"}},
      {"saved_frame_past_last_figs", "", {"simulation.save_figs=true", "simulation.saved_frame=390"}, {"--set simulation.saved_frame=390", "< the 390 frames"}},
      {"filename_too_long", "[simulation]\nfilename = \"" + std::string(300, 'a') + "\"\n", {}, {"[simulation] filename", "at most 200 characters", "got 300 characters"}},
      // The bound the rng_limits message names is the one that applies.
      // The tracker's parts: one word each, from a fixed list.
      {"unknown_motion_model", "[radar]\nmotion_model = \"kinematic\"\n", {}, {"bad.toml:2", "[radar] motion_model", "one of constant_velocity", "\"kinematic\""}},
      {"unknown_gating", "[radar]\ngating = \"euclidean\"\n", {}, {"[radar] gating", "one of range_mahalanobis, mahalanobis", "\"euclidean\""}},
      {"unknown_association", "", {"radar.association=mht"}, {"--set radar.association=mht", "[radar] association", "one of nearest"}},
      {"unknown_update", "[radar]\nupdate = \"doppler_only\"\n", {}, {"[radar] update", "one of position_radial_velocity, position", "\"doppler_only\""}},
      {"unknown_initiation", "[radar]\ninitiation = 2\n", {}, {"[radar] initiation", "one of single_point"}},
      {"unknown_deletion", "[radar]\ndeletion = \"never\"\n", {}, {"[radar] deletion", "one of miss_count", "\"never\""}},
      {"range_one_bin_short", "[radar]\nrng_limits = [500.0, 14985.0]\n", {}, {"[radar] rng_limits", "last range bin of a PRI", "less one bin", "got 14985"}},
  };
  return c;
}

class UnitSceneCatalogue : public ::testing::TestWithParam<BadScene> {};

TEST_P(UnitSceneCatalogue, RejectedWithOneClearLine) {
  const auto& c = GetParam();
  std::string message;
  try {
    semta::scenario::parse_scene(c.toml, "bad.toml", c.overrides);
  } catch (const semta::ConfigError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << c.name << ": accepted";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const auto& e : c.expected) EXPECT_NE(message.find(e), std::string::npos) << c.name << ": " << message;
}

INSTANTIATE_TEST_SUITE_P(Unit, UnitSceneCatalogue, ::testing::ValuesIn(catalogue()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(UnitSceneCatalogueSize, AtLeastEightyCases) { EXPECT_GE(catalogue().size(), 80u); }

// The Pfa bound of the schema: below 1/e the CA-CFAR factor exceeds 1 for
// every window and integration, so a declared cell stands above its noise
// estimate and has a monopulse value (measure/monopulse.hpp). At Pfa = 0.5
// it does not: that gave a quarter of the measurements no angle.
TEST(UnitSceneBounds, PfaBelowOneOverEKeepsTheThresholdAboveTheNoise) {
  const double pfa = semta::scenario::kMaxPfa * (1 - 1e-9);
  for (int k : {1, 2, 4, 8, 32})
    for (int n : {1, 2, 3, 8, 48, 248, 1000, 100000})
      EXPECT_GT(semta::dsp::cfar_alpha_integrated(n, k, pfa), 1.0) << "N = " << n << ", K = " << k;
  EXPECT_LT(semta::dsp::cfar_alpha(248, 0.5), 1.0);  // the case the bound removes
}

// A target through a unit (range 0: a NaN echo) is refused by the plan,
// before the first frame, naming the closest approach.
TEST(UnitSceneBounds, TargetThroughAUnitIsRefusedBeforeTheFirstFrame) {
  const auto scene = semta::scenario::parse_scene(
      "[target.trajectory]\nmodel = \"static\"\npos_st = [0.0, 0.0, 0.0]\n[multi]\ndist_from_center = 0.0\n", "near.toml");
  std::string message;
  try {
    (void)semta::engine::make_plan(scene);
  } catch (const semta::ConfigError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("the target comes within 0 m of unit"), std::string::npos) << message;
  EXPECT_NE(message.find("closest approach"), std::string::npos) << message;
  const auto far = semta::scenario::parse_scene("[target.trajectory]\nmodel = \"static\"\npos_st = [0.0, 0.0, 20.0]\n"
                                                "[target.rcs]\nrcs_model = \"constant\"\n[multi]\ndist_from_center = 0.0\n",
                                                "near.toml");
  EXPECT_NO_THROW((void)semta::engine::make_plan(far));  // 20 m: more than a range bin (7.5 m)
}

}  // namespace
