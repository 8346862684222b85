#pragma once
// One stop flag for the whole process: SIGINT (Ctrl-C), SIGTERM (also the coordinator's death via
// PR_SET_PDEATHSIG, and Slurm's scancel), SIGHUP and SIGUSR1 (Slurm's warning before the time
// limit) set it; a running simulation then checkpoints and returns, a coordinator stops claiming.
#include <atomic>

namespace fracsph::campaign {

std::atomic<bool>& stop_requested();

// Installs the handlers (idempotent) and clears the flag.
void install_stop_handlers();

}  // namespace fracsph::campaign
