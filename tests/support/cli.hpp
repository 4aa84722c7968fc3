#pragma once
// Runs the `semta` program as a user would and captures what it prints.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/device.hpp"
#include "support/paths.hpp"

namespace semta::test {

struct CliResult {
  int status = -1;  // exit status
  std::string out;
  std::string err;
  int err_lines() const {
    int n = 0;
    for (char c : err) n += c == '\n';
    return n;
  }
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `args` is appended to the program path as a shell command line.
inline CliResult run_cli(const std::string& args, const std::string& env = "") {
  const auto dir = fresh_temp_dir("cli");
  const auto out = dir / "out.txt", err = dir / "err.txt";
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(semta::test::kSemtaBinary) + " " + args + " >" +
                          out.string() + " 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace semta::test
