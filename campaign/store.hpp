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
  std::string stage = "run";  // run | setup (campaign/stages.hpp)
  std::string needs;          // the set-up job it starts from; empty: none
};

// The set-up stages of a campaign (campaign/stages.hpp) and the simulated time they saved.
struct StageSummary {
  std::int64_t setups = 0, dependants = 0, started_from_setup = 0;
  std::map<std::string, std::int64_t> setups_by_state;
  // Σ over the set-ups that n ≥ 1 runs started from of (n − 1) × its simulated time: what running
  // each from t = 0 would have repeated (a product per set-up, not a difference of two sums, so
  // one run per set-up saves exactly 0, as the report's stage section says).
  double saved_time = 0;
  double run_time = 0;  // Σ of the runs' simulated time (each from t = 0, set-up included)
};
// "stages: 5 set-up jobs (5 done) shared by 405 jobs; 405 started from a set-up's output, which
// saved X of Y simulated time (Z%)": Y is what the runs would have simulated each from t = 0.
std::string describe(const StageSummary& st);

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
  // Whether the store knows stages (schema 6 on; a read-only store of an older campaign does not).
  [[nodiscard]] bool staged() const { return staged_; }

  std::optional<StudyRecord> latest_study();
  void add_study_version(const Study& s);
  std::set<std::string> job_ids(bool runs_only = false);  // runs_only: no set-up jobs
  // Inserts the jobs not yet present (one transaction); returns how many were new.
  std::size_t insert_jobs(const Study& s);

  std::optional<std::string> meta(const std::string& key);
  void set_meta(const std::string& key, const std::string& value);

  std::optional<JobRow> job(const std::string& id);
  std::vector<JobRow> jobs_in_state(const std::string& state);

  // The next pending job (by seq) that needs no set-up or whose set-up is done: running,
  // attempts + 1, a fresh token, lease. First, the pending jobs of a set-up that failed, was
  // unstable or cancelled get its state and reason (failed; cancelled).
  std::optional<Claim> claim_next(double lease_seconds);
  // The pending runs of a set-up that ended without an output. An unstable one gives its result
  // to each run that would still be going at its divergence (its own stop.end_time later, its
  // stop.max_steps not reached): it diverged before any key they differ in was read, so each
  // would diverge the same way from t = 0 (result text unstable_in_setup names it). Any other run
  // of it, and every run of a failed one, no longer needs it (needs cleared): it runs from t = 0
  // on its own. A cancelled one cancels them (uncancelling it returns them). One transaction;
  // claim_next does it first.
  void settle_dependants();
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
  // Finished jobs taken from another store (provenance.imported_from, schema 7; 0 before).
  std::int64_t imported_jobs();
  // Pending set-ups that no pending or running run needs (claim_next leaves them; in no ETA).
  std::int64_t unneeded_setups();
  // Jobs that need set-up SETUP_ID and are still to run (pending or running).
  std::int64_t pending_dependants(const std::string& setup_id);
  StageSummary stage_summary();
  // Mean wall seconds of finished jobs that have a time of their own (> 0; 0 if none). Jobs
  // imported from another store (another machine's times) count only while none is timed here;
  // the same for the per-stage means.
  double mean_wall_seconds();
  // Mean wall seconds per stage ("setup", "run") of its jobs that have a time (> 0); empty before
  // schema 6 (no stages).
  std::map<std::string, double> mean_wall_seconds_by_stage();
  // Job seconds still to run: per stage (set-up jobs, runs), its pending and running jobs times
  // the mean wall seconds of its jobs that have a time (of all such jobs for a stage without
  // any). A set-up takes a fraction of a run, so one mean over both misjudges a campaign whose
  // set-ups are done. Set-ups no run needs (unneeded_setups) are not counted. Negative when no
  // job has a time yet.
  double estimated_seconds_left();

 private:
  // Rebuilds the view job_results (db/schema.hpp) inside the current transaction when NAMES
  // (parameter keys or numeric result names) hold one it has no column for yet.
  void refresh_view_for(const std::set<std::string>& param_keys, const std::set<std::string>& result_names);

  db::Database db_;
  bool staged_ = true;     // the jobs table has stage and needs (schema 6 on)
  bool imported_ = true;   // provenance has imported_from (schema 7 on)
  bool view_known_ = false;
  bool view_pending_ = false;  // the cache was updated in a transaction not yet known committed
  void view_committed();
  std::set<std::string> view_params_, view_results_;
};

}  // namespace fracsph::campaign
