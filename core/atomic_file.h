// Crash-safe file output: contents go to a temporary file beside the target,
// which is then renamed over it, so a reader never sees a half-written file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace volohm::core {

// Writes `contents` to `path` atomically: to a new temporary beside it
// (created exclusively, never through a link planted under its name), every
// write, the flush, fsync and close checked, then renamed over `path`, and
// the directory synced (where it can be) so that the rename survives a power
// cut.
// Throws std::runtime_error naming the path on failure (a full disk
// included), leaving `path` as it was.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// The same, piece by piece, for outputs too large to hold: Write appends to
// the temporary, Commit checks, syncs and renames it over `path`. Destroyed
// without a Commit (an exception on the way), the temporary is removed and
// `path` is left as it was. Throws std::runtime_error naming the path.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::string& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void Write(std::string_view text);
  void Commit();

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* file_ = nullptr;
  bool written_ = true;  // every Write so far went through
  int write_errno_ = 0;  // why the first that did not failed
};

// Creates `dir` and its parents if needed. Throws InputError naming the path on
// failure.
void EnsureDirectory(const std::string& dir);

}  // namespace volohm::core
