// The model's surface tension three ways (docs/liquid-model.md, "Surface tension"):
//  - a planar film (liquid_slab), Kirkwood–Buff: σ from the whole film's virial;
//  - a zero-gravity drop, Young–Laplace with the pressure of its core only (surface_tension_core:
//    the virial sphere R − 3 h, beyond the surface zone);
//  - against the paper's σ = 0.25 (physics.md): met from physics version 7 (K = 0.0022).
// σ is intensive, and Laplace's law holds for any liquid: the film's σ must not depend on its
// thickness or cell, and the drop's core pressure must be 2σ/R with the film's σ. The 10% for
// the drop is a judgement, not a derived bound: R = 5 h against an interface about 3 h thick
// leaves room for curvature corrections (measured +5.3%).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
double film_sigma(double cell_h, double film_h, double end_time) {
  const RunResult r = run_scene(
      {"liquid_slab", {{"box_h", cell_h}, {"film_h", film_h}, {"stop.end_time", end_time}, {"threads", 1.0}}});
  EXPECT_EQ(r.status, "ok") << r.reason;
  if (r.status != "ok") return std::nan("");
  std::printf("film %.1f h in a %.1f h cell: sigma = %.5f +- %.5f, p_N core %.5f, p_T core %.5f (%.0f s)\n", film_h,
              cell_h, r.scalars.at("surface_tension"), r.scalars.at("surface_tension_stderr"),
              r.scalars.at("pressure_normal_core"), r.scalars.at("pressure_tangential_core"),
              r.scalars.at("wall_seconds"));
  return r.scalars.at("surface_tension");
}
}  // namespace

// Measured 2026-12-23 (physics version 6, K = 0.00097, one thread beside other runs): 0.10995
// (9.13 h film, 4.71 h cell (box_h 4.8), 7936 particles, 473 s) and 0.11180 (12.07 h film, 6.48 h
// cell (box_h 6.5), 19 844 particles, 1093 s): +1.7%. Within 3%, the tolerance of the CI test (σ
// still falls by ~1% over t = 100–300 as the disordered film ages, and each film has its own
// disorder). Version 8 (K = 0.0022, version 7's bits; 2026-12-24, beside campaigns): 0.25048 ±
// 0.00008 (9.13 h film, 386 s) and 0.25043 ± 0.00008 (12 h film, 1041 s): −0.02%.
TEST(SurfaceTension, PlanarFilmIndependentOfThicknessAndCell) {
  const double thin = film_sigma(4.8, 9.0, 300.0), thick = film_sigma(6.5, 12.0, 300.0);
  EXPECT_NEAR(thick, thin, 0.03 * thin);
}

// Measured 2026-12-23 (physics version 6): R = 5 h to t = 250 (664 s), surface_tension_core
// 0.1157 ± 0.0002 (P_core 0.04648 over the sphere of 1.98 h) against the film's 0.10995: +5.3%;
// eq. (6)–(7)'s sphere R − h gives 0.2333 on the same run. Version 8 (K = 0.0022, version 7's
// bits; 2026-12-24, 893 s with the film, beside campaigns): R = 4.975 h, P_core 0.09846 ± 0.00009,
// surface_tension_core 0.24491 against the film's 0.25048: −2.2%; eq. (6)–(7) 0.515.
TEST(SurfaceTension, DropCoreObeysYoungLaplaceWithTheFilmSigma) {
  const double sigma = film_sigma(4.8, 9.0, 300.0);
  const RunResult r =
      run_scene({"zero_gravity_droplet", {{"droplet_radius_h", 5.0}, {"stop.end_time", 250.0}, {"threads", 1.0}}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_TRUE(r.scalars.count("surface_tension_core"));
  const double core = r.scalars.at("surface_tension_core");
  std::printf("drop R = %.3f: P_core %.5f +- %.5f, sigma_core %.5f against the film's %.5f; eq. (6)-(7) %.5f\n",
              r.scalars.at("droplet_radius"), r.scalars.at("virial_pressure_core"),
              r.scalars.at("virial_pressure_core_stderr"), core, sigma, r.scalars.at("surface_tension"));
  EXPECT_NEAR(core, sigma, 0.1 * sigma);
}

// physics.md's σ = 0.25 (the paper's Fig. 2). Physics version 7 recalibrated K to 0.0022 by this
// film: 0.25048 ± 0.00008 (9.13 h film, 4.71 h cell; the calibration campaign's K = 0.0022 job,
// every key of which is version 7's default, 385 s). Versions 5–6 (K = 0.00097): 0.10995, −56%
// (the test was disabled then).
TEST(SurfaceTension, PlanarFilmSigmaIsThePapersWithinTenPercent) {
  EXPECT_NEAR(film_sigma(4.8, 9.0, 300.0), 0.25, 0.025);
}
