#pragma once
// Test support: the checks of a Couette run of the liquid (tests/physics and physics_long): the
// viscosity from the profile's slope and from U/H within 5% of μ, the profile linear within 5%.
#include <gtest/gtest.h>

#include <cstdio>

#include "solver/simulation.hpp"

namespace fracsph::testing {

inline void expect_couette_viscosity_within_five_percent(const solver::RunResult& r, const char* label) {
  ASSERT_EQ(r.status, "ok") << r.reason;
  const auto& s = r.scalars;
  std::printf(
      "couette (%s): tau %.6g (analytic %.6g), mu from profile %.4f, from U/H %.4f, profile error %.2f%%, "
      "slip %.4f h\n",
      label, s.at("wall_stress"), s.at("analytic_wall_stress"), s.at("viscosity_from_profile"),
      s.at("viscosity_from_stress"), 100 * s.at("profile_max_rel_error"), s.at("slip_length"));
  EXPECT_NEAR(s.at("viscosity_rel_error"), 0.0, 0.05);
  EXPECT_NEAR(s.at("viscosity_from_stress_rel_error"), 0.0, 0.05);
  EXPECT_LT(s.at("profile_max_rel_error"), 0.05);
}

}  // namespace fracsph::testing
