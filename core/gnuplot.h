// Plots rendered by gnuplot when it is installed. The script and its data are
// always written, so a user without gnuplot can render them later with `gnuplot
// NAME.gp`.
#pragma once

#include <string>
#include <vector>

namespace volohm::core {

// True when a `gnuplot` executable is on PATH.
bool GnuplotAvailable();

// Writes `dir`/`name`.gp (a PNG terminal, output `name`.png, then `body`: it
// renders the plot when run later) and, when gnuplot is available, renders it
// from `dir`: gnuplot draws to a pipe, and a whole PNG is written atomically
// to `name`.png. gnuplot runs without a shell (fork and exec, `dir` its
// working directory), so no character of `dir` or `name` is ever run as a
// command. Returns true when `dir`/`name`.png was rendered. Throws
// std::runtime_error naming the file when it cannot be written (a full
// disk).
bool RenderGnuplot(const std::string& dir, const std::string& name,
                   const std::string& body, int width = 900, int height = 540);

// The arguments of one RenderGnuplot.
struct GnuplotPlot {
  std::string name;
  std::string body;
  int width = 900;
  int height = 540;
};

// RenderGnuplot of every plot, side by side: each gnuplot is its own process,
// started before any has finished (a gnuplot spends most of its time starting
// up). The names must differ. Returns the names of the PNGs rendered
// (NAME.png), in the plots' order.
// Throws what RenderGnuplot throws, once every plot has finished.
std::vector<std::string> RenderGnuplots(const std::string& dir,
                                        const std::vector<GnuplotPlot>& plots);

}  // namespace volohm::core
