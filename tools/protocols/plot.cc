#include "tools/protocols/plot.h"

#include "model/core/atomic_file.h"
#include "tools/protocols/child_process.h"

#include <unistd.h>

#include <fstream>
#include <locale>
#include <random>
#include <sstream>
#include <stdexcept>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A private scratch folder, removed on scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "eyehand-plot-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("plot: cannot create a temporary folder");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_panel(std::ostream& script, const Panel& panel, const fs::path& dir, int panel_index) {
  script << "set title " << quoted(panel.title) << "\n";
  script << "set xlabel " << quoted(panel.xlabel) << "\nset ylabel " << quoted(panel.ylabel) << "\n";
  script << (panel.equal_axes ? "set size ratio -1\n" : "set size noratio\n");
  if (panel.xmin != panel.xmax) script << "set xrange [" << panel.xmin << ":" << panel.xmax << "]\n";
  else script << "set autoscale x\n";
  if (panel.ymin != panel.ymax) script << "set yrange [" << panel.ymin << ":" << panel.ymax << "]\n";
  else script << "set autoscale y\n";
  script << "plot ";
  bool first = true;
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const Series& series = panel.series[s];
    if (series.x.size() != series.y.size())
      throw std::invalid_argument("plot: series '" + series.title + "' has " +
                                  std::to_string(series.x.size()) + " x values and " +
                                  std::to_string(series.y.size()) + " y values");
    const fs::path data = dir / ("p" + std::to_string(panel_index) + "_s" + std::to_string(s) + ".dat");
    std::ofstream out(data);
    out.imbue(std::locale::classic());  // gnuplot reads '.' decimals, whatever the host's locale
    out.precision(10);
    const bool bars = !series.y_low.empty() || !series.y_high.empty();
    if (bars && (series.y_low.size() != series.y.size() || series.y_high.size() != series.y.size()))
      throw std::invalid_argument("plot: series '" + series.title + "' has " + std::to_string(series.y.size()) +
                                  " y values but " + std::to_string(series.y_low.size()) + " lower and " +
                                  std::to_string(series.y_high.size()) + " upper bounds");
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      out << series.x[i] << ' ' << series.y[i];
      if (bars) out << ' ' << series.y_low[i] << ' ' << series.y_high[i];
      out << '\n';
    }
    if (series.x.empty()) out << "NaN NaN\n";  // gnuplot refuses an empty file
    out.close();
    if (!out) throw std::runtime_error("plot: cannot write " + data.string());
    if (!first) script << ", ";
    first = false;
    if (bars) script << quoted(data.string()) << " using 1:2:3:4 with yerrorbars pt 7 ps 0.8";
    else script << quoted(data.string()) << " using 1:2 with " << series.style;
    if (!bars && series.style == "points") script << " pt 7 ps 0.4";
    if (!bars && series.style == "boxes") script << " fs solid 0.5";
    if (!series.color.empty()) script << " lc rgb " << quoted(series.color);
    if (series.title.empty()) script << " notitle";  // no empty key entries
    else script << " title " << quoted(series.title);
  }
  if (panel.diagonal) script << (first ? "" : ", ") << "x with lines dt 2 lc rgb \"gray40\" title \"ideal\"";
  if (first && !panel.diagonal) script << "NaN notitle";
  script << "\n";
}

}  // namespace

void save_png(const Figure& figure, const fs::path& png) {
  ScratchDir dir;
  const fs::path script_path = dir.path() / "figure.gp";
  const fs::path staged = dir.path() / "figure.png";
  {
    std::ofstream script(script_path);
    script.imbue(std::locale::classic());
    script << "set terminal pngcairo size " << figure.width_px << "," << figure.height_px
           << " font \"sans,9\"\n";
    script << "set output " << quoted(staged.string()) << "\n";
    // Plain text: names like dx_left must not turn into subscripts.
    // The key sits below each panel, outside the data: inside, an opaque box hid points.
    script << "set termoption noenhanced\nset grid\nset key below box\n";
    const int columns = std::max(1, figure.columns);
    const int rows = (static_cast<int>(figure.panels.size()) + columns - 1) / columns;
    script << "set multiplot layout " << std::max(rows, 1) << "," << columns << " title "
           << quoted(figure.title) << "\n";
    for (std::size_t p = 0; p < figure.panels.size(); ++p)
      write_panel(script, figure.panels[p], dir.path(), static_cast<int>(p));
    script << "unset multiplot\n";
    script.close();
    if (!script) throw std::runtime_error("plot: cannot write " + script_path.string());
  }
  const ChildResult gnuplot = run_program({"gnuplot", script_path.string()});
  if (!gnuplot.succeeded() || !fs::exists(staged))
    throw std::runtime_error("plot: gnuplot failed for " + png.string() + " (" + gnuplot.describe() + ")" +
                             (!gnuplot.started ? " (gnuplot is not installed: see tools/deps.txt)" : "") + ": " +
                             gnuplot.output);
  if (png.has_parent_path()) fs::create_directories(png.parent_path());
  eyehand::copy_file_atomic(staged, png);  // the staging folder may be on another file system
}

Series histogram_series(const std::string& title, const std::vector<double>& values, int bins,
                        double lo, double hi) {
  if (bins <= 0 || !(lo < hi)) throw std::invalid_argument("histogram_series: bad bins or range");
  Series series;
  series.title = title;
  series.style = "boxes";
  std::vector<double> counts(bins, 0.0);
  for (double v : values) {
    if (!(v >= lo && v <= hi)) continue;
    const int bin = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
    counts[bin] += 1;
  }
  for (int b = 0; b < bins; ++b) {
    series.x.push_back(lo + (b + 0.5) * (hi - lo) / bins);
    series.y.push_back(counts[b]);
  }
  return series;
}

}  // namespace eyehand::protocols
