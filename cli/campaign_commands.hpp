#pragma once
// The campaign subcommands of the fracsph command line (run, status, and the hidden run-job
// and schema), added to the CLI11 app of cli/cli.cpp.
#include <memory>
#include <optional>

namespace CLI {
class App;
}

namespace fracsph::cli {

struct CampaignCommands;
std::shared_ptr<CampaignCommands> add_campaign_commands(CLI::App& app);
// The exit code if one of the campaign subcommands was given, nothing otherwise.
std::optional<int> run_campaign_command(const CampaignCommands& cmds);

}  // namespace fracsph::cli
