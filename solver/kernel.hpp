#pragma once
// The smoothing kernel W of eq. (4) and the interparticle force of eq. (3).
// Model units: kernel support h = 1, particle mass m = 1 (../shared/physics.md).
#include <algorithm>
#include <cmath>
#include <numbers>

namespace fracsph::solver {

inline constexpr double kernel_support = 1.0;  // h

// Morris's quintic spline (the paper's "fourth-order weighting function", ref. [18]) rescaled
// to support h = 1, q = r/h:
//   W = 9/(40π) [ (3−3q)^5 − 6(2−3q)^5 + 15(1−3q)^5 ], each term only while its base > 0.
// The constant 9/(40π) makes ∫W dV = 1 exactly (some sources print 81/(359π), 0.28% off).
inline constexpr double quintic_norm = 9.0 / (40.0 * std::numbers::pi);

// Branch-free (each term's base clamped at 0 instead of an if), so the pair loops vectorise;
// a clamped term adds exactly 0, so the values equal the piecewise definition.
inline double kernel_w(double r) {
  const double q = r;  // h = 1
  const double a = std::max(3.0 - 3.0 * q, 0.0), b = std::max(2.0 - 3.0 * q, 0.0), c = std::max(1.0 - 3.0 * q, 0.0);
  const double a2 = a * a, b2 = b * b, c2 = c * c;
  double w = a2 * a2 * a;
  w -= 6.0 * b2 * b2 * b;
  w += 15.0 * c2 * c2 * c;
  return quintic_norm * w;
}

// dW/dr (≤ 0); ∇_i W_ij = kernel_dw(r) e_ij with e_ij = (x_i − x_j)/r.
inline double kernel_dw(double r) {
  const double q = r;
  const double a = std::max(3.0 - 3.0 * q, 0.0), b = std::max(2.0 - 3.0 * q, 0.0), c = std::max(1.0 - 3.0 * q, 0.0);
  const double a2 = a * a, b2 = b * b, c2 = c * c;
  double d = a2 * a2;
  d -= 6.0 * b2 * b2;
  d += 15.0 * c2 * c2;
  return quintic_norm * (-15.0) * d;  // d/dr (3−3r)^5 = −15 (3−3r)^4
}

// Cubic-spline shape of the pairwise force: f(q) = 1 − 6q² + 6q³ (q < ½), 2(1 − q)³ (½ ≤ q < 1).
// Branch-free (both pieces evaluated, one selected) for the vectorised force loop.
inline double cubic_spline_shape(double q) {
  const double inner = 1.0 - 6.0 * q * q + 6.0 * q * q * q;
  const double t = std::max(1.0 - q, 0.0);
  const double outer = 2.0 * t * t * t;
  return q < 0.5 ? inner : outer;
}

// Eq. (3): F_ij = s_ij (8/π) [A f(r/h₁) + B f(r/h₂)] e_ij for r < h. A = 2, h₁ = 0.8,
// B = −1, h₂ = 1. The common factor 8/π (3-D cubic-spline constant at h = 1) is the
// calibration of physics.md. Returns the magnitude along e_ij per unit s (>0 repulsive).
inline constexpr double pairwise_a = 2.0, pairwise_h1 = 0.8, pairwise_b = -1.0, pairwise_h2 = 1.0;
inline constexpr double pairwise_norm = 8.0 / std::numbers::pi;

inline double pairwise_force_shape(double r) {
  // Zero for r ≥ h without a branch: both splines vanish there (h₁ < h₂ = h).
  return pairwise_norm *
         (pairwise_a * cubic_spline_shape(r / pairwise_h1) + pairwise_b * cubic_spline_shape(r / pairwise_h2));
}

// Potential of the pairwise force per unit s: φ(r) = ∫_r^h F(ρ) dρ, so F = −dφ/dr.
// Used only for energy diagnostics (numerical quadrature, not in the hot loop).
double pairwise_potential_shape(double r);

}  // namespace fracsph::solver
