#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace volohm::core {

Progress::Progress(std::string label, long total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      shown_(enabled && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  // A run that failed before its first tick leaves no line.
  if (shown_ && done_.load() > 0) Draw(done_.load(), true);
}

void Progress::Tick(long count) {
  const long done = done_.fetch_add(count) + count;
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100))
    return;
  std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  last_draw_ = now;
  Draw(done, false);
}

void Progress::Draw(long done, bool final) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld  %.1fs%s", label_.c_str(),
               filled, "##############################", kWidth - filled, "",
               done, total_, seconds, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace volohm::core
