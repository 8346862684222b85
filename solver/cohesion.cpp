#include "solver/cohesion.hpp"

#include <numbers>
#include <stdexcept>

namespace fracsph::solver {

void Cohesion::configure(double eos_a, double eos_p_s, double eos_rho_s) {
  const double k =
      kind == CohesionKind::DensityDifference
          ? 1.0
          : (kind == CohesionKind::KernelDifference ? strength : 2.0 * eos_p_s * eos_a / (eos_rho_s * eos_rho_s)) /
                vdw_pair_s_ref;
  w_coef = kind == CohesionKind::KernelDifference ? k : 0.0;
  const double pi = std::numbers::pi;
  // ψ′(r) = r (p0 + p1 r + p2 r² + p3 r³ + p4 r⁴), times the norm of ψ.
  double norm = 0.0, p[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  switch (kernel) {
    case AttractionKernel::WendlandC2:  // d/dr (1−r)⁴(1+4r) = −20 r (1−r)³
      norm = 21.0 / (2.0 * pi);
      p[0] = -20.0, p[1] = 60.0, p[2] = -60.0, p[3] = 20.0;
      break;
    case AttractionKernel::Poly6:  // d/dr (1−r²)³ = −6 r (1−r²)²
      norm = poly6_norm(1.0);
      p[0] = -6.0, p[2] = 12.0, p[4] = -6.0;
      break;
    case AttractionKernel::Quartic2:  // d/dr (1−r²)² = −4 r (1−r²)
      norm = 105.0 / (32.0 * pi);
      p[0] = -4.0, p[2] = 4.0;
      break;
  }
  for (int i = 0; i < 5; ++i) c[i] = k * norm * p[i];
  psi_norm = norm;
}

double attraction_kernel_value(const Cohesion& c, double r) {
  if (r >= kernel_support) return 0.0;
  switch (c.kernel) {
    case AttractionKernel::WendlandC2: {
      const double t = 1.0 - r;
      return c.psi_norm * t * t * t * t * (1.0 + 4.0 * r);
    }
    case AttractionKernel::Poly6: {
      const double t = 1.0 - r * r;
      return c.psi_norm * t * t * t;
    }
    case AttractionKernel::Quartic2: {
      const double t = 1.0 - r * r;
      return c.psi_norm * t * t;
    }
  }
  return 0.0;
}

double cohesion_force_shape_any(const Cohesion& c, double r) {
  if (r >= kernel_support) return 0.0;
  switch (c.kind) {
    case CohesionKind::LongRange:
      return 0.0;
    case CohesionKind::PairwiseSpline:
      return cohesion_force_shape<CohesionKind::PairwiseSpline>(c, r, 0.0);
    case CohesionKind::VdwPair:
      return cohesion_force_shape<CohesionKind::VdwPair>(c, r, 0.0);
    case CohesionKind::KernelDifference:
      return cohesion_force_shape<CohesionKind::KernelDifference>(c, r, kernel_dw(r));
    case CohesionKind::DensityDifference:
      return 0.0;
  }
  return 0.0;
}

double cohesion_potential_shape(const Cohesion& c, double r) {
  if (c.kind == CohesionKind::PairwiseSpline) return pairwise_potential_shape(r);  // kernel.cpp
  if (r >= kernel_support) return 0.0;
  // Composite Simpson on [r, h], 256 panels: ~1e-11 on the polynomials of vdw_pair (degree 5),
  // ~1e-9 across the kinks of W (r = 1/3, 2/3) in kernel_difference.
  const int n = 256;
  const double hstep = (kernel_support - r) / n;
  double s = cohesion_force_shape_any(c, r) + cohesion_force_shape_any(c, kernel_support);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * cohesion_force_shape_any(c, r + k * hstep);
  return s * hstep / 3.0;
}

CohesionKind parse_cohesion_kind(const std::string& name) {
  if (name == "long_range") return CohesionKind::LongRange;
  if (name == "pairwise_spline") return CohesionKind::PairwiseSpline;
  if (name == "vdw_pair") return CohesionKind::VdwPair;
  if (name == "kernel_difference") return CohesionKind::KernelDifference;
  if (name == "density_difference") return CohesionKind::DensityDifference;
  throw std::invalid_argument("unknown cohesion model '" + name + "'");
}

AttractionKernel parse_attraction_kernel(const std::string& name) {
  if (name == "wendland_c2") return AttractionKernel::WendlandC2;
  if (name == "poly6") return AttractionKernel::Poly6;
  if (name == "quartic2") return AttractionKernel::Quartic2;
  throw std::invalid_argument("unknown attraction kernel '" + name + "'");
}

}  // namespace fracsph::solver
