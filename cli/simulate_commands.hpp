#pragma once
// The solver's own subcommands: `fracsph simulate SCENE_FILE` (one run, its result files and
// snapshots) and `fracsph scenes` (every scene and the keys it declares).
#include <memory>
#include <optional>

namespace CLI {
class App;
}

namespace fracsph::cli {

struct SimulateCommands;
std::shared_ptr<SimulateCommands> add_simulate_commands(CLI::App& app);
// The exit code if `simulate` or `scenes` was given, nothing otherwise.
std::optional<int> run_simulate_command(const SimulateCommands& cmds);

}  // namespace fracsph::cli
