#pragma once
// The fracsph command line (CLI11): one app, one command group per file of this folder
// (simulate_commands, campaign_commands, slurm_commands, analysis_commands). The exit codes are
// campaign/exit_codes.hpp's.
#include <string>

namespace CLI {
class Validator;
}  // namespace CLI

namespace fracsph::cli {

int run_cli(int argc, char** argv);

// A check for an integer option: "not a whole number: abc" rather than CLI11's "not in range".
CLI::Validator whole_number(long long lo, long long hi);

}  // namespace fracsph::cli
