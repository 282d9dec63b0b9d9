#include "core/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>

namespace volohm::core {

double ProgressLineInterval() {
  if (const char* text = std::getenv("VOLOHM_PROGRESS_SECONDS")) {
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (end != text && *end == '\0' && std::isfinite(seconds) && seconds > 0) {
      return seconds;
    }
  }
  return 10.0;
}

Progress::Progress(std::string label, long total, bool enabled)
    : Progress(std::move(label), total, enabled, stderr,
               ::isatty(STDERR_FILENO) == 1, ProgressLineInterval()) {}

Progress::Progress(std::string label, long total, bool enabled, std::FILE* out,
                   bool terminal, double interval_seconds)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      shown_(enabled),
      terminal_(terminal),
      interval_(terminal ? 0.1 : interval_seconds),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  // A run that failed before its first tick leaves no line; off a terminal,
  // a run shorter than one interval leaves none either.
  if (shown_ && done_.load() > 0 && (terminal_ || drawn_)) {
    Draw(done_.load(), true);
  }
}

void Progress::Tick(long count) {
  const long done = done_.fetch_add(count) + count;
  if (!shown_) return;
  const long long interval =
      std::chrono::duration_cast<std::chrono::nanoseconds>(interval_).count();
  const auto since_start = [&] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now() - start_)
        .count();
  };
  const bool last = terminal_ && done >= total_;
  if (!last && since_start() - last_draw_ns_.load() < interval) return;
  std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  // Another thread may have drawn meanwhile.
  const long long now = since_start();
  if (!last && now - last_draw_ns_.load() < interval) return;
  last_draw_ns_.store(now);
  Draw(done_.load(), false);
}

std::string Progress::Duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

void Progress::Draw(long done, bool final) {
  drawn_ = true;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  const double fraction =
      total_ > 0 ? std::min(1.0, static_cast<double>(done) / total_) : 1.0;
  const std::string eta =
      final || fraction >= 1
          ? "done"
          : (done > 0 ? "ETA " + Duration(seconds * (1 - fraction) / fraction)
                      : "ETA -");
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(out_, "\r%s [%.*s%*s] %ld/%ld  %s  %s   %s", label_.c_str(),
                 filled, "##############################", kWidth - filled, "",
                 done, total_, Duration(seconds).c_str(), eta.c_str(),
                 final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s: %ld/%ld (%.0f%%), %s elapsed, %s\n", label_.c_str(),
                 done, total_, 100 * fraction, Duration(seconds).c_str(),
                 eta.c_str());
  }
  std::fflush(out_);
}

}  // namespace volohm::core
