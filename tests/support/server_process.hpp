#pragma once
// A `semta serve` process for the server tests: started on 127.0.0.1 with
// port 0 (the kernel picks a free one; the first line it prints says which),
// stopped with SIGTERM, or killed with SIGKILL to test crash recovery.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace semta::test {

class ServerProcess {
 public:
  explicit ServerProcess(const std::filesystem::path& data, const std::vector<std::string>& extra = {}) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fd[1], STDOUT_FILENO);
      close(fd[0]);
      close(fd[1]);
      std::vector<std::string> args = {kSemtaBinary, "serve", "--listen", "127.0.0.1:0", "--data", data.string()};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(kSemtaBinary, argv.data());
      _exit(127);
    }
    close(fd[1]);
    // "semta serve: http://127.0.0.1:<port>/ (...)"
    FILE* f = fdopen(fd[0], "r");
    char line[512] = {0};
    if (!f || !fgets(line, sizeof line, f)) throw std::runtime_error("semta serve printed nothing");
    fclose(f);
    const std::string s(line);
    const auto colon = s.find(':', s.find("127.0.0.1"));
    if (colon == std::string::npos) throw std::runtime_error("semta serve: unexpected first line: " + s);
    port_ = std::stoi(s.substr(colon + 1));
  }
  ~ServerProcess() { stop(SIGTERM); }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int port() const { return port_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_); }

  // Returns the exit status (128 + signal when killed).
  int stop(int signal) {
    if (pid_ <= 0) return status_;
    kill(pid_, signal);
    int raw = 0;
    waitpid(pid_, &raw, 0);
    pid_ = -1;
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  int status_ = -1;
};

}  // namespace semta::test
