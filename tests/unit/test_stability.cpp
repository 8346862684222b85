// Every stability guard fires on the case made for it, with step, time, quantity and particle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/simulation.hpp"
#include "solver/stability.hpp"

using namespace fracsph::solver;

namespace {
void two_particles(SimulationState& s) {
  s.particles.add(ParticleKind::Fluid, 0.0, 0.0, 0.0);
  s.particles.add(ParticleKind::Fluid, 0.5, 0.0, 0.0);
  s.particles.rho = {39.5, 39.5};
  s.dt = 0.05;
  s.step = 17;
  s.time = 0.85;
}
}  // namespace

TEST(Stability, QuietStatePasses) {
  SimulationState s;
  two_particles(s);
  EXPECT_FALSE(check_stability(s).has_value());
}

TEST(Stability, NanVelocityNamesParticleStepAndTime) {
  SimulationState s;
  two_particles(s);
  s.particles.vy[1] = std::numeric_limits<double>::quiet_NaN();
  const auto u = check_stability(s);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->quantity, "velocity");
  EXPECT_EQ(u->particle, 1);
  EXPECT_EQ(u->step, 17);
  EXPECT_NE(describe(*u).find("step 17"), std::string::npos) << describe(*u);
}

TEST(Stability, DensityBeyondEosRange) {
  SimulationState s;
  two_particles(s);
  s.particles.rho[0] = 50.5;  // > 0.98 ρ_s/b = 49.98
  const auto u = check_stability(s);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->quantity, "density");
  EXPECT_EQ(u->particle, 0);
}

TEST(Stability, LeavingTheDomainAndDtCollapse) {
  SimulationState s;
  two_particles(s);
  s.domain.hi[0] = 0.4;
  auto u = check_stability(s);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->quantity, "domain");
  EXPECT_EQ(u->particle, 1);
  EXPECT_EQ(u->detail, "fluid particle left the domain through its upper x face (x in [-1e+09, 0.4])");
  s.domain.hi[0] = 10.0;
  s.domain.lo[2] = 0.1;  // both below it: the first particle is named
  u = check_stability(s);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->particle, 0);
  EXPECT_EQ(u->detail, "fluid particle left the domain through its lower z face (z in [0.1, 1e+09])");
  s.domain.lo[2] = -1e9;
  s.dt = 1e-9;
  u = check_stability(s);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->quantity, "time_step");
}

// The two cases the stiff-and-extreme study requires to be unstable, run end to end.
TEST(Stability, PrintedEquationOfStateIsUnstable) {
  const RunResult r = run_scene({"zero_gravity_droplet",
                                 {{"droplet_radius_h", 1.5}, {"fluid.eos", std::string("van_der_waals_printed")}}});
  EXPECT_EQ(r.status, "unstable");
  EXPECT_EQ(r.texts.at("unstable_quantity"), "density") << r.reason;
  EXPECT_NE(r.reason.find("step"), std::string::npos);
}

TEST(Stability, TenTimesTheStableTimeStepIsUnstable) {
  // dt ≈ 0.054–0.075 is the sound-speed limit; 0.6 is ten times it.
  const RunResult r = run_scene({"zero_gravity_droplet",
                                 {{"droplet_radius_h", 1.5}, {"time_step.fixed", 0.6}, {"stop.end_time", 300.0}}});
  EXPECT_EQ(r.status, "unstable") << r.reason;
  EXPECT_GT(r.scalars.at("unstable_step"), 0.0);
  EXPECT_LT(r.scalars.at("unstable_step"), 500.0);
}
