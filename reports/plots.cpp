#include "reports/plots.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/params.hpp"

extern char** environ;

namespace fracsph::reports {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {  // a gnuplot single-quoted string
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') out += "''";
    else if (ch != '\n' && ch != '\r') out += ch;
  }
  return out + "'";
}

bool finite_point(const Series& s, std::size_t i, const Plot& p) {
  if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) return false;
  if (p.log_x && s.x[i] <= 0) return false;
  if (p.log_y && s.y[i] <= 0) return false;
  return true;
}

std::string range(const std::optional<double>& floor) {
  return floor ? "[" + solver::format_number(*floor) + "<*:*]" : "[*:*]";
}

}  // namespace

std::string series_color(std::size_t k) {
  static const char* const palette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                        "#e69f00", "#56b4e9", "#7b3294", "#000000"};
  return palette[k % (sizeof palette / sizeof palette[0])];
}

std::optional<std::string> gnuplot_executable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const fs::path candidate = fs::path(d.empty() ? "." : d) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return std::nullopt;
}

std::string gnuplot_script(const Plot& p, const std::string& terminal, const std::string& output) {
  std::ostringstream g;
  g << "# " << p.title << " (fracsph report; rerun with: gnuplot " << p.name << ".gp)\n";
  if (terminal == "svg") g << "set terminal svg size 720,480 dynamic enhanced font 'sans,13' background '#ffffff'\n";
  else g << "set terminal pngcairo size 960,640 enhanced font 'sans,13'\n";
  g << "set encoding utf8\nset output " << quoted(output) << "\n";
  g << "set title " << quoted(p.title) << " noenhanced\n";
  g << "set xlabel " << quoted(p.x_label) << " noenhanced\nset ylabel " << quoted(p.y_label) << " noenhanced\n";
  g << "set grid\nset key below noenhanced\nset offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06\n";
  // A floor holds when every measured point is at or above it; data below it contradict the
  // physics and are shown rather than cut off. Lines (fits, references) do not count.
  auto holds = [&](const std::optional<double>& floor, bool x_axis) {
    if (!floor) return false;
    for (const auto& s : p.series)
      if (s.markers)
        for (double v : x_axis ? s.x : s.y)
          if (std::isfinite(v) && v < *floor) return false;
    return true;
  };
  if (p.log_x) g << "set logscale x\n";
  else if (holds(p.x_floor, true))
    g << "set xrange " << range(p.x_floor) << "\n";
  if (p.log_y) g << "set logscale y\n";
  else if (holds(p.y_floor, false))
    g << "set yrange " << range(p.y_floor) << "\n";
  std::vector<std::string> clauses;
  int k = 0;
  for (const auto& s : p.series) {
    std::ostringstream data;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!finite_point(s, i, p)) continue;
      data << solver::format_number(s.x[i]) << " " << solver::format_number(s.y[i]);
      if (!s.y_error.empty()) data << " " << solver::format_number(std::isfinite(s.y_error[i]) ? s.y_error[i] : 0.0);
      data << "\n";
      ++n;
    }
    if (n == 0) continue;
    ++k;
    const std::string block = "$d" + std::to_string(k);
    g << block << " << EOD\n" << data.str() << "EOD\n";
    // Measured data: filled square, circle, triangles, diamond; a published value: open circles.
    const int pt = s.reference ? 6 : 5 + 2 * ((k - 1) % 5);
    const std::string color = "lc rgb " + quoted(s.color.empty() ? series_color(k - 1) : s.color);
    const std::string marker = "pt " + std::to_string(pt) + " ps 1.2 " + color;
    const std::string dash = s.reference ? " dt 2" : "";
    const bool bars = s.markers && !s.y_error.empty();
    std::string style;
    if (bars && s.line)
      style = "with yerrorlines lw 2" + dash + " " + marker;
    else if (bars)
      style = "with yerrorbars " + marker;
    else if (s.markers && s.line)
      style = "with linespoints lw 2" + dash + " " + marker;
    else if (s.markers)
      style = "with points " + marker;
    else
      style = "with lines lw 2" + dash + " " + color;
    clauses.push_back(block + " using 1:2" + (bars ? ":3" : "") + " " + style + " " +
                      (s.title.empty() ? std::string("notitle") : "title " + quoted(s.title)));
  }
  if (clauses.empty()) return "";
  g << "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) g << (i ? ", \\\n     " : "") << clauses[i];
  g << "\n";
  return g.str();
}

std::optional<std::string> render_plot(const Plot& p, const std::string& dir) {
  fs::create_directories(dir);
  const auto gp = gnuplot_executable();
  for (const auto& [terminal, ext] : {std::pair{"svg", ".svg"}, std::pair{"pngcairo", ".png"}}) {
    const std::string out = p.name + ext;
    const std::string script = gnuplot_script(p, terminal, out);
    if (script.empty()) return "plot " + p.name + ": no finite data to plot";
    const std::string script_file = (fs::path(dir) / (p.name + (std::string(terminal) == "svg" ? ".gp" : ".png.gp"))).string();
    {
      std::ofstream f(script_file, std::ios::binary);
      f << script;
      if (!f) return "cannot write " + script_file;
    }
    if (!gp) return "gnuplot not found on PATH (scripts/install-deps.sh installs gnuplot-nox); " + p.name + ".gp kept";
    // gnuplot runs in DIR so the output names in the script are relative; no shell.
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = (fs::path(dir) / (p.name + ".log")).string();
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
    const std::string name = fs::path(script_file).filename().string();
    std::vector<char*> argv = {const_cast<char*>(gp->c_str()), const_cast<char*>(name.c_str()), nullptr};
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, gp->c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return "cannot run gnuplot: " + std::string(std::strerror(rc));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "gnuplot failed on " + script_file + " (see " + log + ")";
    std::error_code ec;
    if (fs::file_size(log, ec) == 0) fs::remove(log, ec);
  }
  std::error_code ec;
  fs::remove(fs::path(dir) / (p.name + ".png.gp"), ec);  // the .gp (svg) one is kept
  return std::nullopt;
}

}  // namespace fracsph::reports
