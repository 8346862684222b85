// The SQLite store: schema, stale attempt tokens, many writers at once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "campaign/store.hpp"
#include "campaign/worker_pool.hpp"
#include "db/schema.hpp"

namespace fs = std::filesystem;
using namespace fracsph::campaign;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("fracsph_store_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Study tiny_study(int n) {
  Study s;
  s.name = "t";
  s.text = "text";
  s.text_hash = "h";
  for (int i = 0; i < n; ++i) {
    JobSpec j;
    j.id = "job" + std::to_string(i);
    j.seq = static_cast<std::size_t>(i);
    j.spec.scene = "test_fast";
    j.spec.values["value"] = static_cast<double>(i);
    s.jobs.push_back(j);
  }
  return s;
}

nlohmann::json result_file(const std::string& token, const std::string& status) {
  return {{"token", token},
          {"result", {{"status", status}, {"reason", ""}, {"value", 1.5}, {"dt_limit", "viscous"}}},
          {"series", {{"columns", {"time", "x"}}, {"rows", {{0.0, 1.0}, {1.0, 2.0}}}}}};
}
}  // namespace

TEST(Store, SchemaVersionAndTables) {
  const fs::path d = temp_dir("schema");
  Store s((d / "c.db").string());
  EXPECT_EQ(s.db().user_version(), fracsph::db::kSchemaVersion);
  for (const char* t : {"studies", "jobs", "results", "series", "provenance", "fits"}) {
    auto q = s.db().prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
    q.bind(1, t);
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.int64(0), 1) << t;
  }
  auto q = s.db().prepare("PRAGMA journal_mode");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "wal");
  // A database from a newer fracsph is refused.
  s.db().set_user_version(99);
  EXPECT_THROW(fracsph::db::migrate(s.db()), fracsph::db::Error);
  fs::remove_all(d);
}

TEST(Store, ResultsOfAStaleAttemptAreRejected) {
  const fs::path d = temp_dir("token");
  Store s((d / "c.db").string());
  EXPECT_EQ(s.insert_jobs(tiny_study(2)), 2u);
  EXPECT_EQ(s.insert_jobs(tiny_study(2)), 0u);
  auto c1 = s.claim_next(60);
  ASSERT_TRUE(c1);
  EXPECT_TRUE(s.return_to_pending(c1->id, c1->token, "test"));
  auto c2 = s.claim_next(60);
  ASSERT_TRUE(c2);
  EXPECT_EQ(c2->id, c1->id);
  EXPECT_NE(c2->token, c1->token);
  EXPECT_FALSE(s.ingest(c1->id, result_file(c1->token, "ok"), 1)) << "old token";
  EXPECT_EQ(s.job(c1->id)->state, "running");
  std::string state;
  EXPECT_TRUE(s.ingest(c2->id, result_file(c2->token, "ok"), 1, &state));
  EXPECT_EQ(state, "done");
  EXPECT_FALSE(s.ingest(c2->id, result_file(c2->token, "ok"), 1)) << "twice";
  auto q = s.db().prepare("SELECT COUNT(*) FROM results WHERE job = ?");
  q.bind(1, c2->id);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 4);  // status, reason, value, dt_limit
  fs::remove_all(d);
}

TEST(Store, ManyWritersAtOnceNeverSeeDatabaseLocked) {
  const fs::path d = temp_dir("writers");
  const std::string path = (d / "c.db").string();
  {
    Store s(path);
    s.insert_jobs(tiny_study(200));
  }
  constexpr int kWriters = 8;
  std::vector<pid_t> pids;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      int code = 0;
      try {
        Store s(path);
        while (auto c = s.claim_next(60)) {
          if (!s.ingest(c->id, result_file(c->token, "ok"), 1)) code = 3;
          s.set_meta("writer" + std::to_string(w), c->id);
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer %d: %s\n", w, e.what());
        code = 1;
      }
      ::_exit(code);
    }
    pids.push_back(pid);
  }
  for (pid_t p : pids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
  }
  Store s(path);
  EXPECT_EQ(s.counts().by_state["done"], 200);
  auto q = s.db().prepare("SELECT COUNT(*) FROM results");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 800);
  fs::remove_all(d);
}

TEST(Store, DownsampleKeepsEnds) {
  fracsph::solver::TimeSeries t;
  t.columns = {"time"};
  for (int i = 0; i < 1000; ++i) t.rows.push_back({static_cast<double>(i)});
  const auto s = downsample(t, 200);
  EXPECT_EQ(s.rows.size(), 200u);
  EXPECT_EQ(s.rows.front()[0], 0.0);
  EXPECT_EQ(s.rows.back()[0], 999.0);
  EXPECT_EQ(downsample(t, 2000).rows.size(), 1000u);
}

// A campaign database of schema version 2 (before provenance.resumed_at_step) migrates in place,
// its rows kept, the new column NULL (a run from step 0).
TEST(Store, MigratesAVersion2DatabaseKeepingItsRows) {
  const fs::path d = temp_dir("migrate2");
  const std::string path = (d / "c.db").string();
  {
    fracsph::db::Database db(path);
    fracsph::db::migrate_to(db, 2);
    ASSERT_EQ(db.user_version(), 2);
    db.exec(
        "INSERT INTO jobs(id, study, seq, scene, params, state, attempts, created) "
        "VALUES ('j', 't', 0, 'test_fast', '{}', 'done', 1, 0)");
    db.exec(
        "INSERT INTO provenance(job, code_version, physics_version, build_type, host) VALUES ('j', 'c', 1, 'R', 'h')");
  }
  Store s(path);
  EXPECT_EQ(s.db().user_version(), fracsph::db::kSchemaVersion);
  auto q = s.db().prepare("SELECT code_version, resumed_at_step FROM provenance WHERE job = 'j'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "c");
  EXPECT_TRUE(q.is_null(1));
  fs::remove_all(d);
}

// The ETA's job seconds (Store::estimated_seconds_left): each stage's unfinished jobs at that
// stage's mean, so set-ups of 40 s do not pull the runs' 800 s down to the mean over both.
TEST(Store, TimeLeftTakesEachStageAtItsOwnMean) {
  const fs::path d = temp_dir("left");
  Store s((d / "c.db").string());
  ASSERT_EQ(s.insert_jobs(tiny_study(6)), 6u);
  EXPECT_LT(s.estimated_seconds_left(), 0.0) << "no job has a time yet";
  auto exec = [&](const std::string& sql) { s.db().prepare(sql).step(); };
  // job0, job1: set-ups (job1 still pending, job5 needs it); job2 .. job5: runs, job2, job3, job4
  // done; job4's set-up was unstable, so it has its set-up's provenance with wall_seconds 0.
  exec("UPDATE jobs SET stage = 'setup' WHERE id IN ('job0', 'job1')");
  exec("UPDATE jobs SET needs = 'job1' WHERE id = 'job5'");
  exec("UPDATE jobs SET state = 'done' WHERE id IN ('job0', 'job2', 'job3', 'job4')");
  for (const auto& [job, seconds] :
       std::map<std::string, double>{{"job0", 40.0}, {"job2", 700.0}, {"job3", 900.0}, {"job4", 0.0}})
    exec("INSERT INTO provenance (job, code_version, physics_version, build_type, host, wall_seconds) VALUES ('" + job +
         "', 'x', 10, 'Release', 'h', " + std::to_string(seconds) + ")");
  // One set-up (job1) at 40 s and one run (job5) at 800 s; one mean over the jobs with a time
  // (546.7 s) gives 1093 s, and with job4's 0 s (410 s) 820 s.
  EXPECT_DOUBLE_EQ(s.estimated_seconds_left(), 40.0 + 800.0);
  EXPECT_DOUBLE_EQ(s.mean_wall_seconds(), (40.0 + 700.0 + 900.0) / 3.0);
  // A stage with no finished job takes the mean over all.
  exec("DELETE FROM provenance WHERE job = 'job0'");
  EXPECT_DOUBLE_EQ(s.estimated_seconds_left(), 800.0 + 800.0);
  // A pending set-up that no run still to run needs is not counted (claim_next leaves it).
  exec("UPDATE jobs SET needs = NULL WHERE id = 'job5'");
  EXPECT_EQ(s.unneeded_setups(), 1);
  EXPECT_DOUBLE_EQ(s.estimated_seconds_left(), 800.0);
  fs::remove_all(d);
}
