// Equation of state (eq. 5) in the calibrated form of physics.md.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/eos.hpp"

using namespace fracsph::solver;

TEST(Eos, ZeroPressureLiquidAt39_2) {
  EquationOfState e;
  EXPECT_NEAR(e.liquid_zero_pressure_density(), 39.2, 0.01);
  EXPECT_EQ(e.pressure(39.0), 0.0);  // below ρ₀: the vapour branch is cut
  EXPECT_EQ(e.pressure(4.73), 0.0);  // an isolated particle gets no pressure
  EXPECT_GT(e.pressure(40.0), 0.0);
  EXPECT_GT(e.pressure(41.0), e.pressure(40.0));
}

TEST(Eos, SoundSpeedValuesOfPhysicsMd) {
  EquationOfState e;
  EXPECT_NEAR(e.sound_speed2(39.2), 0.94, 0.01);
  EXPECT_NEAR(e.sound_speed2(40.5), 1.38, 0.02);
  EXPECT_NEAR(e.sound_speed2(41.4), 1.8, 0.03);
  EXPECT_NEAR(e.sound_speed2(20.0), e.sound_speed2(39.2), 1e-12);  // surface particles: liquid c
  // c² is dP/dρ on the liquid branch.
  const double d = 1e-5;
  EXPECT_NEAR(e.sound_speed2(40.0), (e.pressure(40.0 + d) - e.pressure(40.0 - d)) / (2 * d), 1e-5);
}

TEST(Eos, SingularDensityIsOutsideTheValidRange) {
  EquationOfState e;
  EXPECT_NEAR(e.max_valid_density(), 0.98 * 51.0, 1e-9);
  EXPECT_TRUE(std::isinf(e.pressure(51.0)));
  EquationOfState printed;
  printed.kind = EosKind::VanDerWaalsPrinted;
  EXPECT_LT(printed.max_valid_density(), 39.2);  // ρ b/m > 1 at the liquid density
  EXPECT_LT(printed.pressure(39.2), 0.0);         // and beyond its pole the pressure is negative
}

TEST(Eos, LinearAlternative) {
  EquationOfState e;
  e.kind = EosKind::Linear;
  EXPECT_EQ(e.pressure(39.0), 0.0);
  EXPECT_NEAR(e.pressure(40.2), 1.0, 1e-12);
  EXPECT_EQ(e.sound_speed2(40.0), 1.0);
}

TEST(Eos, InternalEnergyIntegratesPressure) {
  EquationOfState e;
  EXPECT_EQ(e.internal_energy(39.0), 0.0);
  const double d = 1e-4, rho = 40.5;
  EXPECT_NEAR((e.internal_energy(rho + d) - e.internal_energy(rho - d)) / (2 * d), e.pressure(rho) / (rho * rho), 1e-7);
}
