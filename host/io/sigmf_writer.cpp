#include "io/sigmf_writer.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <optional>

#include "core/errors.hpp"
#include "dsp/adc_model.hpp"
#include "dsp/precision.hpp"
#include "io/atomic_file.hpp"
#include "io/sigmf_format.hpp"
#include "io/sigmf_scene.hpp"
#include "sim/truth.hpp"

namespace semta::io {

std::filesystem::path sigmf_data_path(const std::filesystem::path& meta) {
  auto p = meta;
  if (p.extension() == sigmf_keys::kMetaSuffix) p.replace_extension();
  p += sigmf_keys::kDataSuffix;
  return p;
}

std::string iso8601_utc(double epoch_s) {
  const double whole = std::floor(epoch_s);
  auto micros = static_cast<long long>(std::llround((epoch_s - whole) * 1e6));
  std::time_t t = static_cast<std::time_t>(whole);
  if (micros >= 1000000) micros -= 1000000, ++t;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char frac[32];
  std::snprintf(frac, sizeof frac, ".%06lldZ", micros);
  return std::string(buf) + frac;
}

namespace {

nlohmann::json truth_json(const sim::TruthRow& t) {
  return {{"time_s", t.time_s},   {"x_m", t.x_m},         {"y_m", t.y_m},
          {"z_m", t.z_m},         {"vx_mps", t.vx_mps},   {"vy_mps", t.vy_mps},
          {"range_m", t.range_m}, {"radial_velocity_mps", t.radial_velocity_mps},
          {"angle_rad", t.angle_rad}, {"aspect_rad", t.aspect_rad}, {"snr_db", t.snr_db}};
}

std::string mode_name(track::RadarMode m) { return m == track::RadarMode::track ? "track" : "search"; }

}  // namespace

// One unit's recording: the data temporary open for appending, the
// metadata growing by one capture per CPI and one annotation per frame.
class SigmfUnitWriter {
 public:
  SigmfUnitWriter(std::filesystem::path meta, const sim::RadarUnit& unit, const engine::RecordingSetup& s,
                  double epoch_s)
      : meta_(std::move(meta)), data_(sigmf_data_path(meta_)), data_tmp_(temporary_name(data_)),
        radar_(s.radar), epoch_s_(epoch_s), precision_(s.plan.precision) {
    out_.open(data_tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw IoError(data_.string() + ": cannot create the file");
    const auto& r = s.radar;
    const bool fp64 = precision_ == dsp::Precision::fp64;
    auto& g = meta_json_["global"];
    g["core:datatype"] = fp64 ? "cf64_le" : "cf32_le";
    if (s.plan.fixed_point) {
      // The fixed-point chain digitises the beams: the recording holds its ADC's codes, worth
      // semta:adc_scale = 1/g each; `semta process` presents each code at the centre of its
      // quantisation cell, so the chain's ADC makes the same code again (io/sigmf_format.hpp).
      adc_ = *s.plan.fixed_point;
      adc_gain_ = dsp::adc_gain(*adc_, r);
      code_bytes_ = adc_->adc_bits <= 16 ? 2 : 4;
      g["core:datatype"] = code_bytes_ == 2 ? "ci16_le" : "ci32_le";
      g["semta:adc_scale"] = 1.0 / adc_gain_;
      g["semta:adc_bits"] = adc_->adc_bits;
      g["semta:adc_rounding"] = adc_->rounding == dsp::FxpRounding::truncate ? "truncate" : "nearest";
    }
    g["core:sample_rate"] = r.f_s;
    g["core:version"] = std::string(sigmf_keys::kVersion);
    g["core:num_channels"] = r.channels;
    g["core:recorder"] = "semta 0.1.0";
    g["core:description"] = "semta simulated receive signal of unit " + std::to_string(unit.index) + ": " +
                            (r.channels > 1 ? "sum and difference beams" : "sum beam") +
                            " after beamforming and receiver noise, one capture per CPI of n_p pulses x n_s samples";
    g["core:extensions"] = nlohmann::json::array(
        {{{"name", "semta"}, {"version", std::string(sigmf_keys::kExtensionVersion)}, {"optional", false}}});
    g["semta:signal"] = "beams";
    g["semta:channels"] = r.channels > 1 ? nlohmann::json::array({"sum", "difference"}) : nlohmann::json::array({"sum"});
    g["semta:synthesis"] = s.plan.per_element_synthesis ? "per_element" : "factorised";
    g["semta:unit"] = {{"index", unit.index},
                       {"x_m", unit.position.x()},
                       {"y_m", unit.position.y()},
                       {"z_m", unit.position.z()},
                       {"boresight_rad", unit.boresight_rad}};
    g["semta:samples_per_pri"] = r.samples_per_pri;
    g["semta:pulse_samples"] = r.pulse_samples;
    g["semta:pulses_per_cpi"] = r.n_p;
    g["semta:cpi_per_frame"] = r.cpi_per_frame;
    g["semta:cpi_s"] = r.cpi_s;
    g["semta:frame_s"] = r.frame_s;
    g["semta:fft_backend"] = s.fft_backend;
    g["semta:scene"] = scene_json(s.scene);
    for (const auto& t : scenario::scene_targets(s.scene)) target_names_.push_back(t.name);
    g["semta:skipped_frames"] = nlohmann::json::array();
    meta_json_["captures"] = nlohmann::json::array();
    meta_json_["annotations"] = nlohmann::json::array();
    cpi_samples_ = static_cast<std::size_t>(r.n_p) * static_cast<std::size_t>(r.samples_per_pri);
    in_bytes_ = static_cast<std::size_t>(r.channels) * cpi_samples_ * dsp::complex_bytes(precision_);
    row_.resize(adc_ ? static_cast<std::size_t>(r.channels) * cpi_samples_ * 2 * code_bytes_ : in_bytes_);
  }

  ~SigmfUnitWriter() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(data_tmp_, ec);
  }

  // [pulse][channel][n_s] from the device to SigMF's [pulse][n_s][channel].
  void cpi(const engine::RecordedFrame& f, int c, std::span<const unsigned char> beams) {
    const std::size_t cb = dsp::complex_bytes(precision_), channels = static_cast<std::size_t>(radar_.channels),
                      n_s = static_cast<std::size_t>(radar_.samples_per_pri), n_p = static_cast<std::size_t>(radar_.n_p);
    if (beams.size() != in_bytes_) throw Error("sigmf writer: a CPI of unexpected size");
    if (adc_) {
      if (precision_ == dsp::Precision::fp64) digitise<double>(beams, channels, n_s, n_p);
      else digitise<float>(beams, channels, n_s, n_p);
    } else {
      for (std::size_t p = 0; p < n_p; ++p)
        for (std::size_t ch = 0; ch < channels; ++ch)
          for (std::size_t n = 0; n < n_s; ++n)
            std::memcpy(row_.data() + ((p * n_s + n) * channels + ch) * cb,
                        beams.data() + ((p * channels + ch) * n_s + n) * cb, cb);
    }
    out_.write(reinterpret_cast<const char*>(row_.data()), static_cast<std::streamsize>(row_.size()));
    if (!out_) throw IoError(data_.string() + ": write failed (disk full?)");
    if (c == 0) frame_start_ = samples_;
    const double start = f.cpi_start_s.back();
    meta_json_["captures"].push_back({{"core:sample_start", samples_},
                                      {"core:frequency", radar_.f_c},
                                      {"core:datetime", iso8601_utc(epoch_s_ + start)},
                                      {"semta:frame", f.frame},
                                      {"semta:cpi", c},
                                      {"semta:cpi_start_s", start},
                                      {"semta:time_s", f.time_s},
                                      {"semta:steer_angle_rad", f.steer_angle_rad},
                                      {"semta:mode", mode_name(f.mode)},
                                      {"semta:integration", std::string(engine::to_string(f.integration))}});
    samples_ += cpi_samples_;
  }

  void frame_done(const engine::RecordedFrame& f) {
    if (f.integration == engine::FrameIntegration::skipped) {
      nlohmann::json j = {{"frame", f.frame}, {"time_s", f.time_s}, {"mode", mode_name(f.mode)},
                          {"steer_angle_rad", f.steer_angle_rad}};
      if (f.truth) j["truth"] = truth_json(*f.truth);
      if (!f.more_truth.empty()) j["truth_targets"] = more_truth_json(f);
      meta_json_["global"]["semta:skipped_frames"].push_back(j);
      return;
    }
    if (!f.truth) return;
    nlohmann::json a = {{"core:sample_start", frame_start_},
                        {"core:sample_count", samples_ - frame_start_},
                        {"core:label", "truth"},
                        {"semta:frame", f.frame},
                        {"semta:truth", truth_json(*f.truth)}};
    if (!f.more_truth.empty()) a["semta:truth_targets"] = more_truth_json(f);
    meta_json_["annotations"].push_back(a);
  }

  // The other targets' truth of a several-target scene, each with its name
  // (semta:truth is the first target's, as in a one-target recording).
  nlohmann::json more_truth_json(const engine::RecordedFrame& f) const {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& t : f.more_truth) {
      auto j = truth_json(t);
      j["target"] = target_names_.at(static_cast<std::size_t>(t.target));
      a.push_back(j);
    }
    return a;
  }

  std::filesystem::path commit() {
    out_.flush();
    if (!out_) throw IoError(data_.string() + ": write failed (disk full?)");
    out_.close();
    write_file_atomic(meta_, meta_json_.dump(1) + "\n");
    commit_atomic(data_tmp_, data_);
    committed_ = true;
    return meta_;
  }

 private:
  // The ADC codes of one CPI, [pulse][n_s][channel] (dsp/adc_model.hpp: the kernel's rule in Real).
  template <class Real>
  void digitise(std::span<const unsigned char> beams, std::size_t channels, std::size_t n_s, std::size_t n_p) {
    const Real gain = static_cast<Real>(adc_gain_);
    for (std::size_t p = 0; p < n_p; ++p)
      for (std::size_t ch = 0; ch < channels; ++ch)
        for (std::size_t n = 0; n < n_s; ++n)
          for (std::size_t part = 0; part < 2; ++part) {
            Real x;
            std::memcpy(&x, beams.data() + (2 * ((p * channels + ch) * n_s + n) + part) * sizeof(Real), sizeof(Real));
            const std::int32_t code = dsp::adc_code(x, gain, adc_->adc_bits, adc_->rounding);
            unsigned char* out = row_.data() + (2 * ((p * n_s + n) * channels + ch) + part) * code_bytes_;
            if (code_bytes_ == 2) {
              const auto c16 = static_cast<std::int16_t>(code);
              std::memcpy(out, &c16, 2);
            } else {
              std::memcpy(out, &code, 4);
            }
          }
  }

  std::filesystem::path meta_, data_, data_tmp_;
  sim::RadarParameters radar_;
  std::optional<dsp::FixedPointConfig> adc_;  // the fixed-point chain: the ADC whose codes are recorded
  double adc_gain_ = 0;
  std::size_t code_bytes_ = 0, in_bytes_ = 0;
  double epoch_s_;
  dsp::Precision precision_;
  std::ofstream out_;
  nlohmann::json meta_json_;
  std::vector<unsigned char> row_;
  std::vector<std::string> target_names_;
  std::size_t cpi_samples_ = 0, samples_ = 0, frame_start_ = 0;
  bool committed_ = false;
};

namespace {

// What the engine holds per unit: forwards to the writer the recordings own.
class ForwardingRecorder : public engine::UnitRecorder {
 public:
  explicit ForwardingRecorder(std::shared_ptr<SigmfUnitWriter> w) : w_(std::move(w)) {}
  void cpi(const engine::RecordedFrame& f, int c, std::span<const unsigned char> beams) override { w_->cpi(f, c, beams); }
  void frame_done(const engine::RecordedFrame& f) override { w_->frame_done(f); }

 private:
  std::shared_ptr<SigmfUnitWriter> w_;
};

double now_epoch_s() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

SigmfRecordings::SigmfRecordings(const RunDirectory& dir, std::string prefix)
    : dir_(dir.path()), prefix_(std::move(prefix)), epoch_s_(now_epoch_s()) {}

SigmfRecordings::~SigmfRecordings() = default;

engine::RecorderFactory SigmfRecordings::factory() {
  const double epoch = epoch_s_;
  return [this, epoch](const sim::RadarUnit& unit, const engine::RecordingSetup& setup) {
    const auto meta = dir_ / (prefix_ + "_unit" + std::to_string(unit.index) + std::string(sigmf_keys::kMetaSuffix));
    auto w = std::make_shared<SigmfUnitWriter>(meta, unit, setup, epoch);
    std::lock_guard lock(mutex_);
    units_.push_back(w);
    return std::make_unique<ForwardingRecorder>(w);
  };
}

std::vector<std::filesystem::path> SigmfRecordings::commit() {
  std::lock_guard lock(mutex_);
  std::vector<std::filesystem::path> paths;
  for (auto& u : units_) paths.push_back(u->commit());
  return paths;
}

}  // namespace semta::io
