#pragma once
// Sends spooled uploads one after another on its own thread, so the engine
// goes on with the next unit while the last one is in flight (and while a
// retry waits).
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <thread>

#include "server/post_client.hpp"

namespace semta::server {

class BackgroundSender {
 public:
  BackgroundSender(PostClient client, std::ostream& log);
  ~BackgroundSender();  // finish()es

  void push(const std::filesystem::path& spool_entry);
  // Waits until everything pushed was tried; what was not delivered stays spooled.
  FlushReport finish();

 private:
  void loop();

  PostClient client_;
  std::ostream& log_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::filesystem::path> queue_;
  bool closing_ = false;
  FlushReport report_;
  std::thread thread_;
};

}  // namespace semta::server
