#include "core/gnuplot.h"

#include <stdio.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"

namespace volohm::core {

bool GnuplotAvailable() {
  static const bool available =
      std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return available;
}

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
  const std::string temporary = png + ".tmp." + std::to_string(::getpid());
  const std::filesystem::path directory(dir);
  const std::string command =
      "cd \"" + directory.string() + "\" && gnuplot >/dev/null 2>&1";
  std::FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) return false;
  const std::string text = script(temporary);
  const bool written =
      std::fwrite(text.data(), 1, text.size(), pipe) == text.size();
  const int status = ::pclose(pipe);
  std::error_code error;
  if (!written || status != 0) {
    std::filesystem::remove(directory / temporary, error);
    return false;
  }
  std::filesystem::rename(directory / temporary, directory / png, error);
  return !error;
}

}  // namespace volohm::core
