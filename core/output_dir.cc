#include "core/output_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/check.h"

namespace volohm::core {
namespace {

namespace fs = std::filesystem;

// The PID a lock file names, or "unknown" while its holder is still writing it.
std::string HolderOf(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::string(text, static_cast<size_t>(n)) : "unknown";
}

bool SameFile(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

OutputDir::OutputDir(const std::string& dir,
                     const std::vector<std::string>& inputs,
                     EarlierResults earlier)
    : dir_(dir), lock_path_(dir + "/.volohm.lock") {
  std::error_code error;
  for (const std::string& input : inputs) {
    VOLOHM_THROW_UNLESS(!fs::equivalent(dir, input, error),
                        "--out " << dir << " is also an input of this run ("
                                 << input
                                 << "); its files would be overwritten. "
                                    "Expected another directory");
  }
  VOLOHM_THROW_UNLESS(!fs::exists(dir, error) || fs::is_directory(dir, error),
                      "--out " << dir
                               << " exists and is not a directory; expected "
                                  "a directory (it is created if missing)");
  for (const char* results : {"summary.json", "runs.jsonl"}) {
    const std::string path = dir + "/" + results;
    VOLOHM_THROW_UNLESS(
        earlier == EarlierResults::kOverwrite || !fs::exists(path, error),
        "--out " << dir << " holds an earlier run's results (" << path
                 << "); pass --force to write over them, or "
                    "choose another --out");
  }
  // The highest directory this claim creates: a refused run removes up to
  // it, and no further.
  fs::path missing = fs::absolute(dir, error).lexically_normal();
  while (!missing.empty() && missing.has_parent_path() &&
         !fs::exists(missing.parent_path(), error) &&
         missing.parent_path() != missing) {
    missing = missing.parent_path();
  }
  if (!fs::exists(missing, error)) top_created_ = missing.string();
  created_ = fs::create_directories(dir, error);
  VOLOHM_THROW_UNLESS(!error && fs::is_directory(dir),
                      "--out " << dir << ": cannot create the directory"
                               << (error ? " (" + error.message() + ")" : ""));
  // Lock, then make sure the file locked is still the one at the name: a run
  // that ended meanwhile removes its lock file, and a lock on a removed file
  // would hold nothing.
  for (;;) {
    lock_fd_ = ::open(lock_path_.c_str(),
                      O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) {
      const std::string reason = std::strerror(errno);
      RemoveCreatedIfEmpty();
      VOLOHM_THROW_UNLESS(
          false, "--out " << dir << ": cannot write in it (" << reason << ")");
    }
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string holder = HolderOf(lock_fd_);
      ::close(lock_fd_);
      lock_fd_ = -1;
      VOLOHM_THROW_UNLESS(false, "--out " << dir
                                          << " is in use by another volohm "
                                             "run (PID "
                                          << holder
                                          << "); wait for it to finish, or "
                                             "choose another --out");
    }
    struct stat locked {
    }, named{};
    if (::fstat(lock_fd_, &locked) == 0 &&
        ::stat(lock_path_.c_str(), &named) == 0 && SameFile(locked, named)) {
      break;
    }
    ::close(lock_fd_);
  }
  // Without the PID the lock holds all the same; a second run then names
  // its holder "unknown".
  const std::string pid = std::to_string(::getpid());
  const bool recorded = ::ftruncate(lock_fd_, 0) == 0 &&
                        ::pwrite(lock_fd_, pid.data(), pid.size(), 0) ==
                            static_cast<ssize_t>(pid.size());
  (void)recorded;
}

void OutputDir::RemoveCreatedIfEmpty() const {
  if (!created_ || top_created_.empty()) return;
  std::error_code error;
  fs::path at = fs::absolute(dir_, error).lexically_normal();
  for (;;) {
    if (!fs::is_empty(at, error) || error || !fs::remove(at, error)) return;
    if (at == fs::path(top_created_)) return;
    at = at.parent_path();
  }
}

OutputDir::~OutputDir() {
  // Removed while still locked, so that no other run locks it in between.
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
  RemoveCreatedIfEmpty();
}

}  // namespace volohm::core
