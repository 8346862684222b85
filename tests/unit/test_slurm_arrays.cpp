// The Slurm pieces that need no cluster: the array split against MaxArraySize (index offsets,
// %M throttling), the sbatch script and command, option checks, and an array task run by hand
// from a manifest in a directory without any campaign.db (a task never opens the store).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "campaign/slurm.hpp"
#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;
using namespace fracsph::campaign::slurm;
using fracsph::testing::run_fracsph;

TEST(SlurmArrays, SplitHonoursMaxArraySizeWithOffsetsAndThrottle) {
  const auto arrays = split_arrays(2500, 1001, 64);
  ASSERT_EQ(arrays.size(), 3u);
  EXPECT_EQ(arrays[0].offset, 0);
  EXPECT_EQ(arrays[1].offset, 1001);
  EXPECT_EQ(arrays[2].offset, 2002);
  EXPECT_EQ(arrays[0].count, 1001);
  EXPECT_EQ(arrays[1].count, 1001);
  EXPECT_EQ(arrays[2].count, 498);
  EXPECT_EQ(arrays[0].array, "0-1000%64");  // task ids 0..MaxArraySize-1
  EXPECT_EQ(arrays[1].array, "0-1000%64");
  EXPECT_EQ(arrays[2].array, "0-497%64");
  // Every manifest index exactly once.
  std::set<std::int64_t> seen;
  for (const auto& a : arrays)
    for (std::int64_t t = 0; t < a.count; ++t) EXPECT_TRUE(seen.insert(a.offset + t).second);
  EXPECT_EQ(seen.size(), 2500u);
  EXPECT_EQ(*seen.rbegin(), 2499);

  // The offset reaches the task as the script's argument; %M and the chaining are on sbatch's line.
  const auto argv = sbatch_command("/c/slurm/submit-1.sh", "/c/logs/slurm-%A_%a.out", arrays[1], "afterany:4242");
  const std::vector<std::string> expected = {"sbatch", "--parsable", "--array=0-1000%64",
                                             "--output=/c/logs/slurm-%A_%a.out", "--dependency=afterany:4242",
                                             "/c/slurm/submit-1.sh", "1001"};
  EXPECT_EQ(argv, expected);
}

TEST(SlurmArrays, EdgeCases) {
  EXPECT_TRUE(split_arrays(0, 1001, 0).empty());
  const auto one = split_arrays(1, 1001, 0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].array, "0-0");  // no throttle when none was asked for
  const auto exact = split_arrays(2002, 1001, 8);
  ASSERT_EQ(exact.size(), 2u);
  EXPECT_EQ(exact[1].offset, 1001);
  EXPECT_EQ(exact[1].array, "0-1000%8");
  const auto tiny = split_arrays(5, 1, 0);
  ASSERT_EQ(tiny.size(), 5u);
  EXPECT_EQ(tiny[4].offset, 4);
  EXPECT_THROW(split_arrays(10, 0, 0), std::invalid_argument);
  EXPECT_THROW(split_arrays(-1, 10, 0), std::invalid_argument);
  // Without a dependency there is no --dependency argument.
  const auto argv = sbatch_command("s.sh", "l", one[0], "");
  for (const auto& a : argv) EXPECT_EQ(a.find("--dependency"), std::string::npos);
}

TEST(SlurmArrays, MaxArraySizeFromScontrol) {
  const std::string text =
      "Configuration data as of 2026-12-14T20:00:00\nAccountingStorageBackupHost = (null)\n"
      "MaxArraySize            = 1001\nMaxJobCount             = 10000\n";
  EXPECT_EQ(parse_max_array_size(text), 1001);
  EXPECT_EQ(parse_max_array_size("MaxJobCount = 5\n"), std::nullopt);
}

TEST(SlurmArrays, ScriptQuotesPathsAndAsksForTheWarning) {
  ScriptOptions o;
  o.fracsph = "/opt/frac sph/bin/fracsph";
  o.dir = "/shared/it's $(here)";
  o.manifest = "slurm/manifest-3.json";
  o.job_name = "fracsph-fig5";
  o.partition = "short";
  o.time = "02:00:00";
  o.cpus_per_task = 4;
  o.checkpoint_every = 500;
  const std::string s = sbatch_script(o);
  EXPECT_NE(s.find("#SBATCH --signal=B:USR1@120\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --time=02:00:00\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=4\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos) << s;
  EXPECT_NE(s.find("exec '/opt/frac sph/bin/fracsph' slurm run-task '/shared/it'\\''s $(here)'"), std::string::npos)
      << s;
  // The quoting survives a real shell: the word comes back unchanged.
  for (const std::string& word : {std::string("/shared/it's $(here) `x` \"q\""), std::string("a\nb")}) {
    FILE* p = ::popen(("printf %s " + shell_quote(word)).c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char buf[256];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    ::pclose(p);
    EXPECT_EQ(out, word);
  }
}

TEST(SlurmArrays, BadOptionsNameTheOptionAndTheFormat) {
  EXPECT_EQ(check_time_limit("02:00:00"), "");
  EXPECT_EQ(check_time_limit("1-12:00"), "");
  EXPECT_EQ(check_time_limit("90"), "");
  EXPECT_NE(check_time_limit("2h").find("--time '2h'"), std::string::npos);
  EXPECT_NE(check_time_limit("2h").find("HOURS:MINUTES:SECONDS"), std::string::npos);
  EXPECT_EQ(time_limit_seconds("90"), 90 * 60);
  EXPECT_EQ(time_limit_seconds("5:30"), 5 * 60 + 30);
  EXPECT_EQ(time_limit_seconds("02:00:00"), 7200);
  EXPECT_EQ(time_limit_seconds("1-12"), 36 * 3600);
  EXPECT_EQ(time_limit_seconds("1-00:30"), 24 * 3600 + 30 * 60);
  EXPECT_EQ(time_limit_seconds("2-01:02:03"), 2 * 86400 + 3600 + 2 * 60 + 3);
  EXPECT_EQ(time_limit_seconds("UNLIMITED"), std::nullopt);
  EXPECT_EQ(time_limit_seconds("2h"), std::nullopt);
  EXPECT_EQ(check_partition("short,long"), "");
  EXPECT_NE(check_partition("a;rm -rf /").find("--partition 'a;rm -rf /'"), std::string::npos);
  // Through the command line: refused (exit 2) before Slurm is asked anything.
  const fs::path d = fracsph::testing::scratch_dir("fracsph_slurm_unit", "badopt");
  std::ofstream(d / "s.yaml") << "study: b\nscene: test_fast\ngrid:\n  value: [1]\n";
  const auto r = run_fracsph("slurm submit " + (d / "s.yaml").string() + " --dir " + (d / "c").string() + " --time 2h");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--time '2h'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "c" / "campaign.db"));
  fs::remove_all(d);
}

TEST(SlurmArrays, TaskRunsItsJobFromTheManifestWithoutTheStore) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_slurm_unit", "task");
  const std::string job = std::string(64, 'a'), token = std::string(32, 'b');
  const nlohmann::json manifest = {
      {"format", "fracsph-slurm-manifest/1"},
      {"series_points", 10},
      {"jobs", {{{"job", std::string(64, 'c')}, {"token", token}, {"scene", "test_fast"}, {"params", {{"value", 1.0}}}},
                {{"job", job}, {"token", token}, {"scene", "test_fast"}, {"params", {{"value", 7.0}}}}}}};
  fs::create_directories(d / "slurm");
  std::ofstream(d / "slurm" / "m.json") << manifest.dump();
  // Index = offset + SLURM_ARRAY_TASK_ID.
  auto r = run_fracsph("slurm run-task " + d.string() + " --manifest slurm/m.json --array-offset 1 --index -1");
  EXPECT_EQ(r.code, 2) << r.output;  // not in a Slurm task and no --index
  EXPECT_NE(r.output.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << r.output;
  r = run_fracsph("slurm run-task " + d.string() + " --manifest slurm/m.json --array-offset 1 --index 1");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path result = d / "results" / (job + "." + token + ".json");
  ASSERT_TRUE(fs::exists(result)) << r.output;
  std::ifstream in(result);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["result"]["status"], "ok");
  EXPECT_EQ(j["result"]["value"], 7.0);
  EXPECT_EQ(j["token"], token);
  EXPECT_FALSE(fs::exists(d / "campaign.db"));  // nothing opened or created the store
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  r = run_fracsph("slurm run-task " + d.string() + " --manifest slurm/m.json --array-offset 0");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("index 5 is outside"), std::string::npos) << r.output;
  r = run_fracsph("slurm run-task " + d.string() + " --manifest slurm/missing.json --index 0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
  fs::remove_all(d);
}

// Stages: set-ups and runs that can start first; each set-up's runs in arrays that wait on it;
// runs of a set-up that is neither done nor submitted nor running in Slurm are held.
TEST(SlurmArrays, SubmissionPlanPutsEachSetupsRunsInArraysWaitingOnIt) {
  const std::vector<PlanJob> todo = {{"s1", "setup", ""}, {"r1", "run", "s1"}, {"r2", "run", "s2"},
                                     {"r3", "run", "s1"}, {"r4", "run", ""},   {"r5", "run", "s3"},
                                     {"r6", "run", "s4"}, {"r7", "run", "s1"}};
  // s2 is done, s3 runs in Slurm from an earlier submission, s4 is neither.
  const SubmissionPlan p = plan_submission(todo, {"s2"}, {"s3"}, 2, 0);
  EXPECT_EQ(p.jobs, (std::vector<std::string>{"s1", "r2", "r4", "r1", "r3", "r7", "r5"}));
  EXPECT_EQ(p.held, (std::vector<std::string>{"r6"}));
  ASSERT_EQ(p.arrays.size(), 5u);
  const std::vector<std::int64_t> offsets = {0, 2, 3, 5, 6};
  const std::vector<std::string> after = {"", "", "s1", "s1", "s3"};
  for (std::size_t k = 0; k < p.arrays.size(); ++k) {
    EXPECT_EQ(p.arrays[k].spec.offset, offsets[k]) << k;
    EXPECT_EQ(p.arrays[k].after_setup, after[k]) << k;
  }
  EXPECT_EQ(p.arrays[2].spec.array, "0-1");
  EXPECT_EQ(p.arrays[3].spec.array, "0-0");
  // With an afterok, a dependency that can no longer be met removes the array from the queue.
  const auto argv = sbatch_command("s.sh", "l", p.arrays[2].spec, "afterok:101_0,afterany:100");
  EXPECT_NE(std::find(argv.begin(), argv.end(), "--dependency=afterok:101_0,afterany:100"), argv.end());
  EXPECT_NE(std::find(argv.begin(), argv.end(), "--kill-on-invalid-dep=yes"), argv.end());
}
