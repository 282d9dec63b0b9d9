#include "core/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"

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

// Runs `program script` with `dir` as its working directory and its standard
// streams on /dev/null, without a shell: the paths are arguments, never
// code. Returns whether it exited with status 0.
bool RunInDirectory(const std::string& program, const std::string& script,
                    const std::filesystem::path& dir) {
  // Everything the child needs is built before the fork: between fork and
  // exec it calls only async-signal-safe functions.
  const std::string directory = dir.string();
  std::vector<char*> argv = {const_cast<char*>(program.c_str()),
                             const_cast<char*>(script.c_str()), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (::chdir(directory.c_str()) != 0) ::_exit(126);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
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
  // This process renders to a temporary of its own and renames it, so a
  // killed run leaves no half-drawn PNG and two runs never share a file.
  const std::string pid = std::to_string(::getpid());
  const std::string temporary = png + ".tmp." + pid;
  const std::string render_script = name + ".gp.tmp." + pid;
  const std::filesystem::path directory(dir);
  WriteFileAtomically((directory / render_script).string(), script(temporary));
  const bool rendered = RunInDirectory(Gnuplot(), render_script, directory);
  std::error_code error;
  std::filesystem::remove(directory / render_script, error);
  if (!rendered) {
    std::filesystem::remove(directory / temporary, error);
    return false;
  }
  std::filesystem::rename(directory / temporary, directory / png, error);
  return !error;
}

}  // namespace volohm::core
