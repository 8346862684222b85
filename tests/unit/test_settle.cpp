// Settled drops before gravity (issue 13): on a wall, gravity waits after the set-up until the
// drop height has stopped drifting (settle.tolerance over settle.window) or settle.max_time has
// passed; the settle time is state (checkpointed), and results record it. A sessile drop (physics
// version 6) instead settles under gravity, which ramps up inside its damped set-up.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "campaign/scene_file.hpp"
#include "solver/scene.hpp"
#include "solver/scenes/drop_on_wall.hpp"
#include "solver/simulation.hpp"
#include "solver/state.hpp"

using namespace fracsph::solver;

namespace {
// A small drop with a short set-up (damped until t = 1, s_fs ramp over 0.5), sampled every step.
SceneSpec small_wall_drop(const std::string& scene, double tolerance, double max_time, double steps) {
  return SceneSpec{scene,
                   {{"droplet_radius_h", 1.2},
                    {"ramp.s_fs_time", 0.5},
                    {"relax.time", 1.0},
                    {"settle.window", 1.0},
                    {"settle.tolerance", tolerance},
                    {"settle.max_time", max_time},
                    {"ramp.gravity_time", 0.5},
                    {"bond", 3.0},
                    {"stop.end_time", 1e6},
                    {"stop.max_steps", steps},
                    {"output.sample_every", 1.0},
                    {"neighbors.skin", 0.05}}};
}

// Gravity of each sample against its time.
void expect_gravity_off_until(const RunResult& r, double settle_time) {
  const int ct = r.series.column("time"), cg = r.series.column("gravity");
  ASSERT_GE(cg, 0);
  bool on = false;
  for (const auto& row : r.series.rows) {
    const double t = row[static_cast<std::size_t>(ct)], g = row[static_cast<std::size_t>(cg)];
    if (t <= settle_time) {
      EXPECT_EQ(g, 0.0) << "gravity before the settle time, t = " << t;
    }
    on = on || g > 0.0;
  }
  EXPECT_TRUE(on) << "gravity never came on";
}
}  // namespace

TEST(Settle, GravityWaitsForTheWindowAfterSetUpThenRecordsSettled) {
  for (const char* scene : {"inclined_wall", "fracture"}) {
    // Tolerance 1: the first sample that closes a full window after set-up passes.
    const RunResult r = run_scene(small_wall_drop(scene, 1.0, 100.0, 150.0));
    ASSERT_EQ(r.status, "ok") << r.reason;
    ASSERT_TRUE(r.scalars.count("settle_time")) << scene << ": " << r.texts.at("settle_reason");
    const double t = r.scalars.at("settle_time");
    EXPECT_GE(t, 1.0 + 1.0) << scene;  // set-up end + settle.window
    EXPECT_LT(t, 2.2) << scene;        // and the first sample after it (dt < 0.2)
    EXPECT_EQ(r.scalars.at("settled"), 1.0) << scene;
    EXPECT_LE(r.scalars.at("settle_height_drift"), 1.0) << scene;
    EXPECT_EQ(r.texts.at("settle_reason").rfind("settled at t = ", 0), 0u) << r.texts.at("settle_reason");
    // What it settled by: a drop on one wall by height and base radius (physics version 7), a
    // fracture's drop by height and its wetted area on each wall.
    EXPECT_EQ(r.texts.at("settle_columns"), std::string(scene) == "fracture"
                                                ? "droplet_height, wetted_area_lower, wetted_area_upper"
                                                : "droplet_height, base_radius")
        << scene;
    EXPECT_NE(r.texts.at("settle_reason").find("largest drift of " + r.texts.at("settle_columns") + ": "),
              std::string::npos)
        << r.texts.at("settle_reason");
    expect_gravity_off_until(r, t);
  }
}

TEST(Settle, SessileDropSettlesUnderGravityRampedInItsSetUpThenMeasuresFromTheSettleTime) {
  // Tolerance 1: the first sample that closes a full window after set-up passes; the set-up
  // ends at max(relax.time 1, ramp.s_fs_time 0.5, ramp.gravity_time 1.5) = 1.5.
  SceneSpec spec = small_wall_drop("sessile_droplet", 1.0, 100.0, 150.0);
  spec.values["ramp.gravity_time"] = 1.5;
  const RunResult r = run_scene(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_TRUE(r.scalars.count("settle_time")) << r.texts.at("settle_reason");
  const double settle = r.scalars.at("settle_time"), g = r.scalars.at("gravity");
  EXPECT_GE(settle, 2.5);
  EXPECT_LT(settle, 2.7);
  EXPECT_EQ(r.scalars.at("settled"), 1.0);
  EXPECT_GT(g, 0.0);
  const int ct = r.series.column("time"), cg = r.series.column("gravity");
  ASSERT_GE(cg, 0);
  // A sample shows the gravity of the step that ended at its time (set at the step's start).
  bool ramping = false;
  for (const auto& row : r.series.rows) {
    const double t = row[static_cast<std::size_t>(ct)], gt = row[static_cast<std::size_t>(cg)];
    EXPECT_LE(gt, g * std::min(1.0, t / 1.5) * (1.0 + 1e-12)) << "t = " << t;
    if (t >= 1.5 + 0.2) {
      EXPECT_EQ(gt, g) << "t = " << t;  // dt < 0.2
    }
    ramping = ramping || (gt > 0.0 && gt < g);
  }
  EXPECT_TRUE(ramping) << "no sample inside the gravity ramp";
  // The angle is averaged from the settle time on (the run is shorter than stop.window), not over
  // the damped settling nor from the settle time + ramp.gravity_time (version 5).
  EXPECT_EQ(r.scalars.at("measure_from_time"), settle);
}

namespace {
// A sessile drop's series: time, step, droplet_height, base_radius, sampled every 1 from t = 0
// to t = 400 (the other columns are not read by the rules under test).
TimeSeries sessile_series(double height_slope, double base_slope) {
  TimeSeries ts;
  ts.columns = {"time", "step", "droplet_height", "base_radius"};
  for (int k = 0; k <= 400; ++k)
    ts.rows.push_back({double(k), double(k), 3.0 * (1.0 + height_slope * k), 2.0 * (1.0 + base_slope * k)});
  return ts;
}
}  // namespace

TEST(Settle, SessileDropSettlesAndStopsOnlyWhenItsBaseRadiusStopsDriftingToo) {
  // The drift over a window of 100: a height that does not move, a base radius that grows by
  // 0.1% per time unit (version 5's R = 3.5 h sphere on a non-wetting wall grew its base by 30%
  // over the settle window while its height drifted by 0.1%).
  const TimeSeries creeping = sessile_series(0.0, 1e-3), still = sessile_series(0.0, 0.0);
  EXPECT_LT(drop_on_wall_drift(creeping, 400.0, 100.0, {"droplet_height"}), 1e-12);  // 0 up to rounding
  EXPECT_GT(drop_on_wall_drift(creeping, 400.0, 100.0, {"droplet_height", "base_radius"}), 0.05);
  EXPECT_LT(drop_on_wall_drift(still, 400.0, 100.0, {"droplet_height", "base_radius"}), 1e-12);

  const Scene* scene = find_scene("sessile_droplet");
  ASSERT_NE(scene, nullptr);
  Params prm;  // defaults: relax.time 150, settle.window 100, settle.tolerance 0.01, stop.window 100
  ASSERT_TRUE(resolve_params(scene_parameters("sessile_droplet"), {}, prm).empty());
  for (const bool moving : {true, false}) {
    SimulationState s;
    s.scene_state["volume"] = 1.0;
    s.series = moving ? creeping : still;
    s.step = 400;
    s.time = 400.0;
    // Settling: decided at the first sample that closes a window of 100 after the set-up (150).
    for (int k = 250; k <= 400 && !s.scene_state.count("settle.time"); ++k) {
      s.series.rows = (moving ? creeping : still).rows;
      s.series.rows.resize(static_cast<std::size_t>(k + 1));
      s.step = k;
      s.time = k;
      scene->update_schedules(prm, s);
    }
    if (moving) {
      EXPECT_EQ(s.scene_state.count("settle.time"), 0u) << "settled while the base radius grew";
      continue;
    }
    ASSERT_EQ(s.scene_state.count("settle.time"), 1u);
    EXPECT_EQ(s.scene_state.at("settle.time"), 250.0);
    EXPECT_EQ(s.damping, 0.0);
    // Stationary only once a whole stop.window after the settle time has passed, and only if
    // the base radius does not drift either.
    s.series.rows = still.rows;
    s.series.rows.resize(300);
    s.step = 299;
    s.time = 299.0;
    EXPECT_FALSE(scene->stop_reason(prm, s).has_value()) << "stopped inside the first window after settling";
    s.series.rows = still.rows;
    s.step = 400;
    s.time = 400.0;
    EXPECT_EQ(scene->stop_reason(prm, s).value_or(""), "stationary");
    s.series = creeping;
    EXPECT_FALSE(scene->stop_reason(prm, s).has_value()) << "stationary while the base radius grew";
  }
}

TEST(Settle, InclinedDropSettlesOnlyWhenItsBaseRadiusStopsDriftingToo) {
  // Physics version 7: by its height alone an R = 4 h drop at s_fs 0.03 "settled" at t = 251 as an
  // unspread sphere (static θ 160.8°) and spread under gravity. A base radius that grows by 0.1%
  // per time unit under a still height keeps gravity off; a still drop settles at the first
  // sample that closes a window after the set-up.
  const Scene* scene = find_scene("inclined_wall");
  ASSERT_NE(scene, nullptr);
  Params prm;  // defaults: set-up to 150, settle.window 100, settle.tolerance 0.01
  ASSERT_TRUE(resolve_params(scene_parameters("inclined_wall"), {}, prm).empty());
  const TimeSeries creeping = sessile_series(0.0, 1e-3), still = sessile_series(0.0, 0.0);
  for (const bool moving : {true, false}) {
    SimulationState s;
    s.scene_state["volume"] = 1.0;
    for (int k = 250; k <= 400 && !s.scene_state.count("settle.time"); ++k) {
      s.series.columns = still.columns;
      s.series.rows = (moving ? creeping : still).rows;
      s.series.rows.resize(static_cast<std::size_t>(k + 1));
      s.step = k;
      s.time = k;
      scene->update_schedules(prm, s);
    }
    if (moving) {
      EXPECT_EQ(s.scene_state.count("settle.time"), 0u) << "settled while the base radius grew";
      EXPECT_GT(s.damping, 0.0) << "undamped while settling";
      EXPECT_EQ(s.model.gravity[0], 0.0);
      continue;
    }
    ASSERT_EQ(s.scene_state.count("settle.time"), 1u);
    EXPECT_EQ(s.scene_state.at("settle.time"), 250.0);
  }
}

TEST(Settle, MaxTimeBringsGravityAnywayAndRecordsNotSettled) {
  // Tolerance 0: a drop never drifts by exactly nothing; gravity at set-up end + max_time = 1.5.
  const RunResult r = run_scene(small_wall_drop("inclined_wall", 0.0, 0.5, 150.0));
  ASSERT_EQ(r.status, "ok") << r.reason;
  const double t = r.scalars.at("settle_time");
  EXPECT_GE(t, 1.5);
  EXPECT_LT(t, 1.7);
  EXPECT_EQ(r.scalars.at("settled"), 0.0);
  EXPECT_EQ(r.texts.at("settle_reason").rfind("not settled: settle.max_time 0.5 after set-up passed", 0), 0u)
      << r.texts.at("settle_reason");
  expect_gravity_off_until(r, t);
  // The static angle is taken over the window before gravity; the drift it had then is recorded.
  EXPECT_TRUE(r.scalars.count("static_contact_angle_cap_deg"));
  EXPECT_TRUE(r.scalars.count("static_height_drift"));
}

TEST(Settle, RunEndingWhileSettlingHasNoSettleTimeAndNoEnergyWindow) {
  const RunResult r = run_scene(small_wall_drop("inclined_wall", 0.0, 100.0, 40.0));
  ASSERT_EQ(r.status, "ok") << r.reason;
  EXPECT_EQ(r.scalars.count("settle_time"), 0u);
  EXPECT_EQ(r.scalars.at("settled"), 0.0);
  EXPECT_NE(r.texts.at("settle_reason").find("still settling"), std::string::npos) << r.texts.at("settle_reason");
  EXPECT_EQ(r.scalars.at("steady"), 0.0);
  EXPECT_EQ(r.scalars.count("energy_drift"), 0u);
  EXPECT_EQ(r.texts.at("energy_drift_method").rfind("not measured", 0), 0u) << r.texts.at("energy_drift_method");
}

TEST(Settle, EndTimeMustPassTheShortestSettling) {
  // inclined_wall: relax.time 150 + min(settle.window 100, settle.max_time 600) +
  // ramp.gravity_time 100 = 350; sessile_droplet ramps gravity inside the set-up: 150 + 100 = 250.
  for (const auto& [scene, shortest] : {std::pair{"inclined_wall", 350.0}, std::pair{"sessile_droplet", 250.0}})
    for (const auto& [end, refused] : {std::pair{shortest - 10.0, true}, std::pair{shortest + 10.0, false}}) {
      Params prm;
      ASSERT_TRUE(resolve_params(scene_parameters(scene), {{"stop.end_time", end}}, prm).empty());
      const auto why = fracsph::campaign::end_time_before_setup(scene, prm);
      ASSERT_EQ(why.has_value(), refused) << scene << " " << end;
      if (why) {
        EXPECT_NE(why->find("above " + format_number(shortest)), std::string::npos) << *why;
        EXPECT_NE(why->find("settle.window = 100"), std::string::npos) << *why;
      }
    }
}

TEST(Settle, SettleDampingActsFromRelaxTimeUntilTheSettleTimeOnly) {
  // The set-up damps at relax.damping until relax.time, the settling phase at settle.damping
  // until the drop has settled (physics version 4: an undamped μ = 0.03 drop oscillates for
  // longer than settle.max_time), and nothing damps once gravity may come on.
  for (const char* name : {"inclined_wall", "sessile_droplet"}) {
    const Scene* scene = find_scene(name);
    ASSERT_NE(scene, nullptr);
    Params prm;
    ASSERT_TRUE(resolve_params(scene_parameters(name),
                               {{"relax.time", 10.0}, {"relax.damping", 0.3}, {"settle.damping", 0.07}}, prm)
                    .empty());
    SimulationState s;
    s.scene_state["volume"] = 1.0;
    // A sessile drop's gravity rises over ramp.gravity_time (100) from t = 0, damped.
    const bool sessile = std::string(name) == "sessile_droplet";
    const double g = drop_on_wall_gravity(prm, s);
    for (const auto& [t, want] :
         {std::pair{0.0, 0.3}, std::pair{9.9, 0.3}, std::pair{10.0, 0.07}, std::pair{50.0, 0.07}}) {
      s.time = t;
      scene->update_schedules(prm, s);
      EXPECT_EQ(s.damping, want) << name << " at t = " << t;
      EXPECT_DOUBLE_EQ(-s.model.gravity[2], sessile ? g * t / 100.0 : 0.0) << name << " at t = " << t;
    }
    s.scene_state["settle.time"] = 50.0;  // settled: as decide_settling records it
    s.time = 50.0;
    scene->update_schedules(prm, s);
    EXPECT_EQ(s.damping, 0.0) << name;
  }
}

// stop.after_settle: the run ends at the settle decision (the step a set-up job ends on), before
// gravity, and its static angle is the same drop's, run on through gravity, bit for bit.
TEST(Settle, AfterSettleStopsAtTheSettleDecisionWithTheSameStaticAngle) {
  for (const char* scene : {"inclined_wall", "fracture"}) {
    const SceneSpec on = small_wall_drop(scene, 1.0, 100.0, 150.0);
    SceneSpec stop = on;
    stop.values["stop.after_settle"] = true;
    const RunResult a = run_scene(on), b = run_scene(stop);
    ASSERT_EQ(a.status, "ok") << a.reason;
    ASSERT_EQ(b.status, "ok") << b.reason;
    EXPECT_EQ(b.texts.at("stop_reason"), "settled_static_angle_measured") << scene;
    ASSERT_TRUE(b.scalars.count("settle_time")) << scene;
    // The step a set-up job of this drop ends on (RunOptions::setup_only).
    RunOptions setup;
    setup.setup_only = true;
    setup.setup_output = (std::filesystem::temp_directory_path() /
                          ("fracsph_after_settle_" + std::string(scene) + std::to_string(::getpid()) + ".h5"))
                             .string();
    const RunResult c = run_scene(on, setup);
    ASSERT_EQ(c.texts.at("stop_reason"), "setup_done") << scene;
    EXPECT_EQ(b.scalars.at("steps"), c.scalars.at("steps")) << scene;
    EXPECT_GE(b.scalars.at("simulated_time"), b.scalars.at("settle_time")) << scene;
    EXPECT_LT(b.scalars.at("steps"), a.scalars.at("steps")) << scene;
    const int cg = b.series.column("gravity");
    for (const auto& row : b.series.rows) EXPECT_EQ(row[static_cast<std::size_t>(cg)], 0.0) << scene;
    int compared = 0;
    for (const auto& [k, v] : b.scalars)
      if (k.rfind("static_", 0) == 0 || k.rfind("settle", 0) == 0) {
        ASSERT_TRUE(a.scalars.count(k)) << scene << ": " << k;
        EXPECT_TRUE(std::memcmp(&v, &a.scalars.at(k), sizeof v) == 0)
            << scene << ": " << k << " " << v << " vs " << a.scalars.at(k);
        ++compared;
      }
    EXPECT_GE(compared, 10) << scene;
    EXPECT_EQ(b.texts.at("settle_reason"), a.texts.at("settle_reason")) << scene;
    // No sliding was simulated, so no velocity, Ca or Re (not zeros); the drop's shape is there.
    for (const char* key : {"velocity_last", "capillary_number", "reynolds_number", "front_velocity"})
      EXPECT_EQ(b.scalars.count(key), 0u) << scene << ": " << key;
    EXPECT_EQ(b.scalars.at("steady"), 0.0);
    EXPECT_NE(b.texts.at("steady_reason").find("stop.after_settle"), std::string::npos) << b.texts.at("steady_reason");
    EXPECT_GT(b.scalars.at("droplet_height"), 0.0) << scene;
    // Started from the set-up job's output, it stops at once with the same static angle.
    RunOptions from_setup;
    from_setup.restart_from = setup.setup_output;
    from_setup.restart_from_setup = true;
    const RunResult d = run_scene(stop, from_setup);
    ASSERT_EQ(d.status, "ok") << d.reason;
    EXPECT_EQ(d.texts.at("stop_reason"), "settled_static_angle_measured") << scene;
    EXPECT_EQ(d.scalars.at("steps"), b.scalars.at("steps")) << scene;
    EXPECT_TRUE(std::memcmp(&d.scalars.at("static_contact_angle_fit_deg"),
                            &b.scalars.at("static_contact_angle_fit_deg"), sizeof(double)) == 0)
        << scene;
    std::filesystem::remove(setup.setup_output);
  }
}
