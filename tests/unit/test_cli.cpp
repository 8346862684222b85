// The command line as a user meets it: exit codes, error messages, result files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;

namespace {
using fracsph::testing::CliRun;
using fracsph::testing::run_fracsph;
fs::path temp_dir(const std::string& name) { return fracsph::testing::scratch_dir("fracsph_cli", name); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "simulate ", "scenes "}) {
    const CliRun r = run_fracsph(std::string(sub) + "--help");
    EXPECT_EQ(r.code, 0) << sub << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
}

TEST(Cli, BadSceneFileExitsTwoNamingFileKeyAndRange) {
  const fs::path d = temp_dir("bad");
  write(d / "bad.yaml", "scene: zero_gravity_droplet\nfluid:\n  viscosity: -3\n");
  const CliRun r = run_fracsph("simulate " + (d / "bad.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fluid.viscosity"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[1e-06, 10000]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out")) << "nothing may be written for bad input";
  fs::remove_all(d);
}

TEST(Cli, SimulateWritesResultSeriesAndSnapshots) {
  const fs::path d = temp_dir("ok");
  write(d / "drop.yaml",
        "scene: zero_gravity_droplet\ndroplet_radius_h: 1.5\nrelax: { time: 2 }\nstop: { end_time: 4 }\n"
        "snapshots: { every: 20 }\n");
  const CliRun r = run_fracsph("simulate " + (d / "drop.yaml").string() + " --quiet --out " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(d / "out" / "result.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"status", "reason", "n_particles", "steps", "simulated_time", "wall_seconds", "mean_density",
                          "virial_pressure", "surface_tension", "droplet_radius", "dt_limit", "code_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["dt_limit"], "sound_speed");
  EXPECT_GE(j["simulated_time"].get<double>(), 4.0);
  std::ifstream csv(d / "out" / "series.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time,step,dt,kinetic_energy", 0), 0u) << header;
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "snapshots.xdmf"));
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "snapshot_000000.h5"));
  fs::remove_all(d);
}

TEST(Cli, OverrideWithSetAndRejectBadOverride) {
  const fs::path d = temp_dir("set");
  write(d / "drop.json", R"({"scene": "zero_gravity_droplet", "droplet_radius_h": 1.5})");
  CliRun r = run_fracsph("simulate " + (d / "drop.json").string() +
                         " --quiet --set relax.time=0.5 --set stop.end_time=1 --out " + (d / "o").string());
  EXPECT_EQ(r.code, 0) << r.output;
  r = run_fracsph("simulate " + (d / "drop.json").string() + " --set stop.end_tme=1 --out " + (d / "o2").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("stop.end_tme"), std::string::npos) << r.output;
  fs::remove_all(d);
}

// A run that stops before its set-up is over measures nothing: refused, naming the keys and the
// bound (it reported status ok and sigma with standard error 0 from one damped sample).
TEST(Cli, EndTimeWithinTheSetUpIsRefusedNamingKeysAndBound) {
  const fs::path d = temp_dir("short");
  write(d / "drop.yaml",
        "scene: zero_gravity_droplet\ndroplet_radius_h: 1.5\nrelax: {time: 100}\nstop: {end_time: 2}\n");
  CliRun r = run_fracsph("simulate " + (d / "drop.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* s : {"drop.yaml", "'stop.end_time'", "relax.time = 100", "above 100"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << " in " << r.output;
  EXPECT_FALSE(fs::exists(d / "o"));
  // The same through --set, and in a study (each job is checked with its own values).
  r = run_fracsph("simulate " + (d / "drop.yaml").string() + " --set relax.time=1 --quiet --out " +
                  (d / "o2").string());
  EXPECT_EQ(r.code, 0) << r.output;
  write(d / "s.yaml",
        "study: short\nscene: zero_gravity_droplet\nstop: {end_time: 50}\ngrid:\n  relax.time: [10, 60]\n");
  r = run_fracsph("run " + (d / "s.yaml").string() + " --dir " + (d / "c").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("job #2 (relax.time=60): key 'stop.end_time': 50 ends the run"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "c"));
  // Past the error limit (5 jobs reported) the rest are not checked, and the output says so.
  write(d / "many.yaml",
        "study: short\nscene: zero_gravity_droplet\nstop: {end_time: 5}\ngrid:\n  relax.time: [10, 20, 30, 40, 50, 60, "
        "70]\n");
  r = run_fracsph("run " + (d / "many.yaml").string() + " --dir " + (d / "c2").string());
  EXPECT_EQ(r.code, 2) << r.output;
  std::size_t jobs_named = 0;
  for (std::size_t at = r.output.find("): key 'stop.end_time'"); at != std::string::npos;
       at = r.output.find("): key 'stop.end_time'", at + 1))
    ++jobs_named;
  EXPECT_EQ(jobs_named, 5u) << r.output;
  EXPECT_NE(r.output.find("(further jobs not checked after 5 errors)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "c2"));
  fs::remove_all(d);
}

TEST(Cli, UnknownSubcommandIsNamedWithTheListOfSubcommands) {
  CliRun r = run_fracsph("simulte x.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  for (const char* s : {"unknown subcommand 'simulte'", "did you mean 'simulate'?", "simulate, scenes, run, status",
                        "schema", "fit", "export", "report"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << " in " << r.output;
  r = run_fracsph("frobnicate");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown subcommand 'frobnicate'; subcommands: simulate"), std::string::npos) << r.output;
}

TEST(Cli, IntegerOptionsSayNotAWholeNumber) {
  for (const char* args : {"run nothere.yaml -j abc", "run nothere.yaml -j 2.5", "run nothere.yaml --retries x",
                           "simulate nothere.yaml --checkpoint-every 1e3"}) {
    const CliRun r = run_fracsph(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("is not a whole number"), std::string::npos) << args << ": " << r.output;
  }
  const CliRun r = run_fracsph("run nothere.yaml -j 0");
  EXPECT_NE(r.output.find("0 is out of range [1, 1024]"), std::string::npos) << r.output;
}

TEST(Cli, HelpListsSchema) {
  const CliRun r = run_fracsph("--help");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\n  schema "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("run-job"), std::string::npos) << "internal commands stay hidden: " << r.output;
}

// The committed studies/study.schema.json is what `fracsph schema` prints now: a key declared
// since (a scene key, a study key) is in the editors' schema too.
TEST(Cli, CommittedStudySchemaIsCurrent) {
  const CliRun r = run_fracsph("schema");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(std::string(FRACSPH_SOURCE_DIR) + "/studies/study.schema.json");
  const std::string committed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(r.output, committed) << "regenerate it: build/fracsph schema > studies/study.schema.json";
}

// test_fast and test_fault are for the campaign engine's tests: not listed, not offered in
// messages, still runnable.
TEST(Cli, TestScenesAreNotListedButStillRun) {
  const fs::path d = temp_dir("hidden_scenes");
  CliRun r = run_fracsph("scenes");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\ninclined_wall\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("test_"), std::string::npos) << r.output;
  write(d / "bad.yaml", "scene: inclined_wal\n");
  r = run_fracsph("simulate " + (d / "bad.yaml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown scene 'inclined_wal' (did you mean 'inclined_wall'?)"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("test_"), std::string::npos) << r.output;
  write(d / "fast.yaml", "scene: test_fast\n");
  r = run_fracsph("simulate " + (d / "fast.yaml").string() + " --quiet --out " + (d / "o").string());
  EXPECT_EQ(r.code, 0) << r.output;
  fs::remove_all(d);
}

TEST(Cli, MisspeltKeysGetASuggestion) {
  const fs::path d = temp_dir("misspelt");
  const std::pair<const char*, const char*> cases[] = {
      {"study: s\nscene: inclined_wall\ngrdi:\n  bond: [1, 2]\n", "unknown key 'grdi' (did you mean 'grid'?)"},
      {"study: s\nscene: inclined_wall\ngrid:\n  wall.s_fz: [0.01]\n",
       "grid axis 'wall.s_fz': not a key of the scene (did you mean 'wall.s_fs'?)"},
      {"study: s\nscene: inclined_wall\nwall: {s_fz: 0.02}\ngrid:\n  bond: [1]\n",
       "key 'wall.s_fz': unknown key 'wall.s_fz' for this scene (did you mean 'wall.s_fs'?)"},
      {"study: s\nscene: inclined_wall\ngrid:\n  bond: [1]\nfti: {group_by: wall.s_fs}\n",
       "unknown key 'fti' (did you mean 'fit'?)"},
  };
  for (const auto& [text, expected] : cases) {
    write(d / "s.yaml", text);
    const CliRun r = run_fracsph("run " + (d / "s.yaml").string() + " --dir " + (d / "c").string());
    EXPECT_EQ(r.code, 2) << text << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << " in " << r.output;
    EXPECT_EQ(r.output.find("grdi.bond"), std::string::npos) << r.output;
  }
  fs::remove_all(d);
}

// Into a pipe or a file (a job log, CI) the progress is whole lines, never '\r' redraws.
TEST(Cli, SimulateWritesNoCarriageReturnWhenNotOnATerminal) {
  const fs::path d = temp_dir("no_cr");
  write(d / "fast.yaml", "scene: test_fast\n");
  const CliRun r = run_fracsph("simulate " + (d / "fast.yaml").string() + " --out " + (d / "o").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("status: ok"), std::string::npos) << r.output;
  fs::remove_all(d);
}
