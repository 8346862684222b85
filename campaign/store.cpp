#include "campaign/store.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <optional>
#include <utility>

#include "db/schema.hpp"
#include "solver/simulation.hpp"
#include "solver/version.hpp"

namespace fracsph::campaign {

double unix_now() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

std::string iso_time(double t) {
  if (t <= 0) return {};
  const std::time_t s = static_cast<std::time_t>(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string new_token() {
  unsigned char bytes[16] = {};
  std::ifstream r("/dev/urandom", std::ios::binary);
  r.read(reinterpret_cast<char*>(bytes), sizeof bytes);
  if (!r) {  // no /dev/urandom: time and pid, still unique enough for one host
    const auto t = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(t >> (8 * i));
    const auto p = static_cast<std::uint64_t>(::getpid());
    for (int i = 0; i < 8; ++i) bytes[8 + i] = static_cast<unsigned char>(p >> (8 * i));
  }
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char b : bytes) {
    s += hex[b >> 4];
    s += hex[b & 15];
  }
  return s;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

Store::Store(const std::string& path, bool read_only)
    : db_(path, read_only ? db::Database::Mode::ReadOnly : db::Database::Mode::ReadWrite) {
  if (!read_only) db::migrate(db_);
  // A read-only store of a campaign from before stages (schema < 6) reads as one without any.
  staged_ = db::has_column(db_, "jobs", "stage");
  imported_ = db::has_column(db_, "provenance", "imported_from");
}

std::optional<StudyRecord> Store::latest_study() {
  auto s = db_.prepare("SELECT name, text, hash, created FROM studies ORDER BY id DESC LIMIT 1");
  if (!s.step()) return std::nullopt;
  return StudyRecord{s.text(0), s.text(1), s.text(2), s.text(3)};
}

void Store::add_study_version(const Study& st) {
  db::Transaction t(db_);
  auto last = db_.prepare("SELECT hash FROM studies ORDER BY id DESC LIMIT 1");
  if (last.step() && last.text(0) == st.text_hash) return;
  db_.prepare("INSERT INTO studies(name, text, hash, created) VALUES (?, ?, ?, ?)")
      .bind(1, st.name)
      .bind(2, st.text)
      .bind(3, st.text_hash)
      .bind(4, iso_time(unix_now()))
      .run();
  auto m =
      db_.prepare("INSERT INTO meta(key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
  m.bind(1, "study").bind(2, st.name).run();
  m.bind(1, "series_points").bind(2, std::to_string(st.series_points)).run();
  m.bind(1, "fit").bind(2, st.fit.dump()).run();
  m.bind(1, "exclude").bind(2, st.exclude.dump()).run();
  t.commit();
}

std::set<std::string> Store::job_ids(bool runs_only) {
  std::set<std::string> ids;
  auto s = db_.prepare(runs_only && staged_ ? "SELECT id FROM jobs WHERE stage = 'run'" : "SELECT id FROM jobs");
  while (s.step()) ids.insert(s.text(0));
  return ids;
}

std::size_t Store::insert_jobs(const Study& st) {
  db::Transaction t(db_);
  std::int64_t base = 0;
  {
    auto m = db_.prepare("SELECT COALESCE(MAX(seq) + 1, 0) FROM jobs");
    if (m.step()) base = m.int64(0);
  }
  auto ins = db_.prepare(
      "INSERT OR IGNORE INTO jobs(id, study, seq, scene, params, state, attempts, created, stage, needs) "
      "VALUES (?, ?, ?, ?, ?, 'pending', 0, ?, ?, ?)");
  std::size_t added = 0;
  const double now = unix_now();
  // Set-ups first (they run first), then the runs; a run already stored keeps what it had (an
  // older campaign's runs keep needing no set-up), so only the set-ups a new run needs are added.
  const auto n_setups = static_cast<std::int64_t>(st.setups.size());
  std::set<std::string> needed;
  {
    const std::set<std::string> stored = job_ids();
    for (const auto& j : st.jobs)
      if (!j.needs.empty() && !stored.count(j.id)) needed.insert(j.needs);
  }
  for (const auto* list : {&st.setups, &st.jobs}) {
    const bool setups = list == &st.setups;
    for (const auto& j : *list) {
      if (setups && !needed.count(j.id)) continue;
      ins.bind(1, j.id)
          .bind(2, st.name)
          .bind(3, base + static_cast<std::int64_t>(j.seq) + (setups ? 0 : n_setups))
          .bind(4, j.spec.scene)
          .bind(5, values_to_json(j.spec.values).dump())
          .bind(6, now)
          .bind(7, setups ? "setup" : "run");
      if (j.needs.empty())
        ins.bind_null(8);
      else
        ins.bind(8, j.needs);
      ins.run();
      if (!setups) added += static_cast<std::size_t>(db_.changes());
    }
  }
  std::set<std::string> keys;
  for (const auto& j : st.jobs)
    for (const auto& [k, v] : j.spec.values) keys.insert(k);
  refresh_view_for(keys, {});
  t.commit();
  view_committed();
  return added;
}

std::optional<std::string> Store::meta(const std::string& key) {
  auto s = db_.prepare("SELECT value FROM meta WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.text(0);
}

void Store::set_meta(const std::string& key, const std::string& value) {
  db::Transaction t(db_);
  db_.prepare("INSERT INTO meta(key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value")
      .bind(1, key)
      .bind(2, value)
      .run();
  t.commit();
}

namespace {
std::string job_columns(bool staged) {
  return std::string(
             "id, study, scene, state, COALESCE(token, ''), COALESCE(host, ''), COALESCE(reason, ''), params, "
             "attempts, COALESCE(worker_pid, 0), COALESCE(lease_expiry, 0), COALESCE(started, 0), "
             "COALESCE(finished, 0), seq, ") +
         (staged ? "stage, COALESCE(needs, '')" : "'run', ''");
}

JobRow read_job(const db::Statement& s) {
  JobRow r;
  r.id = s.text(0);
  r.study = s.text(1);
  r.scene = s.text(2);
  r.state = s.text(3);
  r.token = s.text(4);
  r.host = s.text(5);
  r.reason = s.text(6);
  r.params = nlohmann::json::parse(s.text(7), nullptr, false);
  r.attempts = static_cast<int>(s.int64(8));
  r.pid = s.int64(9);
  r.lease_expiry = s.real(10);
  r.started = s.real(11);
  r.finished = s.real(12);
  r.seq = s.int64(13);
  r.stage = s.text(14);
  r.needs = s.text(15);
  return r;
}
}  // namespace

std::optional<JobRow> Store::job(const std::string& id) {
  auto s = db_.prepare("SELECT " + job_columns(staged_) + " FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_job(s);
}

std::vector<JobRow> Store::jobs_in_state(const std::string& state) {
  auto s = db_.prepare("SELECT " + job_columns(staged_) + " FROM jobs WHERE state = ? ORDER BY seq");
  s.bind(1, state);
  std::vector<JobRow> out;
  while (s.step()) out.push_back(read_job(s));
  return out;
}

namespace {
// The stop.end_time and stop.max_steps a run resolves to (its given values or the scene's
// defaults); nullopt if its parameters no longer resolve.
std::optional<std::pair<double, double>> run_end_of(const std::string& scene, const std::string& params_json) {
  solver::Params prm;
  try {
    const auto given = values_from_json(nlohmann::json::parse(params_json));
    if (!solver::resolve_params(solver::scene_parameters(scene), given, prm).empty()) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!prm.has("stop.end_time") || !prm.has("stop.max_steps")) return std::nullopt;
  return std::make_pair(prm.real("stop.end_time"), static_cast<double>(prm.integer("stop.max_steps")));
}

std::optional<double> result_value(db::Database& db, const std::string& job, const std::string& name) {
  auto q = db.prepare("SELECT value FROM results WHERE job = ? AND name = ? AND value IS NOT NULL");
  q.bind(1, job).bind(2, name);
  if (!q.step()) return std::nullopt;
  return q.real(0);
}

// Settles the pending runs of set-ups that ended without an output (Store::settle_dependants).
void settle_dependants_in(db::Database& db) {
  struct Ended {
    std::string id, state, reason;
  };
  std::vector<Ended> ended;
  {
    auto q = db.prepare(
        "SELECT s.id, s.state, COALESCE(s.reason, '') FROM jobs s WHERE s.stage = 'setup' "
        "AND s.state IN ('failed', 'unstable', 'cancelled') "
        "AND EXISTS (SELECT 1 FROM jobs j WHERE j.needs = s.id AND j.state = 'pending')");
    while (q.step()) ended.push_back({q.text(0), q.text(1), q.text(2)});
  }
  const double now = unix_now();
  for (const auto& e : ended) {
    if (e.state == "cancelled") {
      db.prepare("UPDATE jobs SET state = 'cancelled', reason = ?, finished = ? WHERE needs = ? AND state = 'pending'")
          .bind(1, "its set-up job " + e.id.substr(0, 12) + " is cancelled")
          .bind(2, now)
          .bind(3, e.id)
          .run();
      continue;
    }
    struct Run {
      std::string id, scene, params;
    };
    std::vector<Run> runs;
    {
      auto q = db.prepare("SELECT id, scene, params FROM jobs WHERE needs = ? AND state = 'pending'");
      q.bind(1, e.id);
      while (q.step()) runs.push_back({q.text(0), q.text(1), q.text(2)});
    }
    const auto step = result_value(db, e.id, "unstable_step"), time = result_value(db, e.id, "unstable_time");
    for (const auto& r : runs) {
      // It diverged before any key a run differs in was read: a run that would still be going
      // then (its own end later, its step limit not reached) diverges the same way from t = 0,
      // and gets the set-up's result (series, provenance too).
      const auto end = run_end_of(r.scene, r.params);
      const bool same_fate = e.state == "unstable" && step && time && end && end->first > *time && end->second >= *step;
      if (!same_fate) {
        // A failed set-up (at any step, for any cause: a timeout, a crash), or an unstable one
        // past this run's own end: the run no longer needs it and runs from t = 0 on its own.
        db.prepare("UPDATE jobs SET needs = NULL, reason = ? WHERE id = ? AND state = 'pending'")
            .bind(1, "runs from t = 0: its set-up job " + e.id.substr(0, 12) + " is " + e.state +
                         (e.reason.empty() ? "" : " (" + e.reason + ")"))
            .bind(2, r.id)
            .run();
        continue;
      }
      for (const char* table : {"results", "series", "provenance"})
        db.prepare(std::string("DELETE FROM ") + table + " WHERE job = ?").bind(1, r.id).run();
      db.prepare("INSERT INTO results(job, name, value, text) SELECT ?, name, value, text FROM results WHERE job = ?")
          .bind(1, r.id)
          .bind(2, e.id)
          .run();
      db.prepare("INSERT INTO results(job, name, value, text) VALUES (?, 'unstable_in_setup', NULL, ?)")
          .bind(1, r.id)
          .bind(2, e.id)
          .run();
      db.prepare(
            "INSERT INTO series(job, sample, \"column\", value) SELECT ?, sample, \"column\", value FROM series "
            "WHERE job = ?")
          .bind(1, r.id)
          .bind(2, e.id)
          .run();
      db.prepare(
            "INSERT INTO provenance(job, code_version, physics_version, build_type, host, started, finished, "
            "wall_seconds, resumed_at_step) SELECT ?, code_version, physics_version, build_type, host, started, "
            "finished, 0, resumed_at_step FROM provenance WHERE job = ?")
          .bind(1, r.id)
          .bind(2, e.id)
          .run();
      db.prepare("UPDATE jobs SET state = 'unstable', reason = ?, finished = ? WHERE id = ? AND state = 'pending'")
          .bind(1, e.reason + " (in its set-up job " + e.id.substr(0, 12) + ")")
          .bind(2, now)
          .bind(3, r.id)
          .run();
    }
  }
}
}  // namespace

void Store::settle_dependants() {
  if (!staged_) return;
  db::Transaction t(db_);
  settle_dependants_in(db_);
  t.commit();
}

namespace {
// The states of a run still to run, which needs its set-up: the one rule of pending_dependants,
// claim_next and the ETA.
const std::string kStillToRun = "('pending', 'running')";
// A set-up job J (alias j) that no run still to run needs: its runs are finished (imported from
// another store, or running from t = 0 on their own). Not claimed; in no ETA.
const std::string kUnneededSetup =
    "(j.stage = 'setup' AND NOT EXISTS (SELECT 1 FROM jobs d WHERE d.needs = j.id AND d.state IN " + kStillToRun +
    "))";
}  // namespace

std::optional<Claim> Store::claim_next(double lease_seconds) {
  db::Transaction t(db_);
  if (staged_) settle_dependants_in(db_);
  // A pending job whose set-up is done (or that needs none); set-ups come first by seq. A set-up
  // no run needs is left pending (Slurm submit leaves it out the same way, Store::pending_dependants):
  // a run of it put back to pending (uncancel) makes it needed again.
  auto s = db_.prepare(
      std::string("SELECT j.id, j.attempts FROM jobs j LEFT JOIN jobs s ON s.id = j.needs WHERE j.state = 'pending' "
                  "AND (j.needs IS NULL OR s.state = 'done')") +
      (staged_ ? " AND NOT " + kUnneededSetup : std::string()) + " ORDER BY j.seq LIMIT 1");
  if (!s.step()) {
    t.commit();  // what settle_dependants changed
    return std::nullopt;
  }
  Claim c{s.text(0), new_token(), static_cast<int>(s.int64(1)) + 1};
  const double now = unix_now();
  db_.prepare(
         "UPDATE jobs SET state = 'running', attempts = ?, token = ?, worker_pid = NULL, host = ?, "
         "lease_expiry = ?, started = ?, finished = NULL WHERE id = ? AND state = 'pending'")
      .bind(1, c.attempt)
      .bind(2, c.token)
      .bind(3, host_name())
      .bind(4, now + lease_seconds)
      .bind(5, now)
      .bind(6, c.id)
      .run();
  t.commit();
  return c;
}

void Store::set_worker_pid(const std::string& id, const std::string& token, std::int64_t pid) {
  db::Transaction t(db_);
  db_.prepare("UPDATE jobs SET worker_pid = ? WHERE id = ? AND token = ?")
      .bind(1, pid)
      .bind(2, id)
      .bind(3, token)
      .run();
  t.commit();
}

void Store::renew_leases(double lease_seconds) {
  db::Transaction t(db_);
  db_.prepare("UPDATE jobs SET lease_expiry = ? WHERE state = 'running' AND host = ?")
      .bind(1, unix_now() + lease_seconds)
      .bind(2, host_name())
      .run();
  t.commit();
}

namespace {
// Moves a running job (with this token) to STATE; false if the token is stale.
bool transition(db::Database& db, const std::string& id, const std::string& token, const std::string& state,
                const std::string& reason, bool uncount_attempt) {
  auto u = db.prepare(
      "UPDATE jobs SET state = ?, reason = ?, finished = ?, worker_pid = NULL, lease_expiry = NULL, "
      "attempts = attempts - ? WHERE id = ? AND token = ? AND state = 'running'");
  u.bind(1, state).bind(2, reason).bind(3, unix_now()).bind(4, uncount_attempt ? 1 : 0).bind(5, id).bind(6, token);
  u.run();
  return db.changes() == 1;
}

int attempts_of(db::Database& db, const std::string& id) {
  auto s = db.prepare("SELECT attempts FROM jobs WHERE id = ?");
  s.bind(1, id);
  return s.step() ? static_cast<int>(s.int64(0)) : 0;
}
}  // namespace

bool Store::ingest(const std::string& id, const nlohmann::json& file, int max_attempts, std::string* new_state,
                   const InTransaction& also) {
  const std::string token = file.value("token", "");
  const nlohmann::json& result = file.at("result");
  const std::string status = result.value("status", "failed");
  const std::string reason = result.value("reason", "");
  db::Transaction t(db_);
  std::string state;
  bool uncount = false;
  if (status == "ok")
    state = "done";
  else if (status == "unstable")
    state = "unstable";
  else if (status == "interrupted")
    state = "pending", uncount = true;
  else
    state = attempts_of(db_, id) < max_attempts ? "pending" : "failed";
  const std::string why = status == "ok" ? "" : (status == "failed" ? "failed: " : "") + reason;
  if (!transition(db_, id, token, state, why, uncount)) return false;  // rolls back
  if (state == "done" || state == "unstable") {
    db_.prepare("DELETE FROM results WHERE job = ?").bind(1, id).run();
    db_.prepare("DELETE FROM series WHERE job = ?").bind(1, id).run();
    db_.prepare("DELETE FROM provenance WHERE job = ?").bind(1, id).run();
    auto ins = db_.prepare("INSERT INTO results(job, name, value, text) VALUES (?, ?, ?, ?)");
    std::set<std::string> numeric;
    for (const auto& [name, v] : result.items())
      if ((v.is_number() || v.is_boolean()) && name != "parameters" && name != "scene") numeric.insert(name);
    for (const auto& [name, v] : result.items()) {
      if (name == "parameters" || name == "scene") continue;
      ins.bind(1, id).bind(2, name);
      if (v.is_number())
        ins.bind(3, v.get<double>()).bind_null(4);
      else if (v.is_string())
        ins.bind_null(3).bind(4, v.get<std::string>());
      else if (v.is_boolean())
        ins.bind(3, v.get<bool>() ? 1.0 : 0.0).bind_null(4);
      else
        ins.bind_null(3).bind_null(4);
      ins.run();
    }
    if (file.contains("series")) {
      const auto& cols = file["series"].at("columns");
      const auto& rows = file["series"].at("rows");
      auto srs = db_.prepare("INSERT INTO series(job, sample, \"column\", value) VALUES (?, ?, ?, ?)");
      for (std::size_t r = 0; r < rows.size(); ++r)
        for (std::size_t c = 0; c < cols.size() && c < rows[r].size(); ++c) {
          srs.bind(1, id).bind(2, static_cast<std::int64_t>(r)).bind(3, cols[c].get<std::string>());
          if (rows[r][c].is_number())
            srs.bind(4, rows[r][c].get<double>());
          else
            srs.bind_null(4);
          srs.run();
        }
    }
    auto prov = db_.prepare(
        "INSERT INTO provenance(job, code_version, physics_version, build_type, host, started, finished, "
        "wall_seconds, resumed_at_step) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (const auto it = file.find("resumed_at_step"); it != file.end() && it->is_number())
      prov.bind(9, static_cast<std::int64_t>(it->get<double>()));
    else
      prov.bind_null(9);
    prov.bind(1, id)
        .bind(2, result.value("code_version", std::string(code_version)))
        .bind(3, static_cast<std::int64_t>(result.value("physics_version", static_cast<double>(physics_version))))
        .bind(4, result.value("build_type", std::string(build_type)))
        .bind(5, file.value("host", host_name()))
        .bind(6, file.value("started", ""))
        .bind(7, file.value("finished", ""))
        .bind(8, file.value("wall_seconds", 0.0))
        .run();
    refresh_view_for({}, numeric);
  }
  if (also) also(db_, state);
  t.commit();
  view_committed();
  if (new_state) *new_state = state;
  return true;
}

void Store::view_committed() { view_pending_ = false; }

void Store::refresh_view_for(const std::set<std::string>& param_keys, const std::set<std::string>& result_names) {
  // A cache updated in a transaction that then rolled back (view_committed() not reached) may
  // name columns the view lacks: read it again from the database.
  if (view_pending_) view_known_ = false;
  view_pending_ = true;
  if (!view_known_) {
    view_params_.clear();
    view_results_.clear();
    auto p = db_.prepare("SELECT DISTINCT e.key FROM jobs, json_each(jobs.params) AS e");
    while (p.step()) view_params_.insert(p.text(0));
    auto r = db_.prepare("SELECT DISTINCT name FROM results WHERE value IS NOT NULL");
    while (r.step()) view_results_.insert(r.text(0));
    view_known_ = true;
    // What the view holds now; a key seen in this very transaction is new to it.
    for (const auto& k : param_keys) view_params_.erase(k);
    for (const auto& k : result_names) view_results_.erase(k);
  }
  bool fresh = false;
  for (const auto& k : param_keys) fresh |= view_params_.insert(k).second;
  for (const auto& k : result_names) fresh |= view_results_.insert(k).second;
  if (fresh) db::refresh_job_results_view(db_);
}

bool Store::record_failure(const std::string& id, const std::string& token, const std::string& reason, int max_attempts,
                           std::string* new_state, const InTransaction& also) {
  db::Transaction t(db_);
  const std::string state = attempts_of(db_, id) < max_attempts ? "pending" : "failed";
  if (!transition(db_, id, token, state, reason, false)) return false;
  if (also) also(db_, state);
  t.commit();
  if (new_state) *new_state = state;
  return true;
}

bool Store::return_to_pending(const std::string& id, const std::string& token, const std::string& reason,
                              const InTransaction& also) {
  db::Transaction t(db_);
  if (!transition(db_, id, token, "pending", reason, true)) return false;
  if (also) also(db_, "pending");
  t.commit();
  return true;
}

std::vector<std::string> Store::set_cancelled(const std::vector<std::string>& prefixes, bool cancel) {
  db::Transaction t(db_);
  // JOB prefixes to ids (all jobs of the from-state when none is given).
  const std::string from = cancel ? "state IN ('pending', 'failed')" : "state = 'cancelled'";
  std::vector<std::string> ids;
  if (prefixes.empty()) {
    auto q = db_.prepare("SELECT id FROM jobs WHERE " + from + " ORDER BY seq");
    while (q.step()) ids.push_back(q.text(0));
  }
  for (const auto& p : prefixes) {
    auto q = db_.prepare("SELECT id, state FROM jobs WHERE substr(id, 1, ?) = ? ORDER BY seq");
    q.bind(1, static_cast<std::int64_t>(p.size())).bind(2, p);
    std::vector<std::pair<std::string, std::string>> found;
    while (q.step()) found.emplace_back(q.text(0), q.text(1));
    if (p.empty() || found.empty()) throw std::invalid_argument("no job starts with '" + p + "'");
    if (found.size() > 1)
      throw std::invalid_argument("'" + p + "' is the start of " + std::to_string(found.size()) +
                                  " jobs: give more of the hash");
    const auto& [id, state] = found[0];
    const bool ok = cancel ? (state == "pending" || state == "failed") : state == "cancelled";
    if (!ok)
      throw std::invalid_argument(
          "job " + id.substr(0, 12) + " is " + state +
          (cancel ? ": only pending or failed jobs can be cancelled (a running one: stop the campaign first)"
                  : ": not cancelled"));
    ids.push_back(id);
  }
  if (!cancel && staged_ && !prefixes.empty()) {  // an uncancelled set-up takes the runs it cancelled along
    const std::size_t named = ids.size();
    auto q = db_.prepare(
        "SELECT id FROM jobs WHERE needs = ? AND state = 'cancelled' AND reason LIKE 'its set-up job %' ORDER BY seq");
    for (std::size_t i = 0; i < named; ++i) {
      q.bind(1, ids[i]);
      while (q.step())
        if (std::find(ids.begin(), ids.end(), q.text(0)) == ids.end()) ids.push_back(q.text(0));
      q.reset();
    }
  }
  auto u =
      db_.prepare(cancel ? "UPDATE jobs SET state = 'cancelled', reason = 'cancelled by fracsph cancel' WHERE id = ?"
                         : "UPDATE jobs SET state = 'pending', reason = NULL WHERE id = ?");
  for (const auto& id : ids) u.bind(1, id).run();
  t.commit();
  return ids;
}

Counts Store::counts() {
  Counts c;
  for (const char* s : {"pending", "running", "done", "failed", "unstable", "cancelled"}) c.by_state[s] = 0;
  auto s = db_.prepare("SELECT state, COUNT(*) FROM jobs GROUP BY state");
  while (s.step()) {
    c.by_state[s.text(0)] = s.int64(1);
    c.total += s.int64(1);
  }
  return c;
}

std::int64_t Store::imported_jobs() {
  if (!imported_) return 0;
  auto n = db_.prepare("SELECT COUNT(*) FROM provenance WHERE imported_from IS NOT NULL");
  return n.step() ? n.int64(0) : 0;
}

std::int64_t Store::unneeded_setups() {
  if (!staged_) return 0;
  auto s = db_.prepare("SELECT COUNT(*) FROM jobs j WHERE j.state = 'pending' AND " + kUnneededSetup);
  return s.step() ? s.int64(0) : 0;
}

std::int64_t Store::pending_dependants(const std::string& setup_id) {
  if (!staged_) return 0;
  auto s = db_.prepare("SELECT COUNT(*) FROM jobs WHERE needs = ? AND state IN " + kStillToRun);
  s.bind(1, setup_id);
  return s.step() ? s.int64(0) : 0;
}

std::string describe(const StageSummary& st) {
  char b[400];
  const double unstaged = st.run_time;
  std::snprintf(b, sizeof b,
                "stages: %lld set-up jobs (%lld done) shared by %lld jobs; %lld started from a set-up's output, which "
                "saved %.6g of %.6g simulated time (%.1f%%)",
                static_cast<long long>(st.setups),
                static_cast<long long>(st.setups_by_state.count("done") ? st.setups_by_state.at("done") : 0),
                static_cast<long long>(st.dependants), static_cast<long long>(st.started_from_setup), st.saved_time,
                unstaged, unstaged > 0 ? 100.0 * st.saved_time / unstaged : 0.0);
  return b;
}

StageSummary Store::stage_summary() {
  StageSummary out;
  if (!staged_) return out;
  {
    auto s = db_.prepare("SELECT state, COUNT(*) FROM jobs WHERE stage = 'setup' GROUP BY state");
    while (s.step()) {
      out.setups_by_state[s.text(0)] = s.int64(1);
      out.setups += s.int64(1);
    }
  }
  {
    auto s = db_.prepare("SELECT COUNT(*) FROM jobs WHERE needs IS NOT NULL");
    if (s.step()) out.dependants = s.int64(0);
  }
  // Per set-up that runs started from: (runs − 1) × its simulated time, what running each of
  // them from the start would have repeated.
  auto s = db_.prepare(
      "SELECT COALESCE(SUM((u.n - 1) * t.value), 0), COALESCE(SUM(u.n), 0) FROM (SELECT text AS setup, COUNT(*) AS n "
      "FROM results WHERE name = 'started_from_setup' GROUP BY text) u JOIN results t ON t.job = u.setup AND "
      "t.name = 'simulated_time'");
  if (s.step()) {
    out.saved_time = s.real(0);
    out.started_from_setup = s.int64(1);
  }
  auto all = db_.prepare(
      "SELECT COALESCE(SUM(r.value), 0) FROM results r JOIN jobs j ON j.id = r.job WHERE r.name = 'simulated_time' "
      "AND j.stage = 'run'");
  if (all.step()) out.run_time = all.real(0);
  return out;
}

namespace {
// The mean of the provenance rows' wall_seconds (alias p) timed on this machine: the jobs imported
// from another store (schema 7) count only while none has a time here.
std::string mean_wall_seconds_sql(bool imported_column) {
  return imported_column
             ? "COALESCE(AVG(CASE WHEN p.imported_from IS NULL THEN p.wall_seconds END), AVG(p.wall_seconds))"
             : "AVG(p.wall_seconds)";
}
}  // namespace

double Store::mean_wall_seconds() {
  // Runs whose set-up was unstable copy its provenance with wall_seconds 0: no time of their own.
  auto s = db_.prepare("SELECT " + mean_wall_seconds_sql(imported_) + " FROM provenance p WHERE p.wall_seconds > 0");
  return s.step() && !s.is_null(0) ? s.real(0) : 0.0;
}

std::map<std::string, double> Store::mean_wall_seconds_by_stage() {
  std::map<std::string, double> mean;
  if (!staged_) return mean;
  auto m = db_.prepare("SELECT j.stage, " + mean_wall_seconds_sql(imported_) +
                       " FROM provenance p JOIN jobs j ON j.id = p.job WHERE p.wall_seconds > 0 GROUP BY j.stage");
  while (m.step()) mean[m.text(0)] = m.real(1);
  return mean;
}

double Store::estimated_seconds_left() {
  const double overall = mean_wall_seconds();
  if (overall <= 0.0) return -1.0;
  if (!staged_) {
    const Counts c = counts();
    return static_cast<double>(c.by_state.at("pending") + c.by_state.at("running")) * overall;
  }
  const std::map<std::string, double> mean = mean_wall_seconds_by_stage();
  double left = 0.0;
  auto n = db_.prepare("SELECT j.stage, COUNT(*) FROM jobs j WHERE j.state = 'running' OR (j.state = 'pending' AND NOT " +
                       kUnneededSetup + ") GROUP BY j.stage");
  while (n.step()) {
    const auto it = mean.find(n.text(0));
    left += static_cast<double>(n.int64(1)) * (it != mean.end() ? it->second : overall);
  }
  return left;
}

}  // namespace fracsph::campaign
