#pragma once
// Terminal velocity of a sliding drop from its front positions (physics.md, "Sliding drops"):
// friction is linear in velocity, dv/dt = a − λv, so v(t) = v∞ − Δv e^(−t/τ) and the position is
//   x(t) = x₀ + v∞ t − B (1 − e^(−t/τ)),   B = Δv τ,   t measured from the first sample.
// A comparison of consecutive windows is fooled (it first passes at 94% of v∞); this fit is not.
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

}  // namespace fracsph::solver
