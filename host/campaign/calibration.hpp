#pragma once
// `semta calibrate`: the curves of no-simulation mode and the tracker's
// measured variances, from a waveform-level campaign of the scene's radar
// run through the campaign runner (visit_campaign_trials).
//
// Campaign: the scene with one unit, range offset off, the unit moved over
// `ranges_m` (so the SNR spans the chain's), both frame integrations
// (radar.int_type = binary: search M-of-N; incoherent: track), and three
// beam controls: steering = truth (beam on the target), fixed at boresight
// (the target drifts through the beam: steering offsets) and tracker (the
// seed's loop, with search scans). Trial t of point p runs with the Philox key
// (seed + p, t): every point its own noise, so that no noise alarm or fade is
// counted at every point (with one seed, common random numbers repeat them).
//
// Per frame: the effective SNR (sim::EffectiveSnr), whether an on-target
// measurement came (metrics' on-target window, kMeasurementRangeBins x kMeasurementDopplerBins), its
// SNR, cells and errors; the other measurements are false. Written:
//   detection.csv, measured_snr.csv, false_measurements.csv (sim/detection_curves.hpp),
//   angle_offset.csv   angle std against steering offset, relative to the variance model
//   monopulse.csv      the monopulse coefficient measured (odd cubic fit of the estimator's sine
//                      offset against the truth's about the quantised beams' null, measurements
//                      above 15 dB within half a beamwidth), next to the array's derived one and
//                      the one the runs used, and the mean angle error per signed steering offset
//   measured_variance.csv, range_offset.csv   (formats of sim/error_curves.hpp and
//                      sim/range_offset_curve.hpp; beam-on-target frames only, as before)
// each with its provenance (command, scene, radar hash and keys, trials,
// seed) and the confidence of every point.
#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "campaign/runner.hpp"

namespace semta::campaign {

struct CalibrationRequest {
  std::string scene = "default";       // "default" or an absolute path (Campaign::scene)
  std::vector<std::string> overrides;  // --set of the scene
  std::vector<double> ranges_m = {2000, 3000, 4000, 5500, 7000, 9000, 11000, 13000};
  int trials = 1;
  std::uint32_t seed = 11;
  double seconds = 6.0;  // simulation_time of each trial
  // Trials advanced together as one device batch (engine::Session::run_batch): the points of one
  // integration and steering (one shape) differ only in range and seed. 1: one trial at a time.
  // The reports, and so the curves, are the same whatever the batch.
  int batch = 8;
  std::string command;   // as typed, for the provenance lines
};

// The campaign of the request (a Campaign like any other: trials.csv-free).
Campaign calibration_campaign(const CalibrationRequest& request);

// File name -> text, for every curve file. Throws InputError when the
// campaign produced too few samples for a curve, what a trial throws.
std::map<std::string, std::string> calibrate(const CalibrationRequest& request,
                                             const std::atomic<bool>* interrupted = nullptr,
                                             const std::function<void(const RunProgress&)>& progress = {});

}  // namespace semta::campaign
