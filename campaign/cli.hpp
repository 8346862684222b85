#pragma once
// The fracsph command line (CLI11). Exit codes: 0 ok, 1 failed, 2 bad input, 3 interrupted
// (a checkpoint was written), 4 the simulation was unstable (a result, recorded as such).
namespace fracsph::campaign {

inline constexpr int kExitOk = 0, kExitFailed = 1, kExitBadInput = 2, kExitInterrupted = 3, kExitUnstable = 4;

int run_cli(int argc, char** argv);

}  // namespace fracsph::campaign
