#pragma once
// Test support: a small study whose jobs share set-ups (campaign/stages.hpp).
#include <string>

#include "tests/support/version10_liquid.hpp"

namespace fracsph::testing {

// Four small sliding drops, two strengths s_fs × two Bond numbers: two set-ups, each shared by
// the two Bond numbers (bond is no set-up key under gravity_mode by_g). The drop settles at its
// first full settle.window a little after t = 2 and slides to step 110, on the liquid of physics
// versions 7-10 (version10_liquid.hpp: the kill tests' timings were set on its cost). EXTRA: more
// top-level lines (keys of the scene or the study); MAX_STEPS: where each run stops.
inline std::string staged_study(const std::string& extra, int max_steps = 110) {
  return "study: staged\nscene: inclined_wall\ndroplet_radius_h: 1.2\nwall.length_h: 4.6\nramp.s_fs_time: 0.5\n"
         "relax.time: 1.0\nsettle: {window: 1.0, tolerance: 1.0, max_time: 1.5}\nramp.gravity_time: 0.5\n"
         "inclination_deg: 50\nstop: {end_time: 1000000, max_steps: " +
         std::to_string(max_steps) +
         "}\noutput.sample_every: 1\n"
         "neighbors.skin: 0.05\n" +
         version10_liquid_yaml() + extra + "grid:\n  wall.s_fs: [0.02, 0.03]\n  bond: [1.0, 3.0]\n";
}

}  // namespace fracsph::testing
