// Scratch paths for tests that write files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace volohm::testing {

// A path in the temporary directory, "volohm_<prefix>_<pid>_<name>", with
// nothing left there from an earlier run (the pid keeps ctest -j processes
// apart).
inline std::string FreshTempPath(const std::string& prefix,
                                 const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("volohm_" + prefix + "_" + std::to_string(getpid()) + "_" + name))
          .string();
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace volohm::testing
