#include "cli/analysis_commands.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "campaign/document.hpp"
#include "campaign/exit_codes.hpp"
#include "campaign/result_files.hpp"
#include "db/sqlite.hpp"
#include "reports/inspect.hpp"
#include "reports/report.hpp"
#include "reports/tables.hpp"

namespace fracsph::cli {

using namespace fracsph::reports;
using campaign::kExitBadInput;
using campaign::kExitFailed;
using campaign::kExitOk;

namespace {

// Loads the campaign (without the fits); every error names the directory or file.
template <class F>
int with_campaign_only(const std::string& dir, F&& f) {
  try {
    const CampaignData c = load_campaign(dir);
    return f(c);
  } catch (const campaign::InputError& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const db::Error& e) {
    std::cerr << "fracsph: error: " << dir << ": " << e.what() << "\n";
    return kExitFailed;
  } catch (const std::exception& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

// Loads the campaign and its fits.
template <class F>
int with_campaign(const std::string& dir, F&& f) {
  return with_campaign_only(dir, [&f](const CampaignData& c) { return f(c, fit_scaling_law(c)); });
}

}  // namespace

struct AnalysisCommands {
  std::string dir, format = "csv", what = "fits", out;
  std::string job, state;
  std::vector<std::string> where;
  CLI::App* jobs = nullptr;
  CLI::App* show = nullptr;
  CLI::App* log = nullptr;
  CLI::App* fit = nullptr;
  CLI::App* exp = nullptr;
  CLI::App* rep = nullptr;
};

std::shared_ptr<AnalysisCommands> add_analysis_commands(CLI::App& app) {
  auto c = std::make_shared<AnalysisCommands>();
  c->fit =
      app.add_subcommand("fit", "fit Ca = gamma Bo sin(alpha) - delta_theta per fluid-solid system; store and print");
  c->fit->add_option("dir", c->dir, "campaign directory")->required();
  c->exp = app.add_subcommand("export", "write a table of the campaign: the fits, every job's results, ...");
  c->exp->add_option("dir", c->dir, "campaign directory")->required();
  c->exp->add_option("--format", c->format, "csv, json or md")->check(CLI::IsMember({"csv", "json", "md"}));
  c->exp
      ->add_option("--what", c->what,
                   "fits, results, series, contact-angles, wenzel, surface-tension, flow-curve, flow-curve-fits, "
                   "exclusions or velocities")
      ->check(CLI::IsMember({"fits", "results", "series", "contact-angles", "wenzel", "surface-tension", "flow-curve",
                             "flow-curve-fits", "exclusions", "velocities"}));
  c->exp->add_option("--out", c->out, "output file (default: standard output)");
  c->rep = app.add_subcommand("report", "write DIR/report/: report.md, report.html and the plots (SVG, PNG)");
  c->rep->add_option("dir", c->dir, "campaign directory")->required();
  c->jobs = app.add_subcommand("jobs", "list a campaign's jobs: parameters, state, attempts, wall time, reason");
  c->jobs->add_option("dir", c->dir, "campaign directory")->required();
  c->jobs->add_option("--state", c->state, "only jobs in this state (pending, running, done, failed, unstable)");
  c->jobs->add_option("--where", c->where, "only jobs with parameter KEY equal to VALUE, KEY=VALUE (repeatable)");
  c->show = app.add_subcommand("show", "one job: parameters, every result, provenance, checkpoint, log");
  c->show->add_option("dir", c->dir, "campaign directory")->required();
  c->show->add_option("job", c->job, "job hash or a unique prefix of it")->required();
  c->log = app.add_subcommand("log", "print a job's worker log (its standard error)");
  c->log->add_option("dir", c->dir, "campaign directory")->required();
  c->log->add_option("job", c->job, "job hash or a unique prefix of it")->required();
  return c;
}

std::optional<int> run_analysis_command(const AnalysisCommands& a) {
  if (*a.fit)
    return with_campaign(a.dir, [&](const CampaignData& c, const std::vector<ScalingFit>& fits) {
      const auto n = store_fits(a.dir, c, fits);
      std::cout << fits_table(fits).markdown();
      std::size_t excluded = 0, points = 0;
      for (const auto& f : fits) {
        excluded += f.excluded.size();
        points += f.points.size();
      }
      std::cout << "\n"
                << n << " fit(s) stored in " << a.dir << "/campaign.db (table fits); " << excluded
                << " job(s) excluded: fracsph export " << a.dir << " --what exclusions --format md\n";
      // A study of sessile or zero-gravity drops has no Ca to fit: say so rather than leave the
      // user to read a table of "no fit" rows (its static contact angles are still stored).
      if (points == 0)
        std::cout << "nothing to fit: no done job of study " << c.study.name
                  << " has a sliding drop's Ca and Bo sin(alpha); the scaling law needs inclined_wall results\n";
      return kExitOk;
    });
  if (*a.exp)
    return with_campaign(a.dir, [&](const CampaignData& c, const std::vector<ScalingFit>& fits) {
      Table t = a.what == "fits"              ? fits_table(fits)
                : a.what == "exclusions"      ? exclusions_table(fits)
                : a.what == "velocities"      ? velocities_table(c, fits)
                : a.what == "results"         ? results_table(c)
                : a.what == "series"          ? series_table(c)
                : a.what == "contact-angles"  ? contact_angles_table(c)
                : a.what == "wenzel"          ? wenzel_setups_table(c)
                : a.what == "flow-curve"      ? flow_curve_table(c)
                : a.what == "flow-curve-fits" ? flow_curve_summary_table(c)
                                              : surface_tension_table(c);
      const std::string text = render(t, a.format);
      if (a.out.empty())
        std::cout << text;
      else
        campaign::write_file_atomically(a.out, text);
      return kExitOk;
    });
  if (*a.jobs)
    return with_campaign_only(a.dir, [&](const CampaignData& c) {
      std::cout << aligned_text(jobs_table(c, a.state, a.where));
      return kExitOk;
    });
  if (*a.show)
    return with_campaign_only(a.dir, [&](const CampaignData& c) {
      std::cout << show_job(c, find_job(c, a.job));
      return kExitOk;
    });
  if (*a.log)
    return with_campaign_only(a.dir, [&](const CampaignData& c) {
      const std::string path = job_log_path(c, find_job(c, a.job));
      std::ifstream in(path, std::ios::binary);
      if (!in) {
        std::cerr << "fracsph: error: " << path << ": no log (the job has not run here)\n";
        return kExitFailed;
      }
      std::cout << in.rdbuf();
      return kExitOk;
    });
  if (*a.rep)
    return with_campaign(a.dir, [&](const CampaignData& c, const std::vector<ScalingFit>& fits) {
      if (!fits.empty() && std::any_of(fits.begin(), fits.end(), [](const ScalingFit& f) { return !f.points.empty(); }))
        store_fits(a.dir, c, fits);
      const auto out = write_report(c, fits);
      for (const auto& w : out.warnings) std::cerr << "fracsph: warning: " << w << "\n";
      std::cout << "report: " << out.dir << "/report.html (and report.md, " << out.plots.size() << " plot(s))\n";
      if (out.expectations_failed > 0)
        std::cout << out.expectations_failed << " case(s) did not get the verdict their study states (see Stability)\n";
      return kExitOk;
    });
  return std::nullopt;
}

}  // namespace fracsph::cli
