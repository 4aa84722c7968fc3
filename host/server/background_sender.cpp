#include "server/background_sender.hpp"

namespace semta::server {

BackgroundSender::BackgroundSender(PostClient client, std::ostream& log)
    : client_(std::move(client)), log_(log), thread_([this] { loop(); }) {}

BackgroundSender::~BackgroundSender() { finish(); }

void BackgroundSender::push(const std::filesystem::path& entry) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(entry);
  }
  cv_.notify_one();
}

void BackgroundSender::loop() {
  for (;;) {
    std::filesystem::path entry;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      entry = queue_.front();
      queue_.pop_front();
    }
    const auto outcome = send_spooled(entry, client_, log_);
    std::lock_guard lock(mutex_);
    count(report_, outcome);
  }
}

FlushReport BackgroundSender::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  return report_;
}

}  // namespace semta::server
