// The fracsph executable: the campaign layer's command line plus the analysis commands.
#include "campaign/cli.hpp"
#include "reports/analysis_cli.hpp"

#include <memory>

int main(int argc, char** argv) {
  const auto analysis = fracsph::reports::add_analysis_commands;
  std::shared_ptr<fracsph::reports::AnalysisCommands> cmds;
  return fracsph::campaign::run_cli(
      argc, argv,
      {{[&](CLI::App& app) { cmds = analysis(app); }, [&] { return fracsph::reports::run_analysis_command(*cmds); }}});
}
