// A progress line on stderr for long runs: shown only when stderr is a terminal
// and not silenced, redrawn at most ten times a second. Tick() is safe to call
// from several threads.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace volohm::core {

class Progress {
 public:
  // `enabled` false (for --quiet) silences it even on a terminal.
  Progress(std::string label, long total, bool enabled);
  ~Progress();

  void Tick(long count = 1);

 private:
  void Draw(long done, bool final);

  const std::string label_;
  const long total_;
  const bool shown_;
  std::atomic<long> done_{0};
  std::mutex draw_mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace volohm::core
