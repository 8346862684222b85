#include "solver/velocity_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fracsph::solver {

LineFit fit_line(const std::vector<double>& t, const std::vector<double>& x) {
  LineFit f;
  const std::size_t n = std::min(t.size(), x.size());
  f.points = static_cast<int>(n);
  if (n < 3) return f;
  double mt = 0, mx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mt += t[i];
    mx += x[i];
  }
  mt /= static_cast<double>(n);
  mx /= static_cast<double>(n);
  double stt = 0, stx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t[i] - mt) * (t[i] - mt);
    stx += (t[i] - mt) * (x[i] - mx);
  }
  if (stt <= 0.0) return f;
  f.slope = stx / stt;
  f.intercept = mx - f.slope * mt;
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = x[i] - f.intercept - f.slope * t[i];
    ss += e * e;
  }
  f.slope_stderr = std::sqrt(ss / static_cast<double>(n - 2) / stt);
  f.ok = true;
  return f;
}

namespace {
struct LinearPart {
  double ssr = 0.0;
  Eigen::Vector3d coef = Eigen::Vector3d::Zero();  // x₀, v∞, B
};

LinearPart solve_at(const std::vector<double>& t, const std::vector<double>& x, double tau) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tt = t[static_cast<std::size_t>(i)] - t[0];
    a(i, 0) = 1.0;
    a(i, 1) = tt;
    a(i, 2) = -(1.0 - std::exp(-tt / tau));
    b(i) = x[static_cast<std::size_t>(i)];
  }
  LinearPart r;
  r.coef = a.colPivHouseholderQr().solve(b);
  r.ssr = (a * r.coef - b).squaredNorm();
  return r;
}
}  // namespace

TerminalVelocityFit fit_terminal_velocity(const std::vector<double>& t, const std::vector<double>& x,
                                          double tau_min, double tau_max) {
  TerminalVelocityFit f;
  const std::size_t n = std::min(t.size(), x.size());
  f.points = static_cast<int>(n);
  if (n < 6 || !(tau_min > 0.0) || !(tau_max > tau_min)) return f;
  // Golden-section search on u = log τ.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = std::log(tau_min), hi = std::log(tau_max);
  double u1 = hi - g * (hi - lo), u2 = lo + g * (hi - lo);
  double f1 = solve_at(t, x, std::exp(u1)).ssr, f2 = solve_at(t, x, std::exp(u2)).ssr;
  for (int it = 0; it < 80 && hi - lo > 1e-7; ++it) {
    if (f1 < f2) {
      hi = u2;
      u2 = u1;
      f2 = f1;
      u1 = hi - g * (hi - lo);
      f1 = solve_at(t, x, std::exp(u1)).ssr;
    } else {
      lo = u1;
      u1 = u2;
      f1 = f2;
      u2 = lo + g * (hi - lo);
      f2 = solve_at(t, x, std::exp(u2)).ssr;
    }
  }
  const double tau = std::exp(0.5 * (lo + hi));
  const LinearPart best = solve_at(t, x, tau);
  f.tau = tau;
  f.x0 = best.coef(0);
  f.v_inf = best.coef(1);
  f.amplitude = best.coef(2);
  f.rms = std::sqrt(best.ssr / static_cast<double>(n));
  f.tau_at_bound = std::log(tau) - std::log(tau_min) < 1e-3 || std::log(tau_max) - std::log(tau) < 1e-3;
  // Covariance s² (JᵀJ)⁻¹ with the Jacobian in (x₀, v∞, B, τ).
  Eigen::MatrixXd j(static_cast<Eigen::Index>(n), 4);
  for (std::size_t i = 0; i < n; ++i) {
    const double tt = t[i] - t[0], e = std::exp(-tt / tau);
    const auto r = static_cast<Eigen::Index>(i);
    j(r, 0) = 1.0;
    j(r, 1) = tt;
    j(r, 2) = -(1.0 - e);
    j(r, 3) = f.amplitude * e * tt / (tau * tau);
  }
  const double s2 = best.ssr / static_cast<double>(n - 4);
  const Eigen::Matrix4d jtj = j.transpose() * j;
  Eigen::FullPivLU<Eigen::Matrix4d> lu(jtj);
  if (lu.isInvertible()) {
    const Eigen::Matrix4d cov = s2 * lu.inverse();
    f.v_inf_stderr = std::sqrt(std::max(0.0, cov(1, 1)));
    f.tau_stderr = std::sqrt(std::max(0.0, cov(3, 3)));
  } else {
    f.v_inf_stderr = std::sqrt(s2 / std::max(1e-300, jtj(1, 1)));
    f.tau_stderr = std::numeric_limits<double>::infinity();
  }
  f.ok = std::isfinite(f.v_inf) && std::isfinite(f.v_inf_stderr);
  return f;
}

namespace {
std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
}  // namespace

SlidingVelocity classify_sliding(const TerminalVelocityFit& fit, const LineFit& last, double sound_speed,
                                 double steady_fraction, double max_mach) {
  SlidingVelocity v;
  v.fit = fit;
  v.last = last;
  v.velocity_last = last.ok ? last.slope : 0.0;
  v.velocity_terminal = fit.ok ? fit.v_inf : 0.0;
  if (fit.ok && sound_speed > 0.0) {
    v.terminal_mach = std::abs(fit.v_inf) / sound_speed;
    v.supersonic_fit = v.terminal_mach > max_mach;
  }
  const std::string band = "[" + g3(steady_fraction) + ", " + g3(1.0 / steady_fraction) + "]";
  if (!last.ok) {
    v.reason = "no velocity_last: " + std::to_string(last.points) + " sample(s) in the last window (3 needed)";
  } else if (!fit.ok) {
    v.reason = "no terminal-velocity fit: " + std::to_string(fit.points) + " sample(s) at full gravity (6 needed)";
  } else if (!(fit.v_inf > 0.0)) {
    v.reason = "velocity_terminal = " + g3(fit.v_inf) + " <= 0: the fit found no sliding";
  } else {
    v.ratio = v.velocity_last / fit.v_inf;
    v.steady = v.ratio >= steady_fraction && v.ratio <= 1.0 / steady_fraction;
    v.reason = "velocity_last = " + g3(v.velocity_last) + " is " + g3(v.ratio) +
               " of velocity_terminal = " + g3(fit.v_inf) +
               (v.steady ? " (in " + band + "): steady"
                         : " (outside " + band + "): the run ended before the terminal velocity");
  }
  if (v.supersonic_fit)
    v.reason += "; supersonic_fit: velocity_terminal is " + g3(v.terminal_mach) + " of the sound speed " +
                g3(sound_speed) + " (> " + g3(max_mach) + ")";
  return v;
}

SlidingVelocity measure_sliding(const std::vector<double>& t, const std::vector<double>& x, double t_start,
                                double window, double sound_speed, double tau_min, double tau_max) {
  const std::size_t n = std::min(t.size(), x.size());
  std::vector<double> ft, fx, lt, lx;
  const double t_end = n > 0 ? t[n - 1] : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (t[i] >= t_start) {
      ft.push_back(t[i]);
      fx.push_back(x[i]);
    }
    if (t[i] >= std::max(t_start, t_end - window)) {
      lt.push_back(t[i]);
      lx.push_back(x[i]);
    }
  }
  return classify_sliding(fit_terminal_velocity(ft, fx, tau_min, tau_max), fit_line(lt, lx), sound_speed);
}

}  // namespace fracsph::solver
