// Progress of a long run on stderr. On a terminal: a bar with done/total,
// the elapsed time and an ETA, redrawn at most ten times a second. Anywhere
// else (a scheduler's log, a file): one line every `interval` seconds, and a
// last one at the end if any was written, so that logs show progress too.
// `enabled` false (for --quiet) silences both. Tick() is safe to call from
// several threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace volohm::core {

// Seconds between progress lines off a terminal: $VOLOHM_PROGRESS_SECONDS
// when it is a number > 0, else 10.
double ProgressLineInterval();

class Progress {
 public:
  Progress(std::string label, long total, bool enabled);
  // Where to draw, and how: tests use it with a file.
  Progress(std::string label, long total, bool enabled, std::FILE* out,
           bool terminal, double interval_seconds);
  ~Progress();

  void Tick(long count = 1);

  // "1m05s", "42s", "1h02m": a duration as the progress line prints it.
  static std::string Duration(double seconds);

 private:
  void Draw(long done, bool final);

  const std::string label_;
  const long total_;
  std::FILE* const out_;
  const bool shown_;
  const bool terminal_;
  const std::chrono::duration<double> interval_;
  std::atomic<long> done_{0};
  std::mutex draw_mutex_;
  std::chrono::steady_clock::time_point start_;
  // Nanoseconds from start_ to the last drawing: read by every Tick, written
  // under draw_mutex_.
  std::atomic<long long> last_draw_ns_{0};
  bool drawn_ = false;  // under draw_mutex_ (and in the destructor)
};

}  // namespace volohm::core
