// PNG figures for reports, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal).
// The data and the script are written beside nothing: a private temporary folder is used
// and removed, and the PNG appears by rename only when gnuplot succeeded.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace eyehand::protocols {

struct Series {
  std::string title;
  std::vector<double> x, y;
  // gnuplot style: "lines", "points", "linespoints", "boxes" (histograms), "impulses".
  std::string style = "lines";
  std::string color = {};  // gnuplot colour name or "#rrggbb"; empty: automatic
  // Optional interval per point (both as long as y): drawn as vertical error bars from
  // y_low to y_high, with the style's points.
  std::vector<double> y_low = {}, y_high = {};
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool equal_axes = false;  // same scale on x and y (for "actual against predicted")
  bool diagonal = false;    // draws y = x, the ideal line of a scatter of predictions
  // Optional fixed ranges; equal lo and hi means automatic.
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 1;  // panels are laid out row by row
  int width_px = 900, height_px = 600;
};

// Renders the figure to `png`. Throws std::runtime_error naming the file when gnuplot is
// not installed or fails (its error output is in the message), or when a series' x and y
// differ in length.
void save_png(const Figure& figure, const std::filesystem::path& png);

// A histogram as a boxes series: counts of `values` in `bins` equal bins on [lo, hi].
Series histogram_series(const std::string& title, const std::vector<double>& values, int bins,
                        double lo, double hi);

}  // namespace eyehand::protocols
