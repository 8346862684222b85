// Parameter declarations: defaults, ranges, types, unknown keys.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/params.hpp"
#include "solver/simulation.hpp"

using namespace fracsph::solver;

TEST(Params, DefaultsRangesAndTypes) {
  const std::vector<ParamDecl> decls = {ParamDecl::real("fluid.viscosity", 0.03, 1e-6, 1e4, ""),
                                        ParamDecl::integer("threads", 1, 1, 256, ""),
                                        ParamDecl::boolean("flag", false, ""),
                                        ParamDecl::choice("wall.velocity_model", "zero", {"zero", "extrapolated"}, "")};
  Params p;
  EXPECT_TRUE(resolve_params(decls, {}, p).empty());
  EXPECT_EQ(p.real("fluid.viscosity"), 0.03);
  EXPECT_EQ(p.integer("threads"), 1);
  EXPECT_FALSE(p.boolean("flag"));
  EXPECT_EQ(p.choice("wall.velocity_model"), "zero");

  auto errs = resolve_params(decls,
                             {{"fluid.viscosity", -1.0},
                              {"threads", 1.5},
                              {"flag", std::string("yes")},
                              {"wall.velocity_model", std::string("slip")},
                              {"fluid.viscosty", 1.0}},
                             p);
  ASSERT_EQ(errs.size(), 5u);
  std::string all;
  for (auto& e : errs) all += e.key + ": " + e.message + "\n";
  EXPECT_NE(all.find("fluid.viscosity: expected a number in [1e-06, 10000], got the number -1"), std::string::npos) << all;
  EXPECT_NE(all.find("threads: expected a whole number in [1, 256]"), std::string::npos) << all;
  EXPECT_NE(all.find("one of zero, extrapolated"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown key 'fluid.viscosty'"), std::string::npos) << all;
  EXPECT_FALSE(resolve_params(decls, {{"fluid.viscosity", std::nan("")}}, p).empty());
}

TEST(Params, EveryRegisteredSceneHasConsistentDeclarations) {
  for (const auto& name : scene_names()) {
    Params p;
    const auto decls = scene_parameters(name);
    EXPECT_TRUE(resolve_params(decls, {}, p).empty()) << name;  // defaults lie in their ranges
    for (const auto& d : decls)
      if (d.type == ParamType::Real || d.type == ParamType::Integer) {
        EXPECT_LE(d.min, d.default_number) << name << ": " << d.key;
        EXPECT_LE(d.default_number, d.max) << name << ": " << d.key;
      }
  }
  EXPECT_THROW(scene_parameters("no_such_scene"), InvalidParameters);
}

TEST(Params, InclinedWallPeriodShorterThanTheDropIsAnError) {
  // A period shorter than the drop would start it overlapping its own image, with particles
  // outside the periodic box: the run fails before its first step, naming the key and the bound.
  const RunResult r = run_scene(SceneSpec{"inclined_wall", {{"droplet_radius_h", 2.0}, {"wall.length_h", 4.0}}});
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.reason.find("wall.length_h"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("at least 2 R + h"), std::string::npos) << r.reason;
  EXPECT_EQ(r.series.rows.size(), 0u);
}
