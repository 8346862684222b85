#pragma once
// The `fracsph slurm` subcommand (submit, collect, and the hidden run-task of the array tasks),
// added to the CLI11 app of cli.cpp next to the campaign commands. See campaign/slurm.hpp.
#include <memory>
#include <optional>

namespace CLI {
class App;
}

namespace fracsph::campaign {

struct SlurmCommands;
std::shared_ptr<SlurmCommands> add_slurm_commands(CLI::App& app);
// The exit code if `fracsph slurm ...` was given, nothing otherwise.
std::optional<int> run_slurm_command(const SlurmCommands& cmds);

}  // namespace fracsph::campaign
