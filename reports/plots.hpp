#pragma once
// Plots of a report, rendered by gnuplot (Debian's gnuplot-nox, installed by
// scripts/install-deps.sh) to SVG (for report.html, inline) and PNG (for report.md). Each plot
// also leaves its gnuplot script with the data inline, so a user can restyle it.
#include <optional>
#include <string>
#include <vector>

namespace fracsph::reports {

struct Series {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_error;  // empty: no error bars
  bool markers = true;          // one marker per point (measured data)
  bool line = false;            // a line through the points (a fit, a band edge)
};

struct Plot {
  std::string name;  // file stem: NAME.svg, NAME.png, NAME.gp
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
};

// The gnuplot executable on PATH, if any.
std::optional<std::string> gnuplot_executable();

// The gnuplot script of a plot for one terminal ("svg" or "pngcairo") and output file.
std::string gnuplot_script(const Plot& p, const std::string& terminal, const std::string& output);

// Writes DIR/NAME.gp, DIR/NAME.svg and DIR/NAME.png. Returns an error text, or nullopt.
std::optional<std::string> render_plot(const Plot& p, const std::string& dir);

}  // namespace fracsph::reports
