// The analysis layer: least squares and the scaling-law fit against known lines, exclusions,
// exports that parse back to the same numbers, Richardson extrapolation, and reports whose
// plots hold one marker per done job and the fitted lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "campaign/store.hpp"
#include "campaign/study.hpp"
#include "reports/report.hpp"
#include "reports/scaling_fit.hpp"
#include "reports/tables.hpp"
#include "solver/version.hpp"
#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;
using namespace fracsph;
using namespace fracsph::reports;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// RFC 4180 reader, enough for the round trip: quoted fields with "" and commas, CRLF rows.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false, in_field = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (ch == '"')
        quoted = false;
      else
        field += ch;
    } else if (ch == '"') {
      quoted = in_field = true;
    } else if (ch == ',') {
      rows.back().push_back(field), field.clear();
    } else if (ch == '\r') {
    } else if (ch == '\n') {
      rows.back().push_back(field), field.clear();
      rows.emplace_back();
    } else {
      field += ch, in_field = true;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

// Markers gnuplot drew: each point and each key sample of a marker series is one coloured
// <use xlink:href='#gpPtN' transform='translate(...) ...' color='...'/> (with error bars gnuplot
// first paints a white one under it, not counted). Plain string search: std::regex trips GCC 12's
// maybe-uninitialized warning in the sanitizer build.
int svg_markers(const std::string& svg) {
  int n = 0;
  for (std::size_t at = svg.find("<use xlink:href='#gpPt"); at != std::string::npos;
       at = svg.find("<use xlink:href='#gpPt", at + 1)) {
    const std::size_t end = svg.find("/>", at);
    const std::string tag = svg.substr(at, end - at);
    if (tag.find("transform='translate(") == std::string::npos) continue;  // a definition, not a marker
    if (tag.find("color='#FFFFFF'") != std::string::npos) continue;
    ++n;
  }
  return n;
}
// Plot groups gnuplot wrote (one per series drawn).
int svg_series(const std::string& svg) {
  int n = 0;
  for (std::size_t at = svg.find("<g id=\"gnuplot_plot_"); at != std::string::npos;
       at = svg.find("<g id=\"gnuplot_plot_", at + 1))
    ++n;
  return n;
}

// The plot group gnuplot wrote for the series whose legend title starts with `title`: from its
// <g id="gnuplot_plot_N" ><title>…</title> to the next group (or the end). Empty if none.
std::string svg_group(const std::string& svg, const std::string& title) {
  const std::string open = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const std::size_t t = svg.find("<title>", at);
    if (t == std::string::npos || svg.compare(t + 7, title.size(), title) != 0) continue;
    const std::size_t next = svg.find(open, at + 1);
    return svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
  }
  return "";
}
// Every value of attr='…' in a piece of SVG (gnuplot quotes these with single quotes), spaces
// dropped ("rgb(  0, 114, 178)" -> "rgb(0,114,178)").
std::vector<std::string> svg_attr(const std::string& svg, const std::string& attr) {
  std::vector<std::string> out;
  const std::string key = " " + attr + "='";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const std::size_t from = at + key.size(), end = svg.find('\'', from);
    std::string v;
    for (char ch : svg.substr(from, end - from))
      if (ch != ' ') v += ch;
    out.push_back(v);
  }
  return out;
}
// The colour of a marker series' points (the <use> markers, without gnuplot's white underlay).
std::string marker_color(const std::string& group) {
  for (const auto& c : svg_attr(group, "color"))
    if (c != "#FFFFFF" && c != "white") return c;
  return "";
}
// Error bars: the path segments gnuplot draws in a marker series' group (a series of plain
// points has only <use> markers).
int svg_paths(const std::string& group) {
  int n = 0;
  for (std::size_t at = group.find("<path "); at != std::string::npos; at = group.find("<path ", at + 1)) ++n;
  return n;
}
// The axis tick labels: <text><tspan …> 0.02</tspan></text>, as numbers.
std::vector<double> svg_tick_values(const std::string& svg) {
  std::vector<double> out;
  const std::string key = "<text><tspan font-family=\"sans\" >";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const std::size_t from = at + key.size();
    const std::string v = svg.substr(from, svg.find('<', from) - from);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end != v.c_str()) out.push_back(d);
  }
  return out;
}
// The HTML of the table that follows <h3>TITLE… in a report.
std::string html_table_after(const std::string& html, const std::string& h3_title) {
  const std::size_t h = html.find("<h3>" + h3_title);
  if (h == std::string::npos) return "";
  const std::size_t from = html.find("<table", h), to = html.find("</table>", h);
  return from == std::string::npos ? "" : html.substr(from, to - from);
}
int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

constexpr double kGamma1 = 0.0357, kDelta1 = 0.0021;  // s_fs = 0.01
constexpr double kGamma3 = 0.0210, kDelta3 = 0.0010;  // s_fs = 0.03

// A sliding-drop campaign whose results are written from known lines with noise: the store,
// the study copy and one result per job, as a worker would leave them. Two jobs are special:
// one unstable, one that never moved.
// With CASES (study text), a case on a self-affine wall slides at half the speed, less 0.004
// (kDeltaRough): γ/2 and Δθ + 0.004.
constexpr double kDeltaRough = 0.004;
fs::path synthetic_sliding_campaign(const std::string& name, double noise, const std::string& group_by = "wall.s_fs",
                                    const std::string& cases = "") {
  const fs::path dir = fracsph::testing::scratch_dir("fracsph_analysis", name);
  const std::string text =
      "study: synthetic-fig5\nscene: inclined_wall\ndroplet_radius_h: 1.5\n"
      "grid:\n  bond: [0.3, 0.6, 0.9, 1.2]\n  inclination_deg: [20, 45, 70]\n  wall.s_fs: [0.01, 0.03]\n" +
      cases + "fit: {law: ca_vs_bo_sin_alpha, group_by: " + group_by +
      "}\nexclude: {min_capillary_number: 1e-4}\n"
      "share_setup: false\n";  // results written by hand for the runs alone
  { std::ofstream(dir / "study.yaml") << text; }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::size_t k = 0;
  while (auto claim = store.claim_next(60)) {
    const auto job = store.job(claim->id);
    const double bo = job->params.at("bond").get<double>(), alpha = job->params.at("inclination_deg").get<double>();
    const double sfs = job->params.at("wall.s_fs").get<double>();
    const double x = bo * std::sin(alpha * std::numbers::pi / 180.0);
    const bool rough = job->params.contains("wall.surface") && job->params.at("wall.surface") == "self_affine";
    double ca = (rough ? 0.5 : 1.0) * (sfs < 0.02 ? kGamma1 : kGamma3) * x - (sfs < 0.02 ? kDelta1 : kDelta3) -
                (rough ? kDeltaRough : 0.0) + noise * n01(rng);
    std::string status = "ok", reason;
    if (k == 3) status = "unstable", reason = "density diverged at step 10, t = 0.5: synthetic";
    if (k == 5) ca = 1e-6;  // never moved
    nlohmann::json result = {{"status", status},
                             {"reason", reason},
                             {"capillary_number", ca},
                             // Ca = mu v / sigma at mu / sigma = 0.1; v known to 5%
                             {"front_velocity", 10.0 * ca},
                             {"front_velocity_stderr", 0.5 * std::abs(ca)},
                             {"bond_sin_alpha", x},
                             // v∞ 25% above the measured velocity, Re = 1000 Ca
                             {"capillary_number_terminal", 1.25 * ca},
                             {"velocity_last_over_terminal", 0.8},
                             {"reynolds_number", 1000.0 * ca},
                             {"bond_number", bo},
                             {"steady", 1.0},
                             {"film_fraction", 0.0},
                             // every fourth drop had not settled when gravity came on: its
                             // angle (150°) must not enter the system's static angle
                             {"static_contact_angle_fit_deg", k % 4 == 1   ? 150.0
                                                              : sfs < 0.02 ? 120.0
                                                                           : 77.0},
                             {"static_height_drift", k % 4 == 1 ? 0.05 : 0.002},
                             // front and rear angles 7 (s_fs 0.01) or 12 degrees apart, with
                             // one drop per system far off (outside the median's reach)
                             {"contact_angle_advancing_deg", k % 12 == 0  ? 170.0
                                                             : sfs < 0.02 ? 123.5
                                                                          : 83.0},
                             {"contact_angle_receding_deg", k % 12 == 0  ? 10.0
                                                            : sfs < 0.02 ? 116.5
                                                                         : 71.0},
                             {"contact_angle_hysteresis_deg", k % 12 == 0  ? 160.0
                                                              : sfs < 0.02 ? 7.0
                                                                           : 12.0},
                             {"dt_limit", "sound_speed"},
                             {"code_version", "synthetic"}};
    nlohmann::json file = {{"token", claim->token}, {"result", result}, {"wall_seconds", 1.0 + static_cast<double>(k)}};
    EXPECT_TRUE(store.ingest(claim->id, file, 1));
    ++k;
  }
  return dir;
}

}  // namespace

TEST(StudentT, QuantilesMatchTables) {
  EXPECT_NEAR(student_t_975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_975(10), 2.228, 1e-3);
  EXPECT_NEAR(student_t_975(40), 2.021, 1e-3);
  EXPECT_NEAR(student_t_975(100), 1.984, 1e-3);
  EXPECT_THROW(student_t_975(0), std::invalid_argument);
}

TEST(LeastSquares, RecoversAKnownLineWithinTwoStandardErrors) {
  // 40 noisy points of y = 0.5 x - 0.2; the estimate lies within 2 standard errors of the truth
  // and the standard error matches sigma / sqrt(sum (x - mean)^2) within 25%.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i) {
    x.push_back(0.05 * i);
    y.push_back(0.5 * x.back() - 0.2 + noise(rng));
  }
  const auto f = least_squares_line(x, y);
  ASSERT_TRUE(f.slope_stderr && f.intercept_stderr);
  EXPECT_LT(std::abs(f.slope - 0.5), 2 * *f.slope_stderr);
  EXPECT_LT(std::abs(f.intercept + 0.2), 2 * *f.intercept_stderr);
  double mx = 0, sxx = 0;
  for (double v : x) mx += v / 40;
  for (double v : x) sxx += (v - mx) * (v - mx);
  EXPECT_NEAR(*f.slope_stderr, 0.05 / std::sqrt(sxx), 0.25 * 0.05 / std::sqrt(sxx));
  EXPECT_NEAR(*f.slope_ci95, student_t_975(38) * *f.slope_stderr, 1e-12);
  EXPECT_GT(f.r_squared, 0.9);
  EXPECT_EQ(f.residuals.size(), 40u);
  // An exact line: zero residuals, R^2 = 1; two points: no uncertainties; all x equal: refused.
  const auto exact = least_squares_line({1, 2, 3}, {1, 3, 5});
  EXPECT_NEAR(exact.slope, 2, 1e-12);
  EXPECT_NEAR(exact.intercept, -1, 1e-12);
  EXPECT_NEAR(exact.r_squared, 1, 1e-12);
  EXPECT_FALSE(least_squares_line({1, 2}, {1, 3}).slope_stderr);
  EXPECT_THROW(least_squares_line({1, 1, 1}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(least_squares_line({1}, {1}), std::invalid_argument);
}

// fit.group_by as a list, with the case name: one fit per (case, s_fs), in the order of the
// cases' names and the numbers; γ halves and Δθ grows by 0.004 on the rough case.
TEST(ScalingFit, FitsPerCombinationOfTheGroupKeysAndTheCase) {
  const auto dir = synthetic_sliding_campaign(
      "fit-cases", 2e-5, "[case, wall.s_fs]",
      "cases:\n  - {name: flat}\n  - {name: rough, wall.surface: self_affine, wall.roughness_rms_h: 0.6}\n");
  const auto c = load_campaign(dir.string());
  ASSERT_EQ(c.jobs.size(), 48u);
  const auto fits = fit_scaling_law(c);
  ASSERT_EQ(fits.size(), 4u);
  const char* names[] = {"flat, 0.01", "flat, 0.03", "rough, 0.01", "rough, 0.03"};
  for (std::size_t g = 0; g < 4; ++g) {
    const auto& f = fits[g];
    EXPECT_EQ(f.group_key, "case, wall.s_fs");
    EXPECT_EQ(f.group_value, names[g]);
    ASSERT_TRUE(f.line && f.line->slope_stderr) << f.group_value << ": " << f.status;
    const bool rough = g >= 2, s03 = g % 2 == 1;
    const double gamma = (rough ? 0.5 : 1.0) * (s03 ? kGamma3 : kGamma1);
    const double delta = (s03 ? kDelta3 : kDelta1) + (rough ? kDeltaRough : 0.0);
    EXPECT_LT(std::abs(*f.gamma() - gamma), 3 * *f.line->slope_stderr + 1e-9) << f.group_value;
    EXPECT_LT(std::abs(*f.delta_theta() - delta), 3 * *f.line->intercept_stderr + 1e-9) << f.group_value;
  }
  const auto r = fracsph::testing::run_fracsph("export " + dir.string() + " --what fits --format csv");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"rough, 0.03\""), std::string::npos) << r.output;
  // The report says which systems pin and where their drops start to move (Δθ/γ).
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("Pinning (Δθ above twice its standard error) in case, "), std::string::npos) << md;
  const std::string tag = "rough, 0.03: Δθ = ", onset = "onset at Bo sin α = ";
  const auto at = md.find(tag);
  ASSERT_NE(at, std::string::npos) << md;
  EXPECT_NEAR(std::stod(md.substr(at + tag.size())), kDelta3 + kDeltaRough, 1e-4);
  const auto on = md.find(onset, at);
  ASSERT_NE(on, std::string::npos) << md.substr(at, 200);
  EXPECT_NEAR(std::stod(md.substr(on + onset.size())), (kDelta3 + kDeltaRough) / (0.5 * kGamma3), 0.01);
  fs::remove_all(dir);
}

TEST(ScalingFit, RecoversGammaAndDeltaThetaPerSystemAndListsExclusions) {
  const auto dir = synthetic_sliding_campaign("fit", 2e-4);
  const auto c = load_campaign(dir.string());
  ASSERT_EQ(c.jobs.size(), 24u);
  const auto fits = fit_scaling_law(c);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[0].group_value, "0.01");
  EXPECT_EQ(fits[1].group_value, "0.03");
  const double gammas[] = {kGamma1, kGamma3}, deltas[] = {kDelta1, kDelta3};
  std::size_t excluded = 0, used = 0;
  for (int g = 0; g < 2; ++g) {
    const auto& f = fits[static_cast<std::size_t>(g)];
    ASSERT_TRUE(f.line && f.line->slope_stderr) << f.status;
    EXPECT_LT(std::abs(*f.gamma() - gammas[g]), 2 * *f.line->slope_stderr) << f.group_value;
    EXPECT_LT(std::abs(*f.delta_theta() - deltas[g]), 2 * *f.line->intercept_stderr) << f.group_value;
    EXPECT_EQ(f.status, "ok");
    ASSERT_TRUE(f.static_contact_angle_deg);
    EXPECT_NEAR(*f.static_contact_angle_deg, g == 0 ? 120.0 : 77.0, 1e-9);
    excluded += f.excluded.size();
    used += f.points.size();
    for (const auto& e : f.excluded) {
      const bool known = e.reason.rfind("state unstable: density diverged", 0) == 0 ||
                         e.reason.rfind("never moved (below onset)", 0) == 0;
      EXPECT_TRUE(known) << e.reason;
    }
  }
  EXPECT_EQ(excluded, 2u);
  EXPECT_EQ(used, 22u);
  // k = 1, 5, …, 21: six done drops unsettled, none averaged.
  EXPECT_EQ(fits[0].static_contact_angle_unsettled + fits[1].static_contact_angle_unsettled, 6);

  // `fracsph fit` stores one row per system; a second fit replaces them.
  ASSERT_EQ(fracsph::testing::run_fracsph("fit " + dir.string()).code, 0);
  const auto again = fracsph::testing::run_fracsph("fit " + dir.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("2 job(s) excluded"), std::string::npos) << again.output;
  campaign::Store store((dir / "campaign.db").string(), true);
  auto q = store.db().prepare("SELECT COUNT(*), MIN(group_key) FROM fits WHERE study = 'synthetic-fig5'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 2);
  EXPECT_EQ(q.text(1), "wall.s_fs=0.01");
  fs::remove_all(dir);
}

TEST(ScalingFit, StrictRulesExcludeUnsteadyAndTailedDrops) {
  const auto dir = synthetic_sliding_campaign("rules", 0.0);
  auto c = load_campaign(dir.string());
  c.jobs[0].scalars["steady"] = 0.0;
  c.jobs[1].scalars["film_fraction"] = 0.5;
  const auto fits = fit_scaling_law(c);
  std::vector<std::string> reasons;
  for (const auto& f : fits)
    for (const auto& e : f.excluded) reasons.push_back(e.reason);
  ASSERT_EQ(reasons.size(), 4u);
  EXPECT_EQ(std::count_if(reasons.begin(), reasons.end(),
                          [](const std::string& r) { return r.rfind("not steady (steady = 0", 0) == 0; }),
            1);
  EXPECT_EQ(std::count_if(reasons.begin(), reasons.end(),
                          [](const std::string& r) { return r.rfind("left a tail or broke up", 0) == 0; }),
            1);
  // Without noise the line is exact.
  EXPECT_NEAR(*fits[1].gamma(), kGamma3, 1e-12);
  fs::remove_all(dir);
}

// Issue 13: Ca from the measured velocity, v∞ beside it; a supersonic fit, an unsteady drop
// and an unsettled one are excluded with their reasons (require_settled can be turned off).
TEST(ScalingFit, ExcludesSupersonicUnsteadyAndUnsettledDropsWithTheReason) {
  const auto dir = synthetic_sliding_campaign("issue13", 0.0);
  auto c = load_campaign(dir.string());
  for (auto& j : c.jobs) {
    const double ca = j.scalars["capillary_number"];
    j.scalars["velocity_last"] = ca * 0.21 / 0.03;
    j.scalars["velocity_terminal"] = 1.05 * j.scalars["velocity_last"];
    j.scalars["capillary_number_terminal"] = 1.05 * ca;
    j.scalars["velocity_terminal_mach"] = 0.01;
    j.scalars["settled"] = 1.0;
  }
  c.jobs[0].scalars["velocity_terminal_mach"] = 0.15;
  c.jobs[1].scalars["steady"] = 0.0;
  c.jobs[1].texts["steady_reason"] = "velocity_last = 0.01 is 0.5 of velocity_terminal = 0.02 (outside [0.9, 1.11])";
  c.jobs[2].scalars["settled"] = 0.0;
  c.jobs[2].texts["settle_reason"] = "not settled: settle.max_time 300 after set-up passed";
  auto reasons_of = [](const std::vector<ScalingFit>& fits) {
    std::map<std::string, std::string> r;
    for (const auto& f : fits)
      for (const auto& e : f.excluded) r[e.job] = e.reason;
    return r;
  };
  const auto fits = fit_scaling_law(c);
  auto reasons = reasons_of(fits);
  EXPECT_EQ(reasons[c.jobs[0].id].rfind("supersonic_fit: velocity_terminal = ", 0), 0u) << reasons[c.jobs[0].id];
  EXPECT_NE(reasons[c.jobs[0].id].find("> max_terminal_mach 0.1"), std::string::npos) << reasons[c.jobs[0].id];
  EXPECT_EQ(reasons[c.jobs[1].id].rfind("not steady (steady = 0", 0), 0u) << reasons[c.jobs[1].id];
  EXPECT_NE(reasons[c.jobs[1].id].find("is 0.5 of velocity_terminal"), std::string::npos) << reasons[c.jobs[1].id];
  EXPECT_EQ(reasons[c.jobs[2].id],
            "not settled before gravity (settled = 0): not settled: settle.max_time 300 after set-up passed");
  EXPECT_EQ(reasons.size(), 5u);  // with the unstable job and the one that never moved
  // The points carry both velocities; the line is through the measured Ca (exact without noise).
  const auto j = fits[1].to_json();
  ASSERT_FALSE(j["points"].empty());
  EXPECT_TRUE(j["points"][0]["velocity_last"].is_number());
  EXPECT_NEAR(j["points"][0]["capillary_number_terminal"].get<double>(),
              1.05 * j["points"][0]["capillary_number"].get<double>(), 1e-12);
  EXPECT_NEAR(*fits[1].gamma(), kGamma3, 1e-12);
  // Rules off: all three come back.
  c.study.exclusion.require_settled = false;
  c.study.exclusion.require_steady = false;
  c.study.exclusion.max_terminal_mach = 0.2;
  EXPECT_EQ(reasons_of(fit_scaling_law(c)).size(), 2u);
  fs::remove_all(dir);
}

// The report's header states the campaign's own wall clock (issue 15: "the campaign's wall time,
// stated in the report"): the union of the jobs' start-to-finish spans, so overlapping workers
// count once and the gap between two sittings not at all. Spans [100, 200] and [150, 300] (two
// workers) and [1000, 1100] (a second sitting): 300 s busy, 1000 s from first start to last finish.
TEST(Report, HeaderStatesTheCampaignsWallClockWithoutTheGapsBetweenSittings) {
  const auto dir = synthetic_sliding_campaign("wall_clock", 0.0);
  {
    campaign::Store store((dir / "campaign.db").string());
    store.db().exec("UPDATE jobs SET started = NULL, finished = NULL");
    store.db().exec("UPDATE jobs SET started = 100, finished = 200 WHERE seq = (SELECT MIN(seq) FROM jobs)");
    store.db().exec("UPDATE jobs SET started = 150, finished = 300 WHERE seq = (SELECT MIN(seq) + 1 FROM jobs)");
    store.db().exec("UPDATE jobs SET started = 1000, finished = 1100 WHERE seq = (SELECT MIN(seq) + 2 FROM jobs)");
  }
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("Campaign wall clock: 300 s (0.0833 h) while any of its 3 finished jobs ran"), std::string::npos)
      << md.substr(0, 1200);
  EXPECT_NE(md.find("0.278 h from the first start to the last finish"), std::string::npos) << md.substr(0, 1200);
  // An attempt interrupted by a stop leaves its job pending with the attempt's span: counted, and
  // named as interrupted, not as a finished job.
  {
    campaign::Store store((dir / "campaign.db").string());
    store.db().exec("UPDATE jobs SET state = 'pending' WHERE seq = (SELECT MIN(seq) + 2 FROM jobs)");
  }
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto again = slurp(dir / "report" / "report.md");
  EXPECT_NE(again.find("Campaign wall clock: 300 s (0.0833 h) while any of its 3 jobs' last attempts (2 finished, 1 "
                       "back to pending, to be rerun) ran"),
            std::string::npos)
      << again.substr(0, 1200);
  // A cancelled job's last attempt is named as such (cancel leaves a failed job's span).
  {
    campaign::Store store((dir / "campaign.db").string());
    store.db().exec("UPDATE jobs SET state = 'cancelled' WHERE seq = (SELECT MIN(seq) + 1 FROM jobs)");
  }
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto third = slurp(dir / "report" / "report.md");
  EXPECT_NE(third.find("its 3 jobs' last attempts (1 finished, 1 back to pending, to be rerun, 1 cancelled) ran"),
            std::string::npos)
      << third.substr(0, 1200);
  fs::remove_all(dir);
}

// A drop stopped pinned (stop.pinned_time) is below the onset even when its residual drift gives
// a Ca above exclude.min_capillary_number (up to 0.05 h / 500 = 1e-4 with the studies' keys): it
// is left out with the reason, and the fit of its system stands on the other drops.
TEST(ScalingFit, ExcludesAPinnedDropWhateverItsResidualCa) {
  const auto dir = synthetic_sliding_campaign("pinned", 0.0);
  auto c = load_campaign(dir.string());
  for (auto& j : c.jobs) j.scalars["settled"] = 1.0;
  auto pinned = std::find_if(c.jobs.begin(), c.jobs.end(), [&](const auto& j) {
    return j.state == "done" && j.scalars.at("capillary_number") > c.study.exclusion.min_capillary_number;
  });
  ASSERT_NE(pinned, c.jobs.end());
  pinned->texts["stop_reason"] = "pinned";
  const auto fits = fit_scaling_law(c);
  std::map<std::string, std::string> reasons;
  for (const auto& f : fits)
    for (const auto& e : f.excluded) reasons[e.job] = e.reason;
  EXPECT_EQ(reasons[pinned->id], "pinned (stop.pinned_time): its front did not move at full gravity, below the onset");
  EXPECT_EQ(reasons.size(), 3u);  // with the unstable job and the one that never moved
  fs::remove_all(dir);
}

// A drop stopped by stop.max_mach: its measured velocity is beyond the limit while its fit did not
// converge (no v∞). It is excluded by the measured Mach number, with the stop named; one below the
// limit and results without velocity_last_mach (before the key) are not judged by it.
TEST(ScalingFit, ExcludesADropWhoseMeasuredVelocityLeftWeaklyCompressibleFlow) {
  const auto dir = synthetic_sliding_campaign("measured-mach", 0.0);
  auto c = load_campaign(dir.string());
  for (auto& j : c.jobs) j.scalars["settled"] = 1.0;
  c.jobs[0].scalars["velocity_last"] = 0.12;
  c.jobs[0].scalars["velocity_last_mach"] = 0.123;
  c.jobs[0].texts["stop_reason"] = "front_velocity_above_max_mach";
  c.jobs[1].scalars["velocity_last_mach"] = 0.099;
  // Both above the limit: the fit's v∞ is named first (as for results before the key).
  c.jobs[2].scalars["velocity_last_mach"] = 0.12;
  c.jobs[2].scalars["velocity_terminal_mach"] = 0.15;
  const auto fits = fit_scaling_law(c);
  std::map<std::string, std::string> reasons;
  for (const auto& f : fits)
    for (const auto& e : f.excluded) reasons[e.job] = e.reason;
  EXPECT_EQ(reasons[c.jobs[0].id],
            "supersonic: the measured velocity_last = 0.12 is 0.123 of the sound speed > max_terminal_mach 0.1 "
            "(beyond weakly compressible flow; stop: front_velocity_above_max_mach)");
  EXPECT_EQ(reasons.count(c.jobs[1].id), 0u) << reasons[c.jobs[1].id];
  EXPECT_EQ(reasons[c.jobs[2].id].rfind("supersonic_fit: velocity_terminal", 0), 0u) << reasons[c.jobs[2].id];
  EXPECT_EQ(reasons.size(), 4u);  // with the unstable job and the one that never moved
  fs::remove_all(dir);
}

TEST(Export, CsvJsonAndMarkdownParseBackToTheSameNumbers) {
  const auto dir = synthetic_sliding_campaign("export", 2e-4);
  const auto c = load_campaign(dir.string());
  const auto fits = fit_scaling_law(c);
  for (const auto& table : {fits_table(fits), results_table(c)}) {
    const auto rows = parse_csv(table.csv());
    ASSERT_EQ(rows.size(), table.rows.size() + 1) << table.title;
    EXPECT_EQ(rows[0], table.columns);
    const auto json = nlohmann::json::parse(table.json().dump());
    ASSERT_EQ(json.size(), table.rows.size());
    const std::string md = table.markdown();
    std::vector<std::string> md_lines;
    std::stringstream ms(md);
    for (std::string line; std::getline(ms, line);) md_lines.push_back(line);
    ASSERT_EQ(md_lines.size(), table.rows.size() + 2);
    int numbers = 0;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      std::vector<std::string> md_cells;
      std::stringstream ls(md_lines[r + 2].substr(1));
      for (std::string cell; std::getline(ls, cell, '|');) md_cells.push_back(cell.substr(1, cell.size() - 2));
      ASSERT_EQ(md_cells.size(), table.columns.size());
      for (std::size_t k = 0; k < table.columns.size(); ++k) {
        const auto& cell = table.rows[r][k];
        const auto& js = json[r][table.columns[k]];
        if (std::holds_alternative<double>(cell)) {
          const double v = std::get<double>(cell);
          EXPECT_EQ(std::stod(rows[r + 1][k]), v) << table.columns[k];                     // CSV: exact
          EXPECT_EQ(js.get<double>(), v) << table.columns[k];                              // JSON: exact
          EXPECT_NEAR(std::stod(md_cells[k]), v, 1e-5 * std::abs(v)) << table.columns[k];  // 6 digits
          ++numbers;
        } else if (std::holds_alternative<std::string>(cell)) {
          EXPECT_EQ(rows[r + 1][k], std::get<std::string>(cell));
          EXPECT_EQ(js.get<std::string>(), std::get<std::string>(cell));
        } else {
          EXPECT_EQ(rows[r + 1][k], "");
          EXPECT_TRUE(js.is_null());
        }
      }
    }
    EXPECT_GT(numbers, 10) << table.title;
  }
  // The command line writes the same table, to a file.
  const auto out = dir / "fits.json";
  ASSERT_EQ(
      fracsph::testing::run_fracsph("export " + dir.string() + " --what fits --format json --out " + out.string()).code,
      0);
  const auto j = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["gamma"].get<double>(), *fits[1].gamma());
  EXPECT_EQ(fracsph::testing::run_fracsph("export " + dir.string() + " --format xml").code, 2);
  const auto bad = fracsph::testing::run_fracsph("export " + (dir / "nothing").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("not a campaign directory"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

TEST(Report, SlidingPlotHasOneMarkerPerDoneJobAndTheFittedLines) {
  const auto dir = synthetic_sliding_campaign("report", 2e-4);
  const auto r = fracsph::testing::run_fracsph("report " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto svg = slurp(dir / "report" / "fig5_scaling.svg");
  ASSERT_FALSE(svg.empty());
  EXPECT_TRUE(fs::exists(dir / "report" / "fig5_scaling.png"));
  // 23 done jobs (one unstable): 22 fitted + 1 excluded (never moved) as markers, one key sample
  // per marker series (2 systems + the excluded series), and two fitted lines.
  EXPECT_EQ(svg_markers(svg), 23 + 3);
  // ... and the paper's band Ca / (Bo sin alpha) = 0.002-0.003 (two dashed lines).
  EXPECT_EQ(svg_series(svg), 3 + 2 + 2);
  const auto html = slurp(dir / "report" / "report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("![fig5_scaling](fig5_scaling.png)"), std::string::npos);
  EXPECT_NE(md.find("| 0.03 |"), std::string::npos);
  fs::remove_all(dir);
}

// The velocities table beside the paper: per system the ranges of the measured Ca, of Ca from
// v∞ and of Re over its done drops, the paper's Re_max where it gives one (s_fs = 0.03: 302),
// and the median Ca/(Bo sin α) against 0.0025; the report's text says the same ratio.
TEST(Report, VelocitiesTableSetsMeasuredAndTerminalCaAndReBesideThePaper) {
  const auto dir = synthetic_sliding_campaign("velocities", 0.0);
  const auto r = fracsph::testing::run_fracsph("export " + dir.string() + " --what velocities --format csv");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = parse_csv(r.output);
  ASSERT_EQ(rows.size(), 3u) << r.output;  // header + two systems
  const auto& h = rows[0];
  auto col = [&h](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return static_cast<std::size_t>(it - h.begin());
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const bool s03 = row[0] == "0.03";
    const double gamma = s03 ? kGamma3 : kGamma1, delta = s03 ? kDelta3 : kDelta1;
    // Exact lines: Ca over the grid's Bo sin α, the never-moved drop (1e-6) among the done ones.
    double lo = 1e300, hi = -1e300;
    for (double bo : {0.3, 0.6, 0.9, 1.2})
      for (double a : {20.0, 45.0, 70.0}) {
        const double ca = gamma * bo * std::sin(a * std::numbers::pi / 180.0) - delta;
        lo = std::min(lo, ca), hi = std::max(hi, ca);
      }
    EXPECT_NEAR(std::stod(row[col("ca_max")]), hi, 1e-12 + 1e-9 * hi) << row[0];
    EXPECT_NEAR(std::stod(row[col("ca_terminal_max")]), 1.25 * hi, 1e-9 * hi) << row[0];
    EXPECT_NEAR(std::stod(row[col("re_max")]), 1000.0 * hi, 1e-9 * 1000 * hi) << row[0];
    EXPECT_NEAR(std::stod(row[col("median_v_last_over_v_terminal")]), 0.8, 1e-12);
    EXPECT_GE(std::stod(row[col("ca_min")]), 0.0);
    EXPECT_LE(std::stod(row[col("ca_min")]), lo + 1e-12);
    if (s03) {
      EXPECT_EQ(std::stod(row[col("paper_re_max")]), 302.0);
      EXPECT_NEAR(std::stod(row[col("re_max_over_paper")]), 1000.0 * hi / 302.0, 1e-9);
    } else {
      EXPECT_TRUE(row[col("paper_re_max")].empty()) << "the paper gives no Re_max at s_fs = " << row[0];
    }
    const double med = std::stod(row[col("median_ca_over_bo_sin_alpha")]);
    EXPECT_GT(med, 0.5 * gamma);
    EXPECT_LT(med, gamma);  // Δθ > 0 pulls every Ca/(Bo sin α) below γ
    EXPECT_NEAR(std::stod(row[col("median_over_paper_0.0025")]), med / 0.0025, 1e-9 * med / 0.0025);
    // Medians over the system's done drops.
    EXPECT_EQ(std::stod(row[col("median_hysteresis_deg")]), s03 ? 12.0 : 7.0) << row[0];
    EXPECT_EQ(std::stod(row[col("median_advancing_deg")]), s03 ? 83.0 : 123.5) << row[0];
    EXPECT_EQ(std::stod(row[col("median_receding_deg")]), s03 ? 71.0 : 116.5) << row[0];
  }
  const auto rep = fracsph::testing::run_fracsph("report " + dir.string());
  ASSERT_EQ(rep.code, 0) << rep.output;
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("Sliding velocities per system, beside the paper"), std::string::npos);
  EXPECT_NE(md.find("× the paper's middle value 0.0025"), std::string::npos);
  EXPECT_EQ(md.find("10–15×"), std::string::npos) << "a fixed claim of the old model";
  fs::remove_all(dir);
}

// What a paper's reader sees: the header as HTML, tables in scrolling boxes, fit lines in the
// colour of their points, error bars from the stored standard errors, physical axis ranges,
// Greek letters, the paper's values dashed, identical set-ups once, stability as a job table.
TEST(Report, ReadsAsAPaperInHtmlAndSvg) {
  const auto dir = synthetic_sliding_campaign("paper", 2e-4);
  const auto r = fracsph::testing::run_fracsph("report " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto html = slurp(dir / "report" / "report.html");
  const auto fig4 = slurp(dir / "report" / "fig4_contact_angle.svg");
  const auto fig5 = slurp(dir / "report" / "fig5_scaling.svg");
  ASSERT_FALSE(html.empty());
  ASSERT_FALSE(fig4.empty());
  ASSERT_FALSE(fig5.empty());

  // The header is an HTML list with code spans, not Markdown in <pre>; no backtick reaches the page.
  EXPECT_EQ(html.find("<pre"), std::string::npos);
  EXPECT_NE(html.find("<ul class=\"summary\">\n<li>Campaign: <code>"), std::string::npos) << html.substr(0, 1500);
  EXPECT_EQ(html.find("- Campaign:"), std::string::npos);
  EXPECT_EQ(html.find('`'), std::string::npos);
  EXPECT_NE(html.find("<code>fracsph export "), std::string::npos);

  // Every table scrolls inside its own box.
  EXPECT_NE(html.find(".table-wrap{overflow-x:auto"), std::string::npos);
  const int tables = count_of(html, "<table>");
  EXPECT_GE(tables, 4);
  EXPECT_EQ(count_of(html, "<div class=\"table-wrap\">\n<table>"), tables);

  // Each fit line has the colour of its points; the two systems differ.
  for (const std::string sfs : {"0.01", "0.03"}) {
    const auto pts = svg_group(fig5, "s_fs = " + sfs);
    const auto fit = svg_group(fig5, "fit s_fs = " + sfs + ": γ = ");
    ASSERT_FALSE(pts.empty()) << sfs;
    ASSERT_FALSE(fit.empty()) << sfs;
    const auto strokes = svg_attr(fit, "stroke");
    ASSERT_FALSE(strokes.empty()) << fit;
    EXPECT_EQ(strokes.back(), marker_color(pts)) << sfs;
    EXPECT_NE(marker_color(pts), "");
  }
  EXPECT_NE(marker_color(svg_group(fig5, "s_fs = 0.01")), marker_color(svg_group(fig5, "s_fs = 0.03")));

  // Error bars where a standard error is stored: Ca (from that of the front velocity) per drop,
  // and each system's mean static angle in Fig. 4; the excluded drop's series has none.
  EXPECT_GT(svg_paths(svg_group(fig5, "s_fs = 0.01")), 0);
  EXPECT_GT(svg_paths(svg_group(fig5, "s_fs = 0.03")), 0);
  EXPECT_EQ(svg_paths(svg_group(fig5, "excluded from the fits")), 0);
  EXPECT_GT(svg_paths(svg_group(fig4, "mean per system")), 0);
  // Inclined-wall static angles store no standard error: plain markers.
  EXPECT_EQ(svg_paths(svg_group(fig4, "R / h = 1.5")), 0);

  // Physical ranges: s_fs, θ, Bo sin α and Ca are nonnegative, so is every tick of their axes.
  for (const auto* svg : {&fig4, &fig5}) {
    const auto ticks = svg_tick_values(*svg);
    ASSERT_GT(ticks.size(), 8u);
    EXPECT_GE(*std::min_element(ticks.begin(), ticks.end()), 0.0);
  }

  // Greek letters and units as Unicode, in labels, legends and table headers.
  EXPECT_NE(fig4.find("contact angle θ (°)"), std::string::npos);
  EXPECT_NE(fig5.find("Bo sin α"), std::string::npos);
  EXPECT_NE(fig5.find(", Δθ = "), std::string::npos);
  EXPECT_NE(html.find("<th>γ</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>Δθ</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>θ (°)</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>Bo</th>"), std::string::npos);
  EXPECT_NE(html.find("<th>α (°)</th>"), std::string::npos);
  EXPECT_EQ(html.find("gamma"), std::string::npos);

  // The paper's values, dashed, with a legend entry.
  for (const auto* svg : {&fig4, &fig5}) {
    const auto paper = svg_group(*svg, "paper: ");
    ASSERT_FALSE(paper.empty());
    EXPECT_NE(paper.find("stroke-dasharray"), std::string::npos) << paper;
    EXPECT_NE(paper.find("<text>paper: "), std::string::npos) << paper;
  }

  // Identical static set-ups once, with a count: the jobs of one wall, drop and state that gave
  // the same static angle (they differ only in Bo and α, which act after it is measured).
  const auto angles = html_table_after(html, "Static contact angles");
  ASSERT_FALSE(angles.empty());
  EXPECT_NE(angles.find("<th>job</th><th>jobs</th>"), std::string::npos) << angles.substr(0, 400);
  const int rows = count_of(angles, "<tr>") - 1;
  EXPECT_GE(rows, 4);
  EXPECT_LE(rows, 6);  // 2 systems x settled or not, and the unstable job on its own
  EXPECT_NE(angles.find("<td>0.3, 0.6, 0.9, 1.2</td>"), std::string::npos) << angles;

  // Stability: one row per job with its parameters, state and reason.
  const auto stab = html_table_after(html, "Stability of every job");
  ASSERT_FALSE(stab.empty());
  EXPECT_NE(stab.find("<tr><th>job</th><th>Bo</th><th>α (°)</th><th>s_fs</th><th>state</th>"), std::string::npos)
      << stab.substr(0, 400);
  EXPECT_NE(stab.find("<th>reason</th>"), std::string::npos);
  EXPECT_EQ(stab.find("<th>verdict</th>"), std::string::npos);  // no case states one
  EXPECT_EQ(count_of(stab, "<tr>") - 1, 24);
  EXPECT_NE(stab.find("<td>unstable</td>"), std::string::npos);
  EXPECT_NE(stab.find("density diverged at step 10"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, BuildsFromARealCampaignWithOneMarkerPerDoneJob) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "real");
  {
    // The pairwise force of eq. (3): drops this small and short relax to a positive σ with it
    // (the long_range liquid's range 2 h exceeds them).
    std::ofstream(dir / "tiny.yaml") << "study: tiny-fig2\nscene: zero_gravity_droplet\nrelax: {time: 4}\n"
                                        "fluid: {cohesion: pairwise_spline, number_density: 39.2, eos: van_der_waals}\n"
                                        "stop: {end_time: 8}\ngrid:\n  droplet_radius_h: [1.2, 1.4, 1.6]\n";
  }
  const auto run = fracsph::testing::run_fracsph("run " + (dir / "tiny.yaml").string() + " -j 2 --quiet --dir " +
                                                 (dir / "c").string());
  ASSERT_EQ(run.code, 0) << run.output;
  const auto rep = fracsph::testing::run_fracsph("report " + (dir / "c").string());
  ASSERT_EQ(rep.code, 0) << rep.output;
  // No sliding drop in a Fig. 2 study: fit says there is nothing to fit.
  const auto fit = fracsph::testing::run_fracsph("fit " + (dir / "c").string());
  ASSERT_EQ(fit.code, 0) << fit.output;
  EXPECT_NE(fit.output.find("nothing to fit: no done job of study tiny-fig2"), std::string::npos) << fit.output;
  const auto svg = slurp(dir / "c" / "report" / "fig2_surface_tension.svg");
  // Three done jobs with error bars plus the series' key sample; the paper's line has none.
  EXPECT_EQ(svg_markers(svg), 3 + 1);
  EXPECT_EQ(svg_series(svg), 2);
  // σ with error bars from its stored standard error, the paper's 0.25 dashed, σ and R/h >= 0.
  EXPECT_GT(svg_paths(svg_group(svg, "eq. (7), sphere R − h: s_ff = 0.05")), 0);
  EXPECT_NE(svg_group(svg, "paper: σ = 0.25").find("stroke-dasharray"), std::string::npos);
  const auto ticks = svg_tick_values(svg);
  ASSERT_FALSE(ticks.empty());
  EXPECT_GE(*std::min_element(ticks.begin(), ticks.end()), 0.0);
  const auto md = slurp(dir / "c" / "report" / "report.md");
  EXPECT_NE(md.find("3 done"), std::string::npos) << md.substr(0, 600);
  fs::remove_all(dir);
}

// Wenzel's check (issue 16) on known angles: two flat drops per s_fs at 74.6 and 75.4 deg (mean 75,
// spread s = 0.566, tolerance 2 s sqrt(1 + 1/2) = 1.39 deg) and two rough ones on r = 1.26: one at
// Wenzel's angle + 0.5 deg (within), one 3 deg off (not); the hydrophobic wall the same about
// 110 deg. The flat cases differ only in a surface key (synthetic results: real flat drops
// differing so would be the same bits). Each drop runs at two Bo with the same results, as the
// drops of one shared set-up have: the table lists each set-up once, with its two jobs.
TEST(Report, WenzelTableSetsRoughWallAnglesBesideArccosRCosThetaFlat) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "wenzel");
  {
    std::ofstream(dir / "study.yaml")
        << "study: wenzel-check\nscene: inclined_wall\nshare_setup: false\n"
           "grid:\n  wall.s_fs: [0.019, 0.032]\n  bond: [0.1, 0.2]\n"
           "cases:\n  - {name: flat-1, wall.roughness_seed: 1}\n  - {name: flat-2, wall.roughness_seed: 2}\n"
           "  - {name: rough-1, wall.surface: self_affine, wall.roughness_seed: 1}\n"
           "  - {name: rough-2, wall.surface: self_affine, wall.roughness_seed: 2}\n";
  }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  const double deg = std::numbers::pi / 180.0, r = 1.26;
  auto wenzel = [&](double flat) { return std::acos(r * std::cos(flat * deg)) / deg; };
  while (auto claim = store.claim_next(60)) {
    const auto job = store.job(claim->id);
    const double flat = job->params.at("wall.s_fs").get<double>() < 0.02 ? 110.0 : 75.0;
    const bool rough = job->params.contains("wall.surface") && job->params.at("wall.surface") == "self_affine";
    const int seed = job->params.at("wall.roughness_seed").get<int>();
    nlohmann::json result = {{"status", "ok"}, {"code_version", "synthetic"}, {"dt_limit", "sound_speed"}};
    // Settled but for two: the rough drop of seed 2 on the wetting wall, and a flat drop of the
    // hydrophobic one (which leaves both of its rough drops without a static flat angle).
    const bool wetting = job->params.at("wall.s_fs").get<double>() > 0.02;
    result["static_height_drift"] = rough && seed == 2 && wetting     ? 0.05
                                    : !rough && seed == 2 && !wetting ? 0.03
                                                                      : 0.002;
    if (rough) {
      const double theta = wenzel(flat) + (seed == 1 ? 0.5 : 3.0);
      result["wall_roughness_ratio"] = r;
      result["static_contact_angle_advancing_deg"] = theta + 2.0;  // the mean of the two is theta
      result["static_contact_angle_receding_deg"] = theta - 2.0;
    } else {
      result["static_contact_angle_advancing_deg"] = flat + (seed == 1 ? -0.4 : 0.4);
      result["static_contact_angle_receding_deg"] = flat + (seed == 1 ? -0.4 : 0.4);
    }
    EXPECT_TRUE(store.ingest(claim->id, {{"token", claim->token}, {"result", result}, {"wall_seconds", 1.0}}, 1));
  }
  const auto out = fracsph::testing::run_fracsph("export " + dir.string() + " --what wenzel --format csv");
  ASSERT_EQ(out.code, 0) << out.output;
  const auto rows = parse_csv(out.output);
  ASSERT_EQ(rows.size(), 5u) << out.output;  // header + the four rough set-ups, of two drops each
  const auto& h = rows[0];
  auto col = [&h](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  int within = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const double flat = std::stod(row[col("wall.s_fs")]) < 0.02 ? 110.0 : 75.0;
    EXPECT_NEAR(std::stod(row[col("theta_flat_deg")]), flat, 1e-9);
    EXPECT_EQ(row[col("flat_drops")], "2");
    EXPECT_EQ(row[col("jobs")], "2");
    EXPECT_NEAR(std::stod(row[col("flat_spread_deg")]), 0.8 / std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(std::stod(row[col("tolerance_deg")]), 1.6 / std::sqrt(2.0) * std::sqrt(1.5), 1e-9);
    EXPECT_NEAR(std::stod(row[col("theta_wenzel_deg")]), wenzel(flat), 1e-9);
    const double diff = std::stod(row[col("difference_deg")]);
    EXPECT_TRUE(std::abs(diff - 0.5) < 1e-9 || std::abs(diff - 3.0) < 1e-9) << diff;
    EXPECT_EQ(row[col("within")], std::abs(diff - 0.5) < 1e-9 ? "yes" : "no");
    within += row[col("within")] == "yes";
    const bool seed2 = std::abs(diff - 3.0) < 1e-9;
    EXPECT_EQ(row[col("settled")], flat > 100.0 ? "no (a flat drop: drift 3.0%)" : seed2 ? "no (drift 5.0%)" : "yes");
  }
  EXPECT_EQ(within, 2);
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("2 of 4 rough-wall set-ups agree within it. 3 of them had not settled"), std::string::npos) << md;
  // The header names the runs' physics version; a campaign of this one resumes with this fracsph.
  EXPECT_NE(md.find("`synthetic` (physics version " + std::to_string(fracsph::physics_version) + ")"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Reproduce: `fracsph run " + dir.string() + "` (resumes;"), std::string::npos) << md;
  fs::remove_all(dir);
}

// Wenzel's check with bracketing starts (initial.shape cap above and below θ*): each wall's θ* is
// the mean of its two starts, which end at its advancing and receding limits. Flat: 80 (twice:
// a repeat that differs only in a surface key, the same bits, as a real one would be) and 72 deg
// (θ_flat 76, the mean of the two starts' means); rough (r = 1.26): 62 and 82 deg, mean 72,
// against Wenzel's 72.25 (within); a second rough seed 90 and 110 (mean 100: not). The bracket's
// 8° is the hysteresis, not chance, and the identical repeats give s = 0: the tolerance comes
// from each drop's window standard error se = 0.5 · √((3² + 2²)/4) = 0.901 deg, for two starts
// against the flat wall's (of 2 and 1 drops) 2 · √(2 se²/4 + (2 se²/4 + se²)/4) = 1.69 deg. A third
// seed started from above only (77) is compared with the flat wall's drops from above (80:
// Wenzel 77.36, within 2 · √(se² + 2 se²/4) = 2.21; against θ_flat 76 it would miss by 4.75).
// One row per wall, of its starts' drops.
TEST(Report, WenzelTableTakesTheMeanOfEachWallsBracketingStarts) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "wenzel_starts");
  {
    std::ofstream(dir / "study.yaml")
        << "study: wenzel-starts\nscene: inclined_wall\nshare_setup: false\nwall.s_fs: 0.032\nramp.s_fs_time: 0\n"
           "initial.shape: cap\n"
           "cases:\n  - {name: flat-above, initial.contact_angle_deg: 100}\n"
           "  - {name: flat-above-repeat, wall.roughness_seed: 2, initial.contact_angle_deg: 100}\n"
           "  - {name: flat-below, initial.contact_angle_deg: 50}\n"
           "  - {name: rough-1-above, wall.surface: self_affine, wall.roughness_seed: 1, initial.contact_angle_deg: "
           "100}\n"
           "  - {name: rough-1-below, wall.surface: self_affine, wall.roughness_seed: 1, initial.contact_angle_deg: "
           "50}\n"
           "  - {name: rough-2-above, wall.surface: self_affine, wall.roughness_seed: 2, initial.contact_angle_deg: "
           "100}\n"
           "  - {name: rough-2-below, wall.surface: self_affine, wall.roughness_seed: 2, initial.contact_angle_deg: "
           "50}\n"
           "  - {name: rough-3-above, wall.surface: self_affine, wall.roughness_seed: 3, initial.contact_angle_deg: "
           "100}\n";
  }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  const double deg = std::numbers::pi / 180.0, r = 1.26;
  auto wenzel = [&](double flat) { return std::acos(r * std::cos(flat * deg)) / deg; };
  while (auto claim = store.claim_next(60)) {
    const auto job = store.job(claim->id);
    const bool rough = job->params.contains("wall.surface");
    const bool above = job->params.at("initial.contact_angle_deg").get<double>() > 75.0;
    const int seed = rough ? job->params.at("wall.roughness_seed").get<int>() : 0;
    const double theta = !rough      ? (above ? 80.0 : 72.0)
                         : seed == 1 ? (above ? 82.0 : 62.0)
                         : seed == 2 ? (above ? 110.0 : 90.0)
                                     : 77.0;
    nlohmann::json result = {{"status", "ok"}, {"code_version", "synthetic"}, {"dt_limit", "sound_speed"}};
    result["static_height_drift"] = rough && seed == 2 && !above ? 0.04 : 0.002;
    if (rough) result["wall_roughness_ratio"] = r;
    result["static_contact_angle_advancing_deg"] = theta + 1.0;  // the mean of the two is theta
    result["static_contact_angle_receding_deg"] = theta - 1.0;
    result["static_contact_angle_advancing_deg_std"] = 3.0;
    result["static_contact_angle_receding_deg_std"] = 2.0;
    result["static_contact_angle_edge_samples"] = 4;
    EXPECT_TRUE(store.ingest(claim->id, {{"token", claim->token}, {"result", result}, {"wall_seconds", 1.0}}, 1));
  }
  const auto out = fracsph::testing::run_fracsph("export " + dir.string() + " --what wenzel --format csv");
  ASSERT_EQ(out.code, 0) << out.output;
  const auto rows = parse_csv(out.output);
  ASSERT_EQ(rows.size(), 4u) << out.output;  // header + the three rough walls
  const double se = 0.5 * std::sqrt((3.0 * 3.0 + 2.0 * 2.0) / 4.0);
  const auto& h = rows[0];
  auto col = [&h](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  std::map<long, std::vector<std::string>> by_theta;  // the rows by θ* (whole degrees here)
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_NEAR(std::stod(row[col("flat_spread_deg")]), 0.0, 1e-12) << "identical repeats";
    by_theta[std::lround(std::stod(row[col("theta_deg")]))] = row;
  }
  ASSERT_EQ(by_theta.count(72), 1u) << out.output;
  ASSERT_EQ(by_theta.count(100), 1u) << out.output;
  ASSERT_EQ(by_theta.count(77), 1u) << out.output;
  const auto &seed1 = by_theta[72], &seed2 = by_theta[100], &seed3 = by_theta[77];
  for (const auto* row : {&seed1, &seed2}) {
    EXPECT_NEAR(std::stod((*row)[col("theta_flat_deg")]), 76.0, 1e-9);
    EXPECT_EQ((*row)[col("flat_drops")], "3");
    EXPECT_NEAR(std::stod((*row)[col("tolerance_deg")]),
                2.0 * std::sqrt(2.0 * se * se / 4.0 + (2.0 * se * se / 4.0 + se * se) / 4.0), 1e-9);
    EXPECT_NEAR(std::stod((*row)[col("theta_wenzel_deg")]), wenzel(76.0), 1e-9);
    EXPECT_EQ((*row)[col("starts")], "2");
    EXPECT_EQ((*row)[col("jobs")], "2");
  }
  EXPECT_NEAR(std::stod(seed1[col("start_spread_deg")]), 20.0, 1e-9);
  EXPECT_NEAR(std::stod(seed1[col("difference_deg")]), 72.0 - wenzel(76.0), 1e-9);
  EXPECT_EQ(seed1[col("within")], "yes");
  EXPECT_EQ(seed1[col("settled")], "yes");
  EXPECT_EQ(seed2[col("within")], "no");
  EXPECT_EQ(seed2[col("settled")], "no (drift 4.0%)") << "a start that did not settle marks its wall's row";
  EXPECT_EQ(seed3[col("starts")], "1");
  EXPECT_EQ(seed3[col("start_spread_deg")], "");
  EXPECT_EQ(seed3[col("jobs")], "1");
  EXPECT_NEAR(std::stod(seed3[col("theta_flat_deg")]), 80.0, 1e-9) << "the flat wall's same limit";
  EXPECT_EQ(seed3[col("flat_drops")], "2");
  EXPECT_NEAR(std::stod(seed3[col("tolerance_deg")]), 2.0 * std::sqrt(se * se + 2.0 * se * se / 4.0), 1e-9);
  EXPECT_NEAR(std::stod(seed3[col("difference_deg")]), 77.0 - wenzel(80.0), 1e-9);
  EXPECT_EQ(seed3[col("within")], "yes");
  fs::remove_all(dir);
}

// The flow-curve section and export (issue 13) on known levels: a Newtonian case (τ = μ γ̇ at
// every level) and a Bingham one (τ = 0.004 + μ γ̇ on the way up, 0.002 + μ γ̇ down); three
// levels up, the top, two down. The Bingham lines of the stored results come back as given.
// (The scene's own Bingham fit is the couette scene's; this checks the report and exports.) The
// Newtonian job ran at μ = 3 (as under other defaults than the study resolves to today) and says
// so in flow_curve_viscosity_used: its levels are compared with that μ; the Bingham job's result
// has no such record (older results), so the study's μ = 2 serves.
TEST(Report, FlowCurveListsEveryLevelWithItsViscosityAndEachCaseItsBinghamLines) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "flow_curve");
  {
    std::ofstream(dir / "study.yaml")
        << "study: flow-curve-check\nscene: couette_flow\nfluid: {viscosity: 2.0}\n"
           "ramp: {levels: 3}\n"
           "cases:\n  - {name: newtonian, fluid.cohesion: pairwise_spline, fluid.number_density: 39.2}\n"
           "  - {name: bingham, fluid.cohesion: long_range}\n";
  }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  const double mu = 2.0, rates[5] = {0.001, 0.002, 0.004, 0.002, 0.001}, branch[5] = {1, 1, 0, -1, -1};
  while (auto claim = store.claim_next(60)) {
    const auto job = store.job(claim->id);
    const bool bingham = job->params.at("fluid.cohesion") == "long_range";
    const double mu_run = bingham ? mu : 3.0;
    nlohmann::json result = {{"status", "ok"},
                             {"code_version", "synthetic"},
                             {"dt_limit", "sound_speed"},
                             {"flow_curve_levels", 5},
                             {"flow_curve_levels_done", 5}};
    for (int l = 0; l < 5; ++l) {
      const std::string k = "level_" + std::to_string(l) + "_";
      const double tau = (bingham ? (branch[l] > 0 ? 0.004 : 0.002) : 0.0) + mu_run * rates[l];
      result[k + "shear_rate"] = rates[l];
      result[k + "wall_stress"] = tau;
      result[k + "viscosity"] = tau / rates[l];
      result[k + "branch"] = branch[l];
      result[k + "wall_speed"] = 3.0 * rates[l];
    }
    if (!bingham) result["flow_curve_viscosity_used"] = mu_run;
    result["yield_stress_up"] = bingham ? 0.004 : 0.0;
    result["yield_stress_down"] = bingham ? 0.002 : 0.0;
    EXPECT_TRUE(store.ingest(claim->id, {{"token", claim->token}, {"result", result}, {"wall_seconds", 1.0}}, 1));
  }
  const auto out = fracsph::testing::run_fracsph("export " + dir.string() + " --what flow-curve --format csv");
  ASSERT_EQ(out.code, 0) << out.output;
  const auto rows = parse_csv(out.output);
  ASSERT_EQ(rows.size(), 11u) << out.output;  // header + 5 levels of 2 cases
  const auto& h = rows[0];
  auto col = [&h](const std::string& name) {
    return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const int l = std::stoi(row[col("level")]);
    EXPECT_EQ(row[col("branch")], l < 2 ? "up" : l == 2 ? "top" : "down");
    const double ratio = std::stod(row[col("viscosity_over_mu")]);
    if (row[col("case")] == "newtonian")
      EXPECT_NEAR(ratio, 1.0, 1e-12);
    else
      EXPECT_NEAR(ratio, 1.0 + (l < 2 ? 0.004 : 0.002) / (mu * rates[l]), 1e-12) << "level " << l;
  }
  const auto fits = fracsph::testing::run_fracsph("export " + dir.string() + " --what flow-curve-fits --format csv");
  ASSERT_EQ(fits.code, 0) << fits.output;
  const auto frows = parse_csv(fits.output);
  ASSERT_EQ(frows.size(), 3u) << fits.output;
  auto fcol = [&frows](const std::string& name) {
    return static_cast<std::size_t>(std::find(frows[0].begin(), frows[0].end(), name) - frows[0].begin());
  };
  for (std::size_t i = 1; i < frows.size(); ++i) {
    const bool bingham = frows[i][fcol("case")] == "bingham";
    EXPECT_EQ(frows[i][fcol("fluid.cohesion")], bingham ? "long_range" : "pairwise_spline");
    EXPECT_EQ(frows[i][fcol("fluid.viscosity")], bingham ? "2" : "3");
    EXPECT_NEAR(std::stod(frows[i][fcol("yield_stress_up")]), bingham ? 0.004 : 0.0, 1e-15);
    EXPECT_NEAR(std::stod(frows[i][fcol("yield_stress_down")]), bingham ? 0.002 : 0.0, 1e-15);
  }
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("## Flow curve: plane Couette flow"), std::string::npos) << md;
  EXPECT_NE(md.find("| bingham | long_range | 2 | 5 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "report" / "flow_curve.svg"));
  fs::remove_all(dir);
}

// A sessile drop's angle counts only once the drop settled and then stopped at rest (physics
// version 6; on version 5 the R = 3.5 h drops of Fig. 4 were averaged mid-swing with nothing to
// say so): the contact-angle table says, per drop, which of the two it lacks.
TEST(Report, SessileAnglesSayWhetherTheDropSettledAndCameToRest) {
  // Sessile drops: at rest; settled but stopped at end_time; not settled by settle.max_time; the
  // run ended while settling; a sweep. And an inclined-wall drop whose run ended while settling
  // (no static drift): its cell stays empty, as before version 6.
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "sessile_rest");
  struct Case {
    double s_fs;
    std::optional<double> settle_time;
    double settled;
    const char* stop;
    const char* want;
  };
  const std::vector<Case> cases = {{0.01, 500.0, 1.0, "stationary", "yes"},
                                   {0.02, 500.0, 1.0, "end_time", "settled, not at rest (stopped: end_time)"},
                                   {0.03, 750.0, 0.0, "stationary", "no (not settled by settle.max_time)"},
                                   {0.04, std::nullopt, 0.0, "end_time", "no (the run ended while settling)"},
                                   {0.05, 500.0, 1.0, "sweep_done", "yes (s_fs sweep: levels timed, rest not checked)"}};
  for (const char* scene : {"sessile_droplet", "inclined_wall"}) {
    const bool sessile = std::string(scene) == "sessile_droplet";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "study.yaml") << "study: rest\nscene: " << scene
                                      << "\ngrid:\n  wall.s_fs: [0.01, 0.02, 0.03, 0.04, 0.05]\n";
    const auto study = campaign::load_study((dir / "study.yaml").string());
    campaign::Store store((dir / "campaign.db").string());
    store.add_study_version(study);
    store.insert_jobs(study);
    while (auto claim = store.claim_next(60)) {
      const double s_fs = store.job(claim->id)->params.at("wall.s_fs").get<double>();
      const auto c = std::find_if(cases.begin(), cases.end(), [&](const Case& k) { return k.s_fs == s_fs; });
      ASSERT_NE(c, cases.end());
      nlohmann::json result = {{"status", "ok"},        {"code_version", "synthetic"}, {"dt_limit", "sound_speed"},
                               {"settled", c->settled}, {"stop_reason", c->stop},      {"contact_angle_deg", 90.0}};
      if (c->settle_time) result["settle_time"] = *c->settle_time;
      EXPECT_TRUE(store.ingest(claim->id, {{"token", claim->token}, {"result", result}, {"wall_seconds", 1.0}}, 1));
    }
    const auto out = fracsph::testing::run_fracsph("export " + dir.string() + " --what contact-angles --format csv");
    ASSERT_EQ(out.code, 0) << out.output;
    const auto rows = parse_csv(out.output);
    ASSERT_EQ(rows.size(), cases.size() + 1) << out.output;
    const auto& h = rows[0];
    const auto col = [&h](const std::string& name) {
      return static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
    };
    ASSERT_LT(col("wall.s_fs"), h.size());
    ASSERT_LT(col("settled"), h.size());
    for (std::size_t i = 1; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), h.size());
      const double s_fs = std::stod(rows[i][col("wall.s_fs")]);
      const auto c = std::find_if(cases.begin(), cases.end(), [&](const Case& k) { return k.s_fs == s_fs; });
      ASSERT_NE(c, cases.end()) << rows[i][col("wall.s_fs")];
      EXPECT_EQ(rows[i][col("settled")], sessile ? c->want : "") << scene << " s_fs = " << s_fs;
    }
  }
  fs::remove_all(dir);
}

TEST(Convergence, NoRichardsonEstimateWhenTheDifferencesGrowUnderRefinement) {
  // Monotonic but outside the asymptotic range: θ = 71.8, 72.3, 74.6 at R = 2, 2.5, 3 (the
  // version-5 contact-angle series): e32 > e21 at nearly equal ratios fits no order p > 0 (the
  // ratio e21/e32 is at least ln r21 / ln r32 = 1.22 for every p > 0; here it is 0.19).
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "conv-grow");
  {
    std::ofstream(dir / "study.yaml")
        << "study: conv\nscene: zero_gravity_droplet\n"
           "grid:\n  droplet_radius_h: [2, 2.5, 3]\n"
           "convergence: {quantity: surface_tension, axis: droplet_radius_h, finest: max}\n";
  }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  while (auto claim = store.claim_next(60)) {
    const double r = store.job(claim->id)->params.at("droplet_radius_h").get<double>();
    const double q = r == 2.0 ? 71.8 : r == 2.5 ? 72.3 : 74.6;
    nlohmann::json file = {
        {"token", claim->token}, {"result", {{"status", "ok"}, {"surface_tension", q}}}, {"wall_seconds", r}};
    ASSERT_TRUE(store.ingest(claim->id, file, 1));
  }
  const auto series = convergence_series(load_campaign(dir.string()));
  ASSERT_EQ(series.size(), 1u);
  const auto* cs = &series[0];
  ASSERT_EQ(cs->levels.size(), 3u);
  EXPECT_FALSE(cs->observed_order) << *cs->observed_order;
  EXPECT_FALSE(cs->extrapolated);
  fs::remove_all(dir);
}

TEST(Convergence, RichardsonRecoversOrderAndLimitOfAKnownSeries) {
  // q(R) = 0.25 - 0.4 (1/R)^2 on R = 2, 3, 4.5 (unequal ratios): order 2 and the limit 0.25.
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "conv");
  {
    std::ofstream(dir / "study.yaml")
        << "study: conv\nscene: zero_gravity_droplet\n"
           "grid:\n  droplet_radius_h: [2, 3, 4.5]\n"
           "convergence: {quantity: surface_tension, axis: droplet_radius_h, finest: max}\n";
  }
  const auto study = campaign::load_study((dir / "study.yaml").string());
  ASSERT_TRUE(study.convergence);
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  while (auto claim = store.claim_next(60)) {
    const double r = store.job(claim->id)->params.at("droplet_radius_h").get<double>();
    nlohmann::json file = {{"token", claim->token},
                           {"result", {{"status", "ok"}, {"surface_tension", 0.25 - 0.4 / (r * r)}}},
                           {"wall_seconds", r * r * r}};
    ASSERT_TRUE(store.ingest(claim->id, file, 1));
  }
  const auto series = convergence_series(load_campaign(dir.string()));
  ASSERT_EQ(series.size(), 1u);
  const auto* cs = &series[0];
  EXPECT_EQ(cs->group_key, "");
  ASSERT_EQ(cs->levels.size(), 3u);
  EXPECT_EQ(cs->levels.back().axis_value, 4.5);
  EXPECT_EQ(cs->levels.back().relative_error, 0.0);
  ASSERT_TRUE(cs->observed_order && cs->extrapolated);
  EXPECT_NEAR(*cs->observed_order, 2.0, 1e-6);
  EXPECT_NEAR(*cs->extrapolated, 0.25, 1e-9);
  fs::remove_all(dir);
}

namespace {
// A campaign of STUDY_YAML in DIR whose every job is given the result RESULT_OF(its parameters)
// and a wall time of 1 s, as a worker would store it.
template <class F>
void synthetic_campaign(const fs::path& dir, const std::string& study_yaml, F&& result_of) {
  std::ofstream(dir / "study.yaml") << study_yaml;
  const auto study = campaign::load_study((dir / "study.yaml").string());
  campaign::Store store((dir / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  while (auto claim = store.claim_next(60)) {
    const auto job = store.job(claim->id);
    EXPECT_TRUE(store.ingest(claim->id,
                             {{"token", claim->token}, {"result", result_of(job->params)}, {"wall_seconds", 1.0}}, 1));
  }
}
}  // namespace

// A convergence axis beside another grid axis (studies/wall-jitter-sliding.yaml: the drop's
// radius over three walls) gives one series per value of the other: q = A - 0.4 (1/R)^2 with
// A = 0.25 and 0.5 for fluid.s_ff 0.04 and 0.05, each series recovering order 2 and its own limit
// (one series over all six levels would mix the two and fit neither), and the report draws
// and tabulates both.
TEST(Convergence, OneSeriesPerValueOfTheStudysOtherAxes) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "conv-groups");
  const std::string yaml =
      "study: conv\nscene: zero_gravity_droplet\n"
      "grid:\n  fluid.s_ff: [0.04, 0.05]\n  droplet_radius_h: [2, 3, 4.5]\n"
      "convergence: {quantity: surface_tension, axis: droplet_radius_h, finest: max}\n";
  synthetic_campaign(dir, yaml, [](const auto& params) {
    const double r = params.at("droplet_radius_h").template get<double>();
    const double limit = params.at("fluid.s_ff").template get<double>() == 0.04 ? 0.25 : 0.5;
    return nlohmann::json{{"status", "ok"}, {"surface_tension", limit - 0.4 / (r * r)}};
  });
  const auto series = convergence_series(load_campaign(dir.string()));
  ASSERT_EQ(series.size(), 2u);
  for (const auto& cs : series) {
    EXPECT_EQ(cs.group_key, "fluid.s_ff");
    ASSERT_EQ(cs.levels.size(), 3u) << cs.group_value;
    ASSERT_TRUE(cs.observed_order && cs.extrapolated) << cs.group_value;
    EXPECT_NEAR(*cs.observed_order, 2.0, 1e-6);
    EXPECT_NEAR(*cs.extrapolated, cs.group_value == "0.04" ? 0.25 : 0.5, 1e-9) << cs.group_value;
  }
  EXPECT_EQ(series[0].group_value, "0.04");
  EXPECT_EQ(series[1].group_value, "0.05");
  ASSERT_EQ(fracsph::testing::run_fracsph("report " + dir.string()).code, 0);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("At fluid.s_ff = 0.04 (finest droplet_radius_h = 4.5): Richardson extrapolation from the three "
                    "finest levels: observed order 2, extrapolated surface_tension = 0.25."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("extrapolated surface_tension = 0.5."), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.04 | 4.5 | 0.230247 | 0 |"), std::string::npos) << md;  // the group's finest row
  EXPECT_NE(md.find("| 0.05 | 2 | 0.4 | "), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(Report, FilmSurfaceTensionSectionFitsSigmaProportionalToKAndGivesTheKOfThePapersSigma) {
  // σ = 100 K + 0.01 on two films and a third film failed: the least squares through the origin over
  // the two done films is Σ Kσ / Σ K² = 106 (a fit with an intercept gives 100, the mean of σ/K
  // 107.5, either film alone 110 or 105), so K = 0.25/106 = 0.00235849.
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "film");
  synthetic_campaign(
      dir, "study: film-check\nscene: liquid_slab\ngrid:\n  fluid.far_attraction: [0.001, 0.002, 0.003]\n",
      [](const auto& params) {
        const double k = params.at("fluid.far_attraction").template get<double>();
        nlohmann::json result = {{"status", "ok"}, {"code_version", "synthetic"}, {"dt_limit", "sound_speed"}};
        if (k > 0.0025) {
          result["status"] = "failed";
          result["reason"] = "synthetic failure";
        } else {
          result["surface_tension"] = 100.0 * k + 0.01;
          result["surface_tension_stderr"] = 1e-5;
          result["cell_length"] = 4.71;
        }
        return result;
      });
  const auto out = fracsph::testing::run_fracsph("report " + dir.string());
  ASSERT_EQ(out.code, 0) << out.output;
  std::ifstream in(dir / "report" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Surface tension of planar films"), std::string::npos) << md;
  EXPECT_NE(md.find("over the 2 films: σ = 106 K, so K = 0.00235849 gives σ = 0.25"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "film_surface_tension.svg"));
}

TEST(Report, Fig2ShowsTheCoresSurfaceTensionBesideTheEquationSevenEstimator) {
  // Three zero-gravity drops; the two that have a core (R − core_depth ≥ h/2) store
  // surface_tension_core. The plot gets one series per estimator, the core's with one marker per
  // drop that has it (and the key sample), and the table its own column.
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "fig2-core");
  synthetic_campaign(dir, "study: fig2-core\nscene: zero_gravity_droplet\ngrid:\n  droplet_radius_h: [2, 4, 5]\n",
                     [](const auto& params) {
                       const double r = params.at("droplet_radius_h").template get<double>();
                       nlohmann::json result = {
                           {"status", "ok"},          {"code_version", "synthetic"},    {"dt_limit", "sound_speed"},
                           {"surface_tension", 0.55}, {"surface_tension_stderr", 1e-3}, {"virial_pressure", 1.1 / r},
                           {"droplet_radius", r}};
                       if (r > 3.0) {
                         result["surface_tension_core"] = 0.2468;
                         result["surface_tension_core_stderr"] = 2e-4;
                       }
                       return result;
                     });
  const auto out = fracsph::testing::run_fracsph("report " + dir.string());
  ASSERT_EQ(out.code, 0) << out.output;
  const auto svg = slurp(dir / "report" / "fig2_surface_tension.svg");
  EXPECT_EQ(svg_series(svg), 3);  // eq. (7), core, the paper's line
  EXPECT_EQ(svg_markers(svg_group(svg, "core, sphere R − core_depth: s_ff = 0.05")), 2 + 1);
  EXPECT_EQ(svg_markers(svg_group(svg, "eq. (7), sphere R − h: s_ff = 0.05")), 3 + 1);
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("| σ core | σ core s.e. |"), std::string::npos) << md;
  EXPECT_NE(md.find("0.2468"), std::string::npos) << md;
}

TEST(Report, InclinedDropWithoutAHullFitShowsItsCapAngle) {
  // The quick demo on physics version 7: a small drop at s_fs 0.04 whose hull fit never found the
  // wall's edge over its settle window stores only static_contact_angle_cap_deg (NaN is not
  // written). Its static θ is the cap's, in the contact-angle table and in the scaling table.
  const auto dir = fracsph::testing::scratch_dir("fracsph_analysis", "cap-only");
  const std::string study =
      "study: cap-only\nscene: inclined_wall\nshare_setup: false\nfit: {law: ca_vs_bo_sin_alpha, group_by: wall.s_fs}\n"
      "grid:\n  wall.s_fs: [0.02, 0.04]\n  bond: [0.5, 1]\n";
  synthetic_campaign(dir, study, [](const auto& params) {
    const bool wetting = params.at("wall.s_fs").template get<double>() > 0.03;
    const double bo = params.at("bond").template get<double>();
    nlohmann::json result = {
        {"status", "ok"}, {"code_version", "synthetic"},   {"dt_limit", "sound_speed"},
        {"settled", 1.0}, {"static_height_drift", 0.005},  {"bond_sin_alpha", 0.64 * bo},
        {"steady", 1.0},  {"capillary_number", 0.01 * bo}, {"static_contact_angle_cap_deg", 43.78}};
    if (!wetting) result["static_contact_angle_fit_deg"] = 105.84;
    return result;
  });
  const auto angles = fracsph::testing::run_fracsph("export " + dir.string() + " --what contact-angles --format csv");
  ASSERT_EQ(angles.code, 0) << angles.output;
  // job,state,wall.s_fs,droplet_radius_h,bond,contact_angle_deg,fit_deg,cap_deg,...: θ = the cap's 43.78.
  EXPECT_NE(angles.output.find(",0.04,2,0.5,43.78,,43.78,"), std::string::npos) << angles.output;
  EXPECT_NE(angles.output.find(",0.02,2,0.5,105.84,105.84,43.78,"), std::string::npos) << angles.output;
  const auto fits = fracsph::testing::run_fracsph("fit " + dir.string());
  ASSERT_EQ(fits.code, 0) << fits.output;
  const auto out = fracsph::testing::run_fracsph("export " + dir.string() + " --what fits --format csv");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_NE(out.output.find("43.78"), std::string::npos) << out.output;
}

TEST(Report, ContactAngleFallsBackToTheCapAndABridgeHasNone) {
  JobRecord j;
  j.scalars = {{"static_contact_angle_fit_deg", 80.0}, {"static_contact_angle_cap_deg", 75.0}};
  ASSERT_TRUE(j.contact_angle());
  EXPECT_EQ(*j.contact_angle(), 80.0);
  j.scalars["static_contact_angle_fit_deg"] = std::nan("");  // the hull fit never found the edge
  EXPECT_EQ(j.contact_angle().value_or(-1.0), 75.0);
  j.scalars["bridged"] = 1.0;
  EXPECT_FALSE(j.contact_angle()) << "a bridge's shape on the lower wall is not a contact angle";
  JobRecord sessile;
  sessile.scalars = {{"contact_angle_deg", 66.8}};
  EXPECT_EQ(sessile.contact_angle().value_or(-1.0), 66.8);
}
