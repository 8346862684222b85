#pragma once
// The campaign store: one SQLite file (DIR/campaign.db, schema in db/schema.cpp). The
// coordinator is its only writer; workers only read their job. Every state change is one
// BEGIN IMMEDIATE transaction, and a result is committed with its job's new state in the same
// transaction, against the job's current attempt token (a late result of an old attempt is
// rejected).
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "campaign/study.hpp"
#include "db/sqlite.hpp"

namespace fracsph::campaign {

struct StudyRecord {
  std::string name, text, hash, created;
};

struct Claim {
  std::string id, token;
  int attempt = 0;
};

struct JobRow {
  std::string id, study, scene, state, token, host, reason;
  nlohmann::json params;
  int attempts = 0;
  std::int64_t pid = 0;
  double lease_expiry = 0, started = 0, finished = 0;
  std::int64_t seq = 0;
};

struct Counts {
  std::map<std::string, std::int64_t> by_state;  // every state, 0 included
  std::int64_t total = 0;
};

double unix_now();
std::string iso_time(double unix_seconds);
std::string new_token();  // 128 random bits, hex
std::string host_name();

class Store {
 public:
  explicit Store(const std::string& db_path, bool read_only = false);

  db::Database& db() { return db_; }

  std::optional<StudyRecord> latest_study();
  void add_study_version(const Study& s);
  std::set<std::string> job_ids();
  // Inserts the jobs not yet present (one transaction); returns how many were new.
  std::size_t insert_jobs(const Study& s);

  std::optional<std::string> meta(const std::string& key);
  void set_meta(const std::string& key, const std::string& value);

  std::optional<JobRow> job(const std::string& id);
  std::vector<JobRow> jobs_in_state(const std::string& state);

  // The next pending job (by seq): running, attempts + 1, a fresh token, lease.
  std::optional<Claim> claim_next(double lease_seconds);
  void set_worker_pid(const std::string& id, const std::string& token, std::int64_t pid);
  void renew_leases(double lease_seconds);

  // A worker's result file (see worker_pool.cpp). Returns false (and writes nothing) when the
  // token is not the job's current attempt or the job is not running. max_attempts decides
  // whether a failed result is retried.
  // ALSO (if given) runs inside the same transaction once the transition succeeded, with the new
  // state: bookkeeping that must commit together with it (e.g. campaign/slurm.cpp's task outcome).
  using InTransaction = std::function<void(db::Database&, const std::string& new_state)>;
  bool ingest(const std::string& id, const nlohmann::json& file, int max_attempts, std::string* new_state = nullptr,
              const InTransaction& also = {});
  // A run that ended without a result (crash, timeout, missing file): failed, or pending again
  // while attempts < max_attempts. False if the token is stale.
  bool record_failure(const std::string& id, const std::string& token, const std::string& reason, int max_attempts,
                      std::string* new_state = nullptr, const InTransaction& also = {});
  // Back to pending without counting the attempt (interrupted, coordinator died).
  bool return_to_pending(const std::string& id, const std::string& token, const std::string& reason,
                         const InTransaction& also = {});

  // Cancels (CANCEL) the jobs whose hash starts with one of PREFIXES, each unique, pending or
  // failed; or, with CANCEL false, returns cancelled ones to pending. No prefix: every pending
  // and failed job (every cancelled one). One transaction; std::invalid_argument (nothing
  // changed) for an unknown, ambiguous or wrong-state job. Returns the ids changed.
  std::vector<std::string> set_cancelled(const std::vector<std::string>& prefixes, bool cancel);

  Counts counts();
  // Mean wall seconds of finished jobs (0 if none).
  double mean_wall_seconds();

 private:
  // Rebuilds the view job_results (db/schema.hpp) inside the current transaction when NAMES
  // (parameter keys or numeric result names) hold one it has no column for yet.
  void refresh_view_for(const std::set<std::string>& param_keys, const std::set<std::string>& result_names);

  db::Database db_;
  bool view_known_ = false;
  bool view_pending_ = false;  // the cache was updated in a transaction not yet known committed
  void view_committed();
  std::set<std::string> view_params_, view_results_;
};

}  // namespace fracsph::campaign
