#include "core/data_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace volohm::core {
namespace {

namespace fs = std::filesystem;

// The directory of the running binary, or empty when /proc cannot say.
fs::path BinaryDirectory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

}  // namespace

std::string DefaultDataDir() {
  if (const char* env = std::getenv("VOLOHM_DATA_DIR"); env && *env) {
    return env;
  }
  std::vector<fs::path> candidates;
  const fs::path bin = BinaryDirectory();
  if (!bin.empty())
    candidates.push_back(bin / ".." / "share" / "volohm" / "data");
  candidates.push_back(VOLOHM_SOURCE_DATA_DIR);
  for (const fs::path& dir : candidates) {
    std::error_code error;
    if (fs::is_directory(dir, error)) return dir.lexically_normal().string();
  }
  return "../shared/data";
}

}  // namespace volohm::core
