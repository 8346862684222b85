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

// Honest sliding velocities (issue 13): steady only when the measured velocity of the last
// window is within 0.9 of v∞ of the fit; v∞ above 0.1 of the sound speed is flagged.
namespace {
// x(t) of a drop approaching v∞ with time constant τ from v0 at t0, sampled every 2 time units
// from t0 to t1, with front jitter.
void approach(double v_inf, double tau, double v0, double t0, double t1, std::vector<double>& t, std::vector<double>& x,
              unsigned seed = 3) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (double tt = 0.0; t0 + tt <= t1; tt += 2.0) {
    t.push_back(t0 + tt);
    x.push_back(5.0 + v_inf * tt - (v_inf - v0) * tau * (1.0 - std::exp(-tt / tau)) + noise(rng));
  }
}
TerminalVelocityFit fit_with(double v_inf) {
  TerminalVelocityFit f;
  f.ok = true;
  f.v_inf = v_inf;
  f.points = 100;
  return f;
}
LineFit line_with(double slope) {
  LineFit l;
  l.ok = true;
  l.slope = slope;
  l.points = 50;
  return l;
}
}  // namespace

TEST(SlidingVelocity, RunPastManyTimeConstantsIsSteady) {
  std::vector<double> t, x;
  approach(0.045, 100.0, 0.0, 300.0, 1500.0, t, x);  // 12 τ at full gravity
  const SlidingVelocity v = measure_sliding(t, x, 300.0, 100.0, 1.0);
  ASSERT_TRUE(v.fit.ok);
  ASSERT_TRUE(v.last.ok);
  EXPECT_EQ(v.last.points, 51);  // t = 1400 … 1500
  EXPECT_NEAR(v.velocity_last, 0.045, 0.002);
  EXPECT_NEAR(v.velocity_terminal, 0.045, 0.001);
  EXPECT_TRUE(v.steady) << v.reason;
  EXPECT_FALSE(v.supersonic_fit) << v.reason;
  EXPECT_NE(v.reason.find("steady"), std::string::npos) << v.reason;
}

TEST(SlidingVelocity, RunEndedBeforeTheTerminalVelocityIsNotSteady) {
  // The fig5-reduced case of issue 13: stopped after 1.5 τ, v∞ well beyond what was measured.
  std::vector<double> t, x;
  approach(0.045, 530.0, 0.0, 300.0, 1100.0, t, x);
  const SlidingVelocity v = measure_sliding(t, x, 300.0, 100.0, 1.0);
  ASSERT_TRUE(v.fit.ok);
  EXPECT_NEAR(v.velocity_terminal, 0.045, 0.005);          // the fit extrapolates well …
  EXPECT_LT(v.velocity_last, 0.85 * v.velocity_terminal);  // … beyond what the drop reached
  EXPECT_LT(v.ratio, 0.9);
  EXPECT_FALSE(v.steady) << v.reason;
  EXPECT_NE(v.reason.find("ended before the terminal velocity"), std::string::npos) << v.reason;
  // The window at the end belongs to the sliding phase only: a run shorter than the window at
  // full gravity measures from the start of it.
  const SlidingVelocity short_run = measure_sliding(t, x, 1050.0, 100.0, 1.0);
  EXPECT_EQ(short_run.last.points, 26);
}

TEST(SlidingVelocity, FitAboveATenthOfTheSoundSpeedIsFlagged) {
  std::vector<double> t, x;
  approach(0.3, 100.0, 0.0, 0.0, 1500.0, t, x);
  const SlidingVelocity fast = measure_sliding(t, x, 0.0, 100.0, 2.0);  // v∞ = 0.15 c
  EXPECT_TRUE(fast.steady) << fast.reason;                              // steady, but not a weakly compressible flow
  EXPECT_TRUE(fast.supersonic_fit) << fast.reason;
  EXPECT_NEAR(fast.terminal_mach, 0.15, 0.005);
  EXPECT_NE(fast.reason.find("supersonic_fit"), std::string::npos) << fast.reason;
  const SlidingVelocity slow = measure_sliding(t, x, 0.0, 100.0, 4.0);  // v∞ = 0.075 c
  EXPECT_FALSE(slow.supersonic_fit) << slow.reason;
  EXPECT_EQ(slow.reason.find("supersonic"), std::string::npos) << slow.reason;
}

TEST(SlidingVelocity, ThresholdsAreTheRule) {
  // Exactly the rule, on either side of each threshold.
  EXPECT_FALSE(classify_sliding(fit_with(0.1), line_with(0.089), 10.0).steady);
  EXPECT_TRUE(classify_sliding(fit_with(0.1), line_with(0.091), 10.0).steady);
  EXPECT_TRUE(classify_sliding(fit_with(0.1), line_with(0.11), 10.0).steady);    // slowing onto v∞: 1.1 < 1/0.9
  EXPECT_FALSE(classify_sliding(fit_with(0.1), line_with(0.113), 10.0).steady);  // still well above it
  EXPECT_FALSE(classify_sliding(fit_with(0.1), line_with(0.1), 1.01).supersonic_fit);
  EXPECT_TRUE(classify_sliding(fit_with(0.1), line_with(0.1), 0.98).supersonic_fit);
  EXPECT_FALSE(classify_sliding(fit_with(0.1), line_with(0.1), 0.0).supersonic_fit);  // no sound speed: no flag
  // No fit, no sliding, no last window: never steady.
  TerminalVelocityFit none;
  EXPECT_FALSE(classify_sliding(none, line_with(0.1), 10.0).steady);
  EXPECT_FALSE(classify_sliding(fit_with(-0.01), line_with(-0.01), 10.0).steady);
  EXPECT_FALSE(classify_sliding(fit_with(0.1), LineFit{}, 10.0).steady);
}
