// The terminal-velocity fit recovers v∞ and τ from synthetic front positions with noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/velocity_fit.hpp"

using namespace fracsph::solver;

TEST(VelocityFit, RecoversTerminalVelocityAndTimeConstant) {
  // physics.md: τ ≈ 530, a drop observed over 800 time units reaches only 78% of v∞.
  const double v_inf = 0.045, tau = 530.0, v0 = 0.01;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> noise(0.0, 0.02);  // front jitter of a few hundredths of h
  std::vector<double> t, x;
  for (int k = 0; k <= 400; ++k) {
    const double tt = 2.0 * k;
    t.push_back(300.0 + tt);
    x.push_back(5.0 + v_inf * tt - (v_inf - v0) * tau * (1.0 - std::exp(-tt / tau)) + noise(rng));
  }
  const TerminalVelocityFit f = fit_terminal_velocity(t, x, 5.0, 2e4);
  ASSERT_TRUE(f.ok);
  EXPECT_FALSE(f.tau_at_bound);
  EXPECT_NEAR(f.v_inf, v_inf, 2.0 * f.v_inf_stderr + 1e-12) << "stderr " << f.v_inf_stderr;
  EXPECT_NEAR(f.tau, tau, 2.0 * f.tau_stderr) << "stderr " << f.tau_stderr;
  EXPECT_LT(f.v_inf_stderr, 0.02 * v_inf);
  // The last measured velocity (a line over the last 100) is well below v∞: the fit is needed.
  const LineFit last = fit_line(std::vector<double>(t.end() - 50, t.end()), std::vector<double>(x.end() - 50, x.end()));
  ASSERT_TRUE(last.ok);
  EXPECT_LT(last.slope, 0.85 * v_inf);
}

TEST(VelocityFit, SteadyMotionGivesItsSpeed) {
  std::vector<double> t, x;
  for (int k = 0; k < 100; ++k) {
    t.push_back(k);
    x.push_back(1.0 + 0.03 * k);
  }
  const TerminalVelocityFit f = fit_terminal_velocity(t, x, 5.0, 2e4);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.v_inf, 0.03, 1e-6);
  const LineFit l = fit_line(t, x);
  EXPECT_NEAR(l.slope, 0.03, 1e-12);
  EXPECT_NEAR(l.intercept, 1.0, 1e-12);
}

TEST(VelocityFit, TooFewPointsIsNotOk) {
  EXPECT_FALSE(fit_terminal_velocity({0, 1, 2}, {0, 1, 2}, 5.0, 100.0).ok);
  EXPECT_FALSE(fit_line({0, 1}, {0, 1}).ok);
}
