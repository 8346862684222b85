#pragma once
// `fracsph report DIR`: DIR/report/report.md (PNG plots), report.html (self-contained: inline
// SVG) and the plots as SVG, PNG and gnuplot scripts. Sections appear when the campaign holds
// their data: surface tension (paper Fig. 2), contact angles (Fig. 4), sliding drops with the
// scaling-law fits (Fig. 5), error against run time (a study with `convergence`), stability
// (a table of every job: its parameters, state, verdict, what limited dt, Mach number, density
// range, energy drift, reason). Plots draw ± one stored standard error as error bars, a fit
// line in the colour of its points, the paper's values dashed, and keep nonnegative quantities
// on nonnegative axes; tables show the reader's names (θ, γ, Δθ, σ, α, Bo, Ca) and scroll in
// their own box; identical static set-ups in the contact-angle table are shown once with a count.
#include <string>
#include <vector>

#include "reports/campaign_data.hpp"
#include "reports/scaling_fit.hpp"

namespace fracsph::reports {

struct ReportOutput {
  std::string dir;                     // DIR/report
  std::vector<std::string> plots;      // plot names written
  std::vector<std::string> warnings;   // plots that could not be rendered, etc.
  int expectations_failed = 0;         // cases whose stated verdict was not met
};

// Error against run time over the study's convergence axis: one row per level.
struct ConvergenceLevel {
  double axis_value = 0, quantity = 0, wall_seconds = 0;
  double relative_error = 0;  // against the finest level
  std::string job;
};
struct ConvergenceSeries {
  std::string quantity, axis;
  // The study's other varying keys (grid axes, case keys) and this series' values of them, joined
  // by ", " (empty when the axis is the only one): one series per combination.
  std::string group_key, group_value;
  std::vector<ConvergenceLevel> levels;  // coarse to fine
  // Richardson extrapolation from the three finest levels (Celik et al. 2008, fixed point for
  // unequal refinement ratios): observed order and extrapolated value, when they exist.
  std::optional<double> observed_order, extrapolated;
};
// One series per combination of the study's other varying keys, in the order of their first job;
// those with fewer than two finished levels are left out (none: empty).
std::vector<ConvergenceSeries> convergence_series(const CampaignData& c);

// A case's verdict against its expectation: empty when met, otherwise what differs.
std::string expectation_mismatch(const JobRecord& j);

ReportOutput write_report(const CampaignData& c, const std::vector<ScalingFit>& fits);

}  // namespace fracsph::reports
