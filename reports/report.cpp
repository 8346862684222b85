#include "reports/report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "campaign/result_files.hpp"
#include "campaign/store.hpp"
#include "reports/plots.hpp"
#include "reports/tables.hpp"
#include "solver/version.hpp"

namespace fracsph::reports {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v, int digits = 4) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

struct Section {
  std::string title, text;           // text: Markdown paragraphs (no tables)
  std::vector<Table> tables;
  std::vector<std::string> plots;    // plot names
};

std::optional<double> contact_angle(const JobRecord& j) {
  if (auto th = j.scalar("static_contact_angle_fit_deg"); th && std::isfinite(*th)) return th;
  if (auto th = j.scalar("static_contact_angle_cap_deg"); th && std::isfinite(*th)) return th;
  if (auto th = j.scalar("contact_angle_deg"); th && std::isfinite(*th)) return th;
  return std::nullopt;
}

// Series of done jobs grouped by the text of one parameter (for one marker series per group).
template <class F>
std::vector<Series> grouped(const CampaignData& c, const std::string& key, const std::string& label, F&& point) {
  std::map<double, Series> by_number;
  std::map<std::string, Series> by_text;
  for (const auto& j : c.jobs) {
    if (j.state != "done") continue;
    double x = 0, y = 0, e = -1;
    if (!point(j, x, y, e)) continue;
    const auto num = j.number(key);
    Series& s = num ? by_number[*num] : by_text[j.value_text(key)];
    s.title = label + " = " + j.value_text(key);
    s.x.push_back(x);
    s.y.push_back(y);
    if (e >= 0) s.y_error.push_back(e);
  }
  std::vector<Series> out;
  for (auto& [k, s] : by_number) out.push_back(std::move(s));
  for (auto& [k, s] : by_text) out.push_back(std::move(s));
  for (auto& s : out)
    if (s.y_error.size() != s.y.size()) s.y_error.clear();
  return out;
}

Series reference_line(const std::string& title, double x0, double x1, double y) {
  Series s;
  s.title = title;
  s.x = {x0, x1};
  s.y = {y, y};
  s.markers = false;
  s.line = true;
  return s;
}

std::pair<double, double> x_range(const std::vector<Series>& ss) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : ss)
    for (double x : s.x)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (lo > hi) return {0, 1};
  if (lo == hi) return {lo - 0.5, hi + 0.5};
  return {lo, hi};
}

std::optional<Section> surface_tension_section(const CampaignData& c, std::vector<Plot>& plots) {
  Table t = surface_tension_table(c);
  if (t.rows.empty()) return std::nullopt;
  Section s;
  s.title = "Surface tension from the virial pressure (paper Fig. 2)";
  s.text = "sigma = P0 R / 2 (Young-Laplace, eq. 6), P0 the virial pressure inside the drop (eq. 7), R from the "
           "interior density and the particle count. sigma should not depend on the drop radius. Paper: sigma = 0.25 "
           "at s_ff = 0.05; physics.md band 0.20-0.30.";
  auto sigma = grouped(c, "fluid.s_ff", "s_ff", [](const JobRecord& j, double& x, double& y, double& e) {
    auto r = j.number("droplet_radius_h");
    auto v = j.scalar("surface_tension");
    if (!r || !v || !std::isfinite(*v)) return false;
    x = *r, y = *v, e = j.scalar("surface_tension_stderr").value_or(0.0);
    return true;
  });
  auto p0 = grouped(c, "fluid.s_ff", "s_ff", [](const JobRecord& j, double& x, double& y, double& e) {
    auto r = j.number("droplet_radius_h");
    auto v = j.scalar("virial_pressure");
    if (!r || !v || !std::isfinite(*v)) return false;
    x = *r, y = *v, e = j.scalar("virial_pressure_stderr").value_or(0.0);
    return true;
  });
  if (!sigma.empty()) {
    auto [lo, hi] = x_range(sigma);
    sigma.push_back(reference_line("paper (s_ff = 0.05): 0.25", lo, hi, 0.25));
    plots.push_back({"fig2_surface_tension", "Surface tension against drop radius", "drop radius R / h",
                     "surface tension sigma", false, false, sigma});
    s.plots.push_back("fig2_surface_tension");
  }
  if (!p0.empty()) {
    plots.push_back({"fig2_virial_pressure", "Virial pressure P0 against drop radius", "drop radius R / h",
                     "virial pressure P0", false, false, p0});
    s.plots.push_back("fig2_virial_pressure");
  }
  s.tables.push_back(std::move(t));
  return s;
}

std::optional<Section> contact_angle_section(const CampaignData& c, std::vector<Plot>& plots) {
  Table t = contact_angles_table(c);
  bool any = false;
  for (const auto& j : c.jobs) any = any || (j.state == "done" && contact_angle(j));
  if (t.rows.empty() || !any) return std::nullopt;
  Section s;
  s.title = "Static contact angles (paper Fig. 4)";
  s.text = "theta from the hull fit at the wall where it exists, else the spherical cap 2 atan(H/a); both estimates "
           "and their spread are in the table. Inclined-wall jobs give their static angle, measured before gravity "
           "acts; the column settled says whether the drop had stopped changing shape by then (height drift at most "
           "1% over the last 30 time units); unsettled angles are plotted but not averaged into the scaling table. "
           "Paper: 25 deg at s_fs = 0.05, 60 deg at 0.03, 120-140 deg at 0.001 (dashed).";
  auto series = grouped(c, "droplet_radius_h", "R/h", [](const JobRecord& j, double& x, double& y, double&) {
    auto sfs = j.number("wall.s_fs");
    auto th = contact_angle(j);
    if (!sfs || !th) return false;
    x = *sfs, y = *th;
    return true;
  });
  if (!series.empty()) {
    Series paper;
    paper.title = "paper (s_fs = 0.001, 0.03, 0.05)";
    paper.x = {0.001, 0.03, 0.05};
    paper.y = {130, 60, 25};
    paper.markers = false;
    paper.line = true;
    series.push_back(paper);
    plots.push_back({"fig4_contact_angle", "Static contact angle against fluid-solid strength", "s_fs",
                     "contact angle theta (deg)", false, false, series});
    s.plots.push_back("fig4_contact_angle");
  }
  s.tables.push_back(std::move(t));
  return s;
}

std::optional<Section> sliding_section(const CampaignData& c, const std::vector<ScalingFit>& fits,
                                       std::vector<Plot>& plots) {
  bool any = false;
  for (const auto& j : c.jobs) any = any || j.scalar("capillary_number").has_value();
  if (!any) return std::nullopt;
  Section s;
  s.title = "Sliding drops and the scaling law (paper Fig. 5, eq. 10)";
  s.text = "Ca = mu v / sigma with v the terminal front velocity (exponential fit dv/dt = a - lambda v), against "
           "Bo sin(alpha); one least-squares line Ca = gamma Bo sin(alpha) - delta_theta per fluid-solid system, "
           "95% intervals from Student's t. Excluded points are listed with the reason. The paper's drops slide at "
           "Ca/(Bo sin alpha) of about 0.002-0.003 (physics.md); this model at this resolution is 10-15x faster "
           "(README, \"Known deviations\").";
  Plot p{"fig5_scaling", "Capillary number against Bo sin(alpha)", "Bo sin(alpha)", "Ca", false, false, {}};
  for (const auto& f : fits) {
    Series pts;
    pts.title = f.group_key + " = " + f.group_value;
    for (const auto& pt : f.points) {
      pts.x.push_back(pt.bo_sin_alpha);
      pts.y.push_back(pt.capillary_number);
    }
    if (!pts.x.empty()) p.series.push_back(pts);
  }
  // Excluded but done jobs are still shown, in their own series, so every done job has a marker.
  Series excl;
  excl.title = "excluded from the fits";
  for (const auto& f : fits)
    for (const auto& e : f.excluded)
      for (const auto& j : c.jobs)
        if (j.id == e.job && j.state == "done") {
          auto ca = j.scalar("capillary_number");
          auto x = j.scalar("bond_sin_alpha");
          if (ca && x) excl.x.push_back(*x), excl.y.push_back(*ca);
        }
  if (!excl.x.empty()) p.series.push_back(excl);
  for (const auto& f : fits) {
    if (!f.line) continue;
    double lo = 1e300, hi = -1e300;
    for (const auto& pt : f.points) lo = std::min(lo, pt.bo_sin_alpha), hi = std::max(hi, pt.bo_sin_alpha);
    Series line;
    line.title = "fit " + f.group_value + ": gamma = " + fmt(f.line->slope) + ", dtheta = " + fmt(-f.line->intercept);
    line.x = {lo, hi};
    line.y = {f.line->slope * lo + f.line->intercept, f.line->slope * hi + f.line->intercept};
    line.markers = false;
    line.line = true;
    p.series.push_back(line);
  }
  if (!p.series.empty()) {
    plots.push_back(p);
    s.plots.push_back(p.name);
  }
  s.tables.push_back(fits_table(fits));
  Table ex = exclusions_table(fits);
  if (!ex.rows.empty()) s.tables.push_back(std::move(ex));
  return s;
}

std::optional<Section> convergence_section(const CampaignData& c, std::vector<Plot>& plots) {
  auto cs = convergence_series(c);
  if (!cs) return std::nullopt;
  Section s;
  s.title = "Error against run time: " + cs->quantity + " over " + cs->axis;
  s.text = "Relative error of " + cs->quantity + " against the finest level (" + cs->axis + " = " +
           fmt(cs->levels.back().axis_value) + "), against the wall time each run took.";
  if (cs->observed_order && cs->extrapolated)
    s.text += " Richardson extrapolation from the three finest levels: observed order " + fmt(*cs->observed_order, 3) +
              ", extrapolated " + cs->quantity + " = " + fmt(*cs->extrapolated, 5) + ".";
  else if (cs->levels.size() >= 3)
    s.text += " The three finest levels do not converge monotonically: no Richardson estimate.";
  Table t;
  t.title = "Error against run time";
  t.columns = {cs->axis, cs->quantity, "relative_error_vs_finest", "relative_error_vs_extrapolated", "wall_seconds", "job"};
  Series err;
  err.title = "relative error vs finest";
  for (const auto& l : cs->levels) {
    std::optional<double> vs_ext;
    if (cs->extrapolated && *cs->extrapolated != 0) vs_ext = std::abs(l.quantity - *cs->extrapolated) / std::abs(*cs->extrapolated);
    t.add_row({l.axis_value, l.quantity, l.relative_error, number_cell(vs_ext), l.wall_seconds, l.job});
    if (l.relative_error > 0) err.x.push_back(l.wall_seconds), err.y.push_back(l.relative_error);
  }
  if (!err.x.empty()) {
    plots.push_back({"convergence", "Error against run time (" + cs->axis + ")", "wall seconds",
                     "relative error of " + cs->quantity, true, true, {err}});
    s.plots.push_back("convergence");
  }
  s.tables.push_back(std::move(t));
  return s;
}

Section stability_section(const CampaignData& c, int& failed) {
  Section s;
  s.title = "Stability";
  s.text = "Every job: its state, the verdict its study case states (if any) and whether it was met, the limit "
           "that governed dt for most steps, the largest Mach number, the density range and, where the scene "
           "measures it, the energy drift. An unstable run names the step, time and quantity that diverged.";
  Table t;
  t.title = "Stability";
  t.columns = {"job", "case", "state", "expected", "verdict", "dt_limit", "mach_max", "density_min", "density_max",
               "energy_drift", "reason"};
  for (const auto& j : c.jobs) {
    std::string expected, verdict;
    if (!j.expect.empty()) {
      expected = j.expect.status + (j.expect.dt_limit.empty() ? "" : ", dt " + j.expect.dt_limit) +
                 (j.expect.guard.empty() ? "" : ", guard " + j.expect.guard);
      const std::string miss = expectation_mismatch(j);
      verdict = miss.empty() ? "met" : "NOT MET: " + miss;
      if (!miss.empty()) ++failed;
    }
    t.add_row({j.id.substr(0, 12), j.case_name, j.state, expected, verdict, Cell{j.text("dt_limit").value_or("")},
               number_cell(j.scalar("mach_max")), number_cell(j.scalar("density_min")),
               number_cell(j.scalar("density_max")), number_cell(j.scalar("energy_drift")), j.reason});
  }
  s.tables.push_back(std::move(t));
  return s;
}

std::string summary_text(const CampaignData& c) {
  std::map<std::string, int> states;
  std::set<std::string> versions;
  double wall = 0;
  for (const auto& j : c.jobs) {
    ++states[j.state];
    if (!j.code_version.empty()) versions.insert(j.code_version);
    wall += j.wall_seconds;
  }
  std::ostringstream o;
  o << "- Campaign: `" << c.dir << "` (study `" << c.study.name << "`, stored " << c.created << ", study file SHA-256 "
    << c.study.text_hash.substr(0, 16) << "...)\n";
  o << "- Jobs: " << c.jobs.size();
  for (const auto& [k, n] : states) o << ", " << n << " " << k;
  o << "\n- Wall time of the runs: " << fmt(wall, 5) << " s (sum over jobs)\n";
  o << "- Code versions of the results: ";
  bool first = true;
  for (const auto& v : versions) o << (first ? "" : ", ") << "`" << v << "`", first = false;
  if (versions.empty()) o << "none yet";
  o << "\n- This report: `fracsph report " << c.dir << "` by fracsph `" << code_version << "` (physics version "
    << physics_version << ") at " << campaign::iso_time(campaign::unix_now()) << "\n";
  o << "- Reproduce: `fracsph run " << c.dir << "` (resumes; runs only what is not done), then `fracsph report "
    << c.dir << "`\n";
  return o.str();
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

std::string expectation_mismatch(const JobRecord& j) {
  std::vector<std::string> miss;
  const auto& e = j.expect;
  const std::string status = j.state == "done" ? "ok" : j.state;
  if (!e.status.empty() && e.status != status) miss.push_back("status " + status + " (expected " + e.status + ")");
  if (!e.dt_limit.empty()) {
    const std::string got = j.text("dt_limit").value_or("none");
    if (got != e.dt_limit) miss.push_back("dt limited by " + got + " (expected " + e.dt_limit + ")");
  }
  if (!e.guard.empty() && j.reason.rfind(e.guard + " diverged", 0) != 0)
    miss.push_back("guard: '" + j.reason.substr(0, 60) + "' (expected " + e.guard + ")");
  std::string out;
  for (const auto& m : miss) out += (out.empty() ? "" : "; ") + m;
  return out;
}

std::optional<ConvergenceSeries> convergence_series(const CampaignData& c) {
  if (!c.study.convergence) return std::nullopt;
  const auto& spec = *c.study.convergence;
  ConvergenceSeries cs;
  cs.quantity = spec.quantity;
  cs.axis = spec.axis;
  for (const auto& j : c.jobs) {
    if (j.state != "done") continue;
    auto a = j.number(spec.axis);
    auto q = j.scalar(spec.quantity);
    if (!a || !q || !std::isfinite(*q)) continue;
    cs.levels.push_back({*a, *q, j.wall_seconds, 0.0, j.id});
  }
  if (cs.levels.size() < 2) return std::nullopt;
  const bool max_finest = spec.finest == "max";
  std::sort(cs.levels.begin(), cs.levels.end(), [&](const auto& a, const auto& b) {
    return max_finest ? a.axis_value < b.axis_value : a.axis_value > b.axis_value;
  });
  const double ref = cs.levels.back().quantity;
  for (auto& l : cs.levels) l.relative_error = ref != 0 ? std::abs(l.quantity - ref) / std::abs(ref) : 0.0;
  if (cs.levels.size() >= 3) {
    // Grid spacing of a level: 1/axis when the largest value is finest (drop radius in h), the
    // axis itself when the smallest is (cfl). Levels 1 (coarse) .. 3 (fine) of the finest three.
    const auto& l3 = cs.levels[cs.levels.size() - 1];
    const auto& l2 = cs.levels[cs.levels.size() - 2];
    const auto& l1 = cs.levels[cs.levels.size() - 3];
    auto spacing = [&](double a) { return max_finest ? 1.0 / a : a; };
    const double r21 = spacing(l1.axis_value) / spacing(l2.axis_value);
    const double r32 = spacing(l2.axis_value) / spacing(l3.axis_value);
    const double e21 = l2.quantity - l1.quantity, e32 = l3.quantity - l2.quantity;
    if (e21 != 0 && e32 != 0 && e21 * e32 > 0 && r21 > 1 && r32 > 1) {
      // Celik et al. (2008): p = |ln|e21/e32| + q(p)| / ln r32, q(p) = ln((r32^p - s)/(r21^p - s)), s = 1.
      double p = std::abs(std::log(std::abs(e21 / e32))) / std::log(r32);
      for (int it = 0; it < 50; ++it) {
        const double q = std::log((std::pow(r32, p) - 1.0) / (std::pow(r21, p) - 1.0));
        const double next = std::abs(std::log(std::abs(e21 / e32)) + q) / std::log(r32);
        if (!std::isfinite(next)) break;
        if (std::abs(next - p) < 1e-10) {
          p = next;
          break;
        }
        p = next;
      }
      if (std::isfinite(p) && p > 0) {
        cs.observed_order = p;
        cs.extrapolated = l3.quantity + e32 / (std::pow(r32, p) - 1.0);
      }
    }
  }
  return cs;
}

ReportOutput write_report(const CampaignData& c, const std::vector<ScalingFit>& fits) {
  ReportOutput out;
  out.dir = (fs::path(c.dir) / "report").string();
  fs::create_directories(out.dir);
  std::vector<Plot> plots;
  std::vector<Section> sections;
  if (auto s = surface_tension_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = contact_angle_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = sliding_section(c, fits, plots)) sections.push_back(std::move(*s));
  if (auto s = convergence_section(c, plots)) sections.push_back(std::move(*s));
  sections.push_back(stability_section(c, out.expectations_failed));
  Section jobs;
  jobs.title = "Every job";
  jobs.text = "All parameters and results: `fracsph export " + c.dir + " --what results --format csv`.";
  sections.push_back(jobs);

  std::set<std::string> rendered;
  for (const auto& p : plots) {
    if (auto err = render_plot(p, out.dir)) out.warnings.push_back(*err);
    else rendered.insert(p.name), out.plots.push_back(p.name);
  }

  const std::string title = "fracsph report: " + c.study.name;
  std::ostringstream md, html;
  md << "# " << title << "\n\n" << summary_text(c) << "\n";
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << title
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
          "table{border-collapse:collapse;font-size:13px;margin:1em 0}td,th{border:1px solid #bbb;padding:2px 6px}"
          "th{background:#eee}code{background:#f4f4f4}</style></head><body>\n<h1>"
       << title << "</h1>\n<pre>" << summary_text(c) << "</pre>\n";
  for (const auto& w : out.warnings) {
    md << "> warning: " << w << "\n\n";
    html << "<p><b>warning:</b> " << w << "</p>\n";
  }
  for (const auto& s : sections) {
    md << "## " << s.title << "\n\n" << s.text << "\n\n";
    html << "<h2>" << s.title << "</h2>\n<p>" << s.text << "</p>\n";
    for (const auto& p : s.plots) {
      if (!rendered.count(p)) continue;
      md << "![" << p << "](" << p << ".png)\n\n";
      // Inline SVG: the XML prolog and DOCTYPE gnuplot writes are not HTML.
      const std::string svg = read_file(fs::path(out.dir) / (p + ".svg"));
      const auto at = svg.find("<svg");
      html << "<figure>" << (at == std::string::npos ? svg : svg.substr(at)) << "</figure>\n";
    }
    for (auto t : s.tables) {
      // Job ids shortened to 12 hex digits for reading; exports keep them whole.
      for (std::size_t k = 0; k < t.columns.size(); ++k)
        if (t.columns[k] == "job")
          for (auto& row : t.rows)
            if (std::holds_alternative<std::string>(row[k])) row[k] = std::get<std::string>(row[k]).substr(0, 12);
      md << "**" << t.title << "**\n\n" << t.markdown() << "\n";
      html << "<h3>" << t.title << "</h3>\n" << t.html();
    }
  }
  html << "</body></html>\n";
  campaign::write_file_atomically((fs::path(out.dir) / "report.md").string(), md.str());
  campaign::write_file_atomically((fs::path(out.dir) / "report.html").string(), html.str());
  return out;
}

}  // namespace fracsph::reports
