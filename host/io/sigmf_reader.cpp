#include "io/sigmf_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <algorithm>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/small_file.hpp"
#include "dsp/precision.hpp"
#include "io/sigmf_format.hpp"
#include "io/sigmf_scene.hpp"
#include "io/sigmf_writer.hpp"
#include "sim/frame_clock.hpp"

namespace semta::io {
namespace {

constexpr std::size_t kMaxMetaBytes = 256u << 20;  // a 10 s, 3-unit run writes ~2 MiB per unit

using json = nlohmann::json;

// Typed access to one field, each failure one line: "<source>: <field>: expected ...".
class Fields {
 public:
  Fields(const json& object, std::string source, std::string where)
      : o_(object), source_(std::move(source)), where_(std::move(where)) {}

  bool has(const std::string& key) const { return o_.is_object() && o_.contains(key); }
  const json& raw(const std::string& key) const {
    if (!has(key)) fail(key, "a value (required field missing)");
    return o_.at(key);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& expected, const json* got = nullptr) const {
    std::string s = source_ + ": " + where_ + key + ": expected " + expected;
    if (got) s += ", got " + got->dump().substr(0, 60);
    throw InputError(s);
  }
  double number(const std::string& key) const {
    const auto& v = raw(key);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(key, "a finite number", &v);
    return v.get<double>();
  }
  double number_or(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
    const auto& v = raw(key);
    if (!v.is_number_integer()) fail(key, "an integer", &v);
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
      fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", &v);
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", &v);
    return i;
  }
  std::string string(const std::string& key) const {
    const auto& v = raw(key);
    if (!v.is_string()) fail(key, "a string", &v);
    return v.get<std::string>();
  }
  const json& object(const std::string& key) const {
    const auto& v = raw(key);
    if (!v.is_object()) fail(key, "an object", &v);
    return v;
  }
  const json& array(const std::string& key) const {
    const auto& v = raw(key);
    if (!v.is_array()) fail(key, "an array", &v);
    return v;
  }
  const std::string& source() const { return source_; }
  const std::string& where() const { return where_; }

 private:
  const json& o_;
  std::string source_, where_;
};

// Every fp32 of a block finite: an IEEE single is inf or NaN exactly when its
// exponent bits are all ones. One branch-free pass the compiler vectorises.
bool finite_f32(const unsigned char* data, std::size_t bytes) {
  std::uint32_t all_ones = 0;
  for (std::size_t i = 0; i + 4 <= bytes; i += 4) {
    std::uint32_t w;
    std::memcpy(&w, data + i, 4);
    all_ones |= static_cast<std::uint32_t>((w & 0x7f800000u) == 0x7f800000u);
  }
  return all_ones == 0;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

std::string text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

engine::FrameIntegration integration_of(const Fields& f, const std::string& key) {
  const auto s = f.string(key);
  if (s == "binary") return engine::FrameIntegration::binary;
  if (s == "incoherent") return engine::FrameIntegration::incoherent;
  f.fail(key, "\"binary\" or \"incoherent\"", &f.raw(key));
}

track::RadarMode mode_of(const Fields& f, const std::string& key) {
  if (!f.has(key)) return track::RadarMode::search;
  const auto s = f.string(key);
  if (s == "search") return track::RadarMode::search;
  if (s == "track") return track::RadarMode::track;
  f.fail(key, "\"search\" or \"track\"", &f.raw(key));
}

sim::TruthRow truth_of(const Fields& f, int unit, int frame) {
  sim::TruthRow t;
  t.unit = unit;
  t.frame = frame;
  t.time_s = f.number("time_s");
  t.x_m = f.number("x_m");
  t.y_m = f.number("y_m");
  t.z_m = f.number("z_m");
  t.vx_mps = f.number("vx_mps");
  t.vy_mps = f.number("vy_mps");
  t.range_m = f.number("range_m");
  t.radial_velocity_mps = f.number("radial_velocity_mps");
  t.angle_rad = f.number("angle_rad");
  t.aspect_rad = f.number_or("aspect_rad", 0.0);
  t.snr_db = f.number("snr_db");
  return t;
}

// The scene: semta:scene with the core fields filled in where it leaves them
// out (f_s from core:sample_rate, f_c from the first capture's
// core:frequency), and contradicting them an error.
json scene_object_with_core(const Fields& g, const json& captures, double sample_rate) {
  json scene = g.object("semta:scene");
  auto& radar = scene["radar"];
  if (!radar.is_object()) g.fail("semta:scene.radar", "an object holding the [radar] keys", &radar);
  if (!radar.contains("f_s")) radar["f_s"] = sample_rate;
  else if (!radar["f_s"].is_number() || !same(radar["f_s"].get<double>(), sample_rate))
    g.fail("semta:scene.radar.f_s", "core:sample_rate = " + text(sample_rate) + " (the two contradict each other)",
           &radar["f_s"]);
  if (!radar.contains("f_c") && !captures.empty() && captures[0].is_object() && captures[0].contains("core:frequency"))
    radar["f_c"] = captures[0]["core:frequency"];
  return scene;
}

}  // namespace

SigmfDatatype parse_sigmf_datatype(std::string_view s, const std::string& where) {
  SigmfDatatype d;
  d.name = std::string(s);
  const std::string expected = "a complex little-endian SigMF datatype (cf32_le, cf64_le, ci32_le, ci16_le or ci8)";
  const std::string shown = "\"" + d.name.substr(0, 40) + "\"";
  if (s.empty()) throw InputError(where + ": expected " + expected + ", got \"\"");
  if (s[0] == 'r') throw InputError(where + ": expected " + expected + ", got the real datatype " + shown + " (semta reads I/Q)");
  if (s[0] != 'c') throw InputError(where + ": expected " + expected + ", got the unknown datatype " + shown);
  std::string_view rest = s.substr(1);
  std::string_view endian;
  if (const auto u = rest.find('_'); u != std::string_view::npos) endian = rest.substr(u + 1), rest = rest.substr(0, u);
  struct Type {
    std::string_view name;
    SigmfDatatype::Component c;
    std::size_t bytes;
  };
  constexpr Type types[] = {{"f32", SigmfDatatype::Component::f32, 4}, {"f64", SigmfDatatype::Component::f64, 8},
                            {"i32", SigmfDatatype::Component::i32, 4}, {"i16", SigmfDatatype::Component::i16, 2},
                            {"i8", SigmfDatatype::Component::i8, 1}};
  const Type* found = nullptr;
  for (const auto& t : types)
    if (t.name == rest) found = &t;
  if (!found) {
    if (rest == "u32" || rest == "u16" || rest == "u8")
      throw InputError(where + ": expected " + expected + ", got the unsigned datatype " + shown);
    throw InputError(where + ": expected " + expected + ", got the unknown datatype " + shown);
  }
  if (endian == "be") throw InputError(where + ": expected " + expected + ", got the big-endian datatype " + shown);
  const bool ok_endian = found->bytes == 1 ? (endian.empty() || endian == "le") : endian == "le";
  if (!ok_endian)
    throw InputError(where + ": expected " + expected + ", got " + shown +
                     (endian.empty() ? " (a multi-byte type needs _le)" : " (unknown byte order)"));
  d.component = found->c;
  d.component_bytes = found->bytes;
  return d;
}

SigmfMetadata parse_sigmf_meta(std::string_view text_in, const std::string& source,
                               const std::vector<std::string>& overrides) {
  if (text_in.size() > kMaxMetaBytes)
    throw InputError(source + ": " + std::to_string(text_in.size()) + " bytes: expected SigMF metadata of at most " +
                     std::to_string(kMaxMetaBytes) + " bytes");
  json root;
  try {
    root = json::parse(text_in);
  } catch (const json::exception& e) {
    throw InputError(source + ": expected SigMF metadata (JSON): " + std::string(e.what()).substr(0, 160));
  }
  SigmfMetadata m;
  try {
    if (!root.is_object()) throw InputError(source + ": expected a JSON object with global, captures, annotations");
    const Fields top(root, source, "");
    const Fields g(top.object("global"), source, "global.");
    const json& captures = top.array("captures");
    const json empty = json::array();
    const json& annotations = top.has("annotations") ? top.array("annotations") : empty;

    const auto version = g.string("core:version");
    if (version.rfind("1.", 0) != 0) g.fail("core:version", "a SigMF 1.x version", &g.raw("core:version"));
    m.datatype = parse_sigmf_datatype(g.string("core:datatype"), source + ": global.core:datatype");
    const double sample_rate = g.number("core:sample_rate");
    if (!(sample_rate > 0)) g.fail("core:sample_rate", "a positive number (Hz)", &g.raw("core:sample_rate"));
    m.channels = g.has("core:num_channels") ? static_cast<int>(g.integer("core:num_channels", 1, 64)) : 1;
    for (const char* k : {"core:offset", "core:trailing_bytes", "core:header_bytes"})
      if (g.has(k) && !(g.raw(k).is_number_integer() && g.raw(k).get<std::int64_t>() == 0))
        g.fail(k, "0 or absent (semta reads conforming datasets: samples only)", &g.raw(k));
    if (g.has("core:extensions")) {
      for (const auto& e : g.array("core:extensions")) {
        const Fields x(e, source, "global.core:extensions[].");
        const auto name = x.string("name");
        if (name != "semta" && x.has("optional") && x.raw("optional") == false)
          x.fail("name", "only optional extensions besides semta (this one is required)", &x.raw("name"));
      }
    }
    if (g.has("semta:signal") && g.string("semta:signal") != "beams")
      g.fail("semta:signal", "\"beams\" (sum and difference beams after beamforming)", &g.raw("semta:signal"));
    if (m.datatype.is_integer()) {
      m.scale = g.number("semta:adc_scale");
      if (!(m.scale > 0)) g.fail("semta:adc_scale", "a positive amplitude per integer step", &g.raw("semta:adc_scale"));
      if (g.has("semta:adc_rounding")) {
        const auto rounding = g.string("semta:adc_rounding");
        if (rounding != "nearest" && rounding != "truncate")
          g.fail("semta:adc_rounding", "\"nearest\" or \"truncate\" (the ADC's rounding)", &g.raw("semta:adc_rounding"));
        m.code_offset = rounding == "truncate" ? 0.5 : 0.0;
      }
    }
    m.fft_backend = g.has("semta:fft_backend") ? g.string("semta:fft_backend") : std::string();

    m.scene_object = scene_object_with_core(g, captures, sample_rate);
    m.scene = scene_from_json(m.scene_object, source, overrides);
    m.radar = sim::derive_radar(m.scene);
    const auto& r = m.radar;
    if (!same(m.scene.radar.f_s, sample_rate))
      throw InputError(source + ": --set radar.f_s = " + text(m.scene.radar.f_s) +
                       ": expected core:sample_rate = " + text(sample_rate) + " of the recording");
    // The derived grid against what the recording says it holds: the
    // self-contradictions of sample rate, PRF and pulse length.
    if (g.has("semta:samples_per_pri") && g.integer("semta:samples_per_pri", 1, 1 << 30) != r.samples_per_pri)
      g.fail("semta:samples_per_pri", std::to_string(r.samples_per_pri) + " = floor(core:sample_rate / prf) for core:sample_rate = " +
             text(sample_rate) + " Hz and prf = " + text(r.prf) + " Hz", &g.raw("semta:samples_per_pri"));
    if (g.has("semta:pulse_samples") && g.integer("semta:pulse_samples", 1, 1 << 30) != r.pulse_samples)
      g.fail("semta:pulse_samples", std::to_string(r.pulse_samples) + " = ceil(t_p * core:sample_rate) for t_p = " +
             text(r.t_p) + " s and core:sample_rate = " + text(sample_rate) + " Hz", &g.raw("semta:pulse_samples"));
    if (g.has("semta:pulses_per_cpi") && g.integer("semta:pulses_per_cpi", 1, 1 << 30) != r.n_p)
      g.fail("semta:pulses_per_cpi", std::to_string(r.n_p) + " = semta:scene.radar.n_p", &g.raw("semta:pulses_per_cpi"));
    if (g.has("semta:cpi_per_frame") && g.integer("semta:cpi_per_frame", 1, 1 << 30) != r.cpi_per_frame)
      g.fail("semta:cpi_per_frame", std::to_string(r.cpi_per_frame) + " = semta:scene.radar.cpi_per_frame",
             &g.raw("semta:cpi_per_frame"));
    if (m.channels != r.channels)
      g.fail("core:num_channels",
             std::to_string(r.channels) + (r.channels > 1 ? " (sum, difference)" : " (sum)") + " for n_ant = " +
                 std::to_string(r.n_ant),
             &g.raw("core:num_channels"));

    const Fields u(g.object("semta:unit"), source, "global.semta:unit.");
    m.unit.index = static_cast<int>(u.integer("index", 0, 1 << 20));
    m.unit.position = {u.number("x_m"), u.number("y_m"), u.number("z_m")};
    m.unit.boresight_rad = u.number("boresight_rad");

    // Captures: one per CPI, cpi 0 .. cpi_per_frame-1 of each frame in turn.
    const std::uint64_t cpi_samples = static_cast<std::uint64_t>(r.n_p) * static_cast<std::uint64_t>(r.samples_per_pri);
    std::vector<engine::RecordedFrame> recorded;
    std::uint64_t next_free = 0;
    for (std::size_t i = 0; i < captures.size(); ++i) {
      const Fields c(captures[i], source, "captures[" + std::to_string(i) + "].");
      if (!captures[i].is_object()) throw InputError(source + ": captures[" + std::to_string(i) + "]: expected an object");
      const auto start = static_cast<std::uint64_t>(c.integer("core:sample_start", 0, std::int64_t{1} << 52));
      if (start < next_free)
        c.fail("core:sample_start", ">= " + std::to_string(next_free) + " (captures ascending, each CPI " +
               std::to_string(cpi_samples) + " = n_p x n_s samples, none overlapping)", &c.raw("core:sample_start"));
      next_free = start + cpi_samples;
      if (c.has("core:frequency") && !same(c.number("core:frequency"), r.f_c))
        c.fail("core:frequency", "f_c = " + text(r.f_c) + " Hz of semta:scene.radar (the two contradict each other)",
               &c.raw("core:frequency"));
      const int frame = static_cast<int>(c.integer("semta:frame", 0, 1 << 30));
      const int cpi = static_cast<int>(c.integer("semta:cpi", 0, r.cpi_per_frame - 1));
      const int expected_cpi = recorded.empty() || recorded.back().cpi_start_s.size() == static_cast<std::size_t>(r.cpi_per_frame)
                                   ? 0 : static_cast<int>(recorded.back().cpi_start_s.size());
      if (cpi != expected_cpi) c.fail("semta:cpi", std::to_string(expected_cpi) + " (each frame's CPIs 0 .. " +
                                      std::to_string(r.cpi_per_frame - 1) + " in turn)", &c.raw("semta:cpi"));
      if (cpi == 0) {
        if (!recorded.empty() && frame <= recorded.back().frame)
          c.fail("semta:frame", "> " + std::to_string(recorded.back().frame) + " (frames ascending)", &c.raw("semta:frame"));
        engine::RecordedFrame f;
        f.frame = frame;
        f.time_s = c.number("semta:time_s");
        f.steer_angle_rad = c.number("semta:steer_angle_rad");
        f.integration = integration_of(c, "semta:integration");
        f.mode = mode_of(c, "semta:mode");
        recorded.push_back(f);
        m.starts.emplace_back();
        m.first_capture.push_back(i);
      } else if (frame != recorded.back().frame) {
        c.fail("semta:frame", std::to_string(recorded.back().frame) + " (CPI " + std::to_string(cpi) + " of that frame)",
               &c.raw("semta:frame"));
      }
      // A frame is steered and integrated once: later CPIs may repeat that, not contradict it.
      const auto& head = recorded.back();
      if (c.has("semta:steer_angle_rad") && c.number("semta:steer_angle_rad") != head.steer_angle_rad)
        c.fail("semta:steer_angle_rad", text(head.steer_angle_rad) + " of the frame's first CPI (one beam per frame)",
               &c.raw("semta:steer_angle_rad"));
      if (c.has("semta:integration") && integration_of(c, "semta:integration") != head.integration)
        c.fail("semta:integration", "that of the frame's first CPI", &c.raw("semta:integration"));
      if (c.has("semta:time_s") && c.number("semta:time_s") != head.time_s)
        c.fail("semta:time_s", text(head.time_s) + " of the frame's first CPI (the frame's measurement time)",
               &c.raw("semta:time_s"));
      recorded.back().cpi_start_s.push_back(c.number_or("semta:cpi_start_s", recorded.back().time_s));
      m.starts.back().push_back(start);
    }
    if (!recorded.empty() && recorded.back().cpi_start_s.size() != static_cast<std::size_t>(r.cpi_per_frame))
      throw InputError(source + ": captures: frame " + std::to_string(recorded.back().frame) + " has " +
                       std::to_string(recorded.back().cpi_start_s.size()) + " CPIs: expected cpi_per_frame = " +
                       std::to_string(r.cpi_per_frame));
    m.samples_needed = next_free;

    // Truth: one annotation per recorded frame, and the skipped frames'.
    // The other targets' truth (several-target scenes), each named by a target of semta:scene.
    std::vector<std::string> names;
    for (const auto& t : scenario::scene_targets(m.scene)) names.push_back(t.name);
    const auto more_truth_of = [&](const Fields& f, const std::string& key, int frame) {
      std::vector<sim::TruthRow> rows;
      if (!f.has(key)) return rows;
      const auto& list = f.array(key);
      for (std::size_t k = 0; k < list.size(); ++k) {
        const Fields t(list[k], source, f.where() + key + "[" + std::to_string(k) + "].");
        auto row = truth_of(t, m.unit.index, frame);
        const auto name = t.string("target");
        const auto it = std::find(names.begin() + 1, names.end(), name);
        if (it == names.end()) t.fail("target", "the name of a target of semta:scene after the first", &t.raw("target"));
        row.target = static_cast<int>(it - names.begin());
        rows.push_back(row);
      }
      if (rows.size() + 1 != names.size())
        f.fail(key, "one entry per target of semta:scene after the first (" + std::to_string(names.size() - 1) + ")",
               &f.raw(key));
      return rows;
    };
    for (std::size_t i = 0; i < annotations.size(); ++i) {
      const Fields a(annotations[i], source, "annotations[" + std::to_string(i) + "].");
      if (!a.has("semta:truth")) continue;
      const int frame = static_cast<int>(a.integer("semta:frame", 0, 1 << 30));
      auto it = std::find_if(recorded.begin(), recorded.end(), [&](const auto& f) { return f.frame == frame; });
      if (it == recorded.end()) a.fail("semta:frame", "a recorded frame (one with captures)", &a.raw("semta:frame"));
      it->truth = truth_of(Fields(a.object("semta:truth"), source, a.where() + "semta:truth."), m.unit.index, frame);
      it->more_truth = more_truth_of(a, "semta:truth_targets", frame);
    }
    std::vector<engine::RecordedFrame> skipped;
    if (g.has("semta:skipped_frames")) {
      const auto& list = g.array("semta:skipped_frames");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const Fields s(list[i], source, "global.semta:skipped_frames[" + std::to_string(i) + "].");
        engine::RecordedFrame f;
        f.frame = static_cast<int>(s.integer("frame", 0, 1 << 30));
        f.time_s = s.number("time_s");
        f.steer_angle_rad = s.number_or("steer_angle_rad", 0.0);
        f.mode = mode_of(s, "mode");
        f.integration = engine::FrameIntegration::skipped;
        if (s.has("truth")) {
          f.truth = truth_of(Fields(s.object("truth"), source, s.where() + "truth."), m.unit.index, f.frame);
          f.more_truth = more_truth_of(s, "truth_targets", f.frame);
        }
        skipped.push_back(f);
      }
    }
    // Merge by frame number; a frame both recorded and skipped contradicts itself.
    std::vector<std::vector<std::uint64_t>> starts;
    std::vector<std::size_t> first;
    std::size_t a = 0, b = 0;
    std::sort(skipped.begin(), skipped.end(), [](const auto& x, const auto& y) { return x.frame < y.frame; });
    while (a < recorded.size() || b < skipped.size()) {
      const bool take_recorded = b == skipped.size() || (a < recorded.size() && recorded[a].frame < skipped[b].frame);
      if (a < recorded.size() && b < skipped.size() && recorded[a].frame == skipped[b].frame)
        throw InputError(source + ": global.semta:skipped_frames: frame " + std::to_string(skipped[b].frame) +
                         ": expected a frame without captures (it has some)");
      if (!m.frames.empty() && (take_recorded ? recorded[a].frame : skipped[b].frame) == m.frames.back().frame)
        throw InputError(source + ": global.semta:skipped_frames: frame " + std::to_string(skipped[b].frame) +
                         ": expected each frame once");
      if (take_recorded) {
        m.frames.push_back(recorded[a]);
        starts.push_back(m.starts[a]);
        first.push_back(m.first_capture[a]);
        ++a;
      } else {
        m.frames.push_back(skipped[b++]);
        starts.emplace_back();
        first.push_back(0);
      }
    }
    m.starts = std::move(starts);
    m.first_capture = std::move(first);
    if (m.frames.empty()) throw InputError(source + ": captures: expected at least one CPI (the recording is empty)");
  } catch (const json::exception& e) {
    throw InputError(source + ": expected SigMF metadata: " + std::string(e.what()).substr(0, 160));
  }
  return m;
}

SigmfRecording::SigmfRecording(const std::filesystem::path& meta, const std::vector<std::string>& overrides)
    : meta_path_(meta), data_path_(sigmf_data_path(meta)) {
  const auto text = read_small_file(meta, {"SigMF metadata", kMaxMetaBytes});
  meta_ = parse_sigmf_meta(text, meta.string(), overrides);
  std::error_code ec;
  const auto data_size = std::filesystem::file_size(data_path_, ec);
  if (ec) throw InputError(data_path_.string() + ": cannot read the SigMF dataset: " + ec.message());
  const std::uint64_t sample_bytes = 2 * meta_.datatype.component_bytes * static_cast<std::uint64_t>(meta_.channels);
  if (data_size % sample_bytes != 0)
    throw InputError(data_path_.string() + ": size " + std::to_string(data_size) + " bytes: expected a whole number of " +
                     std::to_string(sample_bytes) + "-byte samples (" + meta_.datatype.name + " x core:num_channels = " +
                     std::to_string(meta_.channels) + ")");
  const std::uint64_t samples = data_size / sample_bytes;
  if (meta_.samples_needed > samples) {
    // Name the first capture that does not fit.
    for (std::size_t f = 0; f < meta_.frames.size(); ++f)
      for (std::size_t c = 0; c < meta_.starts[f].size(); ++c) {
        const auto end = meta_.starts[f][c] + static_cast<std::uint64_t>(meta_.radar.n_p) *
                                                   static_cast<std::uint64_t>(meta_.radar.samples_per_pri);
        if (end > samples)
          throw InputError(meta_path_.string() + ": captures[" + std::to_string(meta_.first_capture[f] + c) +
                           "] (semta:frame " + std::to_string(meta_.frames[f].frame) + ", CPI " + std::to_string(c) +
                           "): samples up to " + std::to_string(end) + ": expected them inside the dataset, " +
                           data_path_.filename().string() + " holds " + std::to_string(samples) +
                           " samples (truncated?)");
      }
  }
  data_.fd = ::open(data_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (data_.fd < 0) throw InputError(data_path_.string() + ": cannot open the SigMF dataset: " + std::strerror(errno));
  data_.bytes = data_size;
  if (data_size > 0) (void)::posix_fadvise(data_.fd, 0, 0, POSIX_FADV_SEQUENTIAL);
}

SigmfRecording::Dataset::~Dataset() {
  if (fd >= 0) ::close(fd);
}

void SigmfRecording::read_exact(std::uint64_t offset, std::size_t bytes, unsigned char* out, std::size_t index,
                                int cpi) const {
  std::size_t got = 0;
  while (got < bytes) {
    const auto n = ::pread(data_.fd, out + got, bytes - got, static_cast<off_t>(offset + got));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw IoError(data_path_.string() + ": cannot read the samples of semta:frame " +
                    std::to_string(meta_.frames[index].frame) + " CPI " + std::to_string(cpi) + ": " +
                    std::strerror(errno));
    if (n == 0)
      throw InputError(data_path_.string() + ": ended at byte " + std::to_string(offset + got) +
                       " while reading semta:frame " + std::to_string(meta_.frames[index].frame) + " CPI " +
                       std::to_string(cpi) + " (bytes " + std::to_string(offset) + " to " +
                       std::to_string(offset + bytes) + "): the file changed while it was read (it held " +
                       std::to_string(data_.bytes) + " bytes when opened)");
    got += static_cast<std::size_t>(n);
  }
}

void SigmfRecording::read_cpi(std::size_t index, int cpi, std::vector<unsigned char>& beams) {
  const auto& r = meta_.radar;
  const std::size_t channels = static_cast<std::size_t>(meta_.channels), n_s = static_cast<std::size_t>(r.samples_per_pri),
                    n_p = static_cast<std::size_t>(r.n_p), cb = 2 * meta_.datatype.component_bytes;
  const std::uint64_t start = meta_.starts.at(index).at(static_cast<std::size_t>(cpi));
  const std::uint64_t first = start * cb * channels, bytes = n_p * n_s * channels * cb;
  if (first + bytes > data_.bytes)  // checked at opening
    throw InputError(data_path_.string() + ": cannot read the samples of semta:frame " +
                     std::to_string(meta_.frames[index].frame) + " CPI " + std::to_string(cpi) + " (file changed?)");
  const auto precision = meta_.scene.simulation.precision;
  const std::size_t out_real = dsp::real_bytes(precision);
  beams.resize(n_p * n_s * channels * 2 * out_real);
  const bool recorded_layout =
      meta_.datatype.component == SigmfDatatype::Component::f32 && precision == dsp::Precision::single;
  if (recorded_layout && channels == 1) {
    // One channel in the chain's own type: the recording's bytes are the chain's layout, read in place.
    read_exact(first, bytes, beams.data(), index, cpi);
    if (finite_f32(beams.data(), bytes)) return;
    cpi_bytes_.assign(beams.begin(), beams.begin() + static_cast<std::ptrdiff_t>(bytes));  // to name the sample below
  } else {
    cpi_bytes_.resize(bytes);
    read_exact(first, bytes, cpi_bytes_.data(), index, cpi);
  }
  const unsigned char* raw = cpi_bytes_.data();
  if (recorded_layout && finite_f32(raw, bytes)) {
    // The recording's own layout and type: only the channels to separate, row by row, in
    // straight copies the compiler vectorises (the checked loop below runs only to name
    // the first non-finite sample).
    const std::size_t row = n_s * 8;
    for (std::size_t p = 0; p < n_p; ++p) {
      const unsigned char* in = raw + p * row * channels;
      if (channels == 1) {
        std::memcpy(beams.data() + p * row, in, row);
        continue;
      }
      for (std::size_t ch = 0; ch < channels; ++ch) {
        unsigned char* out = beams.data() + (p * channels + ch) * row;
        for (std::size_t n = 0; n < n_s; ++n) std::memcpy(out + n * 8, in + (n * channels + ch) * 8, 8);
      }
    }
    return;
  }
  const bool fast = meta_.datatype.component == SigmfDatatype::Component::f32 && precision == dsp::Precision::single;
  const double scale = meta_.scale, offset = meta_.code_offset;
  auto component = [&](std::size_t k) -> double {  // k-th real of the CPI
    const unsigned char* p = raw + k * meta_.datatype.component_bytes;
    switch (meta_.datatype.component) {
      case SigmfDatatype::Component::f32: { float v; std::memcpy(&v, p, 4); return v; }
      case SigmfDatatype::Component::f64: { double v; std::memcpy(&v, p, 8); return v; }
      case SigmfDatatype::Component::i32: { std::int32_t v; std::memcpy(&v, p, 4); return (v + offset) * scale; }
      case SigmfDatatype::Component::i16: { std::int16_t v; std::memcpy(&v, p, 2); return (v + offset) * scale; }
      case SigmfDatatype::Component::i8: { std::int8_t v; std::memcpy(&v, p, 1); return (v + offset) * scale; }
    }
    return 0;
  };
  // [pulse][sample][channel] -> [pulse][channel][sample], checked finite.
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t n = 0; n < n_s; ++n)
      for (std::size_t ch = 0; ch < channels; ++ch) {
        const std::size_t in = (p * n_s + n) * channels + ch, out = (p * channels + ch) * n_s + n;
        if (fast) {
          float v[2];
          std::memcpy(v, raw + in * 8, 8);
          if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
            throw InputError(data_path_.string() + ": sample " + std::to_string(start + p * n_s + n) + " channel " +
                             std::to_string(ch) + " (semta:frame " + std::to_string(meta_.frames[index].frame) +
                             "): expected finite I/Q, got " + (std::isnan(v[0]) || std::isnan(v[1]) ? "NaN" : "inf"));
          std::memcpy(beams.data() + out * 8, v, 8);
          continue;
        }
        const double re = component(2 * in), im = component(2 * in + 1);
        if (!std::isfinite(re) || !std::isfinite(im))
          throw InputError(data_path_.string() + ": sample " + std::to_string(start + p * n_s + n) + " channel " +
                           std::to_string(ch) + " (semta:frame " + std::to_string(meta_.frames[index].frame) +
                           "): expected finite I/Q, got " + (std::isnan(re) || std::isnan(im) ? "NaN" : "inf"));
        if (precision == dsp::Precision::fp64) {
          const double v[2] = {re, im};
          std::memcpy(beams.data() + out * 16, v, 16);
        } else {
          const float v[2] = {static_cast<float>(re), static_cast<float>(im)};
          if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
            throw InputError(data_path_.string() + ": sample " + std::to_string(start + p * n_s + n) +
                             ": expected I/Q within the fp32 range of precision = \"single\"");
          std::memcpy(beams.data() + out * 8, v, 8);
        }
      }
}

}  // namespace semta::io
