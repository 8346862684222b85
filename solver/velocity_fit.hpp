#pragma once
// Terminal velocity of a sliding drop from its front positions (physics.md, "Sliding drops"):
// friction is linear in velocity, dv/dt = a − λv, so v(t) = v∞ − Δv e^(−t/τ) and the position is
//   x(t) = x₀ + v∞ t − B (1 − e^(−t/τ)),   B = Δv τ,   t measured from the first sample.
// A comparison of consecutive windows is fooled (it first passes at 94% of v∞); this fit is not.
#include <string>
#include <vector>

namespace fracsph::solver {

struct LineFit {
  bool ok = false;
  double slope = 0.0, slope_stderr = 0.0, intercept = 0.0;
  int points = 0;
};
LineFit fit_line(const std::vector<double>& t, const std::vector<double>& x);

struct TerminalVelocityFit {
  bool ok = false;
  double v_inf = 0.0, v_inf_stderr = 0.0;  // terminal velocity and its standard error
  double tau = 0.0, tau_stderr = 0.0;      // time constant 1/λ
  double x0 = 0.0, amplitude = 0.0;        // x₀ and B
  double rms = 0.0;                        // rms residual
  int points = 0;
  bool tau_at_bound = false;  // τ ran into its search range: no exponential seen (already steady, or too short)
};

// τ by golden-section search on log τ over [tau_min, tau_max]; x₀, v∞, B by linear least squares
// at each τ. Standard errors from the Jacobian at the optimum (samples treated as independent).
TerminalVelocityFit fit_terminal_velocity(const std::vector<double>& t, const std::vector<double>& x,
                                          double tau_min, double tau_max);

// Honest sliding velocities (issue 13). The velocity a drop reached is the measured one,
// velocity_last: the least-squares slope of the front position over the last `window` of the run
// (the mean front velocity over that window). v∞ of the fit above is an extrapolation: a drop
// counts as steady only when velocity_last is within kSteadyFraction of it (≥ 0.9 v∞ for the
// usual accelerating drop; ≤ v∞/0.9 for one slowing down onto v∞), and a fit whose v∞ exceeds
// kMaxTerminalMach of the liquid's sound speed is flagged supersonic_fit: it extrapolates beyond
// the weakly compressible regime SPH is valid in (|v| ≪ c).
inline constexpr double kSteadyFraction = 0.9;
inline constexpr double kMaxTerminalMach = 0.1;

struct SlidingVelocity {
  TerminalVelocityFit fit;                              // over [t_start, end]
  LineFit last;                                         // over [max(t_start, end − window), end]
  double velocity_last = 0.0, velocity_terminal = 0.0;  // last.slope, fit.v_inf (0 when not ok)
  double ratio = 0.0;          // velocity_last / velocity_terminal (0 when v∞ ≤ 0 or no fit)
  double terminal_mach = 0.0;  // velocity_terminal / sound_speed
  bool steady = false;
  bool supersonic_fit = false;
  std::string reason;  // why steady or not, with the numbers
};

// Classifies a measured fit and last-window line. sound_speed ≤ 0 disables the supersonic flag.
SlidingVelocity classify_sliding(const TerminalVelocityFit& fit, const LineFit& last, double sound_speed,
                                 double steady_fraction = kSteadyFraction, double max_mach = kMaxTerminalMach);

// From a whole front series (t ascending, x): the fit over t ≥ t_start, the line over
// t ≥ max(t_start, t_end − window) (t_end = the last sample), then classify_sliding.
SlidingVelocity measure_sliding(const std::vector<double>& t, const std::vector<double>& x, double t_start,
                                double window, double sound_speed, double tau_min = 5.0, double tau_max = 2e4);

}  // namespace fracsph::solver
