// Energy budget (solver/energy.hpp): a free drop in zero gravity, after its damped set-up, must
// conserve E = kinetic + EOS internal + pair potential up to the viscous work, to the time-step
// error of velocity Verlet. A pair potential or internal energy inconsistent with the forces of
// eqs. (1)-(3) (a wrong normalisation of eq. 3, a missing term) would leave a drift of the order
// of the energy exchanged while the drop oscillates (~1e-2 of the cohesive energy), and leaving
// out the viscous work would leave its 0.073 / |pair energy| = 4e-3. Measured: -4.2e-6 with a
// sample every step (the dissipated work is a trapezoid over samples; every 20 steps, the
// default, gives -1.4e-5), so the test samples every step. Physics version 3 (the long_range
// liquid, whose attraction of range 2 h moves more energy per step): -1.06e-5 at the default
// cfl 0.25, so the test halves the step (velocity Verlet: a quarter of the error). Version 5 (the
// many-body repulsion's energy Σ e(ñ) counted in the pair potential): -3.1e-6 at cfl 0.125.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

TEST(EnergyBudget, FreeDropConservesEnergyUpToViscousWork) {
  const RunResult r = run_scene({"zero_gravity_droplet",
                                 {{"droplet_radius_h", 1.5},
                                  {"relax.time", 20.0},
                                  {"stop.end_time", 120.0},
                                  {"output.sample_every", 1.0},
                                  {"cfl", 0.125},
                                  {"threads", 1.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  const double drift = r.scalars.at("energy_drift");
  const double dissipated = r.scalars.at("viscous_dissipation");
  std::printf("energy drift %.3e of the cohesive energy over t = %.0f..120; viscous work %.4f\n", drift,
              r.scalars.at("energy_drift_from_time"), dissipated);
  EXPECT_LT(std::abs(drift), 1e-5);
  EXPECT_GT(dissipated, 0.0) << "viscosity only dissipates";
}
