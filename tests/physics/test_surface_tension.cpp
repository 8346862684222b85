// The model's surface tension on a planar film (liquid_slab): Kirkwood and Buff's route,
// σ = (W_zz − (W_xx + W_yy)/2) / (2A) from the whole film's virial, needs no radius, no curvature
// and no choice of where a drop's interior begins. Two laws of mechanics hold for any liquid at
// rest and are checked here: across a planar film the normal stress vanishes (nothing outside
// pushes on it), and deeper than the surface zone the liquid is an isotropic bulk (its tangential
// stress equals the normal one). σ is intensive: a thinner film in a smaller cell must give the
// σ of the reference film.
//
// The reference (the default liquid of physics version 11: 20 particles per h³ of mass 1.96, the
// linear EOS, K = fluid.far_attraction 0.0079282): an 8.84 h film in a 4.79 h cell (box_h 4.8,
// film_h 9), 4056 particles, t = 300, window t = 200–300: σ = 0.24820 ± 0.00006 (session 24, 240 s
// beside other runs; every key of that run is version 11's default). This is the σ
// fluid.surface_tension holds from version 11 (0.2482; the van der Waals branch gave 0.25090 at
// K = 0.00806). Versions 7–10 (39.2 per h³, mass 1, K = 0.0022): 0.25048 ± 0.00008 in
// a 9.13 h film (reports/calibration-surface-tension of version 7), held as 0.2505. Versions 5–6 (K = 0.00097) gave
// 0.10995 here, less than half the 0.258 they held from eq. (6)–(7), whose sphere R − h still holds the surface zone's
// tangential stress (docs/liquid-model.md, "Surface tension").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/params.hpp"
#include "solver/scene.hpp"
#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
constexpr double kReferenceSigma = 0.24820;
// The attraction's mean-field pressure on the bulk, K n²/2 (≈ 1.59 at the default K = 0.0079282 and
// n = 20; 1.69 on versions 7–10):
// what a missing or wrongly signed attraction or repulsion term would leave in the core's stresses.
double attraction_pressure() {
  Params prm;
  EXPECT_TRUE(resolve_params(scene_parameters("liquid_slab"), {}, prm).empty());
  const double n = prm.real("fluid.number_density");  // K n²/2 in mass units, for particles of mass ρ₀/n
  return prm.real("fluid.far_attraction") * n * n / 2.0;
}
}  // namespace

// Up to version 10, an 8 h film in the smallest cell the attraction's range allows (box_h 4.4: 4.42 h built; 6075
// particles), to t = 160 (the set-up's damping ends at 100). Measured 2026-12-24 on version 7
// (170 s): σ = 0.25483 ± 0.00004 (+1.7%: the film is younger, and σ still falls by ~1% over the
// reference's t = 100–300; version 6: 0.11177 against 0.10995, +1.7% too), p_N(core) = −0.00118,
// p_T(core) = +0.00202. Tolerances: the core's static stresses within 0.27% of K ρ₀²/2 (0.0046)
// of zero and of each other. That catches a force term missing from the measure or given the
// wrong sign (the attraction alone would put −K ρ₀²/2 ≈ −1.7 on the bulk), not a core that
// reaches into the surface zone. The tolerance scales with K because the cores' anisotropy does:
// p_T − p_N = 0.0003, 0.0010, 0.0023, 0.0040 in the 9.13 h films at K = 0.00097, 0.0016, 0.0022,
// 0.0028 (reports/calibration-surface-tension); at version 6's K it was 0.002 (a 7 h film, whose
// core is 1.07 h thick, gave 0.0008 there). σ within 3% of the reference.
//
// Physics version 11 (20 per h³, spacing 0.368 h; measured 2026-12-25): the 4.4 h cell (4.42 h,
// 12 spacings) gives σ = 0.23703 at t = 160 and 0.23647 at t = 300, 4.5% below the reference:
// at this spacing the smallest cell is a finite-size deviation, not the film's age. So the test
// takes the reference's cell (box_h 4.8: 4.79 h) with the thinner film: σ = 0.24590 ± 0.00002
// (−0.9%), p_N(core) = −0.00135, p_T(core) = +0.00208 (64 s beside other runs); a 5.16 h cell
// (box_h 5.2) gives 0.24391 (−1.7%). Thickness and cell together: physics_long's
// SurfaceTension.PlanarFilmIndependentOfThicknessAndCell.
TEST(SurfaceTension, PlanarFilmHasAPressureFreeIsotropicCoreAndTheReferenceSigma) {
  const SceneSpec spec{"liquid_slab", {{"box_h", 4.8}, {"film_h", 8.0}, {"stop.end_time", 160.0}, {"threads", 1.0}}};
  const RunResult r = run_scene(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  const double sigma = r.scalars.at("surface_tension"), pn = r.scalars.at("pressure_normal_core"),
               pt = r.scalars.at("pressure_tangential_core");
  std::printf(
      "liquid film 8 h, cell 4.8 h: sigma = %.5f +- %.5f (reference %.5f), p_N core %.5f, p_T core %.5f, "
      "core density %.3f, thickness %.3f h (%.0f s)\n",
      sigma, r.scalars.at("surface_tension_stderr"), kReferenceSigma, pn, pt, r.scalars.at("core_density"),
      r.scalars.at("film_thickness"), r.scalars.at("wall_seconds"));
  EXPECT_NEAR(pn, 0.0, 0.0027 * attraction_pressure());
  EXPECT_NEAR(pt - pn, 0.0, 0.0027 * attraction_pressure());
  EXPECT_NEAR(sigma, kReferenceSigma, 0.03 * kReferenceSigma);
  // The film keeps its volume: its thickness from the core's density is the lattice's.
  EXPECT_NEAR(r.scalars.at("film_thickness"), r.scalars.at("film_thickness_built"), 0.02 * 8.0);
}
