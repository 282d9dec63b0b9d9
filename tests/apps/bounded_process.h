// Runs the volohm binary under a time limit, and reports how it ended: its
// exit code or signal, whether it was killed for taking too long, its peak
// resident memory, and what it printed. For the adversarial tests, where a
// hang or a crash is the failure being looked for.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "tests/temp_path.h"

namespace volohm::testing {

struct BoundedRun {
  int exit_code = -1;      // -1 unless it exited
  int signal = 0;          // the signal that ended it, if one did
  bool timed_out = false;  // killed at the time limit
  long peak_rss_kib = 0;
  std::string output;  // stdout and stderr together
};

// Runs `sh -c "cd CWD && exec volohm ARGS"` (ARGS through the shell, so
// quoting works as typed) with `env` ("NAME=value ..." or "") before it.
inline BoundedRun VolohmBounded(const std::string& args, double seconds,
                                const std::string& env = "",
                                const std::string& cwd = ".") {
  const std::string log = FreshTempPath("bounded", "output.txt");
  const std::string script =
      "cd '" + cwd + "' && " + env + (env.empty() ? "" : " ") + "exec " +
      VOLOHM_BINARY + " " + args + " >'" + log + "' 2>&1";
  const pid_t pid = ::fork();
  BoundedRun run;
  if (pid < 0) {
    run.output = "fork failed";
    return run;
  }
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  struct rusage usage {};
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      run.output = "wait4 failed";
      return run;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      run.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status) && !run.timed_out) run.signal = WTERMSIG(status);
  run.peak_rss_kib = usage.ru_maxrss;
  std::ifstream in(log);
  run.output.assign(std::istreambuf_iterator<char>(in), {});
  std::remove(log.c_str());
  return run;
}

}  // namespace volohm::testing
