#include "reports/report.hpp"

#include <algorithm>
#include <cctype>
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
  std::string title, text;  // text: Markdown paragraphs (no tables; `code` spans only)
  std::vector<Table> tables;
  std::vector<std::string> plots;  // plot names
};

// The reader's name of a table column (Greek letters, units); the exports keep the field names,
// and a column not named here (a new result field) keeps its own.
std::string display_column(const std::string& c) {
  static const std::map<std::string, std::string> names = {
      {"wall.s_fs", "s_fs"},
      {"fluid.s_ff", "s_ff"},
      {"droplet_radius_h", "R / h"},
      {"droplet_radius", "R"},
      {"bond", "Bo"},
      {"inclination_deg", "α (°)"},
      {"contact_angle_deg", "θ (°)"},
      {"fit_deg", "θ hull fit (°)"},
      {"cap_deg", "θ cap (°)"},
      {"spread_deg", "|fit − cap| (°)"},
      {"static_contact_angle_deg", "static θ (°)"},
      {"static_contact_angle_stderr", "static θ s.e. (°)"},
      {"static_contact_angle_unsettled", "unsettled drops"},
      {"gamma", "γ"},
      {"gamma_stderr", "γ s.e."},
      {"gamma_ci95", "γ ±95%"},
      {"delta_theta", "Δθ"},
      {"delta_theta_stderr", "Δθ s.e."},
      {"delta_theta_ci95", "Δθ ±95%"},
      {"r_squared", "R²"},
      {"n_excluded", "n excluded"},
      {"virial_pressure", "P₀"},
      {"virial_pressure_stderr", "P₀ s.e."},
      {"surface_tension", "σ"},
      {"surface_tension_stderr", "σ s.e."},
      {"surface_tension_core", "σ core"},
      {"surface_tension_core_stderr", "σ core s.e."},
      {"capillary_number", "Ca"},
      {"bond_sin_alpha", "Bo sin α"},
      {"wall_seconds", "wall time (s)"},
      {"dt_limit", "dt limit"},
      {"mach_max", "Mach max"},
      {"density_min", "ρ min"},
      {"density_max", "ρ max"},
      {"energy_drift", "energy drift"},
      {"relative_error_vs_finest", "rel. error vs finest"},
      {"relative_error_vs_extrapolated", "rel. error vs extrapolated"},
  };
  const auto it = names.find(c);
  return it == names.end() ? c : it->second;
}

// The report's Markdown as HTML: escaped text with `code` spans (all the report's prose uses).
std::string inline_html(const std::string& md) {
  std::string out;
  bool code = false;
  std::size_t from = 0;
  for (std::size_t at = md.find('`'); at != std::string::npos; at = md.find('`', from)) {
    out += escape_html(md.substr(from, at - from)) + (code ? "</code>" : "<code>");
    code = !code;
    from = at + 1;
  }
  out += escape_html(md.substr(from));
  if (code) out += "</code>";
  return out;
}

// Drops the columns that are empty in every row but job, state and reason (a study without cases
// states no expectations, a scene may not measure the energy drift).
Table without_empty_columns(const Table& t) {
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    bool any = false;
    for (const auto& r : t.rows) any = any || !short_text(r[k]).empty();
    if (any || t.columns[k] == "job" || t.columns[k] == "state" || t.columns[k] == "reason") keep.push_back(k);
  }
  Table out;
  out.title = t.title;
  for (std::size_t k : keep) out.columns.push_back(t.columns[k]);
  for (const auto& r : t.rows) {
    std::vector<Cell> row;
    for (std::size_t k : keep) row.push_back(r[k]);
    out.add_row(std::move(row));
  }
  return out;
}

// The standard error of that angle where the scene stores one (a sessile drop's window average
// of the estimate it used); an inclined-wall drop's static angle has none.
std::optional<double> contact_angle_stderr(const JobRecord& j) {
  if (j.scalar("static_contact_angle_fit_deg") || j.scalar("static_contact_angle_cap_deg")) return std::nullopt;
  const bool cap = j.text("contact_angle_estimate_used").value_or("hull_fit") == "spherical_cap";
  auto e = j.scalar(cap ? "contact_angle_cap_stderr" : "contact_angle_fit_stderr");
  if (e && std::isfinite(*e) && *e >= 0) return e;
  return std::nullopt;
}

// The standard error of a drop's capillary number: Ca = μ v / σ with μ and σ set, so
// s.e.(Ca) = Ca s.e.(v) / v, from the stored front_velocity_stderr.
std::optional<double> capillary_number_stderr(const JobRecord& j) {
  auto ca = j.scalar("capillary_number");
  auto v = j.scalar("front_velocity");
  auto ev = j.scalar("front_velocity_stderr");
  if (!ca || !v || !ev || *v == 0 || !std::isfinite(*ev) || *ev < 0) return std::nullopt;
  return std::abs(*ca * *ev / *v);
}

// A parameter's name as the legend shows it.
std::string display_key(const std::string& key) {
  if (key == "droplet_radius_h") return "R / h";
  return display_column(key);
}

std::string display_keys(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + display_key(k);
  return out;
}

// Series of done jobs grouped by the text of one parameter (for one marker series per group).
template <class F>
std::vector<Series> grouped(const CampaignData& c, const std::string& key, F&& point) {
  std::map<double, Series> by_number;
  std::map<std::string, Series> by_text;
  for (const auto& j : c.jobs) {
    if (j.state != "done") continue;
    double x = 0, y = 0, e = -1;
    if (!point(j, x, y, e)) continue;
    const auto num = j.number(key);
    Series& s = num ? by_number[*num] : by_text[j.value_text(key)];
    s.title = display_key(key) + " = " + j.value_text(key);
    s.x.push_back(x);
    s.y.push_back(y);
    if (e >= 0) s.y_error.push_back(e);
  }
  std::vector<Series> out;
  for (auto& [k, s] : by_number) out.push_back(std::move(s));
  for (auto& [k, s] : by_text) out.push_back(std::move(s));
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out[k].y_error.size() != out[k].y.size()) out[k].y_error.clear();
    out[k].color = series_color(k);
  }
  return out;
}

constexpr const char* kReferenceColor = "#444444";

Series reference_line(const std::string& title, double x0, double x1, double y0, double y1) {
  Series s;
  s.title = title;
  s.x = {x0, x1};
  s.y = {y0, y1};
  s.markers = false;
  s.line = true;
  s.reference = true;
  s.color = kReferenceColor;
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
  s.text =
      "σ = P₀ R / 2 (Young–Laplace, eq. 6), P₀ the virial pressure inside the drop (eq. 7, the sphere R − h), R "
      "from the interior density and the particle count; error bars are ± one standard error (block averages). "
      "σ should not depend on the drop radius. Paper: σ = 0.25 at s_ff = 0.05 (dashed); physics.md band "
      "0.20–0.30. With the long_range liquid the sphere R − h still holds the surface zone (about 3 h thick), "
      "whose tangential stress is two to three times the core's pressure, so eq. (7) overstates P₀ about twofold; "
      "the core's Young–Laplace σ (surface_tension_core: the virial over the sphere R − measure.core_depth, "
      "only where that sphere exists) is the liquid's σ, as a planar film measures it (liquid_slab; "
      "docs/liquid-model.md, \"Surface tension\").";
  auto sigma = grouped(c, "fluid.s_ff", [](const JobRecord& j, double& x, double& y, double& e) {
    auto r = j.number("droplet_radius_h");
    auto v = j.scalar("surface_tension");
    if (!r || !v || !std::isfinite(*v)) return false;
    x = *r, y = *v, e = j.scalar("surface_tension_stderr").value_or(0.0);
    return true;
  });
  for (auto& g : sigma) g.title = "eq. (7), sphere R − h: " + g.title;
  auto core = grouped(c, "fluid.s_ff", [](const JobRecord& j, double& x, double& y, double& e) {
    auto r = j.number("droplet_radius_h");
    auto v = j.scalar("surface_tension_core");
    if (!r || !v || !std::isfinite(*v)) return false;
    x = *r, y = *v, e = j.scalar("surface_tension_core_stderr").value_or(0.0);
    return true;
  });
  const std::size_t first_core = sigma.size();
  for (std::size_t k = 0; k < core.size(); ++k) {
    core[k].title = "core, sphere R − core_depth: " + core[k].title;
    core[k].color = series_color(first_core + k);
    sigma.push_back(std::move(core[k]));
  }
  auto p0 = grouped(c, "fluid.s_ff", [](const JobRecord& j, double& x, double& y, double& e) {
    auto r = j.number("droplet_radius_h");
    auto v = j.scalar("virial_pressure");
    if (!r || !v || !std::isfinite(*v)) return false;
    x = *r, y = *v, e = j.scalar("virial_pressure_stderr").value_or(0.0);
    return true;
  });
  if (!sigma.empty()) {
    auto [lo, hi] = x_range(sigma);
    sigma.push_back(reference_line("paper: σ = 0.25 at s_ff = 0.05", lo, hi, 0.25, 0.25));
    plots.push_back({"fig2_surface_tension", "Surface tension against drop radius", "drop radius R / h",
                     "surface tension σ", false, false, 0.0, 0.0, sigma});
    s.plots.push_back("fig2_surface_tension");
  }
  if (!p0.empty()) {
    plots.push_back({"fig2_virial_pressure", "Virial pressure P₀ against drop radius", "drop radius R / h",
                     "virial pressure P₀", false, false, 0.0, 0.0, p0});
    s.plots.push_back("fig2_virial_pressure");
  }
  s.tables.push_back(without_empty_columns(t));  // campaigns from before surface_tension_core have none
  return s;
}

// The liquid's own surface tension on planar films (liquid_slab), against the attraction's strength
// K where the study varies it: σ = c K through the origin (least squares) and the K that gives the
// paper's 0.25.
std::optional<Section> film_surface_tension_section(const CampaignData& c, std::vector<Plot>& plots) {
  Table t = film_surface_tension_table(c);
  if (t.rows.empty()) return std::nullopt;
  Section s;
  s.title = "Surface tension of planar films (the liquid's own σ)";
  s.text =
      "Kirkwood–Buff: σ = (W_zz − (W_xx + W_yy)/2) / (2A) from the whole film's virial (and kinetic part), A the "
      "periodic cell's area; no radius, curvature or choice of a drop's interior enters. In a film at rest the "
      "core's normal and tangential pressures are both 0 (their difference grows with K: the core is not quite "
      "beyond the surface zone). Paper: σ = 0.25 (dashed).";
  double kk = 0.0, ks = 0.0;
  std::size_t n = 0;
  std::set<double> strengths;
  auto sigma = grouped(c, "film_h", [&](const JobRecord& j, double& x, double& y, double& e) {
    auto k = j.number("fluid.far_attraction");
    auto v = j.scalar("surface_tension");
    if (j.scene != "liquid_slab" || !k || !v || !std::isfinite(*v)) return false;
    x = *k, y = *v, e = j.scalar("surface_tension_stderr").value_or(0.0);
    kk += x * x, ks += x * y, ++n;
    strengths.insert(x);
    return true;
  });
  for (auto& series : sigma)
    if (!series.title.empty() && series.title.back() == ' ') series.title = "films";  // film_h not in the study
  if (strengths.size() >= 2 && ks > 0.0) {                                            // a fit needs two strengths
    const double slope = ks / kk;
    std::ostringstream m;
    m << " Least squares through the origin over the " << n << " films: σ = " << slope << " K, so K = " << 0.25 / slope
      << " gives σ = 0.25.";
    s.text += m.str();
  }
  if (!sigma.empty()) {
    auto [lo, hi] = x_range(sigma);
    sigma.push_back(reference_line("paper: σ = 0.25", lo, hi, 0.25, 0.25));
    plots.push_back({"film_surface_tension", "Surface tension of planar films against the attraction's strength",
                     "fluid.far_attraction K", "surface tension σ", false, false, 0.0, 0.0, sigma});
    s.plots.push_back("film_surface_tension");
  }
  s.tables.push_back(std::move(t));
  return s;
}

// The Couette flow curve (issue 13): stress against shear rate per case, up and down; a Newtonian
// liquid lies on τ = μ γ̇ both ways, a yield stress shows as an intercept.
std::optional<Section> flow_curve_section(const CampaignData& c, std::vector<Plot>& plots) {
  Table levels = flow_curve_table(c);
  if (levels.rows.empty()) return std::nullopt;
  Section s;
  s.title = "Flow curve: plane Couette flow, the wall speed ramped up and down";
  s.text =
      "Wall stress τ (the fluid's force on a wall per area) against the measured shear rate γ̇ (the profile's "
      "slope) at each level, averaged over the level's last ramp.window, the wall speed going up in steps and "
      "back down. A Newtonian liquid lies on τ = μ γ̇ at every level both ways (viscosity / μ = 1, dashed); a "
      "yield stress shows as levels that barely shear at a finite stress and as the intercepts of the Bingham "
      "lines τ = τ_y + η γ̇, static on the way up and dynamic on the way down. The second plot shows the apparent "
      "viscosity τ / (μ γ̇) against the stress on a log axis, where the low stresses are told apart.";
  std::vector<Series> curves, ratios;
  std::map<std::string, std::size_t> colour;
  std::set<double> mus;  // one line τ = μ γ̇ per viscosity of the cases
  for (const auto& j : c.jobs) {
    if (j.state != "done" || !is_flow_curve(j)) continue;
    const std::string label = j.case_name.empty() ? j.id.substr(0, 12) : j.case_name;
    const std::size_t k = colour.emplace(label, colour.size()).first->second;
    Series up, down;
    up.title = label + " (up)";
    down.title = label + " (down)";
    up.color = down.color = series_color(k);
    up.line = true;                           // the way up joined, the way down as points only
    Series ratio_up = up, ratio_down = down;  // τ / (μ γ̇) against τ
    const double mu = flow_curve_viscosity(j);
    for (const auto& l : flow_curve_levels(j)) {
      if (!l.shear_rate) continue;
      Series& into = l.branch < 0 ? down : up;
      into.x.push_back(*l.shear_rate);
      into.y.push_back(l.wall_stress);
      if (*l.shear_rate != 0.0 && std::isfinite(mu)) {
        Series& r = l.branch < 0 ? ratio_down : ratio_up;
        r.x.push_back(l.wall_stress);
        r.y.push_back(l.wall_stress / (mu * *l.shear_rate));
      }
    }
    if (std::isfinite(mu)) mus.insert(mu);
    for (auto* ser : {&up, &down})
      if (!ser->x.empty()) curves.push_back(std::move(*ser));
    for (auto* ser : {&ratio_up, &ratio_down})
      if (!ser->x.empty()) ratios.push_back(std::move(*ser));
  }
  if (!curves.empty()) {
    const double hi = x_range(curves).second;
    for (double mu : mus) curves.push_back(reference_line("τ = μ γ̇ (μ = " + fmt(mu) + ")", 0.0, hi, 0.0, mu * hi));
    plots.push_back({"flow_curve", "Couette flow curve", "shear rate (profile slope)", "wall stress", false, false, 0.0,
                     0.0, curves});
    s.plots.push_back("flow_curve");
  }
  if (!ratios.empty()) {
    // The low stresses, where a yield stress or an elastic packing shows, on a log axis.
    const auto [lo, hi] = x_range(ratios);
    ratios.push_back(reference_line("Newtonian: τ / (μ γ̇) = 1", lo, hi, 1.0, 1.0));
    plots.push_back({"flow_curve_viscosity", "Apparent viscosity over μ against wall stress", "wall stress",
                     "τ / (μ γ̇)", true, false, std::nullopt, std::nullopt, ratios});
    s.plots.push_back("flow_curve_viscosity");
  }
  s.tables.push_back(flow_curve_summary_table(c));
  s.tables.push_back(std::move(levels));
  return s;
}

std::optional<Section> contact_angle_section(const CampaignData& c, const std::vector<ScalingFit>& fits,
                                             std::vector<Plot>& plots) {
  Table t = contact_angles_table(c);
  bool any = false;
  for (const auto& j : c.jobs) any = any || (j.state == "done" && j.contact_angle());
  if (t.rows.empty() || !any) return std::nullopt;
  Section s;
  s.title = "Static contact angles (paper Fig. 4)";
  s.text =
      "θ from the hull fit at the wall where it exists, else the spherical cap 2 atan(H/a); both estimates "
      "and their spread are in the table, error bars are ± one standard error where the run stores one. "
      "Inclined-wall jobs give their static angle, measured before gravity acts, so the jobs of one wall and "
      "drop differ only in Bo and α there: the table shows each such set-up once, with the number of jobs. "
      "The column settled says whether the drop had stopped changing shape by then (drift of its height, "
      "and from physics version 7 of its base radius, at most settle.tolerance over settle.window: by default "
      "1% over 100 time units from physics version 4, over 30 before); unsettled angles are plotted but not averaged "
      "into the scaling table. For a sessile drop "
      "(physics version 6: settled under gravity, then measured undamped) it says whether the drop settled "
      "by settle.max_time and then stopped at rest (stop_reason stationary) before its angle was averaged; "
      "the mean per system leaves out the drops that did not settle. "
      "Paper: 25° at s_fs = 0.05, 60° at 0.03, 120–140° at 0.001 (dashed).";
  auto series = grouped(c, "droplet_radius_h", [](const JobRecord& j, double& x, double& y, double& e) {
    auto sfs = j.number("wall.s_fs");
    auto th = j.contact_angle();
    if (!sfs || !th) return false;
    x = *sfs, y = *th, e = contact_angle_stderr(j).value_or(-1.0);
    return true;
  });
  if (!series.empty()) {
    // The systems' static angles of the scaling table (mean over settled drops ± standard error).
    Series mean;
    mean.title = "mean per system (settled drops)";
    mean.color = "#000000";
    for (const auto& f : fits) {
      if (f.group_key != "wall.s_fs" || !f.static_contact_angle_deg || !f.static_contact_angle_stderr) continue;
      char* end = nullptr;
      const double x = std::strtod(f.group_value.c_str(), &end);
      if (end == f.group_value.c_str()) continue;
      mean.x.push_back(x);
      mean.y.push_back(*f.static_contact_angle_deg);
      mean.y_error.push_back(*f.static_contact_angle_stderr);
    }
    if (!mean.x.empty()) series.push_back(mean);
    Series paper;
    paper.title = "paper: 120–140° at s_fs = 0.001, 60° at 0.03, 25° at 0.05";
    paper.x = {0.001, 0.03, 0.05};
    paper.y = {130, 60, 25};
    paper.y_error = {10, 0, 0};
    paper.line = true;
    paper.reference = true;
    paper.color = kReferenceColor;
    series.push_back(paper);
    plots.push_back({"fig4_contact_angle", "Static contact angle against fluid–solid strength",
                     "fluid–solid strength s_fs", "contact angle θ (°)", false, false, 0.0, 0.0, series});
    s.plots.push_back("fig4_contact_angle");
  }
  t.title = "Static contact angles (identical set-ups once; jobs: how many)";
  s.tables.push_back(group_identical_rows(t, {"bond"}, {"wall.s_fs", "droplet_radius_h"}));
  return s;
}

std::optional<Section> wenzel_section(const CampaignData& c) {
  Table t = wenzel_setups_table(c);
  if (t.rows.empty()) return std::nullopt;
  int within = 0, unsettled = 0;
  const auto settled_col =
      static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), "settled") - t.columns.begin());
  for (const auto& row : t.rows) {
    within += std::get<std::string>(row.back()) == "yes" ? 1 : 0;
    unsettled += std::get<std::string>(row[settled_col]).rfind("no", 0) == 0 ? 1 : 0;
  }
  Section s;
  s.title = "Wenzel's law on rough walls";
  s.text =
      "For each drop on a rough wall: its static angle θ* (the mean of the front and rear angles of the "
      "settled drop, before gravity; with drops of that wall started otherwise, initial.shape cap above and "
      "below θ*, the mean over these starts, which end at the advancing and receding limits: starts, and "
      "start_spread_deg between them), the wall's roughness ratio r (true over projected area of the surface "
      "asked for) and Wenzel's prediction arccos(r cos θ_flat) from the flat-wall drops of the same liquid and "
      "radius (drops that differ from it only in the wall's surface and their start; θ_flat is the mean over the "
      "flat wall's starts of each start's mean). The tolerance is twice the difference θ* may show against "
      "θ_flat by chance, from repeats only, never from a bracket, whose spread is the wall's hysteresis: with "
      "flat drops repeated at one start (differing only in surface keys), of pooled spread s (standard "
      "deviation, flat_spread_deg), s √(1/m + Σ 1/n_g / G²) for θ* over m starts and θ_flat over G starts of n_g "
      "drops, or the standard errors of the window means combined the same way (a lower bound), whichever is "
      "larger; at least 1°. A rough wall started from one side only is compared with the flat wall's drops of "
      "that start (the same limit). "
      "Drops of one row share θ*: those of one shared set-up (they differ only in Bo and α) and the starts "
      "of one wall (jobs: how many). " +
      std::to_string(within) + " of " + std::to_string(t.rows.size()) + " rough-wall set-ups agree within it." +
      (unsettled > 0 ? " " + std::to_string(unsettled) +
                           " of them had not settled (settled: no, a height drift above 1% over the settle window, "
                           "of the rough drop or of a flat one): their angles are of drops still changing shape, "
                           "not static ones."
                     : std::string());
  s.tables.push_back(std::move(t));
  return s;
}

std::optional<Section> sliding_section(const CampaignData& c, const std::vector<ScalingFit>& fits,
                                       std::vector<Plot>& plots) {
  bool any = false;
  for (const auto& j : c.jobs) any = any || j.scalar("capillary_number").has_value();
  if (!any) return std::nullopt;
  std::map<std::string, const JobRecord*> by_id;
  for (const auto& j : c.jobs) by_id[j.id] = &j;
  Section s;
  s.title = "Sliding drops and the scaling law (paper Fig. 5, eq. 10)";
  // How far from the paper: the median Ca / (Bo sin α) of all fitted drops against its 0.0025.
  std::vector<double> slopes;
  for (const auto& f : fits)
    for (const auto& pt : f.points)
      if (pt.bo_sin_alpha > 0) slopes.push_back(pt.capillary_number / pt.bo_sin_alpha);
  std::string against_paper;
  if (const auto med = median(slopes))
    against_paper = " Here the median Ca/(Bo sin α) of the fitted drops is " + fmt(*med, 3) + ", " +
                    fmt(*med / 0.0025, 3) + "× the paper's middle value 0.0025.";
  // Pinning (Δθ > 0: drops move only above Bo sin α = Δθ/γ), per system where it is resolved.
  std::string pinned, unpinned;
  for (const auto& f : fits) {
    if (!f.line || !f.line->intercept_stderr || f.line->slope <= 0) continue;
    const double d = -f.line->intercept, e = *f.line->intercept_stderr;
    if (d > 2 * e)
      pinned += std::string(pinned.empty() ? "" : "; ") + f.group_value + ": Δθ = " + fmt(d) + " ± " + fmt(e, 2) +
                ", onset at Bo sin α = " + fmt(d / f.line->slope, 3);
    else
      unpinned += std::string(unpinned.empty() ? "" : ", ") + f.group_value;
  }
  if (!pinned.empty())
    against_paper +=
        " Pinning (Δθ above twice its standard error) in " + display_keys(fits.front().group_by) + " = " + pinned + ".";
  if (!unpinned.empty())
    against_paper += " No pinning resolved (Δθ within twice its standard error of 0 or below) in " +
                     display_keys(fits.front().group_by) + " = " + unpinned + ".";
  s.text =
      "Ca = μ v / σ with v the measured front velocity at the end of the run (velocity_last: the "
      "least-squares slope of the front over the last window at full gravity), against Bo sin α; "
      "the exponential fit's v∞ is reported beside it (Ca∞, and v_last/v∞ in the velocities table), not "
      "used. Error bars are ± one standard error of Ca (from that of v). One least-squares line "
      "Ca = γ Bo sin α − Δθ per fluid–solid system, in the colour of its points, 95% intervals from "
      "Student's t. Excluded points are listed with the reason. The paper's drops slide at "
      "Ca/(Bo sin α) of about 0.002–0.003 (physics.md; dashed)." +
      against_paper;
  Plot p{"fig5_scaling",
         "Capillary number against Bo sin α",
         "Bo sin α",
         "capillary number Ca",
         false,
         false,
         0.0,
         0.0,
         {}};
  std::vector<std::string> colors(fits.size());
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const auto& f = fits[i];
    Series pts;
    pts.title = display_keys(f.group_by) + " = " + f.group_value;
    pts.color = colors[i] = series_color(drawn);
    bool errors = true;
    for (const auto& pt : f.points) {
      pts.x.push_back(pt.bo_sin_alpha);
      pts.y.push_back(pt.capillary_number);
      const auto it = by_id.find(pt.job);
      const auto e = it == by_id.end() ? std::nullopt : capillary_number_stderr(*it->second);
      errors = errors && e.has_value();
      pts.y_error.push_back(e.value_or(0.0));
    }
    if (!errors) pts.y_error.clear();
    if (!pts.x.empty()) p.series.push_back(pts), ++drawn;
  }
  // Excluded but done jobs are still shown, in their own series, so every done job has a marker.
  Series excl;
  excl.title = "excluded from the fits";
  excl.color = "#999999";
  for (const auto& f : fits)
    for (const auto& e : f.excluded)
      for (const auto& j : c.jobs)
        if (j.id == e.job && j.state == "done") {
          auto ca = j.scalar("capillary_number");
          auto x = j.scalar("bond_sin_alpha");
          if (ca && x) excl.x.push_back(*x), excl.y.push_back(*ca);
        }
  if (!excl.x.empty()) p.series.push_back(excl);
  double x_max = 0;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const auto& f = fits[i];
    double lo = 1e300, hi = -1e300;
    for (const auto& pt : f.points) lo = std::min(lo, pt.bo_sin_alpha), hi = std::max(hi, pt.bo_sin_alpha);
    if (!f.points.empty()) x_max = std::max(x_max, hi);
    if (!f.line) continue;
    const auto& l = *f.line;
    auto pm = [](double v, const std::optional<double>& e) { return fmt(v) + (e ? " ± " + fmt(*e, 2) : ""); };
    Series line;
    line.title = "fit " + display_keys(f.group_by) + " = " + f.group_value + ": γ = " + pm(l.slope, l.slope_stderr) +
                 ", Δθ = " + pm(-l.intercept, l.intercept_stderr);
    line.x = {lo, hi};
    line.y = {l.slope * lo + l.intercept, l.slope * hi + l.intercept};
    line.markers = false;
    line.line = true;
    line.color = colors[i];
    p.series.push_back(line);
  }
  if (!p.series.empty()) {
    if (x_max > 0) {
      p.series.push_back(reference_line("paper: Ca / (Bo sin α) = 0.002–0.003", 0, x_max, 0, 0.002 * x_max));
      Series upper = reference_line("", 0, x_max, 0, 0.003 * x_max);
      p.series.push_back(upper);
    }
    plots.push_back(p);
    s.plots.push_back(p.name);
  }
  Table ft = fits_table(fits);
  ft.title = "Scaling-law fits: Ca = γ Bo sin α − Δθ (paper eq. 10; s.e.: standard error)";
  s.tables.push_back(std::move(ft));
  Table ex = exclusions_table(fits);
  if (!ex.rows.empty()) s.tables.push_back(std::move(ex));
  s.tables.push_back(velocities_table(c, fits));
  return s;
}

std::optional<Section> convergence_section(const CampaignData& c, std::vector<Plot>& plots) {
  const auto series = convergence_series(c);
  if (series.empty()) return std::nullopt;
  const auto& first = series.front();
  const bool grouped = !first.group_key.empty();
  Section s;
  s.title = "Error against run time: " + display_column(first.quantity) + " over " + display_column(first.axis);
  s.text = "Relative error of " + first.quantity + " against the finest level of " +
           (grouped ? "each series (one per " + first.group_key + ")" : "the series") +
           ", against the wall time each run took.";
  Table t;
  t.title = "Error against run time";
  if (grouped) t.columns.push_back(first.group_key);
  for (const auto& col :
       {first.axis, first.quantity, std::string("relative_error_vs_finest"),
        std::string("relative_error_vs_extrapolated"), std::string("wall_seconds"), std::string("job")})
    t.columns.push_back(col);
  std::vector<Series> errors;
  for (const auto& cs : series) {
    // "At KEY = VALUE (finest AXIS = A): the estimate." or, one series, "Finest AXIS = A. The estimate."
    const std::string finest = cs.axis + " = " + fmt(cs.levels.back().axis_value);
    auto sentence = [&](const std::string& what) {
      s.text += grouped ? " At " + cs.group_key + " = " + cs.group_value + " (finest " + finest + "): " + what
                        : " Finest " + finest + ". " +
                              static_cast<char>(std::toupper(static_cast<unsigned char>(what[0]))) + what.substr(1);
    };
    if (cs.observed_order && cs.extrapolated)
      sentence("Richardson extrapolation from the three finest levels: observed order " + fmt(*cs.observed_order, 3) +
               ", extrapolated " + cs.quantity + " = " + fmt(*cs.extrapolated, 5) + ".");
    else if (cs.levels.size() >= 3)
      sentence(
          "the three finest levels do not converge monotonically (or their differences grow under refinement, so "
          "they fit no order p > 0): no Richardson estimate.");
    else
      sentence("two levels, no Richardson estimate.");
    Series err;
    err.title = grouped ? cs.group_key + " = " + cs.group_value : "relative error vs finest";
    for (const auto& l : cs.levels) {
      std::optional<double> vs_ext;
      if (cs.extrapolated && *cs.extrapolated != 0)
        vs_ext = std::abs(l.quantity - *cs.extrapolated) / std::abs(*cs.extrapolated);
      std::vector<Cell> row;
      if (grouped) row.push_back(Cell{cs.group_value});
      for (Cell cell : {Cell{l.axis_value}, Cell{l.quantity}, Cell{l.relative_error}, number_cell(vs_ext),
                        Cell{l.wall_seconds}, Cell{l.job}})
        row.push_back(cell);
      t.add_row(std::move(row));
      if (l.relative_error > 0) err.x.push_back(l.wall_seconds), err.y.push_back(l.relative_error);
    }
    if (!err.x.empty()) errors.push_back(std::move(err));
  }
  if (!errors.empty()) {
    plots.push_back({"convergence", "Error against run time (" + display_column(first.axis) + ")", "wall time (s)",
                     "relative error of " + display_column(first.quantity), true, true, std::nullopt, std::nullopt,
                     std::move(errors)});
    s.plots.push_back("convergence");
  }
  s.tables.push_back(std::move(t));
  return s;
}

// The shared set-up jobs (campaign/stages.hpp): what each measured before it handed over, how
// many runs started from it, and the simulated time the sharing saved.
std::optional<Section> stages_section(const CampaignData& c) {
  if (c.setups.empty()) return std::nullopt;
  Section s;
  s.title = "Set-up stages";
  std::map<std::string, int> dependants, started;
  double whole = 0.0;
  for (const auto& j : c.jobs) {
    if (!j.needs.empty()) ++dependants[j.needs];
    if (auto from = j.text("started_from_setup")) ++started[*from];
    whole += j.scalar("simulated_time").value_or(0.0);
  }
  int served = 0;
  for (const auto& [id, n] : dependants) served += n;
  double saved = 0.0;
  for (const auto& st : c.setups)
    if (started[st.id] > 0) saved += (started[st.id] - 1) * st.scalar("simulated_time").value_or(0.0);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6g of the %.6g (%.1f%%)", saved, whole, whole > 0 ? 100.0 * saved / whole : 0.0);
  s.text =
      "The runs whose set-up (relaxation, s_fs ramp, settling before gravity) is the same start from one set-up "
      "job's output instead of repeating it; each is bit-identical to the same run made from the start. " +
      std::to_string(c.setups.size()) + " set-up jobs served " + std::to_string(served) + " runs; the sharing saved " +
      buf + " simulated time units the runs would have taken each from t = 0.";
  Table t;
  t.title = "Set-up jobs";
  const std::vector<std::string> keys = {"wall.s_fs", "droplet_radius_h"};
  t.columns = {"set-up"};
  for (const auto& k : keys) t.columns.push_back(k);
  for (const char* col : {"state", "settled", "settle_time", "static_contact_angle_fit_deg", "simulated_time",
                          "wall_seconds", "jobs", "started_from_it", "reason"})
    t.columns.emplace_back(col);
  for (const auto& st : c.setups) {
    std::vector<Cell> row = {st.id};
    for (const auto& k : keys) row.push_back(number_cell(st.number(k)));
    for (Cell cell : {Cell{st.state}, number_cell(st.scalar("settled")), number_cell(st.scalar("settle_time")),
                      number_cell(st.scalar("static_contact_angle_fit_deg")), number_cell(st.scalar("simulated_time")),
                      Cell{st.wall_seconds}, Cell{static_cast<double>(dependants[st.id])},
                      Cell{static_cast<double>(started[st.id])}, Cell{st.reason}})
      row.push_back(std::move(cell));
    t.add_row(std::move(row));
  }
  s.tables.push_back(std::move(t));
  return s;
}

Section stability_section(const CampaignData& c, int& failed) {
  Section s;
  s.title = "Stability";
  s.text =
      "One row per job: its parameters, state and reason; where the study states a verdict, whether it was "
      "met; the limit that set dt for most steps, the largest Mach number, the density range and the energy "
      "drift where the scene measures it. An unstable run's reason names the step, time and quantity that "
      "diverged.";
  Table t;
  t.title = "Stability of every job";
  const auto keys = c.varying_keys();
  t.columns = {"job"};
  for (const auto& k : keys) t.columns.push_back(k);
  for (const char* col : {"case", "state", "expected", "verdict", "dt_limit", "mach_max", "density_min", "density_max",
                          "energy_drift", "reason"})
    t.columns.emplace_back(col);
  for (const auto& j : c.jobs) {
    std::string expected, verdict;
    if (!j.expect.empty()) {
      expected = j.expect.status + (j.expect.dt_limit.empty() ? "" : ", dt " + j.expect.dt_limit) +
                 (j.expect.guard.empty() ? "" : ", guard " + j.expect.guard);
      const std::string miss = expectation_mismatch(j);
      verdict = miss.empty() ? "met" : "NOT MET: " + miss;
      if (!miss.empty()) ++failed;
    }
    std::vector<Cell> row = {j.id};
    for (const auto& k : keys) {
      if (auto v = j.number(k))
        row.emplace_back(*v);
      else
        row.emplace_back(j.value_text(k));
    }
    for (Cell cell :
         {Cell{j.case_name}, Cell{j.state}, Cell{expected}, Cell{verdict}, Cell{j.text("dt_limit").value_or("")},
          number_cell(j.scalar("mach_max")), number_cell(j.scalar("density_min")), number_cell(j.scalar("density_max")),
          number_cell(j.scalar("energy_drift")), Cell{j.reason}})
      row.push_back(std::move(cell));
    t.add_row(std::move(row));
  }
  s.tables.push_back(without_empty_columns(t));
  return s;
}

// The report's header: one Markdown list item each (`code` spans only).
std::vector<std::string> summary_items(const CampaignData& c) {
  std::map<std::string, int> states;
  std::set<std::string> versions;
  double wall = 0;
  for (const auto& j : c.jobs) {
    ++states[j.state];
    if (!j.code_version.empty()) versions.insert(j.code_version);
    wall += j.wall_seconds;
  }
  std::vector<std::string> items;
  items.push_back("Campaign: `" + c.dir + "` (study `" + c.study.name + "`, stored " + c.created +
                  ", study file SHA-256 " + c.study.text_hash.substr(0, 16) + "...)");
  std::string jobs = "Jobs: " + std::to_string(c.jobs.size());
  for (const auto& [k, n] : states) jobs += ", " + std::to_string(n) + " " + k;
  items.push_back(jobs);
  items.push_back("Wall time of the runs: " + fmt(wall, 5) + " s (sum over jobs)");
  // The campaign's own wall clock: the time while at least one job ran, the union of the jobs'
  // (and set-ups') start-to-finish spans, so the sittings of a resumed campaign without the gaps
  // between them (of each job its last attempt: an interrupted attempt before it is not counted).
  // A job back to pending after an attempt that a stop interrupted (or that failed and is retried)
  // keeps that attempt's span, as a cancelled job its last one: counted, and named apart from the
  // jobs whose last attempt finished them (done, failed, unstable).
  std::vector<std::pair<double, double>> spans;
  std::size_t pending = 0, cancelled = 0;
  for (const auto* list : {&c.setups, &c.jobs})
    for (const auto& j : *list)
      if (j.started > 0 && j.finished >= j.started) {
        spans.emplace_back(j.started, j.finished);
        pending += j.state == "pending";
        cancelled += j.state == "cancelled";
      }
  if (!spans.empty()) {
    std::sort(spans.begin(), spans.end());
    double busy = 0, lo = spans.front().first, hi = spans.front().second, end = hi;
    for (const auto& [a, b] : spans) {
      if (a > hi) busy += hi - lo, lo = a, hi = b;
      hi = std::max(hi, b);
      end = std::max(end, b);
    }
    busy += hi - lo;
    std::string attempts = std::to_string(spans.size()) + " finished jobs";
    if (pending + cancelled > 0) {
      attempts = std::to_string(spans.size()) + " jobs' last attempts (" +
                 std::to_string(spans.size() - pending - cancelled) + " finished";
      if (pending > 0) attempts += ", " + std::to_string(pending) + " back to pending, to be rerun";
      if (cancelled > 0) attempts += ", " + std::to_string(cancelled) + " cancelled";
      attempts += ")";
    }
    items.push_back("Campaign wall clock: " + fmt(busy, 5) + " s (" + fmt(busy / 3600.0, 3) + " h) while any of its " +
                    attempts +
                    " ran (the union of their last attempts' start-to-finish spans, set-ups included: "
                    "its sittings without the gaps between them); " +
                    fmt((end - spans.front().first) / 3600.0, 3) + " h from the first start to the last finish");
  }
  // Jobs that ran in another store and were taken from it (fracsph run --import): how many, and
  // from which files (each file's name without the time of the import).
  std::map<std::string, int> imported;
  for (const auto& j : c.jobs)
    if (!j.imported_from.empty()) ++imported[j.imported_from.substr(0, j.imported_from.rfind(" (imported "))];
  if (!imported.empty()) {
    int n = 0;
    std::string from;
    for (const auto& [file, k] : imported) n += k, from += (from.empty() ? "" : ", ") + ("`" + file + "`");
    items.push_back(
        "Carried from other stores (`fracsph run --import`; each is the same job by its hash, run "
        "elsewhere): " +
        std::to_string(n) + " of the " + std::to_string(c.jobs.size()) + " jobs, from " + from +
        "; `fracsph show` names each one's store");
  }
  std::string v = "Code versions of the results: ";
  bool first = true;
  for (const auto& ver : versions) v += (first ? "" : ", ") + ("`" + ver + "`"), first = false;
  if (versions.empty()) v += "none yet";
  v += " (physics version " + std::to_string(c.study.physics_version) + ")";
  items.push_back(v);
  items.push_back("This report: `fracsph report " + c.dir + "` by fracsph `" + std::string(code_version) +
                  "` (physics version " + std::to_string(physics_version) + ") at " +
                  campaign::iso_time(campaign::unix_now()));
  // A campaign of another physics version resumes only with a build of its own version (`run`
  // refuses it: every job would run again).
  const std::string build = c.study.physics_version == physics_version
                                ? ""
                                : " with a fracsph of physics version " + std::to_string(c.study.physics_version) +
                                      " (this one, version " + std::to_string(physics_version) +
                                      ", refuses to resume it: its results differ)";
  items.push_back("Reproduce: `fracsph run " + c.dir + "`" + build +
                  " (resumes; runs only what is not done), then `fracsph report " + c.dir + "`");
  return items;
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

namespace {
// Sorts CS's levels coarse to fine, their errors against the finest, and Richardson's estimate.
void finish_convergence_series(ConvergenceSeries& cs, bool max_finest) {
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
      // The order must reproduce the ratio of the differences, e21/e32 = r32^p (r21^p − 1)/(r32^p − 1):
      // differences that grow under refinement (outside the asymptotic range) fit no p > 0, and the
      // iteration's |·| would still return one.
      const double model =
          std::isfinite(p) && p > 0 ? std::pow(r32, p) * (std::pow(r21, p) - 1.0) / (std::pow(r32, p) - 1.0) : 0.0;
      const bool consistent = model > 0 && std::abs(model - std::abs(e21 / e32)) <= 1e-6 * std::abs(e21 / e32);
      if (consistent) {
        cs.observed_order = p;
        cs.extrapolated = l3.quantity + e32 / (std::pow(r32, p) - 1.0);
      }
    }
  }
}
}  // namespace

std::vector<ConvergenceSeries> convergence_series(const CampaignData& c) {
  std::vector<ConvergenceSeries> out;
  if (!c.study.convergence) return out;
  const auto& spec = *c.study.convergence;
  // The keys of the other factors that take more than one value (the axis is a factor of its own:
  // the study refuses a zipped one), threads among them too: a series per thread count (the same
  // bits, so the same numbers).
  std::vector<std::string> others;
  for (const auto& f : c.study.factors) {
    if (f.size() < 2 || std::any_of(f.axes.begin(), f.axes.end(), [&](const auto& a) { return a.key == spec.axis; }))
      continue;
    for (const auto& a : f.axes)
      if (!a.key.empty() && std::find(others.begin(), others.end(), a.key) == others.end()) others.push_back(a.key);
  }
  std::vector<ConvergenceSeries> groups;
  for (const auto& j : c.jobs) {
    if (j.state != "done") continue;
    auto a = j.number(spec.axis);
    auto q = j.scalar(spec.quantity);
    if (!a || !q || !std::isfinite(*q)) continue;
    const std::string value = j.group_text(others);
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& s) { return s.group_value == value; });
    if (g == groups.end()) {
      groups.push_back({spec.quantity, spec.axis, group_key_text(others), value, {}, std::nullopt, std::nullopt});
      g = groups.end() - 1;
    }
    g->levels.push_back({*a, *q, j.wall_seconds, 0.0, j.id});
  }
  for (auto& g : groups)
    if (g.levels.size() >= 2) {
      finish_convergence_series(g, spec.finest == "max");
      out.push_back(std::move(g));
    }
  return out;
}

ReportOutput write_report(const CampaignData& c, const std::vector<ScalingFit>& fits) {
  ReportOutput out;
  out.dir = (fs::path(c.dir) / "report").string();
  fs::create_directories(out.dir);
  std::vector<Plot> plots;
  std::vector<Section> sections;
  if (auto s = surface_tension_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = film_surface_tension_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = flow_curve_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = contact_angle_section(c, fits, plots)) sections.push_back(std::move(*s));
  if (auto s = wenzel_section(c)) sections.push_back(std::move(*s));
  if (auto s = sliding_section(c, fits, plots)) sections.push_back(std::move(*s));
  if (auto s = convergence_section(c, plots)) sections.push_back(std::move(*s));
  if (auto s = stages_section(c)) sections.push_back(std::move(*s));
  sections.push_back(stability_section(c, out.expectations_failed));
  Section jobs;
  jobs.title = "Every job";
  jobs.text = "All parameters and results: `fracsph export " + c.dir + " --what results --format csv`.";
  sections.push_back(jobs);

  std::set<std::string> rendered;
  for (const auto& p : plots) {
    if (auto err = render_plot(p, out.dir))
      out.warnings.push_back(*err);
    else
      rendered.insert(p.name), out.plots.push_back(p.name);
  }

  const std::string title = "fracsph report: " + c.study.name;
  std::ostringstream md, html;
  const auto summary = summary_items(c);
  md << "# " << title << "\n\n";
  for (const auto& item : summary) md << "- " << item << "\n";
  md << "\n";
  // Wide tables scroll inside their own box (.table-wrap) rather than widening the page; plots
  // shrink to the column.
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape_html(title)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
          ".table-wrap{overflow-x:auto;max-width:100%;margin:1em 0}"
          "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #bbb;padding:2px 6px}"
          "td.num{white-space:nowrap;text-align:right}"
          "th{background:#eee}code{background:#f4f4f4}figure{margin:1em 0}figure svg{max-width:100%;height:auto}"
          "ul.summary{line-height:1.5}</style></head><body>\n<h1>"
       << escape_html(title) << "</h1>\n<ul class=\"summary\">\n";
  for (const auto& item : summary) html << "<li>" << inline_html(item) << "</li>\n";
  html << "</ul>\n";
  for (const auto& w : out.warnings) {
    md << "> warning: " << w << "\n\n";
    html << "<p><b>warning:</b> " << escape_html(w) << "</p>\n";
  }
  for (const auto& s : sections) {
    md << "## " << s.title << "\n\n" << s.text << "\n\n";
    html << "<h2>" << escape_html(s.title) << "</h2>\n<p>" << inline_html(s.text) << "</p>\n";
    for (const auto& p : s.plots) {
      if (!rendered.count(p)) continue;
      md << "![" << p << "](" << p << ".png)\n\n";
      // Inline SVG: the XML prolog and DOCTYPE gnuplot writes are not HTML.
      const std::string svg = read_file(fs::path(out.dir) / (p + ".svg"));
      const auto at = svg.find("<svg");
      html << "<figure>" << (at == std::string::npos ? svg : svg.substr(at)) << "</figure>\n";
    }
    for (auto t : s.tables) {
      // Job ids shortened to 12 hex digits for reading (exports keep them whole); columns under
      // the reader's names.
      for (std::size_t k = 0; k < t.columns.size(); ++k) {
        if (t.columns[k] == "job")
          for (auto& row : t.rows)
            if (std::holds_alternative<std::string>(row[k])) row[k] = std::get<std::string>(row[k]).substr(0, 12);
        t.columns[k] = display_column(t.columns[k]);
      }
      md << "**" << t.title << "**\n\n" << t.markdown() << "\n";
      html << "<h3>" << escape_html(t.title) << "</h3>\n<div class=\"table-wrap\">\n" << t.html() << "</div>\n";
    }
  }
  html << "</body></html>\n";
  campaign::write_file_atomically((fs::path(out.dir) / "report.md").string(), md.str());
  campaign::write_file_atomically((fs::path(out.dir) / "report.html").string(), html.str());
  return out;
}

}  // namespace fracsph::reports
