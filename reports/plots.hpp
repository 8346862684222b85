#pragma once
// Plots of a report, rendered by gnuplot (Debian's gnuplot-nox, installed by
// scripts/install-deps.sh) to SVG (for report.html, inline) and PNG (for report.md). Each plot
// also leaves its gnuplot script with the data inline, so a user can restyle it.
#include <optional>
#include <string>
#include <vector>

namespace fracsph::reports {

struct Series {
  std::string title;  // the legend entry; empty: none (a second segment of a band)
  std::vector<double> x, y;
  std::vector<double> y_error;  // empty: no error bars (standard errors, drawn as +- one)
  bool markers = true;          // one marker per point (measured data)
  bool line = false;            // a line through the points (a fit, a band edge)
  bool reference = false;       // a published value: dashed line, open markers
  std::string color;            // "#rrggbb"; empty: series_color(k) for the k-th series drawn
};

struct Plot {
  std::string name;  // file stem: NAME.svg, NAME.png, NAME.gp
  std::string title, x_label, y_label;  // UTF-8 (Greek letters, degree sign) as they are
  bool log_x = false, log_y = false;
  // The physical lower bound of an axis (0 for a nonnegative quantity): the autoscaled range
  // does not extend below it (gnuplot's [min<*:*]), unless a measured point lies below it.
  std::optional<double> x_floor, y_floor;
  std::vector<Series> series;
};

// The k-th colour (from 0) of the report's palette (Okabe-Ito, no yellow), "#rrggbb". A fit
// line takes the colour of its points by naming the same k.
std::string series_color(std::size_t k);

// The gnuplot executable on PATH, if any.
std::optional<std::string> gnuplot_executable();

// The gnuplot script of a plot for one terminal ("svg" or "pngcairo") and output file.
std::string gnuplot_script(const Plot& p, const std::string& terminal, const std::string& output);

// Writes DIR/NAME.gp, DIR/NAME.svg and DIR/NAME.png. Returns an error text, or nullopt.
std::optional<std::string> render_plot(const Plot& p, const std::string& dir);

}  // namespace fracsph::reports
