// fracsph slurm submit/collect against a real one-node Slurm cluster (the CTest fixture
// slurm_cluster_start runs scripts/slurm-one-node.sh with MaxArraySize = 4). Without a cluster
// these tests skip, unless CI=true: then they fail.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "campaign/store.hpp"
#include "tests/support/run_fracsph.hpp"
#include "tests/support/staged_study.hpp"

namespace fs = std::filesystem;
using fracsph::campaign::Store;
using fracsph::testing::CliRun;
using fracsph::testing::run_fracsph;

namespace {

// True when the fixture's cluster is up (and SLURM_CONF is set for this process and its children).
bool cluster_ready(std::string* why) {
  const fs::path dir = FRACSPH_SLURM_CLUSTER_DIR;
  if (!fs::exists(dir / "ready")) {
    *why = "no one-node Slurm cluster in " + dir.string() +
           " (the fixture test slurm_cluster_start could not start it; see its output)";
    return false;
  }
  ::setenv("SLURM_CONF", (dir / "slurm.conf").c_str(), 1);
  return true;
}

#define REQUIRE_CLUSTER()                                                           \
  do {                                                                              \
    std::string why_;                                                               \
    if (!cluster_ready(&why_)) {                                                    \
      const char* ci_ = std::getenv("CI");                                          \
      if (ci_ && std::string(ci_) == "true") FAIL() << why_ << " and CI=true";     \
      GTEST_SKIP() << why_;                                                         \
    }                                                                               \
  } while (0)

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Everything stored about the jobs and their results, as text (for "nothing changed").
std::string dump(const fs::path& dir) {
  Store s((dir / "campaign.db").string(), true);
  std::string out;
  for (const char* sql :
       {"SELECT id || '|' || state || '|' || attempts || '|' || COALESCE(token, '') || '|' || COALESCE(reason, '') || "
        "'|' || COALESCE(finished, 0) FROM jobs ORDER BY id",
        "SELECT job || '|' || name || '|' || COALESCE(printf('%.17g', value), text, 'null') FROM results "
        "ORDER BY job, name",
        "SELECT job || '|' || sample || '|' || \"column\" || '|' || COALESCE(printf('%.17g', value), 'null') "
        "FROM series ORDER BY job, sample, \"column\"",
        "SELECT job || '|' || host || '|' || COALESCE(started, '') || '|' || COALESCE(finished, '') FROM provenance "
        "ORDER BY job",
        "SELECT job || '|' || token || '|' || COALESCE(outcome, '') FROM slurm_tasks ORDER BY job, token"}) {
    auto q = s.db().prepare(sql);
    while (q.step()) out += q.text(0) + "\n";
  }
  return out;
}

std::int64_t count(const fs::path& dir, const std::string& sql) {
  Store s((dir / "campaign.db").string(), true);
  auto q = s.db().prepare(sql);
  return q.step() ? q.int64(0) : -1;
}

std::string job_of_value(const fs::path& dir, double value) {
  Store s((dir / "campaign.db").string(), true);
  for (const auto& state : {"pending", "running", "done", "failed", "unstable"})
    for (const auto& j : s.jobs_in_state(state))
      if (j.params.value("value", -1.0) == value) return j.id;
  return {};
}

// The pid of the running `fracsph slurm run-task DIR ...` process of array task TASK, or 0.
pid_t task_pid(const fs::path& dir, int task) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = read(e.path() / "cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find("slurm run-task " + dir.string()) == std::string::npos) continue;
    std::string env = read(e.path() / "environ");
    std::replace(env.begin(), env.end(), '\0', '\n');
    if (("\n" + env).find("\nSLURM_ARRAY_TASK_ID=" + std::to_string(task) + "\n") != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return 0;
}

}  // namespace

TEST(SlurmCluster, SubmitSplitsIntoArraysAndCollectIngestsEveryJobOnce) {
  REQUIRE_CLUSTER();
  const fs::path d = fracsph::testing::scratch_dir("fracsph_slurm", "submit");
  const std::string study = write(d / "s.yaml",
                                  "study: arrays\nscene: test_fast\nstop: {end_time: 3.0}\n"
                                  "grid:\n  value: [1, 2, 3]\n  radius: [0.6, 0.7]\n");
  const fs::path dir = d / "campaign";
  // 6 jobs, MaxArraySize 4: two arrays (offsets 0 and 4), at most 2 tasks at once.
  CliRun r = run_fracsph("slurm submit " + study + " --dir " + dir.string() + " --max-parallel 2 --time 5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("as 2 job arrays"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--array=0-3%2, offset 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--array=0-1%2, offset 4"), std::string::npos) << r.output;
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM slurm_arrays WHERE slurm_job_id IS NOT NULL"), 2);
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM jobs WHERE state = 'running' AND host = 'slurm'"), 6);
  const std::string script = read(dir / "slurm" / "submit-1.sh");
  EXPECT_NE(script.find("#SBATCH --signal=B:USR1@120"), std::string::npos) << script;

  r = run_fracsph("status " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("slurm: 1 submission(s)"), std::string::npos) << r.output;

  r = run_fracsph("slurm collect " + dir.string() + " --wait --poll 0.5 --timeout 120");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("6 done"), std::string::npos) << r.output;
  // Every job done exactly once: one attempt, one set of results, one provenance row each.
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM jobs WHERE state = 'done' AND attempts = 1"), 6);
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM results WHERE name = 'value'"), 6);
  EXPECT_EQ(count(dir, "SELECT COUNT(DISTINCT job) FROM results WHERE name = 'value'"), 6);
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM provenance"), 6);
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM slurm_tasks WHERE outcome = 'ok'"), 6);
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM results r JOIN jobs j ON j.id = r.job WHERE r.name = 'value' AND "
                       "r.value = json_extract(j.params, '$.value')"),
            6);  // each result belongs to its own job

  // Idempotent: collecting again, or ingesting a result file a second time, changes nothing.
  const std::string before = dump(dir);
  r = run_fracsph("slurm collect " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("collected 0 results"), std::string::npos) << r.output;
  {
    Store s((dir / "campaign.db").string());
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir / "results")) {
      std::ifstream in(e.path());
      const auto file = nlohmann::json::parse(in);
      EXPECT_FALSE(s.ingest(file["job"], file, 1)) << e.path();
      ++files;
    }
    EXPECT_EQ(files, 6);
  }
  EXPECT_EQ(dump(dir), before);
  // Nothing left to submit: no new submission.
  r = run_fracsph("slurm submit " + dir.string() + " --resubmit-failed");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing to submit: 6 done"), std::string::npos) << r.output;
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM slurm_submissions"), 1);
  EXPECT_EQ(dump(dir), before);
  fs::remove_all(d);
}

TEST(SlurmCluster, CancelledAndKilledTasksAreResubmittedAndContinueFromTheirCheckpoints) {
  REQUIRE_CLUSTER();
  const fs::path d = fracsph::testing::scratch_dir("fracsph_slurm", "kill");
  const std::string study = write(d / "s.yaml",
                                  "study: kill\nscene: test_fast\nstop: {end_time: 12.0}\nstep_delay: 0.02\n"
                                  "grid:\n  value: [1, 2]\n");
  const fs::path dir = d / "campaign";
  CliRun r = run_fracsph("slurm submit " + study + " --dir " + dir.string() + " --checkpoint-every 20");
  ASSERT_EQ(r.code, 0) << r.output;
  std::string array_id;
  {
    Store s((dir / "campaign.db").string(), true);
    auto q = s.db().prepare("SELECT slurm_job_id FROM slurm_arrays");
    ASSERT_TRUE(q.step());
    array_id = q.text(0);
  }
  const std::string job1 = job_of_value(dir, 1), job2 = job_of_value(dir, 2);
  ASSERT_FALSE(job1.empty());
  ASSERT_FALSE(job2.empty());
  // Wait until both tasks run and have written a periodic checkpoint.
  pid_t pid2 = 0;
  for (int i = 0; i < 600; ++i) {
    pid2 = task_pid(dir, 1);
    if (pid2 && task_pid(dir, 0) && fs::exists(dir / "checkpoints" / (job1 + ".h5")) &&
        fs::exists(dir / "checkpoints" / (job2 + ".h5")))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(dir / "checkpoints" / (job1 + ".h5"))) << "no checkpoint of task 0 after 30 s";
  ASSERT_TRUE(fs::exists(dir / "checkpoints" / (job2 + ".h5"))) << "no checkpoint of task 1 after 30 s";
  ASSERT_GT(pid2, 0) << "task 1 not found running";
  // Task 0 (job value=1) is cancelled: SIGTERM, it checkpoints and stops. Task 1 (value=2) is
  // killed outright (as by a node failure): it vanishes without a result.
  const std::string manifest_index_of_job1 =
      nlohmann::json::parse(read(dir / "slurm" / "manifest-1.json"))["jobs"][0]["job"].get<std::string>();
  ASSERT_EQ(manifest_index_of_job1, job1);
  ASSERT_EQ(std::system(("scancel " + array_id + "_0").c_str()), 0);
  ASSERT_EQ(::kill(pid2, SIGKILL), 0);

  r = run_fracsph("slurm collect " + dir.string() + " --wait --poll 0.5 --timeout 60");
  EXPECT_EQ(r.code, 1) << r.output;  // a failed (vanished) job
  EXPECT_NE(r.output.find("1 interrupted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 task(s) vanished"), std::string::npos) << r.output;
  {
    Store s((dir / "campaign.db").string(), true);
    EXPECT_EQ(s.job(job1)->state, "pending");
    EXPECT_EQ(s.job(job2)->state, "failed");
    EXPECT_NE(s.job(job2)->reason.find("vanished: Slurm task " + array_id + "_1"), std::string::npos)
        << s.job(job2)->reason;
  }
  r = run_fracsph("status " + dir.string());
  EXPECT_NE(r.output.find("1 vanished without a result"), std::string::npos) << r.output;
  // Both checkpoints are kept for the next attempt.
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / (job1 + ".h5")));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / (job2 + ".h5")));
  std::string old_token2;
  {
    Store s((dir / "campaign.db").string(), true);
    old_token2 = s.job(job2)->token;
  }

  r = run_fracsph("slurm submit " + dir.string() + " --resubmit-failed --checkpoint-every 20");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("submitted 2 jobs"), std::string::npos) << r.output;
  r = run_fracsph("slurm collect " + dir.string() + " --wait --poll 0.5 --timeout 120");
  ASSERT_EQ(r.code, 0) << r.output;
  Store s((dir / "campaign.db").string(), true);
  EXPECT_EQ(s.counts().by_state.at("done"), 2);
  EXPECT_EQ(s.job(job1)->attempts, 1);  // an interrupted attempt does not count
  EXPECT_EQ(s.job(job2)->attempts, 2);
  EXPECT_NE(s.job(job2)->token, old_token2);
  // Each final result continued from a checkpoint, and ends where an uninterrupted run ends.
  const std::string ref_scene =
      write(d / "ref.yaml", "scene: test_fast\nstop: {end_time: 12.0}\nvalue: 1\n");
  r = run_fracsph("simulate " + ref_scene + " --quiet --out " + (d / "ref").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto ref = nlohmann::json::parse(read(d / "ref" / "result.json"));
  for (const std::string& job : {job1, job2}) {
    const auto row = s.job(job);
    const auto file = nlohmann::json::parse(read(dir / "results" / (job + "." + row->token + ".json")));
    EXPECT_EQ(file["result"]["status"], "ok");
    ASSERT_TRUE(file.contains("resumed_at_step")) << job;
    EXPECT_GE(file["resumed_at_step"].get<double>(), 20.0) << job;
    EXPECT_EQ(file["result"]["steps"], ref["steps"]) << job;
    EXPECT_EQ(file["result"]["kinetic_energy_final"], ref["kinetic_energy_final"]) << job;
  }
  // The old attempt's file is stale now: never ingested again.
  {
    Store w((dir / "campaign.db").string());
    const auto old = nlohmann::json::parse(read(dir / "results" / (job1 + "." + [&] {
      auto q = w.db().prepare("SELECT token FROM slurm_tasks WHERE job = ? AND outcome = 'interrupted'");
      q.bind(1, job1);
      return q.step() ? q.text(0) : std::string("none");
    }() + ".json")));
    EXPECT_FALSE(w.ingest(job1, old, 1));
  }
  fs::remove_all(d);
}

// Stages on a real cluster: each run's array waits on its own set-up's task (afterok), so no
// run starts before its set-up has finished, and every run starts from its set-up's output.
TEST(SlurmCluster, StagedRunsStartAfterTheirOwnSetupTaskFromItsOutput) {
  REQUIRE_CLUSTER();
  const fs::path d = fracsph::testing::scratch_dir("fracsph_slurm", "staged");
  const fs::path dir = d / "campaign";
  CliRun r = run_fracsph("slurm submit " + write(d / "s.yaml", fracsph::testing::staged_study("")) + " --dir " +
                         dir.string() + " --time 5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("as 3 job arrays"), std::string::npos) << r.output;  // set-ups, then 2 × 2 runs
  EXPECT_NE(r.output.find("after set-up"), std::string::npos) << r.output;
  r = run_fracsph("slurm collect " + dir.string() + " --wait --poll 0.5 --timeout 300");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count(dir, "SELECT COUNT(*) FROM jobs WHERE state = 'done'"), 6);
  // Every run started (its provenance) after its set-up finished, from that set-up's output.
  EXPECT_EQ(count(dir,
                  "SELECT COUNT(*) FROM jobs j JOIN provenance p ON p.job = j.id JOIN provenance s ON s.job = j.needs "
                  "JOIN results f ON f.job = j.id AND f.name = 'started_from_setup' AND f.text = j.needs "
                  "WHERE j.stage = 'run' AND p.started >= s.finished"),
            4);
  fs::remove_all(d);
}
