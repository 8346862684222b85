#pragma once
// The local worker pool. The coordinator (run_pool) is the only writer of the store: it claims
// jobs, runs each in its own process (fork/exec of this binary: `fracsph run-job DIR JOB TOKEN`),
// and ingests the result file the worker writes atomically to DIR/results/JOB.TOKEN.json.
// A crash, a timeout or a missing result is recorded as failed with the reason; workers die with
// the coordinator (PR_SET_PDEATHSIG) after writing a checkpoint.
#include <string>

#include "campaign/store.hpp"

namespace fracsph::campaign {

struct PoolOptions {
  std::string dir;
  int workers = 1;
  int retries = 0;            // a failed job runs at most 1 + retries times
  double job_timeout = 0;     // seconds; 0 = none
  double job_memory_mb = 0;   // address-space limit of each worker (RLIMIT_AS); 0 = none
  long checkpoint_every = 2000;  // steps between worker checkpoints
  double lease_seconds = 120;
  bool quiet = false;
};

// Runs every pending job. Exit code: 0 all done/unstable, 1 some failed, 3 interrupted.
int run_pool(Store& store, const PoolOptions& options);

// At start-up (holding the coordinator lock): orphaned workers of a dead coordinator are
// stopped, result files of current attempts are ingested, and running jobs whose worker is gone
// (or whose lease expired) go back to pending.
void recover(Store& store, const PoolOptions& options);

// The hidden `fracsph run-job DIR JOB TOKEN` subcommand (the worker process): reads its job from
// the store (read-only) and calls run_job_task.
int run_job_main(const std::string& dir, const std::string& id, const std::string& token, long checkpoint_every);

// One attempt of one job, however its spec was obtained (the store, or a Slurm manifest).
struct JobTask {
  std::string dir, id, token;
  solver::SceneSpec spec;
  int series_points = 200;
  long checkpoint_every = 0;
  nlohmann::json extra = nlohmann::json::object();  // more top-level keys for the result file
  std::string stage = "run";  // setup: run the scene's set-up only, its output to DIR/stages/JOB.h5
  std::string needs;          // the set-up job whose output it starts from (campaign/stages.hpp)
};
// Runs the job (continuing from DIR/checkpoints/JOB.h5 if present; the result file then says
// "resumed_at_step"; else from its set-up's output DIR/stages/NEEDS.h5 if it needs one and that
// is there, the result then has the text started_from_setup = NEEDS; else from the start) and writes
// DIR/results/JOB.TOKEN.json atomically; never opens the store. Returns the exit code (0 ok, 1 failed, 3 interrupted, 4
// unstable). WHO prefixes messages.
int run_job_task(const JobTask& task, const std::string& who);

// Evenly spaced rows of SERIES (first and last included), at most N.
solver::TimeSeries downsample(const solver::TimeSeries& series, int n);

}  // namespace fracsph::campaign
