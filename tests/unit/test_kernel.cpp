// Kernel W (eq. 4), its gradient, and the pairwise force of eq. (3) / Fig. 1.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/kernel.hpp"

using namespace fracsph::solver;

TEST(Kernel, IntegratesToOne) {
  // ∫W dV = 4π ∫_0^1 W(r) r² dr, Simpson with many panels (W is C⁴ piecewise polynomial).
  const int n = 30000;
  const double h = 1.0 / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * h;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += w * kernel_w(r) * r * r;
  }
  EXPECT_NEAR(4.0 * std::numbers::pi * s * h / 3.0, 1.0, 1e-6);
}

TEST(Kernel, LatticeSumGivesLiquidDensityWith170Neighbours) {
  const double spacing = std::cbrt(1.0 / 39.2);
  EXPECT_NEAR(spacing, 0.2944, 1e-4);
  double rho = 0.0;
  int neighbours = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      for (int k = -4; k <= 4; ++k) {
        const double r = spacing * std::sqrt(double(i * i + j * j + k * k));
        rho += kernel_w(r);
        if (r > 0.0 && r < 1.0) ++neighbours;
      }
  EXPECT_NEAR(rho, 39.2, 0.05);  // physics.md: 39.21
  EXPECT_EQ(neighbours, 170);
}

TEST(Kernel, ContinuousAtSupportAndJoints) {
  const double e = 1e-9;
  EXPECT_NEAR(kernel_w(1.0 - e), 0.0, 1e-12);
  EXPECT_NEAR(kernel_dw(1.0 - e), 0.0, 1e-12);
  EXPECT_EQ(kernel_w(1.0), 0.0);
  EXPECT_EQ(kernel_dw(1.0), 0.0);
  EXPECT_EQ(kernel_w(1.5), 0.0);
  for (double q : {1.0 / 3.0, 2.0 / 3.0}) {
    EXPECT_NEAR(kernel_w(q - e), kernel_w(q + e), 1e-7) << "W jumps at q = " << q;
    EXPECT_NEAR(kernel_dw(q - e), kernel_dw(q + e), 1e-6) << "W' jumps at q = " << q;
  }
}

TEST(Kernel, GradientIsDerivativeAndNegative) {
  for (double r = 0.01; r < 0.99; r += 0.037) {
    const double d = 1e-6;
    const double fd = (kernel_w(r + d) - kernel_w(r - d)) / (2 * d);
    EXPECT_NEAR(kernel_dw(r), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "r = " << r;
    EXPECT_LT(kernel_dw(r), 0.0);
  }
  EXPECT_NEAR(kernel_dw(0.0), 0.0, 1e-12);  // smooth at the origin
}

TEST(PairwiseForce, ShapeOfFigure1) {
  // physics.md: F(0) = 2.546 s (repulsive), zero at r = 0.453, minimum −0.167 s at r = 0.595,
  // zero for r ≥ h.
  EXPECT_NEAR(pairwise_force_shape(0.0), 8.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(pairwise_force_shape(0.0), 2.546, 1e-3);
  double r_zero = -1.0, r_min = 0.0, f_min = 1e9;
  for (double r = 0.0; r < 1.0; r += 1e-4) {
    const double f = pairwise_force_shape(r);
    if (r_zero < 0 && f <= 0.0) r_zero = r;
    if (f < f_min) {
      f_min = f;
      r_min = r;
    }
  }
  EXPECT_NEAR(r_zero, 0.453, 2e-3);
  EXPECT_NEAR(r_min, 0.595, 5e-3);
  EXPECT_NEAR(f_min, -0.167, 2e-3);
  for (double r = 0.0; r < 0.45; r += 0.01) EXPECT_GT(pairwise_force_shape(r), 0.0) << "repulsive at r = " << r;
  for (double r = 0.46; r < 0.999; r += 0.01) EXPECT_LT(pairwise_force_shape(r), 0.0) << "attractive at r = " << r;
  EXPECT_EQ(pairwise_force_shape(1.0), 0.0);
  EXPECT_EQ(pairwise_force_shape(1.3), 0.0);
  EXPECT_NEAR(pairwise_force_shape(1.0 - 1e-9), 0.0, 1e-12);
}

TEST(PairwiseForce, PotentialIsMinusIntegral) {
  // F = −dφ/dr and φ(h) = 0.
  EXPECT_NEAR(pairwise_potential_shape(1.0), 0.0, 1e-15);
  for (double r = 0.05; r < 0.95; r += 0.09) {
    const double d = 1e-5;
    const double fd = -(pairwise_potential_shape(r + d) - pairwise_potential_shape(r - d)) / (2 * d);
    EXPECT_NEAR(fd, pairwise_force_shape(r), 1e-5) << "r = " << r;
  }
}
