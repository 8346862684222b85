#pragma once
// Exit codes of fracsph and of its worker processes (run-job, slurm run-task): the coordinator
// reads a worker's state from them. 0 ok, 1 failed, 2 bad input, 3 interrupted (a checkpoint
// was written), 4 the simulation was unstable (a result, recorded as such), 5 a write failed for
// lack of space (no result written; the job goes back to pending and the campaign stops).
namespace fracsph::campaign {

inline constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2, kExitInterrupted = 3, kExitUnstable = 4,
                     kExitDiskFull = 5;

}  // namespace fracsph::campaign
