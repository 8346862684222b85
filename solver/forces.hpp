#pragma once
// The two passes of a step: density (eq. 4) with pressure (eq. 5), then the momentum
// equation (eq. 1): pressure, Morris viscosity (eq. 2) and the pairwise force (eq. 3).
#include "solver/cohesion.hpp"
#include "solver/eos.hpp"
#include "solver/kernel.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

struct ForceModel {
  EquationOfState eos;
  double viscosity = 0.03;    // dynamic viscosity μ
  double visc_eps2 = 1.0e-3;  // ε² of Morris's term (keeps 1/(r² + ε²) finite)
  double s_ff = 0.05;         // fluid–fluid strength of eq. (3)
  double s_fs = 0.0;          // fluid–solid strength of eq. (3)
  Cohesion cohesion;          // which pair force eq. (3) is (cohesion.hpp)
  double gravity[3] = {0.0, 0.0, 0.0};
  bool extrapolated_wall_velocity = false;  // Adami 2012 instead of v_wall = 0 (walls.hpp)
  // m = ρ₀/n of the liquid's particles (physics version 11). The solver works per unit particle
  // mass: density is the number density Σ W, and configure_model has divided the EOS's pressure
  // scale, μ and the attraction's K by m, so that every acceleration is the mass-m liquid's; what
  // is reported in mass units (stress, density, energy) is multiplied back by m.
  double particle_mass = 1.0;
};

// The central pair force per unit mass on i from j along e_ij (> 0 repulsive): the pressure
// part of eq. (1), −(P_i/ρ_i² + P_j/ρ_j²) W′(r), plus the pairwise force of eq. (3), s_ij F(r)
// with the shape of the cohesion model K. One definition for the force pass and the virial
// pressure (eq. 7) alike.
template <CohesionKind K>
inline double central_pair_force(const Cohesion& c, double p_rho2_i, double p_rho2_j, double s_ij, double r,
                                 double dw) {
  return -(p_rho2_i + p_rho2_j) * dw + s_ij * cohesion_force_shape<K>(c, r, dw);
}
inline double central_pair_force_any(const Cohesion& c, double p_rho2_i, double p_rho2_j, double s_ij, double r,
                                     double dw) {
  switch (c.kind) {
    case CohesionKind::LongRange:
      return central_pair_force<CohesionKind::LongRange>(c, p_rho2_i, p_rho2_j, s_ij, r, dw);
    case CohesionKind::PairwiseSpline:
      return central_pair_force<CohesionKind::PairwiseSpline>(c, p_rho2_i, p_rho2_j, s_ij, r, dw);
    case CohesionKind::VdwPair: return central_pair_force<CohesionKind::VdwPair>(c, p_rho2_i, p_rho2_j, s_ij, r, dw);
    case CohesionKind::KernelDifference:
      return central_pair_force<CohesionKind::KernelDifference>(c, p_rho2_i, p_rho2_j, s_ij, r, dw);
    case CohesionKind::DensityDifference:
      return central_pair_force<CohesionKind::DensityDifference>(c, p_rho2_i, p_rho2_j, s_ij, r, dw);
  }
  return 0.0;
}

// Density pass: ρ_i = Σ_j m_j W(r_ij) including i itself (eq. 4). Fluid sums fluid and wall
// neighbours; walls add the current fluid part to their fixed wall–wall part. Then P = P(ρ).
// Also leaves in nl the lists of neighbours within h, for the force pass.
void compute_density(Particles& p, NeighborList& nl, const EquationOfState& eos, int threads);

// density_difference cohesion (cohesion.hpp): d_i = ρ̃_i − ρ_i for the fluid (walls 0) from the
// within-h lists of the density pass, then its force −κ Σ_j [d_i (w_ij ψ′ − W′) + d_j (ψ′ − W′)] e_ij
// added to the fluid accelerations; and its energy (κ/2) Σ d_i².
void compute_density_difference(Particles& p, const NeighborList& nl, const ForceModel& m, int threads);
void add_density_difference_force(Particles& p, const NeighborList& nl, const ForceModel& m, int threads);
double density_difference_energy(const Particles& p, const ForceModel& m);

// Force pass for fluid particles (walls are never integrated). Uses the predicted velocities
// vsx/vsy/vsz (set by the integrator) in the viscous term. Writes ax/ay/az. Needs the density
// pass at the same positions first (ρ, P and the within-h lists it leaves in nl).
void compute_accelerations(Particles& p, NeighborList& nl, const ForceModel& model, int threads);

}  // namespace fracsph::solver
