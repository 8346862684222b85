// Young–Laplace (paper Sec. III, Fig. 2): zero-gravity drops at s_ff = 0.05, σ = R P₀ / 2 (eq. 6)
// with P₀ the virial pressure of eq. (7) over pairs with midpoint within R − h.
// Band from ../shared/physics.md: σ in 0.20–0.30, and the drops within 15% of their mean.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
struct Drop {
  double radius_h, relax_time, end_time;
};

RunResult run_drop(const Drop& d) {
  SceneSpec spec{"zero_gravity_droplet",
                 {{"droplet_radius_h", d.radius_h},
                  {"fluid.s_ff", 0.05},
                  {"fluid.viscosity", 0.03},
                  {"relax.time", d.relax_time},
                  {"stop.end_time", d.end_time},
                  {"threads", 1.0}}};
  return run_scene(spec);
}

double measured_sigma(const Drop& d) {
  const RunResult r = run_drop(d);
  EXPECT_EQ(r.status, "ok") << r.reason;
  if (r.status != "ok") return std::nan("");
  std::printf("R0 = %.1f h: N = %.0f, R = %.3f, interior rho = %.3f, P0 = %.5f +- %.5f, sigma = %.4f "
              "(%.0f steps, %.0f s)\n",
              d.radius_h, r.scalars.at("n_particles"), r.scalars.at("droplet_radius"), r.scalars.at("mean_density"),
              r.scalars.at("virial_pressure"), r.scalars.at("virial_pressure_stderr"), r.scalars.at("surface_tension"),
              r.scalars.at("steps"), r.scalars.at("wall_seconds"));
  EXPECT_NEAR(r.scalars.at("droplet_radius"), d.radius_h, 0.05 * d.radius_h);  // R from the volume
  return r.scalars.at("surface_tension");
}

void expect_in_band_and_agreeing(const std::vector<Drop>& drops) {
  std::vector<double> sigma;
  for (const auto& d : drops) {
    sigma.push_back(measured_sigma(d));
    EXPECT_GE(sigma.back(), 0.20) << "R = " << d.radius_h;
    EXPECT_LE(sigma.back(), 0.30) << "R = " << d.radius_h;
  }
  double mean = 0.0;
  for (double s : sigma) mean += s / static_cast<double>(sigma.size());
  for (std::size_t k = 0; k < sigma.size(); ++k)
    EXPECT_LE(std::abs(sigma[k] - mean), 0.15 * mean) << "R = " << drops[k].radius_h;
}
}  // namespace

// R = 2, 3 and 4 h. The R = 4 h drop (10.4 k particles) is the costly one: a shorter run, still
// well past the set-up relaxation (its σ moves by < 2% after t = 100). Measured on physics
// version 5 (204 s): σ = 0.2543 (R = 2 h), 0.2571 (3 h), 0.2588 (4 h); the Fig. 2 campaign
// (t = 400) 0.264 at R = 2 h, 0.255 at 3 h, 0.260 at 4 h. The small drop (R = 2 h, the attraction's range)
// failed before: σ = 0.13 on versions 3–4 (the bulk, held by the SPH pressure, never reached
// inside so small a drop), 0.113 on versions 1–2 with the estimator unsettled (the virial sphere
// R − 1.25 h gave 0.094, R − 1.5 h 0.449); the test was kept disabled then.
//
// Disabled on physics version 7: not met, and not a measure of this liquid's σ. Measured
// 2026-12-24 (`fracsph simulate`, these three runs): 0.5957 (R = 2 h), 0.4790 (3 h), 0.5871 (4 h),
// outside 0.20–0.30 and 20% apart. The liquid's σ is 0.2505 (a planar film,
// tests/physics/test_surface_tension.cpp), and the R = 4 h drop's core agrees:
// surface_tension_core 0.2495 ± 0.0008 (the virial sphere R − 3 h) on the same run. With the
// attraction's range of 2 h the sphere R − h of eq. (7) holds the surface zone's tangential stress,
// about twice the core's pressure (docs/liquid-model.md, "Surface tension"). Versions 5–6 gave the
// paper's number with it for a liquid whose σ was 0.110. σ against the band is checked by the film
// (CI) and the drop's core (SurfaceTension.DropCoreObeysYoungLaplaceWithTheFilmSigma).
TEST(YoungLaplace, DISABLED_SurfaceTensionInBandAndIndependentOfRadius) {
  expect_in_band_and_agreeing({{2.0, 100.0, 200.0}, {3.0, 100.0, 200.0}, {4.0, 80.0, 160.0}});
}
