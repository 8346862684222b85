#pragma once
// The analysis subcommands of the fracsph command line:
//   fracsph fit DIR                     fit the scaling law per fluid-solid system, store, print
//   fracsph export DIR --format csv|json|md [--what fits|results|contact-angles|surface-tension] [--out FILE]
//   fracsph report DIR                  DIR/report/report.md, report.html, plots
//   fracsph jobs DIR [--state S] [--where KEY=VALUE]   fracsph show DIR JOB   fracsph log DIR JOB
//                                       inspecting a campaign (reports/inspect.hpp); the work is reports/'s
#include <memory>
#include <optional>

namespace CLI {
class App;
}

namespace fracsph::cli {

struct AnalysisCommands;
std::shared_ptr<AnalysisCommands> add_analysis_commands(CLI::App& app);
// The exit code if one of the analysis subcommands was given, nothing otherwise.
std::optional<int> run_analysis_command(const AnalysisCommands& cmds);

}  // namespace fracsph::cli
