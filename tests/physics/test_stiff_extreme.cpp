// Stiff and extreme cases (studies/stiff-extreme.yaml): every case must get the verdict its
// study states. The study is run as a user runs it (a campaign on two workers), and the verdicts
// are read back from the store by the report's own check, so the file the user edits is the
// test's specification.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "campaign/store.hpp"
#include "reports/campaign_data.hpp"
#include "reports/report.hpp"
#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;

TEST(StiffExtreme, EveryCaseGetsItsVerdict) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_stiff", "campaign");
  const auto run = fracsph::testing::run_fracsph("run " + std::string(FRACSPH_SOURCE_DIR) +
                                                 "/studies/stiff-extreme.yaml -j 2 --quiet --dir " + (dir / "c").string());
  ASSERT_EQ(run.code, 0) << run.output;  // unstable jobs are results, not campaign failures
  const auto c = fracsph::reports::load_campaign((dir / "c").string());
  ASSERT_EQ(c.jobs.size(), 8u);
  int guarded = 0;
  for (const auto& j : c.jobs) {
    ASSERT_FALSE(j.expect.empty()) << j.case_name << ": every case states its verdict";
    const std::string miss = fracsph::reports::expectation_mismatch(j);
    std::printf("%-18s %-9s dt %-12s %s%s\n", j.case_name.c_str(), j.state.c_str(),
                j.text("dt_limit").value_or("-").c_str(), miss.empty() ? "met" : ("NOT MET: " + miss).c_str(),
                j.reason.empty() ? "" : ("  [" + j.reason.substr(0, 90) + "]").c_str());
    EXPECT_EQ(miss, "") << j.case_name;
    if (j.state == "unstable") {
      ++guarded;
      EXPECT_NE(j.reason.find(" diverged at step "), std::string::npos) << j.reason;
    }
  }
  EXPECT_EQ(guarded, 2) << "the printed EOS and the tenfold time step must both be caught";
  // No NaN reaches the store: a non-finite number would be a NULL value without a text (the
  // superhydrophobic drop's velocity fit has no finite tau error: it is named in
  // undefined_results instead).
  fracsph::campaign::Store store((dir / "c" / "campaign.db").string(), true);
  auto q = store.db().prepare("SELECT COUNT(*) FROM results WHERE value IS NULL AND text IS NULL");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 0);
  fs::remove_all(dir);
}

// A wall of weight w = 1.74 (it attracts 1.74 times as strongly as the liquid; s_fs = 0.18 under
// physics version 10's map, 0.1 on versions 5–9; the scene file says so): the drop spreads to a film one
// particle layer thick and stays on the wall; the run ends ok. Physics versions 2–4 lost fluid
// through the wall at t = 78–94 (a particle leaving the domain: unstable). Version 5: ok, all 515
// particles in the hollows of the wall's top layer, none deeper than a quarter spacing. Versions
// 7–8 (K = 0.0022 for the paper's σ): 405 of the 515 deeper than a quarter spacing (fluid_in_wall;
// the wall's attraction grows with K, the bounded SPH wall pressure does not), so the test was
// disabled. Version 9 adds the wall core (solver/wall_core.hpp, D₀ = 0.01, r₀ = one spacing, for
// wall weights above 0.87), measured 2026-12-24 on this scene file to t = 300: fluid_in_wall 0,
// fluid_below_wall 0, base_length 9.12 h, droplet_height 0.338 h, every particle 0.15–0.35 h above
// the wall's top layer (a snapshot at t ≈ 240): one layer, resting on the wall particles (from
// 0.21 h in a hollow to 0.29 h on top of one, r₀ away) instead of in the hollows as on version 5.
// So "one layer" is droplet_height < 1.5 spacings (0.44 h): a second layer would stand a spacing
// higher, at ≥ 0.5 h (the test asked < 1 spacing while the layer lay in the hollows, at 0.12 h).
// Without the core at s_fs 0.0525, 0.055, 0.06 (w = 0.91–1.04): 1, 14, 28 in the wall; with it 0.
// Version 10 (the knee of w above s_fs 0.04), measured 2026-12-24: at s_fs 0.18 (w = 1.743)
// fluid_in_wall 0, base_length 7.96 h, droplet_height 0.340 h; the same scene at s_fs 0.1 (w = 1.144,
// fully wetting still, w > 0.82 where cos θ reaches 1) is a one-layer film by t = 137 (height 0.38 h)
// but only 6.22 h long at t = 300, so it would fail the spreading check below; it slides out to
// 10.6 h by t = 700, none of it in the wall.
TEST(StiffExtreme, FullyWettingWallHoldsItsFilm) {
  const auto dir = fracsph::testing::scratch_dir("fracsph_stiff", "wetting");
  const auto run = fracsph::testing::run_fracsph("simulate " + std::string(FRACSPH_SOURCE_DIR) +
                                                 "/studies/scenes/fully-wetting.yaml --quiet --out " + dir.string());
  ASSERT_EQ(run.code, 0) << run.output;
  std::ifstream in(dir / "result.json");
  const auto r = nlohmann::json::parse(in);
  EXPECT_EQ(r.at("status"), "ok") << r.value("reason", "");
  EXPECT_EQ(r.at("fluid_in_wall").get<double>(), 0.0) << "fluid deeper than a quarter spacing into the wall";
  const double spacing = std::cbrt(1.0 / 20.0);  // fluid.number_density
  EXPECT_LT(r.at("droplet_height").get<double>(), 1.5 * spacing) << "not spread to a film of one layer";
  // And spread over the wall: at least as far along the slope as a one-layer disc of its particles
  // (N spacing² of area: 7.5 h across for 515), not held in the footprint of a cap (version 9: 9.12 h).
  const double n = r.at("n_particles").get<double>();
  EXPECT_GT(r.at("base_length").get<double>(), 2.0 * std::sqrt(n * spacing * spacing / std::acos(-1.0)));
  EXPECT_GE(r.at("simulated_time").get<double>(), 300.0 - 1e-6);
  fs::remove_all(dir);
}
