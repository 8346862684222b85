// The campaign database as sqlite3 and pandas users meet it: the README's own queries on a
// database of the quick-demo study, and the view job_results on a migrated older database.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/store.hpp"
#include "campaign/study.hpp"
#include "db/schema.hpp"
#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;
using namespace fracsph::campaign;

namespace {

std::string readme() {
  std::ifstream in(std::string(FRACSPH_SOURCE_DIR) + "/README.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text between the first OPEN after the line holding MARKER's start and the next CLOSE.
std::string quoted_after(const std::string& text, const std::string& marker, const std::string& open,
                         const std::string& close) {
  const auto at = text.find(marker);
  if (at == std::string::npos) return "";
  const auto begin = text.find(open, at + marker.size());
  if (begin == std::string::npos) return "";
  const auto end = text.find(close, begin + open.size());
  return end == std::string::npos ? "" : text.substr(begin + open.size(), end - begin - open.size());
}

// Every job of the study done, with the results an inclined-wall run has (made up values).
void finish_all(Store& store) {
  int i = 0;
  while (auto c = store.claim_next(60)) {
    const nlohmann::json file = {{"token", c->token},
                                 {"result",
                                  {{"status", "ok"},
                                   {"front_velocity", 0.001 * ++i},
                                   {"capillary_number", 0.01 * i},
                                   {"steady", true},
                                   {"dt_limit", "viscous"}}}};
    ASSERT_TRUE(store.ingest(c->id, file, 1));
  }
}

}  // namespace

TEST(Database, ReadmeQueriesReturnTheDemoJobs) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_database", "readme");
  const std::string text = readme();
  const std::string cli_sql =
      quoted_after(text, "sqlite3 -header -column campaigns/quick-demo/campaign.db", "'", "'\n");
  const std::string pandas_sql = quoted_after(text, "pd.read_sql_query(", "\"", "\", con)");
  ASSERT_FALSE(cli_sql.empty()) << "the README's sqlite3 example is gone";
  ASSERT_FALSE(pandas_sql.empty()) << "the README's pandas example is gone";

  const Study study = load_study(std::string(FRACSPH_SOURCE_DIR) + "/studies/quick-demo.yaml");
  ASSERT_EQ(study.jobs.size(), 6u);
  Store store((d / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  finish_all(store);

  for (const std::string& sql : {cli_sql, pandas_sql}) {
    auto q = store.db().prepare(sql);
    int rows = 0;
    while (q.step()) ++rows;
    EXPECT_EQ(rows, 6) << sql;
  }
  // The columns by their study names, with values.
  auto q = store.db().prepare(cli_sql);
  std::set<double> s_fs;
  while (q.step()) {
    ASSERT_FALSE(q.is_null(0)) << "wall.s_fs";
    ASSERT_FALSE(q.is_null(1)) << "bond";
    ASSERT_FALSE(q.is_null(4)) << "capillary_number";
    s_fs.insert(q.real(0));
  }
  EXPECT_EQ(s_fs, (std::set<double>{0.02, 0.04}));
  // The JSON path the README documents, on the runs (the set-up of each s_fs is a job too).
  auto j = store.db().prepare(
      "SELECT COUNT(*) FROM jobs WHERE stage = 'run' AND json_extract(params, '$.\"wall.s_fs\"') = 0.04");
  ASSERT_TRUE(j.step());
  EXPECT_EQ(j.int64(0), 3);
  auto setups = store.db().prepare("SELECT COUNT(*) FROM jobs WHERE stage = 'setup'");
  ASSERT_TRUE(setups.step());
  EXPECT_EQ(setups.int64(0), 2);  // one per s_fs: Bo and the slope are no set-up keys
  fs::remove_all(d);
}

// A campaign of schema version 3 (before the view) gets job_results with its own parameters and
// results on migration: one row per job, a result named like a parameter as result.NAME.
TEST(Database, MigratingAVersion3CampaignAddsTheViewOfItsJobs) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_database", "migrate3");
  const std::string path = (d / "campaign.db").string();
  {
    fracsph::db::Database db(path);
    fracsph::db::migrate_to(db, 3);
    ASSERT_EQ(db.user_version(), 3);
    db.exec(
        "INSERT INTO jobs(id, study, seq, scene, params, state, attempts, created) VALUES "
        "('a', 's', 0, 'test_fast', '{\"value\":1.0,\"wall.s_fs\":0.02}', 'done', 1, 0), "
        "('b', 's', 1, 'test_fast', '{\"value\":2.0}', 'pending', 0, 0)");
    db.exec(
        "INSERT INTO results(job, name, value, text) VALUES ('a', 'value', 1.0, NULL), "
        "('a', 'capillary_number', 0.5, NULL), ('a', 'dt_limit', NULL, 'viscous')");
  }
  Store store(path);
  EXPECT_EQ(store.db().user_version(), fracsph::db::kSchemaVersion);
  const auto cols = fracsph::db::job_results_columns(store.db());
  EXPECT_EQ(cols, (std::vector<std::string>{"job", "study", "scene", "state", "attempts", "reason", "value",
                                            "wall.s_fs", "capillary_number", "result.value"}));
  auto q = store.db().prepare(
      "SELECT job, state, value, \"wall.s_fs\", capillary_number, \"result.value\" FROM job_results");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "a");
  EXPECT_EQ(q.text(1), "done");
  EXPECT_EQ(q.real(2), 1.0);
  EXPECT_EQ(q.real(3), 0.02);
  EXPECT_EQ(q.real(4), 0.5);
  EXPECT_EQ(q.real(5), 1.0);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "b");
  EXPECT_EQ(q.real(2), 2.0);
  EXPECT_TRUE(q.is_null(3));
  EXPECT_TRUE(q.is_null(4));
  EXPECT_FALSE(q.step());
  fs::remove_all(d);
}

// A result name first seen in a transaction that rolls back must still become a column when it
// next arrives: the store's cache of the view's columns forgets what a rolled-back transaction
// added (it once kept it, and the view lacked the column until another new name came).
TEST(Database, ViewGetsAColumnFirstSeenInARolledBackTransaction) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_database", "rollback");
  const std::string s = (d / "s.yaml").string();
  std::ofstream(s) << "study: v\nscene: test_fast\ngrid:\n  value: [1, 2]\n";
  const Study study = load_study(s);
  Store store((d / "campaign.db").string());
  store.add_study_version(study);
  store.insert_jobs(study);
  auto file = [](const std::string& token) {
    return nlohmann::json{{"token", token}, {"result", {{"status", "ok"}, {"brand_new_result", 4.5}}}};
  };
  auto a = store.claim_next(60);
  ASSERT_TRUE(a);
  EXPECT_THROW(
      store.ingest(a->id, file(a->token), 1, nullptr,
                   [](fracsph::db::Database&, const std::string&) { throw std::runtime_error("rolled back"); }),
      std::runtime_error);
  auto cols = fracsph::db::job_results_columns(store.db());
  EXPECT_EQ(std::count(cols.begin(), cols.end(), "brand_new_result"), 0) << "the rollback kept a column";
  EXPECT_TRUE(store.ingest(a->id, file(a->token), 1));
  cols = fracsph::db::job_results_columns(store.db());
  EXPECT_EQ(std::count(cols.begin(), cols.end(), "brand_new_result"), 1);
  auto q = store.db().prepare("SELECT brand_new_result FROM job_results WHERE job = ?");
  q.bind(1, a->id);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.real(0), 4.5);
  fs::remove_all(d);
}
