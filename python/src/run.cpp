// Runs in this process: engine::Session (kept across runs, as a campaign
// worker keeps it) and its reports. A report's tables are the CSV text of
// io/run_writer.cpp's tables (so a DataFrame holds what the CSV file holds,
// bit for bit), its metrics metrics.json's, its saved frame's cubes numpy
// views of the vectors the report holds (no copy; the array keeps the report
// alive). The GIL is released while a run computes; SIGINT during a run on
// the main thread sets the flag the frame loop polls, so Ctrl-C stops it
// between frames and the call raises KeyboardInterrupt.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "core/errors.hpp"
#include "engine/no_simulation_run.hpp"
#include "engine/replay.hpp"
#include "engine/session.hpp"
#include "io/atomic_file.hpp"
#include "io/run_directory.hpp"
#include "io/run_writer.hpp"
#include "io/sigmf_reader.hpp"
#include "run_interruption.hpp"

namespace nb = nanobind;

namespace semta::python {
namespace {

// One run's report, shared by the Python object and the arrays handed out.
struct Report {
  std::shared_ptr<const engine::RunReport> report;
  const engine::RunResult& result() const { return report->result; }
};

// Per frame: progress(unit, units, frame, frames) under the GIL. An
// exception from the callback stops the run between frames and is raised
// again once the run has unwound.
class PythonProgress : public engine::ProgressSink {
 public:
  PythonProgress(nb::object callback, std::atomic<bool>& stop) : callback_(std::move(callback)), stop_(stop) {}
  void frame_done(const engine::FrameProgress& p) override {
    nb::gil_scoped_acquire gil;
    if (error) return;
    try {
      callback_(p.unit, p.units, p.frame, p.frames);
    } catch (nb::python_error& e) {
      error.emplace(e);
      stop_.store(true);
    }
  }
  std::optional<nb::python_error> error;

 private:
  nb::object callback_;
  std::atomic<bool>& stop_;
};

template <class Run>
Report interruptible(bool catch_sigint, nb::object progress, Run&& run) {
  std::atomic<bool> stop{false};
  std::optional<PythonProgress> sink;
  if (!progress.is_none()) sink.emplace(progress, stop);
  std::optional<engine::RunReport> report;
  {
    SigintFlag sigint(stop, catch_sigint);
    nb::gil_scoped_release release;
    try {
      report.emplace(run(stop, sink ? &*sink : nullptr));
    } catch (const Interrupted&) {
      if (!stop.load()) throw;
    }
  }
  if (sink && sink->error) throw nb::python_error(*sink->error);
  if (stop.load()) throw Interrupted("semta: interrupted; the run stopped between frames and nothing was kept");
  return Report{std::make_shared<const engine::RunReport>(std::move(*report))};
}

nb::object table(const Report& r, const std::string& name) {
  const auto& res = r.result();
  std::string text;
  if (name == "units") text = io::units_table(res).text();
  else if (name == "truth") text = io::truth_table(res).text();
  else if (name == "detections") text = io::detections_table(res).text();
  else if (name == "tracks") text = io::track_table(res.units, false).text();
  else if (name == "tracks_smoothed") text = io::track_table(res.units, true).text();
  else if (name == "tracks_multi") text = io::tracks_multi_table(*r.report).text();
  else if (name == "errors") text = io::errors_table(*r.report).text();
  else if (name == "tracking_metrics") text = io::tracking_metrics_table(*r.report).text();
  else throw InputError("no table " + name);
  return nb::str(text.c_str(), text.size());
}

template <class T>
nb::object cube(const std::vector<T>& v, std::initializer_list<std::size_t> shape, nb::handle owner) {
  if (v.empty()) return nb::none();
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  if (n != v.size()) throw InternalError("saved frame: a cube of " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
  return nb::cast(nb::ndarray<nb::numpy, const T, nb::c_contig>(v.data(), shape.size(), std::data(shape), owner),
                  nb::rv_policy::reference);
}

// The error variances of each measurement, in the rows of detections.csv
// (the tracker's R; not a column of the CSV files).
nb::dict measurement_variances(const Report& r) {
  std::vector<double> range, glint, velocity, angle;
  for (const auto& u : r.result().units)
    for (const auto& m : u.measurements) {
      range.push_back(m.range_var_m2);
      glint.push_back(m.range_glint_var_m2);
      velocity.push_back(m.radial_velocity_var);
      angle.push_back(m.angle_var_rad2);
    }
  nb::dict d;
  d["range_var_m2"] = range;
  d["range_glint_var_m2"] = glint;
  d["radial_velocity_var_m2ps2"] = velocity;
  d["angle_var_rad2"] = angle;
  return d;
}

// The saved frame (save_mat) as run.h5's /frame: attributes and the cubes, named as there.
nb::dict saved_frame(nb::handle self) {
  const Report& r = nb::cast<const Report&>(self);
  nb::dict d;
  const auto& res = r.result();
  if (!res.saved) return d;
  const auto& s = *res.saved;
  const std::size_t n_p = static_cast<std::size_t>(res.radar.n_p), n_s = static_cast<std::size_t>(res.radar.samples_per_pri);
  d["unit"] = s.unit;
  d["frame"] = s.frame;
  d["steer_angle_rad"] = s.steer_angle_rad;
  d["integration"] = std::string(engine::to_string(engine::recorded(s.integration)));
  const auto& t = s.tap;
  if (!t.cpi_cubes) return d;
  d["rx_signal"] = cube(t.element_cube, {static_cast<std::size_t>(res.radar.n_ant), n_p, n_s}, self);
  d["rx_sum"] = cube(t.rx_sum, {n_p, n_s}, self);
  d["correlation_spectrum"] = cube(t.correlation, {n_p, static_cast<std::size_t>(res.radar.n_fft)}, self);
  d["range_cube"] = cube(t.range_cube, {n_p, n_s}, self);
  d["rd_power"] = cube(t.rd_power, {n_p, n_s}, self);
  d["incoherent_power"] = cube(t.incoherent_power, {n_p, n_s}, self);
  d["hit_mask"] = cube(t.hit_mask, {n_p, n_s}, self);
  return d;
}

// The run directory `semta run` writes (or `semta process`: its files only).
std::string write_directory(const Report& r, const std::string& parent, bool processed) {
  const auto& res = r.result();
  const std::string stamp = res.scene.simulation.timestampfile ? io::utc_timestamp() : std::string();
  io::check_output_folder(parent, "out");
  const io::RunDirectory dir(parent, res.scene.simulation.filename + (processed ? "_process" : ""), stamp);
  if (!processed) {
    io::write_run(dir, *r.report);
    return dir.path().string();
  }
  io::write_scenario(dir, res.scene);
  io::write_units(dir, res);
  io::write_detections(dir, res);
  if (res.plan.tracks_csv) io::write_tracks(dir, res);
  if (res.plan.tracks_multi_csv && r.report->multistatic) io::write_tracks_multi(dir, *r.report);
  if (res.plan.error_estimation) {
    io::write_truth(dir, res);
    io::write_errors(dir, *r.report);
    io::write_metrics(dir, *r.report);
  }
  return dir.path().string();
}

class PySession {
 public:
  PySession(const std::string& device, const std::optional<std::string>& fft)
      : device_(device), fft_(fft), session_(device, fft) {}

  Report run(const scenario::Scene& scene, nb::object progress, bool catch_sigint) {
    if (scene.simulation.save_sigmf)
      throw InputError("[simulation] save_sigmf: recordings are written by `semta run`, not by semta.run");
    return interruptible(catch_sigint, std::move(progress), [&](std::atomic<bool>& stop, engine::ProgressSink* sink) {
      engine::RunOptions o;
      o.device = device_;
      o.fft = fft_;
      o.interrupted = &stop;
      o.progress = sink;
      if (engine::chain_variant(scene.simulation) == engine::ChainVariant::no_simulation)
        return engine::run_no_simulation(scene, o);
      return session_.run(scene, o);
    });
  }
  std::size_t chains_built() const { return session_.chains_built(); }

 private:
  std::string device_;
  std::optional<std::string> fft_;
  engine::Session session_;
};

// semta process: the recordings (.sigmf-meta) of one run, as cmd_process.cpp checks them.
Report process(const std::vector<std::string>& recordings, const std::vector<std::string>& overrides,
               const std::string& device, const std::optional<std::string>& fft, bool catch_sigint) {
  if (recordings.empty()) throw InputError("semta.process: expected at least one .sigmf-meta");
  std::vector<std::unique_ptr<io::SigmfRecording>> opened;
  for (const auto& path : recordings) {
    opened.push_back(std::make_unique<io::SigmfRecording>(path, overrides));
    if (opened.back()->metadata().scene_object != opened.front()->metadata().scene_object)
      throw InputError(path + ": global.semta:scene: expected the scene of " + recordings.front() +
                       " (recordings processed together come from one run)");
  }
  engine::ReplayOptions options;
  options.device = device;
  const auto& recorded_fft = opened.front()->metadata().fft_backend;
  if (fft) options.fft = fft;
  else if (!recorded_fft.empty()) options.fft = recorded_fft;
  auto scene = opened.front()->metadata().scene;
  scene.source = recordings.front();
  std::vector<engine::RecordedUnit*> sources;
  for (auto& r : opened) sources.push_back(r.get());
  return interruptible(catch_sigint, nb::none(), [&](std::atomic<bool>& stop, engine::ProgressSink*) {
    options.interrupted = &stop;
    return engine::replay(scene, sources, options);
  });
}

}  // namespace

void bind_run(nb::module_& m) {
  nb::class_<Report>(m, "Report", "one run's report (wrapped by semta.Result)")
      .def("table", &table, nb::arg("name"), "a run directory table as its CSV text")
      .def("metrics_json", [](const Report& r) { return io::metrics_json(*r.report).dump(); })
      .def("measurement_variances", &measurement_variances)
      .def("saved_frame", [](nb::handle self) { return saved_frame(self); })
      .def("write", &write_directory, nb::arg("parent"), nb::arg("processed"), "writes the run directory; its path")
      .def_prop_ro("scene", [](const Report& r) { return r.result().scene; })
      .def_prop_ro("device", [](const Report& r) { return r.result().device; })
      .def_prop_ro("fft_backend", [](const Report& r) { return r.result().fft_backend; })
      .def_prop_ro("setup_s", [](const Report& r) { return r.result().setup_s; })
      .def_prop_ro("wall_s", [](const Report& r) { return r.result().wall_s; })
      .def_prop_ro("target_altitude_m", [](const Report& r) { return r.result().target_altitude_m; });
  nb::class_<PySession>(m, "Session", "engine::Session (wrapped by semta.Session)")
      .def(nb::init<const std::string&, const std::optional<std::string>&>(), nb::arg("device"), nb::arg("fft").none())
      .def("run", &PySession::run, nb::arg("scene"), nb::arg("progress").none(), nb::arg("catch_sigint"))
      .def_prop_ro("chains_built", &PySession::chains_built);
  m.def("process", &process, nb::arg("recordings"), nb::arg("overrides"), nb::arg("device"), nb::arg("fft").none(),
        nb::arg("catch_sigint"));
}

}  // namespace semta::python
