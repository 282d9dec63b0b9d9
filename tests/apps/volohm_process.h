// Runs the volohm binary for end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

#include "tests/temp_path.h"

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

}  // namespace volohm::testing
