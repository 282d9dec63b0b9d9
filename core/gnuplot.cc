#include "core/gnuplot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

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
  const std::string script =
      "set terminal pngcairo size " + std::to_string(width) + "," +
      std::to_string(height) + " font 'DejaVu Sans,10'\nset output '" + png +
      ".tmp'\n" + body + "\nset output\n";
  WriteFileAtomically(dir + "/" + name + ".gp", script);
  if (!GnuplotAvailable()) return false;
  const std::filesystem::path directory(dir);
  const std::string command = "cd \"" + directory.string() +
                              "\" && gnuplot \"" + name +
                              ".gp\" >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0) return false;
  std::error_code error;
  std::filesystem::rename(directory / (png + ".tmp"), directory / png, error);
  return !error;
}

}  // namespace volohm::core
