#include "scenario/schema.hpp"

namespace semta::scenario {
namespace {

Limits positive() { return {0.0, std::nullopt, true, false}; }
Limits non_negative() { return {0.0, std::nullopt, false, false}; }
Limits at_least(double v) { return {v, std::nullopt, false, false}; }
Limits between(double lo, double hi) { return {lo, hi, false, false}; }
Limits open_between(double lo, double hi) { return {lo, hi, true, true}; }
Limits any() { return {}; }
// The geometry is flat-earth: within 10,000 km. Speeds stay << c for the
// first-order Doppler model (1e5 m/s: v/c < 3.4e-4).
Limits distance() { return between(-kMaxDistance, kMaxDistance); }
Limits speed() { return between(-kMaxSpeed, kMaxSpeed); }

}  // namespace

const std::vector<std::string>& section_names() {
  static const std::vector<std::string> names = {"radar", "simulation", "target", "target.rcs", "target.trajectory",
                                                   "multi", "fixed_point", "metrics"};
  return names;
}

bool is_target_section(const std::string& section) { return section == "target" || section.rfind("target.", 0) == 0; }

const std::vector<ObsoleteKey>& obsolete_keys() {
  static const std::vector<ObsoleteKey> keys = {
      {"radar", "EKF"}, {"radar", "sigma_v_multi"}, {"radar", "limitSensorFusion"}, {"simulation", "clear_cube"}};
  return keys;
}

std::vector<KeySpec> bind_schema(Scene& s) {
  auto& r = s.radar;
  auto& m = s.simulation;
  auto& c = s.rcs;
  auto& t = s.trajectory;
  auto& u = s.multi;
  std::vector<KeySpec> k;
  // A choice field lists the words of its enum (scenario/choices.hpp).
  auto add = [&](std::string section, std::string name, std::string unit, std::string doc, FieldRef field,
                 Limits limits = any(), bool added = false) {
    std::vector<std::string> choices;
    if (auto* c = std::get_if<ChoiceRef>(&field))
      for (auto n : c->names) choices.emplace_back(n);
    if (auto* c = std::get_if<ChoiceListRef>(&field))
      for (auto n : c->names) choices.emplace_back(n);
    k.push_back({std::move(section), std::move(name), std::move(unit), std::move(doc), std::move(field), limits,
                 std::move(choices), added});
  };
  auto added = [&](std::string section, std::string name, std::string unit, std::string doc, FieldRef field,
                   Limits limits = any()) {
    add(std::move(section), std::move(name), std::move(unit), std::move(doc), std::move(field), limits, true);
  };

  // [radar]: SetupRadarScenario.m, waveform, antennas, processing, detection, tracking.
  add("radar", "f_c", "Hz", "centre (carrier) frequency; HF to millimetre waves, the bands the echo and RCS models are written for",
      &r.f_c, between(kMinCarrierHz, kMaxCarrierHz));
  add("radar", "f_s", "Hz", "ADC sampling frequency of the complex baseband; must be >= bw", &r.f_s, between(1e3, 1e11));
  add("radar", "t_p", "s", "duration of the LFM pulse; must be shorter than 1/prf", &r.t_p, positive());
  add("radar", "bw", "Hz", "bandwidth of the LFM pulse (up-chirp from -bw/2 to +bw/2)", &r.bw, positive());
  add("radar", "prf", "Hz", "pulse repetition frequency; unambiguous range c/(2 prf)", &r.prf, positive());
  add("radar", "n_p", "#", "LFM pulses per CPI (the Doppler FFT length)", &r.n_p, at_least(2));
  add("radar", "n_ant", "#", "elements of the uniform linear receive/transmit array", &r.n_ant, between(1, 1024));
  added("radar", "element_spacing", "m", "element spacing of the array; 0 means half a wavelength at f_c",
        &r.element_spacing, non_negative());
  add("radar", "tx_pow", "W", "peak transmit power of a single channel; the array has n_ant channels", &r.tx_pow,
      {0.0, 1e9, true, false});
  add("radar", "rx_ant_gain", "dB", "gain of the receive array at beam peak (after beamforming)", &r.rx_ant_gain_db,
      between(-50, 80));
  add("radar", "tx_ant_gain", "dB", "gain of the transmit array at beam peak", &r.tx_ant_gain_db, between(-50, 80));
  add("radar", "rx_nf", "dB", "noise figure of the receiver", &r.rx_nf_db, between(0, 40));
  add("radar", "range_off", "bool", "apply the range offset curve (scenarios/curves/range_offset.csv) to the centroid",
      &r.range_off);
  add("radar", "beamwidth", "deg",
      "3-dB beamwidth of the sum beam at broadside; must agree within 25% with n_ant and element_spacing",
      &r.beamwidth_deg, open_between(0, 180));
  add("radar", "mono_coeff", "-",
      "monopulse coefficient: sine-space angle offset from the beam per unit of the ratio Re(delta/sum); \"auto\": "
      "the inverse slope of the array's sum/difference patterns (2 lambda / (pi n_ant d) without phase quantisation)",
      &r.mono_coeff, {0.0, 100.0, true, false});
  add("radar", "phase_bits", "#", "phase-shifter resolution; 0 means ideal (unquantised) steering phases",
      &r.phase_bits, between(0, 24));
  add("radar", "r_win", "-", "window of the range (matched) filter", choice_field(&r.r_win));
  add("radar", "d_win", "-", "window of the Doppler FFT", choice_field(&r.d_win));
  added("radar", "r_win_sll_db", "dB", "sidelobe level of a taylor or chebyshev range window", &r.r_win_sll_db,
        between(13, 200));
  added("radar", "d_win_sll_db", "dB", "sidelobe level of a taylor or chebyshev Doppler window", &r.d_win_sll_db,
        between(13, 200));
  added("radar", "taylor_nbar", "#", "number of nearly constant sidelobes of a taylor window", &r.taylor_nbar,
        between(1, 64));
  added("radar", "mti", "-",
        "moving-target indication before the Doppler FFT: none, two_pulse ([1, -1]) or three_pulse ([1, -2, 1]) "
        "canceller along the pulses, scaled to keep the noise power; the last 1 or 2 pulses of the Doppler FFT are "
        "zero-filled and d_win weights the canceller's output",
        choice_field(&r.mti));
  add("radar", "detect_type", "-", "detector on the range-Doppler power cube: 2D CA-CFAR or a fixed threshold",
      choice_field(&r.detect_type));
  add("radar", "thresh", "dB",
      "threshold over the estimated noise floor when detect_type = \"threshold\"; >= 0 dB, so every detected cell "
      "rises above the floor and has a monopulse angle",
      &r.thresh_db, between(0, 200));
  add("radar", "Pfa", "-",
      "design probability of false alarm per cell of the CFAR detector (default 1e-8: a frame tests ~1.2e5 cells, so "
      "< 1 false alarm per 100 frames needs Pfa < 9e-8); below 1/e, so the threshold lies above the noise estimate "
      "and every detected cell has a monopulse angle",
      &r.Pfa,
      open_between(0, kMaxPfa));
  added("radar", "cfar_type", "-",
        "CFAR variant: ca (cell averaging), go (greatest-of the lagging and leading range halves' means) or os "
        "(ordered statistic, Rohling); go and os have a one-CPI threshold, so they need binary integration "
        "(int_type = \"binary\")",
        choice_field(&r.cfar_type));
  added("radar", "cfar_os_rank", "-",
        "rank of the ordered-statistic CFAR as a fraction of its N training cells: k = round(cfar_os_rank N), "
        "at least 1",
        &r.cfar_os_rank, {0.0, 1.0, true, false});
  add("radar", "num_guard", "#", "CFAR guard cells on each side of the cell under test, [range, Doppler]",
      std::span<int>(r.num_guard), non_negative());
  add("radar", "num_train", "#", "CFAR training cells on each side beyond the guard cells, [range, Doppler]",
      std::span<int>(r.num_train), non_negative());
  add("radar", "rng_limits", "m", "minimum and maximum range tested by the detector, [min, max]",
      std::span<double>(r.rng_limits), non_negative());
  add("radar", "det_m", "#", "M of the binary M-of-N integration (search frames)", &r.det_m, at_least(1));
  added("radar", "cpi_per_frame", "#", "CPIs per frame: the N of M-of-N and the incoherent integration length",
        &r.cpi_per_frame, between(1, 32));
  added("radar", "int_type", "-",
        "frame integration: auto (binary in search mode, incoherent in track mode), binary or incoherent",
        choice_field(&r.int_type));
  added("radar", "cluster_split", "-",
        "measurements per cluster of touching detected cells: \"none\" (one, at the power-weighted centroid) or "
        "\"peaks\" (one per local maximum of the power, each cell given to the peak it climbs to; two peaks stay "
        "apart when the saddle between them is at least cluster_split_db below the lower one)",
        choice_field(&r.cluster_split));
  added("radar", "cluster_split_db", "dB",
        "with cluster_split = \"peaks\": depth of the saddle below the lower of two touching peaks that keeps "
        "them apart; 1 dB: two equal targets 1.5 resolution cells apart (3 bins at f_s = 2 bw) dip about 1 dB "
        "between their peaks with the hamming range window, while a cell of one target's mainlobe at >= 20 dB SNR "
        "fluctuates by < 0.6 dB rms",
        &r.cluster_split_db, between(0, 100));
  add("radar", "min_SNR", "dB", "radar-equation SNR below which fast_simulation skips a frame's signal level",
      &r.min_SNR_db, between(-100, 200));
  add("radar", "max_vel", "m/s", "maximum target speed: coarse gate and initial velocity variance", &r.max_vel,
      {0.0, kMaxSpeed, true, false});
  add("radar", "max_acc", "m/s^2", "maximum target acceleration: bounds the velocity variance of a new track",
      &r.max_acc, between(0, 1e4));
  add("radar", "dist_thresh", "-", "Mahalanobis distance gate of the fine gate (distance, not squared)",
      &r.dist_thresh, {0.0, 1e3, true, false});
  add("radar", "miss_max", "#", "consecutive misses after which a track is deactivated", &r.miss_max, at_least(1));
  add("radar", "sigma_v", "m/s^1.5",
      "process noise: spectral density sqrt of the white acceleration in x and y (continuous white-noise "
      "acceleration model)",
      &r.sigma_v, between(0, 1e4));
  add("radar", "bi_multi", "bool", "bidirectional (forward + backward) tracking for multistatic fusion",
      &r.bi_multi);
  add("radar", "bi_single", "bool", "bidirectional (forward + backward) tracking in single-unit post-processing",
      &r.bi_single);
  added("radar", "search_sector", "deg", "azimuth sector scanned in search mode, [min, max] from boresight",
        std::span<double>(r.search_sector_deg), open_between(-90, 90));
  added("radar", "confirm_hits", "#", "associated updates that confirm a tentative track", &r.confirm_hits,
        at_least(1));
  // The tracker's parts, one word each (host/track composes them per frame).
  added("radar", "motion_model", "-",
        "the tracker's predictor: \"constant_velocity\" (state x, y, vx, vy in the ground plane at the known "
        "altitude; continuous white-noise acceleration of spectral density sigma_v^2)",
        choice_field(&r.motion_model));
  added("radar", "gating", "-",
        "which measurements a track may take: \"range_mahalanobis\" (a range change of at most max_vel per second "
        "plus 3 sigma of range noise, then the Mahalanobis distance <= dist_thresh) or \"mahalanobis\" (the "
        "Mahalanobis distance alone)",
        choice_field(&r.gating));
  added("radar", "association", "-",
        "which gated measurement updates which track: \"nearest\" (gated pairs taken in order of Mahalanobis "
        "distance; each track and each measurement used at most once) or \"gnn\" (global nearest neighbour: the "
        "one-to-one pairing of least total squared Mahalanobis distance, a track left without a measurement "
        "costing dist_thresh squared)",
        choice_field(&r.association));
  added("radar", "update", "-",
        "the track update: \"position_radial_velocity\" (Kalman update with the converted position, then the "
        "measured radial velocity as a second EKF row) or \"position\" (the converted position only)",
        choice_field(&r.update));
  added("radar", "initiation", "-",
        "how a measurement no track takes starts one: \"single_point\" (a tentative track at the converted "
        "position, zero velocity of variance max_vel^2/3; confirmed after confirm_hits updates)",
        choice_field(&r.initiation));
  added("radar", "deletion", "-",
        "when a track is dropped: \"miss_count\" (after miss_max consecutive frames without an update)",
        choice_field(&r.deletion));

  // [simulation]: SetupSimulation.m, options of the run.
  add("simulation", "readout", "bool", "print one line per frame with the unit's measurement and track",
      &m.readout);
  add("simulation", "send_alert", "bool", "send an e-mail (through the local sendmail) when the run ends",
      &m.send_alert);
  add("simulation", "attach_zip", "bool", "attach a zip of the run directory to the alert e-mail", &m.attach_zip);
  add("simulation", "alert_address", "-", "address of the alert e-mail", &m.alert_address);
  add("simulation", "par_cfar", "bool", "parallel CFAR; the CFAR always runs data-parallel on the OpenCL device",
      &m.par_cfar);
  add("simulation", "fast_simulation", "bool", "skip the signal level of frames whose SNR is below min_SNR",
      &m.fast_simulation);
  add("simulation", "filename", "-", "prefix of the run directory name", &m.filename);
  add("simulation", "timestampfile", "bool", "append a timestamp to the run directory name", &m.timestampfile);
  add("simulation", "save_format", "-", "figure formats written when save_figs, any of png, svg, pdf",
      choice_list_field(&m.save_format));
  add("simulation", "save_figs", "bool", "write the figures (semta.plot) into figures/ (run.h5 is written for them)",
      &m.save_figs);
  add("simulation", "save_mat", "bool", "write run.h5 with cubes and intermediate data", &m.save_mat);
  add("simulation", "reduce_mat", "bool", "leave the large cubes out of run.h5", &m.reduce_mat);
  add("simulation", "save_track", "bool", "write tracks_multi.csv (multistatic tracking results)", &m.save_track);
  add("simulation", "save_track_single", "bool", "write tracks.csv (single-unit tracking results)",
      &m.save_track_single);
  add("simulation", "server_IP", "-", "host:port of the post-processing server (same as --post)", &m.server_IP);
  added("simulation", "mode", "-", "system variant (the seed's FullSystem scripts)", choice_field(&m.mode));
  added("simulation", "seed", "#", "seed of every random number (Philox key)", &m.seed, between(0, 4294967295.0));
  added("simulation", "precision", "-", "floating point of the kernels: single, or double where the device has it",
        choice_field(&m.precision));
  added("simulation", "steering", "-",
        "beam control: tracker (the seed's feedback loop), truth (beam on the true target) or fixed",
        choice_field(&m.steering));
  added("simulation", "steer_angle", "deg", "beam angle from boresight when steering = \"fixed\"",
        &m.steer_angle_deg, open_between(-90, 90));
  added("simulation", "frame_time", "s", "time between frame starts; 0 means back-to-back frames", &m.frame_time,
        non_negative());
  added("simulation", "saved_frame", "#", "frame whose receive signal and cubes go to run.h5", &m.saved_frame,
        non_negative());
  added("simulation", "saved_unit", "#", "unit whose frame goes to run.h5", &m.saved_unit, non_negative());
  added("simulation", "trial", "#",
        "Monte Carlo trial: the Philox key is (seed, trial), so trial t of a campaign replays alone", &m.trial,
        between(0, 4294967295.0));
  added("simulation", "synthesis", "-",
        "echo synthesis: auto (factorised when the target is narrow against the array) or per_element (always)",
        choice_field(&m.synthesis));
  added("simulation", "fixed_point", "bool",
        "bit-true integer ADC, range compression, Doppler FFT, power and CFAR kernels with the word lengths of "
        "[fixed_point] (the seed's FullSystem_FixedPoint); n_p must be a power of two",
        &m.fixed_point);
  added("simulation", "difference_beam", "-",
        "monopulse difference beam: sparse (its range-Doppler value by a direct transform at the declared cells "
        "only) or full (the whole cube through the FFTs, as the sum beam); the same numbers within fp32 rounding",
        choice_field(&m.difference_beam));
  added("simulation", "concurrent_units", "bool",
        "process the units of a run side by side (one thread and command queue each) until fusion; the outputs "
        "are the same as one after another",
        &m.concurrent_units);
  added("simulation", "save_sigmf", "bool",
        "write each unit's receive signal (the sum and difference beams of every CPI) as a SigMF recording, "
        "<filename>_unit<N>.sigmf-meta/-data in the run directory, that `semta process` reads back",
        &m.save_sigmf);
  added("simulation", "no_simulation", "bool",
        "skip the signal level: per frame and unit, detections and their errors are drawn from the curves that "
        "`semta calibrate` measured for this radar (the seed's FullSystem_NoSimulation); tracking, fusion and "
        "errors run as usual",
        &m.no_simulation);
  added("simulation", "curves", "-",
        "directory of the curve files no_simulation reads (detection.csv, measured_snr.csv, "
        "false_measurements.csv, angle_offset.csv, measured_variance.csv, range_offset.csv); empty: the built-in scenarios/curves",
        &m.curves);
  added("simulation", "outside_curves", "-",
        "no_simulation when the scene's truth SNR or unit range leaves the validity range written in the curves' "
        "header (validity.snr_db, validity.range_m): refuse (exit 2 before the first frame), warn (one line on "
        "stderr, then run) or allow",
        choice_field(&m.outside_curves));

  // [target]: one target; a scene with several holds one [[target]] table per target.
  added("target", "name", "-",
        "name of the target in truth.csv, errors.csv, metrics.json and figures; several targets are TOML's array of "
        "tables, [[target]] each followed by its own [target.rcs] and [target.trajectory]; --set target[i].section.key "
        "sets target i (from 0), target.section.key every target",
        &s.target_name);

  // [target.rcs]: SetupTarget.m, scenario.rcs.
  add("target.rcs", "rcs_model", "-", "RCS: fluctuating scatterer ensemble (model) or constant", choice_field(&c.rcs_model));
  add("target.rcs", "ave_rcs", "dBsm", "average RCS of the target", &c.ave_rcs_dbsm, between(-100, 100));
  add("target.rcs", "dim", "m", "size of the target: the ensemble scatterers lie uniformly in a dim x dim horizontal square about its centre", &c.dim,
      {0.0, 1e4, true, false});
  add("target.rcs", "n_sc", "#", "point scatterers of the RCS ensemble", &c.n_sc, between(0, 100000));
  add("target.rcs", "res_a", "deg", "aspect resolution of the RCS tables", &c.res_a_deg, open_between(0, 90));
  add("target.rcs", "freq", "Hz", "frequency span of the RCS tables, [min, max]", std::span<double>(c.freq),
      between(kMinCarrierHz, kMaxCarrierHz));
  added("target.rcs", "n_freq", "#", "frequency points of the RCS tables", &c.n_freq, between(2, 100000));
  add("target.rcs", "specular_on", "bool", "add the specular peak of a semi-cylindrical body", &c.specular_on);
  add("target.rcs", "theta_zero", "deg", "aspect from broadside at which the specular term is 0 dBsm",
      &c.theta_zero_deg, open_between(0, 90));
  add("target.rcs", "theta_ave", "deg", "aspect from broadside at which the specular term equals ave_rcs",
      &c.theta_ave_deg, open_between(0, 90));
  add("target.rcs", "peak_rcs", "dBsm", "specular RCS at broadside", &c.peak_rcs_dbsm, between(-100, 100));

  // [target.trajectory]: SetupTarget.m, scenario.traj.
  add("target.trajectory", "model", "-",
      "static (pos_st), linear (pos_st + vel_st t), model (along-track yvel, sinusoidal cross-track excursion) or "
      "waypoints (constant velocity between the waypoints)",
      choice_field(&t.model));
  add("target.trajectory", "alt", "m", "altitude of the model trajectory", &t.alt, distance());
  add("target.trajectory", "yvel", "m/s", "along-track velocity of the model trajectory", &t.yvel, speed());
  add("target.trajectory", "exc", "m", "amplitude of the cross-track excursion of the model trajectory", &t.exc,
      distance());
  add("target.trajectory", "per", "s", "period of the cross-track excursion", &t.per, {0.0, 1e9, true, false});
  add("target.trajectory", "pos_st", "m", "position [x, y, z] of the static and linear trajectories",
      std::span<double>(t.pos_st), distance());
  add("target.trajectory", "vel_st", "m/s", "velocity [vx, vy, vz] of the linear trajectory",
      std::span<double>(t.vel_st), speed());
  added("target.trajectory", "waypoints", "s, m",
        "[[t, x, y, z], ...] of the waypoints trajectory: at least two, times increasing; the target moves at "
        "constant velocity between them and stays at the first before its time and at the last after it",
        &t.waypoints, distance());

  // [multi]: SetupMulti.m.
  add("multi", "num_receivers", "#", "radar units", &u.num_receivers, between(1, 64));
  add("multi", "dist_from_center", "m", "cross-track distance from the trajectory centre to the line of units",
      &u.dist_from_center, distance());
  add("multi", "unit_spacing", "m", "along-track distance between units", &u.unit_spacing, between(0, kMaxDistance));
  add("multi", "spacing_offset", "m", "along-track offset of the line of units", &u.spacing_offset, distance());
  add("multi", "simulation_time", "s", "simulated time", &u.simulation_time, positive());
  add("multi", "timing_jitter", "s", "maximum random deviation of a unit's frame time (uniform, per frame)",
      &u.timing_jitter, non_negative());
  added("multi", "fusion", "-",
        "track-to-track fusion of the units' tracks: \"information\" (full covariances, inverse-covariance "
        "weighting), \"diagonal\" (the seed's per-component inverse-variance average) or "
        "\"covariance_intersection\" (robust to correlated tracks)",
        choice_field(&u.fusion));

  // [metrics]: the multi-target tracking metrics every run writes (tracking_metrics.csv, metrics.json).
  added("metrics", "gospa_cutoff_m", "m",
        "cut-off c of GOSPA (p = 2, alpha = 2) and OSPA (p = 2) between the confirmed tracks and the targets, on "
        "ground positions; also SIAP's track-to-truth association threshold",
        &s.metrics.gospa_cutoff_m, between(1e-3, kMaxDistance));

  // [fixed_point]: word lengths of the integer chain (simulation.fixed_point = true). A format
  // (word W, fraction F) holds signed integers of W bits worth int * 2^-F; data are in units of
  // the ADC full scale. Every stage counts its saturations (metrics.json).
  auto& f = s.fixed_point;
  const Limits word = between(1, 32), fraction = between(0, 32);
  added("fixed_point", "adc_bits", "#", "ADC resolution per I/Q component (the ADC clips at full scale)",
        &f.adc_bits, word);
  added("fixed_point", "adc_noise_dbfs", "dB",
        "receiver gain: the thermal noise rms of one I/Q component of the sum channel sits this far below ADC "
        "full scale (headroom for targets and clutter above the noise)",
        &f.adc_noise_dbfs, between(-200, 0));
  added("fixed_point", "range_filter_word", "#", "word length of the matched-filter spectrum coefficients",
        &f.range_filter_word, word);
  added("fixed_point", "range_filter_fraction", "#",
        "fraction bits of the matched-filter spectrum (normalised to peak magnitude 1); <= range_filter_word",
        &f.range_filter_fraction, fraction);
  added("fixed_point", "fft_data_word", "#",
        "word length of the data through range compression and the Doppler FFT (FFT inputs, butterflies, outputs)",
        &f.fft_data_word, word);
  added("fixed_point", "fft_data_fraction", "#",
        "fraction bits of the FFT data in units of ADC full scale (word - 1 - fraction bits of headroom for the "
        "compression gain); <= fft_data_word",
        &f.fft_data_fraction, fraction);
  added("fixed_point", "fft_twiddle_word", "#", "word length of the FFT twiddles and the Doppler window",
        &f.fft_twiddle_word, word);
  added("fixed_point", "fft_twiddle_fraction", "#", "fraction bits of the twiddles and window; <= fft_twiddle_word",
        &f.fft_twiddle_fraction, fraction);
  added("fixed_point", "power_word", "#",
        "word length of the power cube |sum|^2 (unsigned), the monopulse cross term (signed) and their incoherent "
        "sums",
        &f.power_word, word);
  added("fixed_point", "power_fraction", "#", "fraction bits of the power cube; <= power_word", &f.power_fraction,
        fraction);
  added("fixed_point", "cfar_sum_word", "#", "word length (unsigned) of the CFAR training-cell sums",
        &f.cfar_sum_word, word);
  added("fixed_point", "cfar_sum_fraction", "#", "fraction bits of the CFAR sums; <= cfar_sum_word",
        &f.cfar_sum_fraction, fraction);
  added("fixed_point", "rounding", "-",
        "requantisation: round to nearest (half up) or truncate (toward minus infinity)", choice_field(&f.rounding));
  added("fixed_point", "overflow", "-",
        "on overflow of a digital stage: saturate to the word or wrap (two's complement); both are counted",
        choice_field(&f.overflow));
  added("fixed_point", "fft_scaling", "-",
        "FFT scaling schedule: per_stage (1/2 at every radix-2 stage) or block_floating_point (1/2 at a stage "
        "only when the row's largest component reaches a quarter of full scale; the exponent travels with the row)",
        choice_field(&f.fft_scaling));
  return k;
}

}  // namespace semta::scenario
