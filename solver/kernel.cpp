#include "solver/kernel.hpp"

namespace fracsph::solver {

double pairwise_potential_shape(double r) {
  if (r >= kernel_support) return 0.0;
  // Composite Simpson on [r, h]; F is piecewise cubic, so 64 panels are exact to round-off
  // except across the kinks at q = ½ (r = 0.4, 0.5), where the error is ~1e-9.
  const int n = 256;
  const double hstep = (kernel_support - r) / n;
  double s = pairwise_force_shape(r) + pairwise_force_shape(kernel_support);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * pairwise_force_shape(r + k * hstep);
  return s * hstep / 3.0;
}

}  // namespace fracsph::solver
