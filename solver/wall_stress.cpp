#include "solver/wall_stress.hpp"

#include <cmath>

#include "solver/cohesion.hpp"
#include "solver/kernel.hpp"

namespace fracsph::solver {

WallForces forces_on_walls(const Particles& p, const NeighborList& nl, const ForceModel& m, const FarAttraction& far,
                           const NeighborList& far_nl, double split) {
  WallForces out;
  const std::size_t nf = p.n_fluid();
  if (nl.within_count.size() != p.size()) return out;  // no force pass at these positions yet
  const double two_mu = 2.0 * m.viscosity;
  for (std::size_t i = 0; i < nf; ++i) {
    const std::uint64_t b = nl.offsets[i], e = b + nl.within_count[i];
    for (std::uint64_t k = b; k < e; ++k) {
      const std::uint32_t j = nl.within[k];
      if (j < nf) continue;
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      nl.box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double r = std::sqrt(r2), dw = kernel_dw(r);
      const double radial = central_pair_force_any(m.cohesion, p.p_rho2[i], p.p_rho2[j], m.s_fs, r, dw);
      const double fr = r > 0.0 ? radial / r : 0.0;
      const double fv = two_mu * p.inv_rho[i] * p.inv_rho[j] * r * dw / (r2 + m.visc_eps2);
      double* f = p.z[j] < split ? out.below : out.above;
      // The force on fluid i from wall j, with the opposite sign: the force on the wall.
      f[0] -= fr * dx + fv * (p.vsx[i] - p.vsx[j]);
      f[1] -= fr * dy + fv * (p.vsy[i] - p.vsy[j]);
      f[2] -= fr * dz + fv * (p.vsz[i] - p.vsz[j]);
    }
  }
  if (far.on() && far_nl.offsets.size() == p.size() + 1) {
    const double h2 = far.range * far.range;
    const double c = far.strength * poly6_norm(far.range) * 6.0 / h2;
    // With walls in the many-body repulsion's ñ, a fluid–wall pair carries w − w_r g_i (g from
    // the force pass's ñ at these positions).
    const bool many = far.many_body() && far.repulsion_wall_weight > 0.0 && far_nl.smoothed.size() == nf;
    for (std::size_t i = 0; i < nf; ++i)
      for (auto k = far_nl.begin(i); k < far_nl.end(i); ++k) {
        const std::uint32_t j = far_nl.index[k];
        if (j < nf) continue;
        double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
        far_nl.box.nearest_image(dx, dy, dz);
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= h2) continue;
        const double weight = many ? far.wall_weight - far.repulsion_wall_weight * far.repulsion_weight(far_nl.smoothed[i])
                                   : far.wall_weight;
        const double t = 1.0 - r2 / h2, fr = -weight * c * t * t;  // far_attraction.cpp's pair force
        double* f = p.z[j] < split ? out.below : out.above;
        f[0] -= fr * dx;
        f[1] -= fr * dy;
        f[2] -= fr * dz;
      }
  }
  // The sums are per unit particle mass (forces.hpp): the force is m times them.
  for (int a = 0; a < 3; ++a) out.below[a] *= m.particle_mass, out.above[a] *= m.particle_mass;
  return out;
}

}  // namespace fracsph::solver
