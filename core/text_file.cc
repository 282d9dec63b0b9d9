#include "core/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/check.h"
#include "core/memory_budget.h"

namespace volohm::core {
namespace {

// Closes the descriptor on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string ReadTextFile(const std::string& path, const std::string& what) {
  // Non-blocking, so that a FIFO without a writer reads as empty instead of
  // waiting forever.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  VOLOHM_THROW_UNLESS(fd.get() >= 0, path << ": cannot open the " << what
                                          << " (" << std::strerror(errno)
                                          << "); expected a readable file");
  struct stat facts {};
  VOLOHM_THROW_UNLESS(::fstat(fd.get(), &facts) == 0,
                      path << ": cannot stat the " << what << " ("
                           << std::strerror(errno) << ")");
  VOLOHM_THROW_UNLESS(
      !S_ISDIR(facts.st_mode),
      path << ": the " << what << " is a directory; expected a file");
  const bool regular = S_ISREG(facts.st_mode);
  const double most =
      static_cast<double>(regular ? kMaxInputBytes : kMaxStreamBytes);
  const auto too_large = [&](double bytes) {
    VOLOHM_THROW_UNLESS(
        bytes <= most,
        path << ": the " << what << " is " << (regular ? "" : "more than ")
             << FormatBytes(bytes) << ", more than the " << FormatBytes(most)
             << " " << (regular ? "an input file" : "a stream (device or pipe)")
             << " may hold");
    RequireMemory(bytes, path);
  };
  if (regular) too_large(static_cast<double>(facts.st_size));
  const double limit = std::min(most, MemoryCapBytes());
  ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);

  std::string bytes;
  if (regular) bytes.reserve(static_cast<size_t>(facts.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    VOLOHM_THROW_UNLESS(n >= 0, path << ": cannot read the " << what << " ("
                                     << std::strerror(errno) << ")");
    if (n == 0) break;
    bytes.append(buffer, static_cast<size_t>(n));
    if (static_cast<double>(bytes.size()) > limit) too_large(bytes.size());
  }
  return bytes;
}

}  // namespace volohm::core
