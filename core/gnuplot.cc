#include "core/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/check.h"

namespace volohm::core {
namespace {

// The gnuplot executable on PATH, or "" when there is none.
std::string FindGnuplot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

const std::string& Gnuplot() {
  static const auto* gnuplot = new std::string(FindGnuplot());
  return *gnuplot;
}

// Runs `program script` with `dir` as its working directory, standard input
// and error on /dev/null, and returns what it wrote to standard output, or
// nothing when it could not run or exited with a status other than 0. No
// shell: the paths are arguments, never code.
std::optional<std::string> OutputOf(const std::string& program,
                                    const std::string& script,
                                    const std::filesystem::path& dir) {
  // Everything the child needs is built before the fork: between fork and
  // exec it calls only async-signal-safe functions.
  const std::string directory = dir.string();
  std::vector<char*> argv = {const_cast<char*>(program.c_str()),
                             const_cast<char*>(script.c_str()), nullptr};
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return std::nullopt;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    if (::chdir(directory.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::dup2(pipe_fds[1], STDOUT_FILENO);  // dup2 clears O_CLOEXEC
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  std::string output;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    output.append(buffer, static_cast<size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return std::nullopt;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return output;
}

// Whether `bytes` are a whole PNG: its signature first, its IEND chunk last.
bool IsWholePng(const std::string& bytes) {
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() > kSignature.size() + kEnd.size() &&
         bytes.compare(0, kSignature.size(), kSignature) == 0 &&
         bytes.compare(bytes.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
}

}  // namespace

bool GnuplotAvailable() { return !Gnuplot().empty(); }

bool RenderGnuplot(const std::string& dir, const std::string& name,
                   const std::string& body, int width, int height) {
  const std::string png = name + ".png";
  const std::string terminal =
      "set terminal pngcairo size " + std::to_string(width) + "," +
      std::to_string(height) + " font 'DejaVu Sans,10'\n";
  const auto script = [&](const std::string& output) {
    return terminal + "set output '" + output + "'\n" + body + "\nset output\n";
  };
  // The saved script renders NAME.png, for a user who runs it later.
  WriteFileAtomically(dir + "/" + name + ".gp", script(png));
  if (!GnuplotAvailable()) return false;
  // gnuplot draws to its standard output (it would follow a link planted at
  // any file name it was given); the PNG, checked whole, then goes through
  // the one checked writer. The script it runs is a temporary of this
  // process, created exclusively.
  const std::filesystem::path directory(dir);
  const std::string render_script =
      name + ".gp.tmp." + std::to_string(::getpid());
  WriteFileAtomically((directory / render_script).string(),
                      terminal + "set output\n" + body + "\nset output\n");
  const std::optional<std::string> png_bytes =
      OutputOf(Gnuplot(), render_script, directory);
  std::error_code error;
  std::filesystem::remove(directory / render_script, error);
  if (!png_bytes || !IsWholePng(*png_bytes)) return false;
  WriteFileAtomically((directory / png).string(), *png_bytes);
  return true;
}

std::vector<std::string> RenderGnuplots(const std::string& dir,
                                        const std::vector<GnuplotPlot>& plots) {
  for (size_t i = 0; i < plots.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      // Each render's temporaries are named after its plot.
      VOLOHM_DEMAND(plots[i].name != plots[j].name);
    }
  }
  std::vector<std::future<bool>> rendering;
  for (const GnuplotPlot& plot : plots) {
    rendering.push_back(std::async(std::launch::async, [&dir, &plot] {
      return RenderGnuplot(dir, plot.name, plot.body, plot.width, plot.height);
    }));
  }
  // Every future is waited for before any exception leaves (a future from
  // std::async waits in its destructor too, but not in this order).
  std::vector<std::string> rendered;
  std::exception_ptr failure;
  for (size_t i = 0; i < plots.size(); ++i) {
    try {
      if (rendering[i].get()) rendered.push_back(plots[i].name + ".png");
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return rendered;
}

}  // namespace volohm::core
