#include "campaign/slurm.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "campaign/campaign_dir.hpp"
#include "campaign/exit_codes.hpp"
#include "campaign/result_files.hpp"
#include "campaign/stages.hpp"
#include "campaign/stop_signal.hpp"
#include "campaign/store.hpp"
#include "campaign/store_transfer.hpp"
#include "campaign/study.hpp"
#include "campaign/worker_pool.hpp"
#include "solver/version.hpp"

namespace fs = std::filesystem;

namespace fracsph::campaign::slurm {

namespace {

// A job handed to Slurm has no lease the local pool could see expire: `fracsph run` on the same
// campaign leaves it alone (and ingests its result file if one is there).
constexpr double kNoLeaseExpiry = 1e15;

class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProcessResult {
  int code = -1;  // exit code; -1 if it could not run or died by a signal
  std::string out, err;
};

// fork/exec of ARGV (PATH lookup, no shell), stdout and stderr captured.
ProcessResult run_process(const std::vector<std::string>& argv) {
  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) throw SlurmError(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    throw SlurmError(std::string("pipe: ") + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) throw SlurmError(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    std::vector<char*> args;
    std::vector<std::string> copy = argv;
    for (auto& a : copy) args.push_back(a.data());
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    const std::string msg = "cannot run " + argv[0] + ": " + std::strerror(errno) + "\n";
    [[maybe_unused]] const auto n = ::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  ProcessResult r;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string command_text(const std::vector<std::string>& argv) {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + shell_quote(a);
  return s;
}

std::int64_t query_max_array_size() {
  const std::vector<std::string> argv = {"scontrol", "show", "config"};
  const ProcessResult r = run_process(argv);
  if (r.code != 0)
    throw SlurmError("cannot read the cluster's configuration (`scontrol show config` exited with " +
                     std::to_string(r.code) + "): " + trim(r.err));
  const auto m = parse_max_array_size(r.out);
  if (!m) throw SlurmError("`scontrol show config` does not list MaxArraySize");
  if (*m < 1) throw SlurmError("job arrays are disabled on this cluster (MaxArraySize = " + std::to_string(*m) + ")");
  return *m;
}

// Slurm states of the tasks of array job ID: task id -> state. Empty when Slurm no longer knows
// the job. Throws SlurmError when squeue fails for another reason (then nothing may be concluded).
std::map<std::int64_t, std::string> squeue_array(const std::string& slurm_job_id) {
  const std::vector<std::string> argv = {"squeue", "-h", "-r", "-t", "all", "-j", slurm_job_id, "-o", "%K|%T"};
  const ProcessResult r = run_process(argv);
  std::map<std::int64_t, std::string> out;
  if (r.code != 0) {
    if (r.err.find("Invalid job id") != std::string::npos) return out;
    throw SlurmError("squeue failed (exit " + std::to_string(r.code) + "): " + trim(r.err));
  }
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    const std::string task = trim(line.substr(0, bar)), state = trim(line.substr(bar + 1));
    if (task.empty() || !std::all_of(task.begin(), task.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    out[std::stoll(task)] = state;
  }
  return out;
}

bool is_terminal_state(const std::string& s) {
  static const std::set<std::string> terminal = {"COMPLETED",     "CANCELLED", "FAILED",      "TIMEOUT",
                                                 "NODE_FAIL",     "PREEMPTED", "BOOT_FAIL",   "DEADLINE",
                                                 "OUT_OF_MEMORY", "REVOKED",   "SPECIAL_EXIT"};
  // "CANCELLED by 0" in some versions' long form
  return terminal.count(s.substr(0, s.find(' '))) > 0;
}

std::optional<nlohmann::json> read_result(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("result") || !j["result"].is_object()) return std::nullopt;
  return j;
}

bool is_hex(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string short_id(const std::string& id) { return id.substr(0, 10); }

bool has_slurm_tables(db::Database& db) {
  auto q = db.prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'slurm_tasks'");
  return q.step() && q.int64(0) == 1;
}

// ---- collect -------------------------------------------------------------------------------

struct TaskRow {
  std::string job, token, slurm_job_id, job_state, job_token, outcome;
  std::int64_t submission = 0, index = 0, offset = 0;
};

struct Report {
  std::map<std::string, int> ingested;  // result status -> count
  std::map<std::string, int> in_slurm;  // Slurm state -> count (tasks still there)
  std::vector<std::string> vanished;    // descriptions
  int not_submitted = 0, late = 0, closed = 0;
  int awaiting_setup = 0;  // runs removed with their set-up's failed task, pending again
  [[nodiscard]] int outstanding() const {
    int n = 0;
    for (const auto& [s, c] : in_slurm) n += c;
    return n;
  }
};

std::vector<TaskRow> task_rows(db::Database& db, const std::string& where) {
  auto q = db.prepare(
      "SELECT t.job, t.token, t.submission, t.manifest_index, t.array_offset, COALESCE(a.slurm_job_id, ''), "
      "j.state, COALESCE(j.token, ''), COALESCE(t.outcome, '') FROM slurm_tasks t JOIN jobs j ON j.id = t.job "
      "LEFT JOIN slurm_arrays a ON a.submission = t.submission AND a.array_offset = t.array_offset WHERE " +
      where + " ORDER BY t.submission, t.manifest_index");
  std::vector<TaskRow> rows;
  while (q.step()) {
    TaskRow r;
    r.job = q.text(0);
    r.token = q.text(1);
    r.submission = q.int64(2);
    r.index = q.int64(3);
    r.offset = q.int64(4);
    r.slurm_job_id = q.text(5);
    r.job_state = q.text(6);
    r.job_token = q.text(7);
    r.outcome = q.text(8);
    rows.push_back(std::move(r));
  }
  return rows;
}

Store::InTransaction set_outcome(const std::string& job, const std::string& token, const std::string& outcome) {
  return [job, token, outcome](db::Database& db, const std::string&) {
    db.prepare("UPDATE slurm_tasks SET outcome = ? WHERE job = ? AND token = ?")
        .bind(1, outcome)
        .bind(2, job)
        .bind(3, token)
        .run();
  };
}

// One pass over the tasks not yet collected. Caller holds the CoordinatorLock.
Report collect_once(Store& store, const std::string& dir) {
  Report rep;
  std::vector<std::string> awaiting;  // runs Slurm took out with their set-up's task
  db::Database& db = store.db();
  // A task marked vanished whose result file turned up later (a slow shared file system, or a
  // task Slurm lost track of that did finish): while its token is still the job's current attempt,
  // the job is reopened and the result ingested below. A newer attempt makes the file stale.
  for (const auto& r : task_rows(db, "t.outcome = 'vanished' AND j.state = 'failed' AND j.token = t.token")) {
    if (!fs::exists(result_path(dir, r.job, r.token))) continue;
    db::Transaction t(db);
    db.prepare(
          "UPDATE jobs SET state = 'running', finished = NULL, reason = NULL WHERE id = ? AND token = ? AND "
          "state = 'failed'")
        .bind(1, r.job)
        .bind(2, r.token)
        .run();
    db.prepare("UPDATE slurm_tasks SET outcome = NULL WHERE job = ? AND token = ?")
        .bind(1, r.job)
        .bind(2, r.token)
        .run();
    t.commit();
    ++rep.late;
  }
  const auto rows = task_rows(db, "t.outcome IS NULL");
  // Tasks whose job moved on by another way (e.g. `fracsph run` ingested the file): closed.
  std::vector<TaskRow> open;
  for (const auto& r : rows) {
    if (r.job_state == "running" && r.job_token == r.token) {
      open.push_back(r);
      continue;
    }
    db::Transaction t(db);
    set_outcome(r.job, r.token, r.job_token == r.token ? "closed:" + r.job_state : "superseded")(db, "");
    t.commit();
    ++rep.closed;
  }
  std::map<std::string, std::map<std::int64_t, std::string>> queue;  // squeue answers, one call per array
  for (const auto& r : open) {
    const std::string rpath = result_path(dir, r.job, r.token);
    auto read_own = [&]() -> std::optional<nlohmann::json> {  // a file of this attempt, or nothing
      auto f = read_result(rpath);
      if (f && (f->value("token", "") != r.token || f->value("job", "") != r.job)) return std::nullopt;
      return f;
    };
    auto file = read_own();
    std::map<std::int64_t, std::string>* tasks = nullptr;
    if (!file && !r.slurm_job_id.empty()) {
      // No result yet: ask Slurm, then look again, so that a task ending in between is not
      // taken for vanished (its file is renamed into place before it exits).
      if (!queue.count(r.slurm_job_id)) queue[r.slurm_job_id] = squeue_array(r.slurm_job_id);
      tasks = &queue[r.slurm_job_id];
      file = read_own();
    }
    if (file) {
      const std::string status = (*file)["result"].value("status", "failed");
      std::string state;
      if (store.ingest(r.job, *file, 0, &state, set_outcome(r.job, r.token, status))) {
        ++rep.ingested[status];
        // A failed run would fail again from its own checkpoint; an interrupted one continues.
        if (state != "pending") {
          std::error_code ec;
          fs::remove(checkpoint_path(dir, r.job), ec);
        }
      }
      continue;
    }
    if (r.slurm_job_id.empty()) {  // sbatch never accepted this array
      if (store.return_to_pending(r.job, r.token, "not submitted: sbatch did not accept the array",
                                  set_outcome(r.job, r.token, "not-submitted")))
        ++rep.not_submitted;
      continue;
    }
    const std::string slurm_name = r.slurm_job_id + "_" + std::to_string(r.index - r.offset);
    const auto it = tasks->find(r.index - r.offset);
    if (it != tasks->end() && !is_terminal_state(it->second)) {
      ++rep.in_slurm[it->second];
      continue;
    }
    const std::string how = it == tasks->end() ? "left Slurm's queue" : "ended " + it->second;
    std::string reason = "vanished: Slurm task " + slurm_name + " " + how +
                         " without a result (time limit, node failure, cancelled, or no space left for its result); "
                         "`fracsph slurm submit " +
                         dir + " --resubmit-failed` runs it again from its checkpoint";
    // A run Slurm removed because its set-up's task did not succeed (its afterok can never be
    // met): if the set-up is to run again (interrupted at its time limit, preempted), the run
    // waits for it, pending, its attempt not counted; if the set-up ended without an output, the
    // run is settled with it (Store::settle_dependants) rather than failed as vanished.
    if (const auto job = store.job(r.job); job && !job->needs.empty())
      if (const auto setup = store.job(job->needs); setup && setup->state != "done") {
        const std::string why = "waits for its set-up job " + setup->id.substr(0, 12) + " (" + setup->state +
                                "): Slurm task " + slurm_name + " " + how + " as its dependency was not met";
        if (store.return_to_pending(r.job, r.token, why, set_outcome(r.job, r.token, "awaiting-setup")))
          awaiting.push_back(r.job);
        continue;
      }
    if (store.record_failure(r.job, r.token, reason, 0, nullptr, set_outcome(r.job, r.token, "vanished")))
      rep.vanished.push_back("job " + short_id(r.job) + " (Slurm task " + slurm_name + ", " + how + ")");
  }
  store.settle_dependants();          // the runs of set-ups that ended without an output
  release_stage_outputs(store, dir);  // and the outputs no run needs any more
  // Of the runs Slurm took out with their set-up's task, those still pending (the others were
  // settled with their set-up just now: unstable with its result).
  int still_pending = 0;
  for (const auto& id : awaiting)
    if (const auto j = store.job(id); j && j->state == "pending") ++still_pending;
  rep.awaiting_setup = still_pending;
  return rep;
}

void print_report(const Report& rep, Store& store, const std::string& dir) {
  int n = 0;
  for (const auto& [s, c] : rep.ingested) n += c;
  std::cerr << "collected " << n << " result" << (n == 1 ? "" : "s");
  if (n > 0) {
    std::string sep = " (";
    for (const auto& [s, c] : rep.ingested) {
      std::cerr << sep << c << " " << s;
      sep = ", ";
    }
    std::cerr << ")";
  }
  std::cerr << "\n";
  if (rep.late) std::cerr << rep.late << " late result(s) of tasks marked vanished were found and ingested\n";
  if (rep.not_submitted)
    std::cerr << rep.not_submitted << " job(s) whose array sbatch never accepted are pending again\n";
  if (rep.awaiting_setup)
    std::cerr << rep.awaiting_setup
              << " job(s) left Slurm's queue with their set-up's task (not done) and are pending again; "
                 "`fracsph slurm submit` runs them (after their set-up, or from t = 0 if it failed)\n";
  if (!rep.vanished.empty()) {
    std::cerr << rep.vanished.size() << " task(s) vanished without a result (recorded as failed; `fracsph slurm submit "
              << dir << " --resubmit-failed` reruns them, from their checkpoints):\n";
    for (std::size_t i = 0; i < rep.vanished.size() && i < 20; ++i) std::cerr << "  " << rep.vanished[i] << "\n";
    if (rep.vanished.size() > 20) std::cerr << "  ... and " << rep.vanished.size() - 20 << " more\n";
  }
  if (rep.outstanding() > 0) {
    std::cerr << rep.outstanding() << " task(s) still in Slurm:";
    for (const auto& [s, c] : rep.in_slurm) std::cerr << " " << c << " " << s;
    std::cerr << "\n";
  }
  const Counts c = store.counts();
  std::cerr << "campaign: " << c.by_state.at("done") << " done, " << c.by_state.at("unstable") << " unstable, "
            << c.by_state.at("failed") << " failed, " << c.by_state.at("running") << " running, "
            << c.by_state.at("pending") << " pending of " << c.total << " jobs";
  if (const std::int64_t n = store.unneeded_setups(); n > 0)
    std::cerr << " (" << n << " of the pending are set-ups no run still to run needs: not submitted)";
  std::cerr << "\n";
}

std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("fracsph") : p.string();
}

}  // namespace

// ---- pieces (unit-tested) -------------------------------------------------------------------

std::vector<ArraySpec> split_arrays(std::int64_t n_jobs, std::int64_t max_array_size, int max_parallel) {
  if (n_jobs < 0) throw std::invalid_argument("split_arrays: negative job count " + std::to_string(n_jobs));
  if (max_array_size < 1)
    throw std::invalid_argument("split_arrays: MaxArraySize must be at least 1, not " + std::to_string(max_array_size));
  std::vector<ArraySpec> out;
  for (std::int64_t off = 0; off < n_jobs; off += max_array_size) {
    ArraySpec a;
    a.offset = off;
    a.count = std::min(max_array_size, n_jobs - off);
    a.array = "0-" + std::to_string(a.count - 1);
    if (max_parallel > 0) a.array += "%" + std::to_string(max_parallel);
    out.push_back(std::move(a));
  }
  return out;
}

SubmissionPlan plan_submission(const std::vector<PlanJob>& todo, const std::set<std::string>& done_setups,
                               const std::set<std::string>& awaited_setups, std::int64_t max_array_size,
                               int max_parallel) {
  SubmissionPlan plan;
  std::set<std::string> submitted_setups;
  for (const auto& j : todo)
    if (j.stage == "setup") submitted_setups.insert(j.id);
  std::vector<std::string> first;
  std::vector<std::string> order;  // set-ups waited on, in order of first need
  std::map<std::string, std::vector<std::string>> waiting;
  for (const auto& j : todo) {
    if (j.stage == "setup" || j.needs.empty() || done_setups.count(j.needs)) {
      first.push_back(j.id);
    } else if (submitted_setups.count(j.needs) || awaited_setups.count(j.needs)) {
      auto& w = waiting[j.needs];
      if (w.empty()) order.push_back(j.needs);
      w.push_back(j.id);
    } else {
      plan.held.push_back(j.id);
    }
  }
  auto add = [&](const std::vector<std::string>& ids, const std::string& after) {
    const auto base = static_cast<std::int64_t>(plan.jobs.size());
    for (auto a : split_arrays(static_cast<std::int64_t>(ids.size()), max_array_size, max_parallel)) {
      a.offset += base;
      plan.arrays.push_back({a, after});
    }
    plan.jobs.insert(plan.jobs.end(), ids.begin(), ids.end());
  };
  add(first, "");
  for (const auto& setup : order) add(waiting.at(setup), setup);
  return plan;
}

std::optional<std::int64_t> parse_max_array_size(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {  // "MaxArraySize            = 1001"
    const std::string t = trim(line);
    if (t.rfind("MaxArraySize", 0) != 0) continue;
    std::string rest = trim(t.substr(12));
    if (rest.empty() || rest[0] != '=') continue;
    rest = trim(rest.substr(1));
    if (rest.empty() || rest.size() > 18 || !all_digits(rest)) continue;
    return std::stoll(rest);
  }
  return std::nullopt;
}

std::string shell_quote(const std::string& text) {
  std::string s = "'";
  for (char c : text) {
    if (c == '\'')
      s += "'\\''";
    else
      s += c;
  }
  return s + "'";
}

std::optional<long> time_limit_seconds(const std::string& t) {
  // [DAYS-]A[:B[:C]]: with DAYS, A:B:C are hours, minutes, seconds; without, A = minutes,
  // A:B = minutes:seconds, A:B:C = hours:minutes:seconds.
  if (t.empty() || t.size() > 20) return std::nullopt;
  long days = -1;
  std::string rest = t;
  if (const auto dash = t.find('-'); dash != std::string::npos) {
    const std::string d = t.substr(0, dash);
    if (d.empty() || !all_digits(d)) return std::nullopt;
    days = std::stol(d);
    rest = t.substr(dash + 1);
  }
  std::vector<long> f;
  std::size_t pos = 0;
  while (true) {
    const auto colon = rest.find(':', pos);
    const std::string part = rest.substr(pos, colon == std::string::npos ? std::string::npos : colon - pos);
    if (part.empty() || !all_digits(part) || (!f.empty() && part.size() > 2)) return std::nullopt;
    f.push_back(std::stol(part));
    if (colon == std::string::npos) break;
    pos = colon + 1;
  }
  if (f.size() > 3) return std::nullopt;
  if (days >= 0) {
    while (f.size() < 3) f.push_back(0);
    return ((days * 24 + f[0]) * 60 + f[1]) * 60 + f[2];
  }
  if (f.size() == 1) return f[0] * 60;
  if (f.size() == 2) return f[0] * 60 + f[1];
  return (f[0] * 60 + f[1]) * 60 + f[2];
}

std::string check_time_limit(const std::string& t) {
  if (t.empty() || t == "UNLIMITED" || t == "INFINITE" || time_limit_seconds(t)) return {};
  return "--time '" + t +
         "': expected one of Slurm's formats MINUTES, MINUTES:SECONDS, HOURS:MINUTES:SECONDS, DAYS-HOURS, "
         "DAYS-HOURS:MINUTES, DAYS-HOURS:MINUTES:SECONDS (e.g. 02:00:00) or UNLIMITED";
}

std::string check_partition(const std::string& p) {
  bool ok = p.empty() || (p.front() != ',' && p.back() != ',' && p.find(",,") == std::string::npos);
  for (char c : p)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == ',');
  if (ok) return {};
  return "--partition '" + p + "': expected partition names of letters, digits, '_', '.', '-', separated by ','";
}

std::string sbatch_script(const ScriptOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `fracsph slurm submit`: one array task runs one job of the manifest, by index\n"
    << "# OFFSET + SLURM_ARRAY_TASK_ID; submitted as  sbatch --array=0-K[%M] THIS_SCRIPT OFFSET\n"
    << "# The task never opens campaign.db: it writes results/JOB.TOKEN.json atomically, and on Slurm's\n"
    << "# warning (SIGUSR1, " << o.warning_seconds << " s before the time limit) writes checkpoints/JOB.h5 and stops.\n"
    << "#SBATCH --job-name=" << o.job_name << "\n"
    << "#SBATCH --signal=B:USR1@" << o.warning_seconds << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  if (o.cpus_per_task > 0) s << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  s << "set -eu\n"
    << "export OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\"\n"
    << "# exec: fracsph is the batch step itself, so the B: signal reaches it\n"
    << "exec " << shell_quote(o.fracsph) << " slurm run-task " << shell_quote(o.dir) << " --manifest "
    << shell_quote(o.manifest) << " --array-offset \"${1:?usage: sbatch --array=... THIS_SCRIPT OFFSET}\""
    << " --checkpoint-every " << o.checkpoint_every << "\n";
  return s.str();
}

std::vector<std::string> sbatch_command(const std::string& script_path, const std::string& log_pattern,
                                        const ArraySpec& a, const std::string& dependency) {
  std::vector<std::string> argv = {"sbatch", "--parsable", "--array=" + a.array, "--output=" + log_pattern};
  if (!dependency.empty()) argv.push_back("--dependency=" + dependency);
  if (dependency.find("afterok:") != std::string::npos) argv.push_back("--kill-on-invalid-dep=yes");
  argv.push_back(script_path);
  argv.push_back(std::to_string(a.offset));
  return argv;
}

// ---- submit ---------------------------------------------------------------------------------

namespace {
// The set-up jobs running in Slurm (an earlier submission) and their tasks, "ARRAY_TASK".
std::map<std::string, std::string> running_setup_tasks(db::Database& db) {
  std::map<std::string, std::string> out;
  auto q = db.prepare(
      "SELECT t.job, a.slurm_job_id, t.manifest_index - t.array_offset FROM slurm_tasks t "
      "JOIN jobs j ON j.id = t.job AND j.token = t.token AND j.state = 'running' AND j.stage = 'setup' "
      "JOIN slurm_arrays a ON a.submission = t.submission AND a.array_offset = t.array_offset "
      "WHERE a.slurm_job_id IS NOT NULL AND a.slurm_job_id != ''");
  while (q.step()) out[q.text(0)] = q.text(1) + "_" + std::to_string(q.int64(2));
  return out;
}
}  // namespace

int submit(const SubmitArgs& a) {
  for (const std::string& msg : {check_time_limit(a.time), check_partition(a.partition)})
    if (!msg.empty()) {
      std::cerr << "fracsph: error: " << msg << "\n";
      return kExitBadInput;
    }
  CampaignTarget t;
  try {
    t = resolve_campaign_target(a.target, a.dir, a.allow_large);
  } catch (const InputError& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const Study& study = t.study;
  const std::string& study_path = t.study_path;
  std::string dir = t.dir;
  if (!import_sources_ok(a.imports)) return kExitBadInput;  // before anything is written
  try {
    const std::int64_t max_array = query_max_array_size();   // reach Slurm before writing anything
    dir = fs::weakly_canonical(fs::absolute(dir)).string();  // the tasks run elsewhere: an absolute path
    const std::string db_path = dir + "/" + kCampaignDbName;
    fs::create_directories(dir);
    CoordinatorLock lock(dir);
    // Opened read-write under the lock before the comparison: see run_campaign (a campaign.db
    // left without its schema by a killed coordinator is an empty campaign, not an error).
    Store store(db_path);
    if (const std::string why = study_refusal(store, study, dir); !why.empty()) {
      std::cerr << "fracsph: error: " << study_path << ": changed study: " << why
                << "; use another --dir, or `fracsph run " << study_path << " --dir " << dir
                << " --new` to move the old campaign aside\n";
      return kExitBadInput;
    }
    if (!t.target_is_dir) write_file_atomically(dir + "/" + study_copy_name(study_path), study.text);
    store.add_study_version(study);
    const std::size_t added = store.insert_jobs(study);
    store.set_meta("physics_version", std::to_string(physics_version));
    db::Database& db = store.db();

    // Results of earlier submissions first: done jobs are not submitted again, vanished ones are.
    const Report before = collect_once(store, dir);
    int collected = 0;
    for (const auto& [s, c] : before.ingested) collected += c;
    if (!a.quiet && (collected > 0 || !before.vanished.empty())) print_report(before, store, dir);
    if (!import_all(store, dir, a.imports)) return kExitBadInput;

    store.settle_dependants();  // runs of a set-up that failed fail with its reason
    std::vector<JobRow> todo = store.jobs_in_state("pending");
    if (a.resubmit_failed) {
      auto failed = store.jobs_in_state("failed");
      todo.insert(todo.end(), failed.begin(), failed.end());
      std::sort(todo.begin(), todo.end(), [](const JobRow& x, const JobRow& y) { return x.seq < y.seq; });
    }
    // A set-up no run needs any more (its runs done, or running from t = 0) is not run again.
    todo.erase(std::remove_if(todo.begin(), todo.end(),
                              [&store](const JobRow& j) { return j.stage == "setup" && store.pending_dependants(j.id) == 0; }),
               todo.end());
    // Stages: set-ups and ready runs first, each set-up's runs in arrays waiting on its task.
    std::set<std::string> done_setups;
    for (const auto& j : store.jobs_in_state("done"))
      if (j.stage == "setup") done_setups.insert(j.id);
    const std::map<std::string, std::string> awaited = running_setup_tasks(db);
    std::set<std::string> awaited_ids;
    for (const auto& [id, task] : awaited) awaited_ids.insert(id);
    std::vector<PlanJob> plan_in;
    for (const auto& j : todo) plan_in.push_back({j.id, j.stage, j.needs});
    const SubmissionPlan plan = plan_submission(plan_in, done_setups, awaited_ids, max_array, a.max_parallel);
    {
      std::map<std::string, JobRow> by_id;
      for (auto& j : todo) by_id.emplace(j.id, std::move(j));
      todo.clear();
      for (const auto& id : plan.jobs) todo.push_back(std::move(by_id.at(id)));
    }
    if (!plan.held.empty() && !a.quiet)
      std::cerr << plan.held.size() << " jobs wait for set-ups that are neither done nor in Slurm; `fracsph slurm "
                << "submit` again once those are\n";
    if (todo.empty()) {
      const Counts c = store.counts();
      std::cerr << "nothing to submit: " << c.by_state.at("done") << " done, " << c.by_state.at("unstable")
                << " unstable, " << c.by_state.at("failed") << " failed"
                << (c.by_state.at("failed") > 0 && !a.resubmit_failed ? " (--resubmit-failed runs them again)" : "")
                << ", " << c.by_state.at("running") << " in Slurm of " << c.total << " jobs\n";
      return kExitOk;
    }
    fs::create_directories(dir + "/slurm");
    fs::create_directories(dir + "/results");
    fs::create_directories(dir + "/checkpoints");
    fs::create_directories(dir + "/logs");
    std::vector<ArraySpec> arrays;
    for (const auto& sa : plan.arrays) arrays.push_back(sa.spec);
    const std::string fracsph_bin = a.fracsph.empty() ? self_path() : fs::absolute(a.fracsph).string();
    nlohmann::json options = {{"partition", a.partition},         {"time", a.time},
                              {"cpus_per_task", a.cpus_per_task}, {"max_parallel", a.max_parallel},
                              {"max_array_size", max_array},      {"checkpoint_every", a.checkpoint_every},
                              {"fracsph", fracsph_bin},           {"resubmit_failed", a.resubmit_failed}};
    std::int64_t submission = 0;
    std::string manifest_rel, script_rel;
    {
      // Tokens, manifest and script in one transaction: the files are written before the commit,
      // so a committed submission always has them (a crash before leaves orphan files only).
      db::Transaction t(db);
      db.prepare("INSERT INTO slurm_submissions(created, manifest, script, options, jobs) VALUES (?, '', '', ?, ?)")
          .bind(1, iso_time(unix_now()))
          .bind(2, options.dump())
          .bind(3, static_cast<std::int64_t>(todo.size()))
          .run();
      submission = db.last_insert_rowid();
      manifest_rel = "slurm/manifest-" + std::to_string(submission) + ".json";
      script_rel = "slurm/submit-" + std::to_string(submission) + ".sh";
      db.prepare("UPDATE slurm_submissions SET manifest = ?, script = ? WHERE id = ?")
          .bind(1, manifest_rel)
          .bind(2, script_rel)
          .bind(3, submission)
          .run();
      nlohmann::json jobs = nlohmann::json::array();
      auto claim = db.prepare(
          "UPDATE jobs SET state = 'running', attempts = attempts + 1, token = ?, host = 'slurm', worker_pid = NULL, "
          "lease_expiry = ?, started = ?, finished = NULL, reason = NULL WHERE id = ? AND state = ?");
      auto task = db.prepare(
          "INSERT INTO slurm_tasks(job, token, submission, manifest_index, array_offset) VALUES (?, ?, ?, ?, ?)");
      const double now = unix_now();
      std::size_t next_array = 0;
      for (std::size_t i = 0; i < todo.size(); ++i) {
        const auto idx = static_cast<std::int64_t>(i);
        while (next_array + 1 < arrays.size() && arrays[next_array + 1].offset <= idx) ++next_array;
        const std::string token = new_token();
        claim.bind(1, token).bind(2, kNoLeaseExpiry).bind(3, now).bind(4, todo[i].id).bind(5, todo[i].state).run();
        if (db.changes() != 1) throw SlurmError("job " + todo[i].id + " changed while submitting");
        task.bind(1, todo[i].id)
            .bind(2, token)
            .bind(3, submission)
            .bind(4, idx)
            .bind(5, arrays[next_array].offset)
            .run();
        nlohmann::json entry = {
            {"job", todo[i].id}, {"token", token}, {"scene", todo[i].scene}, {"params", todo[i].params}};
        if (todo[i].stage != "run") entry["stage"] = todo[i].stage;
        if (!todo[i].needs.empty()) entry["needs"] = todo[i].needs;
        jobs.push_back(std::move(entry));
      }
      auto arr = db.prepare("INSERT INTO slurm_arrays(submission, array_offset, count) VALUES (?, ?, ?)");
      for (const auto& ar : arrays) arr.bind(1, submission).bind(2, ar.offset).bind(3, ar.count).run();
      const nlohmann::json manifest = {{"format", "fracsph-slurm-manifest/1"},
                                       {"campaign", dir},
                                       {"study", study.name},
                                       {"submission", submission},
                                       {"series_points", study.series_points},
                                       {"physics_version", physics_version},
                                       {"jobs", jobs}};
      write_file_atomically(dir + "/" + manifest_rel, manifest.dump(1) + "\n");
      ScriptOptions so;
      so.fracsph = fracsph_bin;
      so.dir = dir;
      so.manifest = manifest_rel;
      so.job_name = "fracsph-" + study.name;
      so.partition = a.partition;
      so.time = a.time;
      so.cpus_per_task = a.cpus_per_task;
      so.checkpoint_every = a.checkpoint_every;
      // The warning must leave the task time to run: with a limit of 4 minutes or less it comes
      // at half the limit instead of 120 s before it (else every attempt would stop at once).
      if (const auto limit = time_limit_seconds(a.time); limit && *limit <= 2 * so.warning_seconds) {
        so.warning_seconds = static_cast<int>(std::max(1L, *limit / 2));
        if (!a.quiet)
          std::cerr << "note: --time " << a.time << " is short: the tasks are warned " << so.warning_seconds
                    << " s before it, not 120 s\n";
      }
      write_file_atomically(dir + "/" + script_rel, sbatch_script(so));
      ::chmod((dir + "/" + script_rel).c_str(), 0755);
      t.commit();
    }
    // One sbatch per array. With --max-parallel, each array waits for the previous one
    // (afterany), so that at most M tasks of the submission run at once.
    // A run that needs a set-up waits on that set-up's own task: ARRAY_TASK of this submission's
    // set-up arrays (submitted before any that wait on them) or of an earlier submission.
    std::string previous;
    std::vector<std::string> ids;
    std::map<std::string, std::string> setup_task = awaited;
    for (std::size_t k = 0; k < arrays.size(); ++k) {
      std::string dependency;
      if (const std::string& need = plan.arrays[k].after_setup; !need.empty())
        dependency = "afterok:" + setup_task.at(need);
      if (a.max_parallel > 0 && !previous.empty())
        dependency += (dependency.empty() ? "" : ",") + std::string("afterany:") + previous;
      const auto argv = sbatch_command(dir + "/" + script_rel, dir + "/logs/slurm-%A_%a.out", arrays[k], dependency);
      const ProcessResult r = run_process(argv);
      std::string id = trim(r.out.substr(0, r.out.find(';')));
      const bool ok =
          r.code == 0 && !id.empty() && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!ok) {
        // The arrays sbatch did not accept never ran: their jobs go back to pending.
        std::cerr << "fracsph: error: " << command_text(argv) << " failed (exit " << r.code << "): " << trim(r.err)
                  << trim(r.out) << "\n";
        const Report rep = collect_once(store, dir);
        std::cerr << "submitted " << k << " of " << arrays.size() << " arrays; the " << rep.not_submitted
                  << " jobs of the others are pending again\n";
        return kExitFailed;
      }
      db::Transaction t(db);
      db.prepare("UPDATE slurm_arrays SET slurm_job_id = ? WHERE submission = ? AND array_offset = ?")
          .bind(1, id)
          .bind(2, submission)
          .bind(3, arrays[k].offset)
          .run();
      t.commit();
      ids.push_back(
          id + " (--array=" + arrays[k].array + ", offset " + std::to_string(arrays[k].offset) +
          (plan.arrays[k].after_setup.empty() ? "" : ", after set-up " + plan.arrays[k].after_setup.substr(0, 10)) +
          ")");
      for (std::int64_t i = 0; i < arrays[k].count; ++i) {
        const JobRow& j = todo[static_cast<std::size_t>(arrays[k].offset + i)];
        if (j.stage == "setup") setup_task[j.id] = id + "_" + std::to_string(i);
      }
      previous = id;
    }
    if (!a.quiet) {
      std::cerr << "submitted " << todo.size() << " jobs of " << study.name << " (" << added
                << " new in the campaign) as " << arrays.size() << " job array" << (arrays.size() == 1 ? "" : "s")
                << ":";
      for (const auto& s : ids) std::cerr << " " << s;
      std::cerr << "\n  manifest " << dir << "/" << manifest_rel << ", script " << dir << "/" << script_rel
                << "\n  `fracsph status " << dir << "` shows them, `fracsph slurm collect " << dir
                << "` ingests their results\n";
    }
    std::cout << submission << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

// ---- collect --------------------------------------------------------------------------------

int collect(const CollectArgs& a) {
  const std::string db_path = a.dir + "/" + kCampaignDbName;
  if (!fs::exists(db_path)) {
    std::cerr << "fracsph: error: " << a.dir << " is not a campaign directory (no " << kCampaignDbName << ")\n";
    return kExitBadInput;
  }
  try {
    const std::string dir = fs::canonical(a.dir).string();
    install_stop_handlers();
    const auto t0 = std::chrono::steady_clock::now();
    Report total;
    while (true) {
      Report rep;
      {
        CoordinatorLock lock(dir);
        Store store(db_path);
        if (!has_slurm_tables(store.db())) throw SlurmError(dir + " has no Slurm submission");
        rep = collect_once(store, dir);
        for (const auto& [s, c] : rep.ingested) total.ingested[s] += c;
        total.vanished.insert(total.vanished.end(), rep.vanished.begin(), rep.vanished.end());
        total.late += rep.late;
        total.not_submitted += rep.not_submitted;
        total.awaiting_setup += rep.awaiting_setup;
        total.in_slurm = rep.in_slurm;
        const bool finished = !a.wait || rep.outstanding() == 0;
        const bool timed_out =
            a.timeout > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > a.timeout;
        if (finished || timed_out || stop_requested().load()) {
          if (!a.quiet) print_report(total, store, dir);
          if (!finished) {
            std::cerr << (timed_out ? "gave up waiting after " + std::to_string(static_cast<long>(a.timeout)) + " s"
                                    : std::string("interrupted"))
                      << " with " << rep.outstanding() << " task(s) still in Slurm\n";
            return timed_out ? kExitFailed : kExitInterrupted;
          }
          return store.counts().by_state.at("failed") > 0 ? kExitFailed : kExitOk;
        }
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(a.poll));
    }
  } catch (const std::exception& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

// ---- the array task -------------------------------------------------------------------------

int run_task(const std::string& dir, const std::string& manifest, std::int64_t offset, std::int64_t index,
             long checkpoint_every) {
  const std::string who = "fracsph slurm run-task";
  const std::string mpath = fs::path(manifest).is_absolute() ? manifest : dir + "/" + manifest;
  auto bad = [&](const std::string& msg) {
    std::cerr << who << ": error: " << msg << "\n";
    return kExitBadInput;
  };
  nlohmann::json m;
  {
    std::ifstream in(mpath, std::ios::binary);
    if (!in) return bad("cannot read the manifest " + mpath + ": " + std::strerror(errno));
    std::stringstream ss;
    ss << in.rdbuf();
    m = nlohmann::json::parse(ss.str(), nullptr, false);
  }
  if (m.is_discarded() || !m.is_object() || !m.contains("jobs") || !m["jobs"].is_array())
    return bad(mpath + ": not a fracsph Slurm manifest (no 'jobs' array)");
  if (index < 0) {
    const char* env = std::getenv("SLURM_ARRAY_TASK_ID");
    if (!env) return bad("SLURM_ARRAY_TASK_ID is not set (not a Slurm array task); give --index");
    const std::string t = env;
    if (t.empty() || t.size() > 12 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return bad("SLURM_ARRAY_TASK_ID '" + t + "' is not a task index");
    if (offset < 0) return bad("--array-offset " + std::to_string(offset) + " must be >= 0");
    index = offset + std::stoll(t);
  }
  const auto n = static_cast<std::int64_t>(m["jobs"].size());
  if (index >= n)
    return bad("index " + std::to_string(index) + " is outside " + mpath + "'s jobs 0.." + std::to_string(n - 1));
  const nlohmann::json& e = m["jobs"][static_cast<std::size_t>(index)];
  if (!e.is_object() || !is_hex(e.value("job", "")) || !is_hex(e.value("token", "")) ||
      !e.value("scene", nlohmann::json()).is_string() || !e.value("params", nlohmann::json()).is_object())
    return bad(mpath + ": /jobs/" + std::to_string(index) + ": expected {job, token (hex), scene, params}");
  install_stop_handlers();
  JobTask task;
  task.dir = dir;
  task.id = e["job"].get<std::string>();
  task.token = e["token"].get<std::string>();
  task.spec.scene = e["scene"].get<std::string>();
  task.spec.values = values_from_json(e["params"]);
  task.stage = e.value("stage", "run");
  task.needs = e.value("needs", "");
  task.series_points = m.value("series_points", 200);
  task.checkpoint_every = checkpoint_every;
  const char* aj = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* at = std::getenv("SLURM_ARRAY_TASK_ID");
  if (aj && at) task.extra["slurm_task"] = std::string(aj) + "_" + at;
  task.extra["manifest_index"] = index;
  // A task Slurm runs again (requeue) after it had finished: the result stands, nothing reruns.
  if (auto prev = read_result(result_path(dir, task.id, task.token))) {
    const std::string st = (*prev)["result"].value("status", "");
    if (st == "ok" || st == "unstable" || st == "failed") {
      std::cerr << who << ": job " << task.id << " already has a result of this attempt (" << st << ")\n";
      return st == "ok" ? kExitOk : st == "unstable" ? kExitUnstable : kExitFailed;
    }
  }
  std::cerr << who << ": job " << task.id << " (index " << index << " of " << mpath << ") on " << host_name() << "\n";
  return run_job_task(task, who);
}

// ---- status ---------------------------------------------------------------------------------

std::optional<nlohmann::json> status_json(Store& store) {
  db::Database& db = store.db();
  if (!has_slurm_tables(db)) return std::nullopt;
  std::int64_t submissions = 0;
  {
    auto q = db.prepare("SELECT COUNT(*) FROM slurm_submissions");
    if (q.step()) submissions = q.int64(0);
  }
  if (submissions == 0) return std::nullopt;
  nlohmann::json j;
  j["submissions"] = submissions;
  j["arrays"] = nlohmann::json::array();
  {
    auto q = db.prepare(
        "SELECT submission, array_offset, count, COALESCE(slurm_job_id, '') FROM slurm_arrays "
        "ORDER BY submission, array_offset");
    while (q.step())
      j["arrays"].push_back(
          {{"submission", q.int64(0)}, {"offset", q.int64(1)}, {"count", q.int64(2)}, {"slurm_job_id", q.text(3)}});
  }
  const auto rows = task_rows(db, "t.outcome IS NULL AND j.state = 'running' AND j.token = t.token");
  j["not_collected"] = rows.size();
  nlohmann::json states = nlohmann::json::object();
  std::map<std::string, std::map<std::int64_t, std::string>> queue;
  try {
    for (const auto& r : rows) {
      std::string s = "NOT_SUBMITTED";
      if (!r.slurm_job_id.empty()) {
        if (!queue.count(r.slurm_job_id)) queue[r.slurm_job_id] = squeue_array(r.slurm_job_id);
        const auto& tasks = queue[r.slurm_job_id];
        const auto it = tasks.find(r.index - r.offset);
        s = it == tasks.end() ? "GONE" : it->second;
      }
      states[s] = states.value(s, 0) + 1;
    }
  } catch (const std::exception& e) {
    j["squeue_error"] = e.what();
  }
  j["slurm_states"] = states;
  {
    auto q = db.prepare(
        "SELECT COUNT(*) FROM slurm_tasks t JOIN jobs j ON j.id = t.job AND j.token = t.token "
        "WHERE t.outcome = 'vanished' AND j.state = 'failed'");
    j["vanished"] = q.step() ? q.int64(0) : 0;
  }
  return j;
}

void print_status(const nlohmann::json& j, const std::string& dir, std::ostream& out) {
  out << "slurm: " << j.value("submissions", 0) << " submission(s), arrays";
  for (const auto& a : j["arrays"])
    out << " " << (a["slurm_job_id"].get<std::string>().empty() ? "?" : a["slurm_job_id"].get<std::string>());
  out << "\n  " << j.value("not_collected", 0) << " task(s) not collected yet";
  if (j.contains("squeue_error")) {
    out << " (Slurm states unknown: " << j["squeue_error"].get<std::string>() << ")\n";
  } else {
    std::string sep = ": ";
    for (const auto& [s, c] : j["slurm_states"].items()) {
      out << sep << c.get<int>() << " " << s;
      sep = ", ";
    }
    out << "\n";
  }
  if (j.value("not_collected", 0) > 0) out << "  `fracsph slurm collect " << dir << "` ingests the finished ones\n";
  if (j.value("vanished", 0) > 0)
    out << "  " << j["vanished"].get<int>() << " vanished without a result; `fracsph slurm submit " << dir
        << " --resubmit-failed` reruns them\n";
}

}  // namespace fracsph::campaign::slurm
