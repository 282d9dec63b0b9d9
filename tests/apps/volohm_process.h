// Runs the volohm binary for end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace volohm::testing {

struct CommandRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs `volohm <args>` through the shell and waits for it.
inline CommandRun Volohm(const std::string& args) {
  const std::string command = std::string(VOLOHM_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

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
