// The shear-wave test that tells a liquid from a solid (issue "A liquid that flows like a
// liquid", deliverable 1): a transverse wave v_x = U sin(k z) in a periodic box of relaxed,
// disordered liquid decays as exp(−ν k² t) in a Newtonian liquid and oscillates in a solid.
//
// Plain SPH (no cohesion: pairwise_spline with s_ff = 0) is the control. The liquid is the
// default model of physics version 5 (fluid.cohesion: long_range with the many-body repulsion
// fluid.far_repulsion, docs/liquid-model.md), filled at the equation of state's zero-pressure
// density, where its bulk is pressure-free. Both must decay at ν k² within 5%, with no
// oscillation (box 4.8 h, μ = 1: ν k² ≈ 0.043).
//
// The pairwise force of eq. (3) (physics versions 1–2) oscillates in the same test (box 4 h:
// fitted decay −57% at U = 0.01, −17% at U = 0.001, both with a sign change); the liquid of
// versions 3–4 (no repulsion, bulk held by the SPH pressure at ρ 40.13) decays −12.5% too slowly
// at μ = 1 and oscillates at μ = 0.03. Their numbers are in docs/liquid-model.md, and
// studies/liquid-model-shear-wave.yaml reruns them.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "solver/simulation.hpp"

using namespace fracsph::solver;

namespace {
// The control (plain SPH: no cohesion at all) or the default long_range liquid; EXTRA keys on top.
RunResult wave(bool liquid, double mu, double amplitude, double end_time,
               const std::map<std::string, ParamValue>& extra = {}) {
  SceneSpec spec{"shear_wave",
                 {{"fluid.viscosity", mu}, {"amplitude", amplitude}, {"stop.end_time", end_time}, {"threads", 1.0}}};
  for (const auto& [k, v] : extra) spec.values[k] = v;
  if (!liquid) {
    spec.values["fluid.cohesion"] = std::string("pairwise_spline");
    spec.values["fluid.s_ff"] = 0.0;
  }
  const RunResult r = run_scene(spec);
  if (r.status == "ok")
    std::printf("shear wave (%s, mu = %g, U = %g): decay rate %.5f vs nu k^2 %.5f (%+.1f%%), %g sign changes\n",
                liquid ? "long_range liquid" : "plain SPH", mu, amplitude, r.scalars.at("decay_rate"),
                r.scalars.at("analytic_decay_rate"), 100 * r.scalars.at("decay_rate_rel_error"),
                r.scalars.at("amplitude_sign_changes"));
  return r;
}
}  // namespace

TEST(ShearWave, PlainSphDecaysAtNuKSquaredWithoutOscillating) {
  // 75 time units after the wave starts: three decay times 1/(ν k²) = 22 (box 4.8 h). Measured at
  // 150 (2.2 decay times): −1.0%, no sign change.
  const RunResult r = wave(false, 1.0, 0.01, 175.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
  EXPECT_LT(r.scalars.at("amplitude_end"), 0.1 * r.scalars.at("amplitude_start"));
}

// Physics version 5's liquid. Measured on version 5 (box 4.8 h, one thread, 86 s): decay rate
// 0.04561 against ν k² = 0.04540 (+0.46%), no sign change; the candidate before it became the
// default (K = 0.0011, walls not counted) gave +0.46% too (the conservative forces vanish in the
// uniform bulk at n_ref, so K hardly enters); version 4: −12.5%.
TEST(ShearWave, LiquidDecaysAtNuKSquaredWithoutOscillating) {
  const RunResult r = wave(true, 1.0, 0.01, 175.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
}

// At the paper's viscosity (μ = 0.03, ν k² = 1.35e-3 in the 4.8 h box, three decay times by
// t ≈ 2340). A known deviation up to physics version 10, kept failing there: the liquid at 39.2
// particles per h³ (particle mass 1) decayed +17.10% fast (version 5's candidate +17.0%, plain SPH
// at its zero-pressure density +16.6%: the discretisation's own error at this Reynolds number, not
// the cohesion); the excess was additive in μ (+0.46%, +1.79%, +5.15% at μ = 1, 0.3, 0.1) and went
// with the packing's number density (below). Physics version 11 moves the liquid to 20 particles
// per h³ at the same mass density 39.2 (particle mass 1.96) with the linear EOS (docs/liquid-model.md,
// "Physics version 11"): −0.98% of ν k², no sign change (measured 2026-12-25 as the equivalent
// mass-1 liquid). With the van der Waals branch instead, the same liquid decays +24.6% fast.
TEST(ShearWave, LiquidDecaysAtNuKSquaredAtThePapersViscosity) {
  const RunResult r = wave(true, 0.03, 0.01, 2450.0);
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
}

// What the version-10 excess was (session 23, studies/liquid-model-shear-wave-packing.yaml,
// docs/liquid-model.md): the packing's neighbour number. Plain SPH at the paper's ν = 0.03/39.2
// (particle mass 1, μ scaled with the density: the same Re and decay time), the linear EOS cut at
// ρ0 = the number density, c0 = 1: +16.35% at 39.2 per h³ (164 neighbours in the kernel's support),
// −0.26% at 20 (84). At ν = 0.1/39.2: −3.6% at 15, +0.4% at 20, +2.8% at 25, +5.8/6.5% at 30
// (two seeds), +5.4/6.3% at 39.2. Here the same control on version 11: 20 per h³ of mass 1.96,
// the paper's μ = 0.03 in mass units (the same ν), the linear EOS cut at ρ₀ = 39.2, c₀ = 1 (the
// default from version 11, named so that the control stays plain SPH's packing study's; ~70 s on
// one core). With the van der Waals branch instead plain SPH decays +26.4% fast (measured
// 2026-12-25, no sign change), as the liquid does (+24.6%).
TEST(ShearWave, PlainSphDecaysAtNuKSquaredAtThePapersViscosity) {
  const RunResult r = wave(false, 0.03, 0.01, 2450.0, {{"fluid.eos", std::string("linear")}});
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_NEAR(r.scalars.at("decay_rate_rel_error"), 0.0, 0.05);
  EXPECT_EQ(r.scalars.at("amplitude_sign_changes"), 0.0);
}
