#include "apps/tune_report.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/version.h"

namespace volohm::apps {
namespace {

using tune::TraceFit;

constexpr int kSampleTraces = 6;  // traces drawn in each decay-fit plot

void WriteFitsCsv(const std::string& dir, const tune::TuneOutcome& o) {
  core::CsvTable t({"source", "agent", "curve", "start", "fitted", "n", "y0",
                    "y0_se", "y_inf", "y_inf_se", "kappa", "kappa_se",
                    "kappa_ci_low", "kappa_ci_high", "r2", "outliers",
                    "identifiable", "note"});
  for (const TraceFit& f : o.analysis.fits) {
    const auto& d = f.fit;
    const auto num = [&](double v) {
      return f.fitted ? core::FormatDouble(v) : std::string("nan");
    };
    t.AddRow({f.source, f.agent, f.curve, std::to_string(f.start),
              f.fitted ? "1" : "0", std::to_string(f.fitted ? d.n : 0),
              num(d.y0.value), num(d.y0.std_error), num(d.y_inf.value),
              num(d.y_inf.std_error), num(d.kappa.value),
              num(d.kappa.std_error), num(d.kappa.ci.low), num(d.kappa.ci.high),
              num(d.r2), std::to_string(f.fitted ? d.outliers : 0),
              f.fitted && d.identifiable ? "1" : "0",
              f.fitted ? d.note : f.skipped});
  }
  t.WriteAtomically(dir + "/fits.csv");
}

// surface.dat: index 0 the group means with their standard errors, index 1
// the fitted curve, index 2 the fine grid's means (when it ran).
bool PlotSurface(const std::string& dir, const tune::TuneOutcome& o) {
  const tune::SurfaceFit& s = o.analysis.surface;
  std::ostringstream dat;
  dat << "# rate mean se censored\n";
  for (const auto& g : s.groups) {
    dat << g.x << " " << g.mean << " " << (g.n > 1 ? g.sd / std::sqrt(g.n) : 0)
        << " " << g.censored << "\n";
  }
  dat << "\n\n# rate fitted\n";
  const double lo = s.groups.front().x, hi = s.groups.back().x;
  for (int i = 0; i <= 200; ++i) {
    const double x = lo * std::pow(hi / lo, i / 200.0);
    dat << x << " " << s.Predict(x) << "\n";
  }
  dat << "\n\n# rate fine-grid mean\n";
  for (const auto& g : o.grid_search.groups)
    dat << g.x << " " << g.mean << "\n";
  if (o.grid_search.groups.empty()) dat << "nan nan\n";
  core::WriteFileAtomically(dir + "/surface.dat", dat.str());

  std::ostringstream gp;
  gp << "set title 'Recovery cost against the decay rate ("
     << tune::SurfaceModelName(s.model) << ", R^2 = " << s.r2
     << ")'\nset xlabel '" << tune::DecayRateName(o.data.decay)
     << "'\nset ylabel 'post-event episodes to recovery'\nset logscale x\n"
     << "set grid\nset key top center\n"
     << "set arrow from " << s.optimum << ", graph 0 to " << s.optimum
     << ", graph 1 nohead lc 'dark-green' lw 2\n"
     << "set arrow from " << o.default_rate << ", graph 0 to " << o.default_rate
     << ", graph 1 nohead dt 2 lc 'gray' lw 2\n";
  if (s.interior) {
    gp << "set object 1 rect from " << s.optimum_ci.low << ", graph 0 to "
       << s.optimum_ci.high
       << ", graph 1 fc rgb '#cceecc' fs solid 0.5 noborder behind\n";
  }
  gp << "plot 'surface.dat' index 0 using 1:2:3 with yerrorbars pt 7 lc 1 "
        "title 'mean +- SE per rate', "
     << "'surface.dat' index 1 using 1:2 with lines lw 2 lc 2 title 'fitted "
        "model', "
     << "'surface.dat' index 2 using 1:2 with points pt 6 lc 3 title "
        "'exhaustive grid', "
     << "NaN with lines lc 'dark-green' lw 2 title 'optimum"
     << (s.interior ? " and 95% CI" : " (range edge)") << "', "
     << "NaN with lines dt 2 lc 'gray' lw 2 title 'default'\n";
  return core::RenderGnuplot(dir, "surface", gp.str());
}

// Traces of 0/1 returns: up to kSampleTraces of them, as the success rate
// over the last kSuccessWindow episodes, with nothing fitted.
bool PlotSuccessRates(const std::string& dir,
                      const std::vector<const TraceFit*>& traces) {
  std::vector<const TraceFit*> shown;
  const size_t n = std::min<size_t>(kSampleTraces, traces.size());
  for (size_t i = 0; i < n; ++i) shown.push_back(traces[i * traces.size() / n]);
  std::ostringstream dat;
  for (const TraceFit* f : shown) {
    dat << "# " << f->source << "\n";
    for (size_t i = 0; i < f->y.size(); ++i) dat << i << " " << f->y[i] << "\n";
    dat << "\n\n";
  }
  core::WriteFileAtomically(dir + "/return_fits.dat", dat.str());
  std::ostringstream gp;
  gp << "set title 'Success after the event: " << shown.size() << " of "
     << traces.size() << " traces (returns are 0 or 1, so none is fitted)'\n"
     << "set xlabel 'episodes since the event'\nset ylabel 'success rate over "
        "the last "
     << tune::kSuccessWindow
     << " episodes'\nset yrange [-0.05:1.05]\nset grid\nset key outside "
        "right\nplot ";
  for (size_t k = 0; k < shown.size(); ++k) {
    gp << (k ? ", " : "") << "'return_fits.dat' index " << k
       << " using 1:2 with steps lw 2 lc " << k + 1 << " title '"
       << shown[k]->agent << " " << k + 1 << "'";
  }
  gp << "\n";
  return core::RenderGnuplot(dir, "return_fits", gp.str());
}

// `curve`'s fits: up to kSampleTraces identifiable ones of the tuned agent
// (spread over the list), their points and fitted curves.
bool PlotFits(const std::string& dir, const tune::TuneOutcome& o,
              const std::string& curve) {
  std::vector<const TraceFit*> pool, binary;
  for (const TraceFit& f : o.analysis.fits) {
    if (f.curve != curve) continue;
    if (f.fitted && f.fit.identifiable) pool.push_back(&f);
    if (f.binary && f.agent == o.data.agent) binary.push_back(&f);
  }
  if (pool.empty() && !binary.empty()) return PlotSuccessRates(dir, binary);
  if (pool.empty()) return false;
  std::vector<const TraceFit*> shown;
  for (int i = 0; i < kSampleTraces && i < static_cast<int>(pool.size()); ++i) {
    shown.push_back(
        pool[i * pool.size() / std::min<size_t>(kSampleTraces, pool.size())]);
  }
  std::ostringstream dat;
  for (size_t k = 0; k < shown.size(); ++k) {
    dat << "# " << shown[k]->source << "\n";
    for (size_t i = 0; i < shown[k]->y.size(); ++i) {
      dat << i << " " << shown[k]->y[i] << " " << shown[k]->fit.Predict(i)
          << "\n";
    }
    dat << "\n\n";
  }
  const std::string name = curve + "_fits";
  core::WriteFileAtomically(dir + "/" + name + ".dat", dat.str());
  std::ostringstream gp;
  gp << "set title '" << (curve == "entropy" ? "Policy entropy" : "Return")
     << " after the event: " << shown.size() << " of " << pool.size()
     << " identifiable traces and their fits'\n"
     << "set xlabel 'episodes since "
     << (curve == "entropy" ? "the entropy peak" : "the event") << "'\n"
     << "set ylabel '" << (curve == "entropy" ? "H(A|S), bits" : "return")
     << "'\nset grid\nset key outside right\nplot ";
  for (size_t k = 0; k < shown.size(); ++k) {
    gp << (k ? ", " : "") << "'" << name << ".dat' index " << k
       << " using 1:2 with points pt 7 ps 0.5 lc " << k + 1 << " title '"
       << shown[k]->agent << " " << k + 1 << " (kappa "
       << core::FormatDouble(std::round(shown[k]->fit.kappa.value * 1e4) / 1e4)
       << ")', '" << name << ".dat' index " << k
       << " using 1:3 with lines lw 2 lc " << k + 1 << " notitle";
  }
  gp << "\n";
  return core::RenderGnuplot(dir, name, gp.str());
}

}  // namespace

std::vector<std::string> WriteTuneOutputs(const std::string& dir,
                                          const tune::TuneOutcome& outcome,
                                          TunedConfig tuned) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  if (tuned == TunedConfig::kWrite) {
    core::WriteJsonAtomically(dir + "/tuned.json",
                              tune::TunedConfigJson(outcome));
    written.push_back("tuned.json");
  }
  core::WriteJsonAtomically(dir + "/summary.json",
                            tune::TuneSummaryToJson(outcome));
  written.push_back("summary.json");
  WriteFitsCsv(dir, outcome);
  written.push_back("fits.csv");
  std::ostringstream md;
  md << "# volohm tune\n\nversion " << core::Version() << "\n\n```\n"
     << tune::FormatTuneReport(outcome) << "```\n\n";
  if (tuned == TunedConfig::kWrite) {
    md << "`tuned.json` (for `volohm replicate`, `navigate` or `compare "
          "--config`)"
       << (outcome.recommended ? "" : ", written though not recommended")
       << ":\n\n```json\n"
       << tune::TunedConfigJson(outcome).dump(2) << "\n```\n\n";
  } else {
    md << "No `tuned.json`: " << outcome.caveat << ".\n\n";
  }
  std::vector<std::string> plots;
  if (PlotSurface(dir, outcome)) {
    plots.push_back(
        "`surface.png` (the data, the fitted model, the optimum "
        "and its interval, the default)");
    written.push_back("surface.png");
  }
  if (PlotFits(dir, outcome, "entropy")) {
    plots.push_back("`entropy_fits.png` (sample traces and their decay fits)");
    written.push_back("entropy_fits.png");
  }
  if (PlotFits(dir, outcome, "return")) {
    plots.push_back(
        "`return_fits.png` (sample traces and their decay fits, or their "
        "success rate when the returns are 0 or 1)");
    written.push_back("return_fits.png");
  }
  md << "Plots: ";
  for (size_t i = 0; i < plots.size(); ++i) md << (i ? ", " : "") << plots[i];
  if (plots.empty()) {
    md << "none rendered (gnuplot is not installed; the `*.gp` scripts and "
          "their data are here)";
  }
  md << ". Every fit is in `fits.csv` and `summary.json`.\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");
  return written;
}

}  // namespace volohm::apps
