// Young–Laplace (paper Sec. III, Fig. 2): zero-gravity drops of R = 2, 3, 4 h at s_ff = 0.05.
// Band from ../shared/physics.md: σ in 0.20–0.30, and the three within 15% of their mean.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
RunResult run_drop(double radius, double end_time) {
  SceneSpec spec{"zero_gravity_droplet",
                 {{"droplet_radius_h", radius},
                  {"fluid.s_ff", 0.05},
                  {"fluid.viscosity", 0.03},
                  {"relax.time", 0.5 * end_time},
                  {"stop.end_time", end_time},
                  {"threads", 2.0}}};
  return run_scene(spec);
}
}  // namespace

TEST(YoungLaplace, SurfaceTensionIndependentOfRadiusAndInBand) {
  const double radii[] = {2.0, 3.0, 4.0};
  // The R = 4 h drop (10.5 k particles) is the costly one: shorter, still past its relaxation.
  const double end_times[] = {200.0, 200.0, 160.0};
  double sigma[3];
  for (int k = 0; k < 3; ++k) {
    const RunResult r = run_drop(radii[k], end_times[k]);
    ASSERT_EQ(r.status, "ok") << r.reason;
    sigma[k] = r.scalars.at("surface_tension");
    std::printf("R0 = %.1f h: N = %.0f, R = %.3f, rho = %.3f, P0 = %.5f +- %.5f, sigma = %.4f, %.0f steps, %.1f s\n",
                radii[k], r.scalars.at("n_particles"), r.scalars.at("droplet_radius"), r.scalars.at("mean_density"),
                r.scalars.at("virial_pressure"), r.scalars.at("virial_pressure_stderr"), sigma[k],
                r.scalars.at("steps"), r.scalars.at("wall_seconds"));
    EXPECT_NEAR(r.scalars.at("droplet_radius"), radii[k], 0.15 * radii[k]);
    EXPECT_GE(sigma[k], 0.20) << "R = " << radii[k];
    EXPECT_LE(sigma[k], 0.30) << "R = " << radii[k];
  }
  const double mean = (sigma[0] + sigma[1] + sigma[2]) / 3.0;
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(sigma[k] - mean), 0.15 * mean) << "R = " << radii[k];
}
