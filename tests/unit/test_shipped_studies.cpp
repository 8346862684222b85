// Every study and scene file shipped in studies/ is valid and expands to the grid it promises.
#include <gtest/gtest.h>

#include <filesystem>

#include "campaign/scene_file.hpp"
#include "campaign/study.hpp"

namespace fs = std::filesystem;
using namespace fracsph::campaign;

TEST(ShippedStudies, AllValidWithTheirJobCounts) {
  const std::map<std::string, std::size_t> expected = {{"quick-demo.yaml", 6},
                                                       {"fig2-surface-tension.yaml", 7},
                                                       {"fig4-contact-angles.yaml", 21},
                                                       {"fig5-sliding-drops.yaml", 405},
                                                       {"fig5-sliding-drops-by-radius.yaml", 12},
                                                       {"roughness.yaml", 36},
                                                       {"roughness-pinning.yaml", 28},
                                                       {"wenzel.yaml", 16},
                                                       {"wall-jitter-sliding.yaml", 15},
                                                       {"wall-jitter-hysteresis.yaml", 12},
                                                       {"wall-jitter-sliding-large.yaml", 2},
                                                       {"liquid-model-shear-wave-packing.yaml", 18},
                                                       {"sliding-viscosity.yaml", 4},
                                                       {"convergence-sliding-fixed-oh.yaml", 4},
                                                       {"convergence-sliding-resolution.yaml", 5}};
  std::size_t seen = 0;
  for (const auto& e : fs::directory_iterator(fs::path(FRACSPH_SOURCE_DIR) / "studies")) {
    if (e.path().extension() != ".yaml") continue;
    const Study s = load_study(e.path().string());
    ++seen;
    auto it = expected.find(e.path().filename().string());
    if (it != expected.end()) {
      EXPECT_EQ(s.jobs.size(), it->second) << e.path();
    }
    EXPECT_GT(s.jobs.size(), 0u) << e.path();
  }
  EXPECT_GE(seen, expected.size());
  for (const auto& e : fs::directory_iterator(fs::path(FRACSPH_SOURCE_DIR) / "studies" / "scenes"))
    EXPECT_NO_THROW(load_scene_file(e.path().string())) << e.path();
}
