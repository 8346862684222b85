#pragma once
// The two passes of a step: density (eq. 4) with pressure (eq. 5), then the momentum
// equation (eq. 1): pressure, Morris viscosity (eq. 2) and the pairwise force (eq. 3).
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
  double gravity[3] = {0.0, 0.0, 0.0};
  bool extrapolated_wall_velocity = false;  // Adami 2012 instead of v_wall = 0 (walls.hpp)
};

// The central pair force per unit mass on i from j along e_ij (> 0 repulsive): the pressure
// part of eq. (1), −(P_i/ρ_i² + P_j/ρ_j²) W′(r), plus the pairwise force of eq. (3), s_ij F(r).
// One definition for the force pass and the virial pressure (eq. 7) alike.
inline double central_pair_force(double p_rho2_i, double p_rho2_j, double s_ij, double r, double dw) {
  return -(p_rho2_i + p_rho2_j) * dw + s_ij * pairwise_force_shape(r);
}

// Density pass: ρ_i = Σ_j m_j W(r_ij) including i itself (eq. 4). Fluid sums fluid and wall
// neighbours; walls add the current fluid part to their fixed wall–wall part. Then P = P(ρ).
// Also leaves in nl the lists of neighbours within h, for the force pass.
void compute_density(Particles& p, NeighborList& nl, const EquationOfState& eos, int threads);

// Force pass for fluid particles (walls are never integrated). Uses the predicted velocities
// vsx/vsy/vsz (set by the integrator) in the viscous term. Writes ax/ay/az. Needs the density
// pass at the same positions first (ρ, P and the within-h lists it leaves in nl).
void compute_accelerations(Particles& p, NeighborList& nl, const ForceModel& model, int threads);

}  // namespace fracsph::solver
