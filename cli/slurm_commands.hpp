#pragma once
// The `fracsph slurm` subcommand (submit, collect, and the hidden run-task of the array tasks),
// added to the CLI11 app of cli/cli.cpp next to the campaign commands. The work is campaign/slurm.hpp's.
#include <memory>
#include <optional>

namespace CLI {
class App;
}

namespace fracsph::cli {

struct SlurmCommands;
std::shared_ptr<SlurmCommands> add_slurm_commands(CLI::App& app);
// The exit code if `fracsph slurm ...` was given, nothing otherwise.
std::optional<int> run_slurm_command(const SlurmCommands& cmds);

}  // namespace fracsph::cli
