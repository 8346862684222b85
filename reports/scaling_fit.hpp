#pragma once
// The scaling law of sliding drops, paper eq. (10): Ca = gamma * Bo * sin(alpha) - delta_theta,
// fitted by least squares per fluid-solid system (each value of the study's fit.group_by),
// with standard errors, 95% intervals (Student t), R^2 and residuals. Points that violate the
// law's assumptions are excluded by the study's rules and listed with the reason.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/campaign_data.hpp"

namespace fracsph::reports {

// y = slope * x + intercept by least squares (QR). Uncertainties need n >= 3 (n - 2 degrees of
// freedom); with n = 2 the line is exact and the errors are absent (nullopt).
struct LineFit {
  std::size_t n = 0;
  double slope = 0, intercept = 0;
  std::optional<double> slope_stderr, intercept_stderr, slope_ci95, intercept_ci95;  // ci95: half-widths
  double r_squared = 0;
  std::vector<double> residuals;  // y - fit, in input order
};
// Throws std::invalid_argument for fewer than two points or all x equal.
LineFit least_squares_line(const std::vector<double>& x, const std::vector<double>& y);

// The 97.5% quantile of Student's t with dof degrees of freedom (two-sided 95% interval).
double student_t_975(int dof);

// A point of the law: Ca from the measured velocity (result capillary_number, from
// velocity_last), with the extrapolated one (v∞ of the fit) beside it where the result has it.
struct ScalingPoint {
  std::string job;
  double bo_sin_alpha = 0, capillary_number = 0;
  std::optional<double> capillary_number_terminal, velocity_last, velocity_terminal;
};
struct Exclusion {
  std::string job, reason;
};

struct ScalingFit {
  std::vector<std::string> group_by;   // the keys of the system (the study's fit.group_by)
  std::string group_key, group_value;  // those keys and their values, joined by ", "
  std::vector<ScalingPoint> points;  // those used
  std::vector<Exclusion> excluded;
  std::optional<LineFit> line;       // slope = gamma, intercept = -delta_theta
  std::string status;                // "ok", or why there is no fit (too few points)
  // The static contact angle of the system: mean over its done jobs (measured before gravity),
  // leaving out the drops that were still changing shape when gravity came on (their count).
  std::optional<double> static_contact_angle_deg, static_contact_angle_stderr;
  int static_contact_angle_unsettled = 0;

  [[nodiscard]] std::optional<double> gamma() const { return line ? std::optional(line->slope) : std::nullopt; }
  [[nodiscard]] std::optional<double> delta_theta() const {
    return line ? std::optional(-line->intercept) : std::nullopt;
  }
  [[nodiscard]] nlohmann::json to_json() const;
};

// An inclined-wall drop whose height changed by more than this (relative, over the settle.window
// before gravity; result static_height_drift) had not reached its static shape: its angle is not
// a static contact angle (measured: 1.5–15% at the default 150 time units of set-up, before
// gravity waited for settling; since then such a drop also has settled = 0).
inline constexpr double kSettledHeightDrift = 0.01;

// One fit per group of the campaign's jobs (study fit spec, or the defaults for a sliding-drop
// study without one). Jobs without a capillary number count as excluded, with the reason.
std::vector<ScalingFit> fit_scaling_law(const CampaignData& c);

// Replaces the study's rows of the fits table (one transaction); returns how many were written.
std::size_t store_fits(const std::string& dir, const CampaignData& c, const std::vector<ScalingFit>& fits);

}  // namespace fracsph::reports
