#pragma once
// The uploads of one short real run, made once per test process: `semta run`
// (default scene, 1 s, seed 3) with --post to a port where nothing listens,
// so every unit's upload stays in the run's spool, where the tests read it.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "server/post_client.hpp"
#include "support/cli.hpp"

namespace semta::test {

struct SpooledRun {
  std::filesystem::path out, run_dir;
  std::string run;                            // the server's name for it
  std::map<int, server::UploadFiles> units;  // the spooled uploads
  CliResult cli;                              // what semta run printed
};

inline const SpooledRun& spooled_run() {
  static const SpooledRun r = [] {
    SpooledRun s;
    s.out = fresh_temp_dir("spooled");
    s.cli = run_cli("run --out " + s.out.string() +
                    " --set multi.simulation_time=1 --set simulation.timestampfile=false"
                    " --set simulation.filename=spooled --seed 3 --post http://127.0.0.1:1");
    if (s.cli.status != 0) throw std::runtime_error("semta run failed: " + s.cli.err);
    s.run_dir = s.out / "spooled";
    for (const auto& e : server::Spool(s.run_dir).pending()) {
      std::ifstream in(e);
      const auto j = nlohmann::json::parse(in);
      s.run = j.at("run");
      s.units[j.at("unit").get<int>()] = j.at("files").get<server::UploadFiles>();
    }
    return s;
  }();
  return r;
}

}  // namespace semta::test
