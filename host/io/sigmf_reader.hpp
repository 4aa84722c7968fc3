#pragma once
// `semta process`: a SigMF recording (io/sigmf_format.hpp) as the engine's
// RecordedUnit. Everything is checked before the first sample is processed:
// the metadata (required fields, datatypes, the semta: keys against each
// other and against the core fields) and the data file's size against the
// captures; samples are checked to be finite as they are read. Each problem
// is an InputError of one line naming the file, the field and what was
// expected.
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/recording.hpp"
#include "scenario/scene.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::io {

// A SigMF sample type semta reads: complex, little-endian (or 8-bit).
struct SigmfDatatype {
  enum class Component { f32, f64, i32, i16, i8 } component = Component::f32;
  std::size_t component_bytes = 4;
  std::string name;  // as written, e.g. "cf32_le"
  bool is_integer() const { return component != Component::f32 && component != Component::f64; }
};

// Throws InputError(where: expected ...) for real, unsigned, big-endian or unknown types.
SigmfDatatype parse_sigmf_datatype(std::string_view text, const std::string& where);

struct SigmfMetadata {
  scenario::Scene scene;
  nlohmann::json scene_object;  // semta:scene as read (recordings of one run share it)
  sim::RadarParameters radar;
  SigmfDatatype datatype;
  int channels = 1;
  double scale = 1.0;  // amplitude of one integer step (semta:adc_scale); 1 for floats
  // Where in its quantisation cell a code's value lies, in steps: 0 for an ADC that rounds to
  // nearest, 0.5 for one that truncates (semta:adc_rounding = "truncate": code k holds
  // [k, k+1) steps); a sample is (code + code_offset) scale.
  double code_offset = 0.0;
  sim::RadarUnit unit;
  std::string fft_backend;  // semta:fft_backend, "" when absent
  std::vector<engine::RecordedFrame> frames;        // recorded and skipped, in frame order
  std::vector<std::vector<std::uint64_t>> starts;   // per frame: each CPI's core:sample_start
  std::vector<std::size_t> first_capture;           // per frame: index of its first capture
  std::uint64_t samples_needed = 0;                 // end of the last capture
};

// The metadata alone (no data file): what the fuzz target exercises.
SigmfMetadata parse_sigmf_meta(std::string_view text, const std::string& source,
                               const std::vector<std::string>& overrides);

class SigmfRecording : public engine::RecordedUnit {
 public:
  // meta: the .sigmf-meta; the data is the .sigmf-data beside it.
  SigmfRecording(const std::filesystem::path& meta, const std::vector<std::string>& overrides);

  const SigmfMetadata& metadata() const { return meta_; }
  const std::filesystem::path& meta_path() const { return meta_path_; }
  const sim::RadarUnit& unit() const override { return meta_.unit; }
  const std::vector<engine::RecordedFrame>& frames() const override { return meta_.frames; }
  void read_cpi(std::size_t index, int cpi, std::vector<unsigned char>& beams) override;

 private:
  std::filesystem::path meta_path_, data_path_;
  SigmfMetadata meta_;
  // The dataset, read CPI by CPI with pread (not mapped: a mapping of a file
  // that another process truncates kills the reader with SIGBUS, where a
  // read that comes back short is an error naming the file).
  struct Dataset {
    int fd = -1;
    std::uint64_t bytes = 0;  // the size when opened
    Dataset() = default;
    Dataset(const Dataset&) = delete;
    Dataset& operator=(const Dataset&) = delete;
    ~Dataset();
  };
  Dataset data_;
  // One CPI as recorded, reused across CPIs: read_cpi is called one CPI at
  // a time (engine::replay's read-ahead keeps one read in flight).
  std::vector<unsigned char> cpi_bytes_;
  // Reads `bytes` bytes at `offset` into `out`; InputError naming the file
  // when the file ends first (it shrank since it was opened).
  void read_exact(std::uint64_t offset, std::size_t bytes, unsigned char* out, std::size_t index, int cpi) const;
};

}  // namespace semta::io
