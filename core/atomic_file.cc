#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/check.h"

namespace volohm::core {

namespace {

// Creates a temporary beside `path` that did not exist before (O_EXCL, and
// O_NOFOLLOW: a link planted under the name is refused, never followed).
std::FILE* CreateTemporary(const std::string& path, std::string& temporary) {
  const std::string stem = path + ".tmp." + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary = stem + std::to_string(attempt);
    const int fd =
        ::open(temporary.c_str(),
               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0) {
      std::FILE* file = ::fdopen(fd, "wb");
      if (file == nullptr) ::close(fd);
      return file;
    }
    if (errno != EEXIST) break;
  }
  throw std::runtime_error(
      path + ": cannot create a temporary beside it: " + std::strerror(errno));
}

// Makes the rename itself durable: fsync of the directory that holds `path`.
// Best effort: the file is already whole under its name, and a directory
// that cannot be opened (write-only) or synced (some file systems) leaves
// only the rename's durability to the file system.
void SyncDirectoryOf(const std::string& path) {
  const std::filesystem::path parent =
      std::filesystem::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path) {
  file_ = CreateTemporary(path, temporary_);
  if (file_ == nullptr) {
    std::remove(temporary_.c_str());
    throw std::runtime_error(
        path + ": cannot open for writing: " + std::strerror(errno));
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_ == nullptr) return;  // committed
  std::fclose(file_);
  std::remove(temporary_.c_str());
}

void AtomicFileWriter::Write(std::string_view text) {
  VOLOHM_DEMAND(file_ != nullptr && "no Write after Commit");
  if (written_ &&
      std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    written_ = false;
    write_errno_ = errno;
  }
}

void AtomicFileWriter::Commit() {
  VOLOHM_DEMAND(file_ != nullptr && "Commit once");
  const bool flushed =
      written_ && std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    const std::string reason = std::strerror(written_ ? errno : write_errno_);
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": write failed: " + reason);
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ +
                             ": cannot rename the temporary file: " + reason);
  }
  SyncDirectoryOf(path_);
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFileWriter file(path);
  file.Write(contents);
  file.Commit();
}

void EnsureDirectory(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  VOLOHM_THROW_UNLESS(!error && std::filesystem::is_directory(dir),
                      dir << ": cannot create the output directory"
                          << (error ? ": " + error.message() : std::string()));
}

}  // namespace volohm::core
