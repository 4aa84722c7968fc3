// Campaigns into a campaign directory, the way `semta campaign` starts one
// (host/cli/cmd_campaign.cpp: load, points, validation, FFT backend,
// campaign.toml, the runner, the tables); semta/_campaign.py reads the
// tables back as DataFrames. Resuming, shards and MPI ranks stay with the CLI.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <atomic>
#include <filesystem>

#include "bindings.hpp"
#include "campaign/campaign_file.hpp"
#include "campaign/runner.hpp"
#include "campaign/summary.hpp"
#include "campaign/trial_store.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/run_directory.hpp"
#include "run_interruption.hpp"

namespace nb = nanobind;

namespace semta::python {
namespace {

namespace fs = std::filesystem;

// text: the campaign file's TOML; base_dir: where its relative scene path
// is resolved. Returns the campaign directory.
std::string run_campaign(const std::string& text, const std::string& source, const std::string& base_dir,
                         const std::string& out, int jobs, int batch, nb::object progress, bool catch_sigint) {
  using namespace semta::campaign;
  if (jobs < 1) throw InputError("jobs " + std::to_string(jobs) + ": expected 1 or more");
  if (batch < 0 || batch > kMaxCampaignBatch)
    throw InputError("batch " + std::to_string(batch) + ": expected 0 (the campaign's) to " + std::to_string(kMaxCampaignBatch));
  Campaign c = parse_campaign(text, source, base_dir);
  const auto points = campaign_points(c);
  const auto scenes = validate_points(c, points);
  const fs::path dir = out.empty() ? fs::path("results") / c.name : fs::path(out);
  io::check_output_folder(dir, "out");
  if (fs::exists(dir / "campaign.toml"))
    throw InputError(dir.string() + ": already holds a campaign (`semta campaign --resume` continues it; or choose another out)");
  std::atomic<bool> stop{false};
  std::optional<nb::python_error> error;
  RunnerOptions ro;
  ro.jobs = jobs;
  ro.batch = batch > 0 ? batch : c.batch;
  ro.interrupted = &stop;
  if (!progress.is_none())
    ro.progress = [&](const RunProgress& p) {
      nb::gil_scoped_acquire gil;
      if (error) return;
      try {
        progress(p.done, p.total);
      } catch (nb::python_error& e) {
        error.emplace(e);
        stop.store(true);
      }
    };
  long long missing = 0;
  {
    SigintFlag sigint(stop, catch_sigint);
    nb::gil_scoped_release release;
    // Workers are forked processes: the parent measures the FFT choice in a child too.
    c.fft = resolve_fft(c, scenes.front(), jobs == 1);
    const TrialStore folder(dir);
    folder.create();
    write_file_durable(dir / "campaign.toml", write_campaign_toml(c));
    const TrialStore store(dir, campaign_identity(c));
    missing = run_campaign_tasks(c, points, store, ro);
    if (missing == 0 && !stop.load())
      write_tables(dir, c, points, store, shard_tasks(task_count(c, points.size()), Shard{}));
  }
  if (error) throw nb::python_error(*error);
  if (missing > 0 || stop.load())
    throw Interrupted("semta: interrupted; every finished trial is recorded in " + dir.string() +
                      " (semta campaign --resume " + dir.string() + " continues it)");
  return dir.string();
}

}  // namespace

void bind_campaign(nb::module_& m) {
  m.def("run_campaign", &run_campaign, nb::arg("text"), nb::arg("source"), nb::arg("base_dir"), nb::arg("out"),
        nb::arg("jobs"), nb::arg("batch"), nb::arg("progress").none(), nb::arg("catch_sigint"),
        "runs a campaign into a campaign directory; its path");
}

}  // namespace semta::python
