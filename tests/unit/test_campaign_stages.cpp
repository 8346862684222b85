// Set-up stages in the campaign engine (campaign/stages.hpp), through the fracsph binary: jobs
// that share a set-up start from one set-up job's output and end bit-identical to the same study
// run without stages, also through kill -9 and resume; a failed set-up fails its runs with its
// reason, an unstable one makes them unstable with its result.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "campaign/store.hpp"
#include "tests/support/campaign_results.hpp"
#include "tests/support/run_fracsph.hpp"
#include "tests/support/staged_study.hpp"

namespace fs = std::filesystem;
using fracsph::campaign::JobRow;
using fracsph::campaign::Store;
using fracsph::testing::CliRun;
using fracsph::testing::Results;
using fracsph::testing::results_of;
using fracsph::testing::run_fracsph;

namespace {
using fracsph::testing::staged_study;

fs::path write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

std::vector<JobRow> jobs_of(const fs::path& dir, const std::string& stage) {
  Store s((dir / "campaign.db").string(), true);
  std::vector<JobRow> out;
  for (const char* state : {"pending", "running", "done", "failed", "unstable", "cancelled"})
    for (auto& j : s.jobs_in_state(state))
      if (j.stage == stage) out.push_back(j);
  return out;
}

// The runs' results without what only a staged run has (its set-up's name).
Results runs_only(const fs::path& dir) {
  Results all = results_of(dir);
  Results out;
  for (const auto& j : jobs_of(dir, "run")) {
    auto r = all.at(j.id);
    r.erase("started_from_setup");
    out[j.id] = r;
  }
  return out;
}
}  // namespace

TEST(CampaignStages, SharedSetupsGiveTheBitsOfAnUnstagedCampaignAndSaySoInStatus) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_stages", "bits");
  const fs::path staged = d / "staged", plain = d / "plain";
  CliRun r = run_fracsph("run " + write(d / "s.yaml", staged_study("")).string() + " -j 2 --dir " + staged.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stages: 2 set-up jobs (2 done) shared by 4 jobs; 4 started from a set-up's output"),
            std::string::npos)
      << r.output;
  r = run_fracsph("run " + write(d / "p.yaml", staged_study("share_setup: false\n")).string() + " -j 2 --quiet --dir " +
                  plain.string());
  ASSERT_EQ(r.code, 0) << r.output;

  const auto setups = jobs_of(staged, "setup");
  const auto runs = jobs_of(staged, "run");
  ASSERT_EQ(setups.size(), 2u);
  ASSERT_EQ(runs.size(), 4u);
  std::set<std::string> setup_ids;
  for (const auto& s : setups) {
    EXPECT_EQ(s.state, "done") << s.reason;
    EXPECT_FALSE(s.params.contains("bond")) << s.params.dump();
    setup_ids.insert(s.id);
  }
  const Results all = results_of(staged);
  for (const auto& j : runs) {
    EXPECT_EQ(j.state, "done") << j.reason;
    EXPECT_EQ(setup_ids.count(j.needs), 1u) << j.needs;
    EXPECT_EQ(all.at(j.id).at("started_from_setup"), j.needs);  // it did start from it
  }
  EXPECT_TRUE(jobs_of(plain, "setup").empty());
  // The same jobs (ids), the same bits.
  EXPECT_EQ(runs_only(staged), runs_only(plain));
  // The set-up outputs are gone once no job needs them.
  EXPECT_TRUE(!fs::exists(staged / "stages") || fs::is_empty(staged / "stages"));

  r = run_fracsph("status " + staged.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["stages"]["setups"], 2);
  EXPECT_EQ(j["stages"]["started_from_setup"], 4);
  // Each set-up ran once for its two runs: once its simulated time saved.
  double setup_time = 0.0, whole = 0.0;
  for (const auto& s : setups) setup_time += std::stod(all.at(s.id).at("simulated_time"));
  for (const auto& run : runs) whole += std::stod(all.at(run.id).at("simulated_time"));
  EXPECT_GT(setup_time, 0.0);
  EXPECT_NEAR(j["stages"]["simulated_time_saved"].get<double>(), setup_time, 1e-9 * setup_time);
  EXPECT_NEAR(j["stages"]["simulated_time_unstaged"].get<double>(), whole, 1e-9 * whole);
  // The mean job time of each stage, and nothing left to run.
  EXPECT_GT(j["mean_job_seconds_by_stage"]["setup"].get<double>(), 0.0);
  EXPECT_GT(j["mean_job_seconds_by_stage"]["run"].get<double>(), 0.0);
  EXPECT_EQ(j["eta_seconds"].get<double>(), 0.0);

  // The report lists the set-ups; its analysis reads the runs only.
  r = run_fracsph("report " + staged.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(staged / "report" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Set-up stages"), std::string::npos) << md;
  EXPECT_NE(md.find("2 set-up jobs served 4 runs"), std::string::npos) << md;

  // The job listing: the set-ups first, each run with its set-up; `show` finds a set-up too.
  r = run_fracsph("jobs " + staged.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::string> lines;
  for (std::size_t at = 0, nl; (nl = r.output.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(r.output.substr(at, nl - at));
  ASSERT_EQ(lines.size(), 7u) << r.output;  // header, 2 set-ups, 4 runs
  EXPECT_NE(lines[0].find("stage"), std::string::npos) << lines[0];
  for (std::size_t i = 1; i < 3; ++i) EXPECT_NE(lines[i].find(" setup "), std::string::npos) << lines[i];
  for (std::size_t i = 3; i < 7; ++i) {
    const bool names_a_setup = lines[i].find(" " + setups[0].id.substr(0, 12) + " ") != std::string::npos ||
                               lines[i].find(" " + setups[1].id.substr(0, 12) + " ") != std::string::npos;
    EXPECT_NE(lines[i].find(" run "), std::string::npos) << lines[i];
    EXPECT_TRUE(names_a_setup) << lines[i];
  }
  r = run_fracsph("show " + staged.string() + " " + setups[0].id.substr(0, 12));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("static_contact_angle_fit_deg"), std::string::npos) << r.output;
  fs::remove_all(d);
}

// kill -9 of the coordinator while set-ups and runs are under way, again and again, then a
// resume: every run done once, started from its set-up's output, with the bits of the unstaged
// campaign.
TEST(CampaignStages, KillNineDuringSetupsAndRunsThenResumeEqualsUnstaged) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_stages", "kill");
  const fs::path dir = d / "c";
  // Runs of 400 steps, so that the campaign lasts long enough on an idle machine to be killed
  // often (at 110 steps it took under a second and was done after two kills, session 24; at
  // 1 100 two of its drops go unstable, at steps 543 and 864).
  const std::string s = write(d / "s.yaml", staged_study("", 400)).string();
  CliRun r = run_fracsph("run " + write(d / "p.yaml", staged_study("share_setup: false\n", 400)).string() +
                         " -j 2 --quiet --dir " + (d / "plain").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::mt19937 rng(2026u);  // fixed: a failure can be rerun as it was
  std::uniform_int_distribution<int> ms(100, 500);
  // Attempts that continued from a checkpoint an interrupted attempt left (set-ups and runs).
  auto resumed = [&dir] {
    int n = 0;
    if (fs::exists(dir / "logs"))
      for (const auto& e : fs::directory_iterator(dir / "logs")) {
        std::ifstream in(e.path());
        for (std::string line; std::getline(in, line);)
          n += line.find("continuing from checkpoint") != std::string::npos;
      }
    return n;
  };
  int kills = 0, later = 0, resumed_before = 0;  // later: as in Campaign.KillNine… under load
  for (int round = 0; round < 60 && (kills < 8 || resumed() < 2); ++round) {
    const pid_t pid = fracsph::testing::spawn_fracsph(
        {"fracsph", "run", s, "-j", "2", "--quiet", "--checkpoint-every", "5", "--dir", dir.string()});
    std::this_thread::sleep_for(std::chrono::milliseconds(ms(rng) + later));
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ++kills;
    }
    ::waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
    const int resumed_now = resumed();
    if (resumed_now == resumed_before) later = std::min(later + 100, 3000);
    resumed_before = resumed_now;
  }
  r = run_fracsph("run " + s + " -j 2 --quiet --dir " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_GE(kills, 3) << "the campaign finished before it could be killed often";
  EXPECT_GE(resumed(), 2) << "too few attempts were interrupted mid-run (" << kills << " kills)";
  for (const auto& j : jobs_of(dir, "setup")) EXPECT_EQ(j.state, "done") << j.reason;
  const auto runs = jobs_of(dir, "run");
  ASSERT_EQ(runs.size(), 4u);
  const Results all = results_of(dir);
  for (const auto& j : runs) {
    EXPECT_EQ(j.state, "done") << j.reason;
    EXPECT_EQ(all.at(j.id).at("started_from_setup"), j.needs) << "after " << kills << " kills";
  }
  EXPECT_EQ(runs_only(dir), runs_only(d / "plain")) << "after " << kills << " kills";
  fs::remove_all(d);
}

// An unstable set-up: each of its runs, run from t = 0, diverges the same way before any key
// they differ in is read, so each gets the set-up's result (the bits of the unstaged campaign).
TEST(CampaignStages, AnUnstableSetupMakesItsRunsUnstableWithTheUnstagedResult) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_stages", "unstable");
  // A fixed time step far above the sound-speed limit: unstable at the first step.
  CliRun r = run_fracsph("run " + write(d / "s.yaml", staged_study("time_step.fixed: 5.0\n")).string() +
                         " -j 2 --quiet --dir " + (d / "c").string());
  EXPECT_EQ(r.code, 0) << r.output;  // unstable is a result, not a failure
  r = run_fracsph("run " + write(d / "p.yaml", staged_study("time_step.fixed: 5.0\nshare_setup: false\n")).string() +
                  " -j 2 --quiet --dir " + (d / "p").string());
  EXPECT_EQ(r.code, 0) << r.output;
  const auto setups = jobs_of(d / "c", "setup");
  ASSERT_EQ(setups.size(), 2u);
  for (const auto& s : setups) EXPECT_EQ(s.state, "unstable") << s.reason;
  const auto runs = jobs_of(d / "c", "run");
  ASSERT_EQ(runs.size(), 4u);
  const Results staged = results_of(d / "c"), plain = results_of(d / "p");
  for (const auto& j : runs) {
    EXPECT_EQ(j.state, "unstable");
    EXPECT_EQ(j.attempts, 0);  // never started: its set-up's result is its own
    EXPECT_NE(j.reason.find("(in its set-up job " + j.needs.substr(0, 12) + ")"), std::string::npos) << j.reason;
    auto got = staged.at(j.id);
    EXPECT_EQ(got.at("unstable_in_setup"), j.needs);
    got.erase("unstable_in_setup");
    EXPECT_EQ(got, plain.at(j.id)) << j.id;
  }
  fs::remove_all(d);
}

// A failed set-up (here its scene cannot be built) says nothing of its runs' fate that they
// would not find themselves: they run from t = 0 on their own (needs cleared) and end as they
// would unstaged.
TEST(CampaignStages, AFailedSetupLetsItsRunsRunFromTheStart) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_stages", "failed");
  // The drop (R = 1.2 h) is too big for a 2.5 h period: build() refuses it, naming the key.
  std::string text = staged_study("");
  text.replace(text.find("wall.length_h: 4.6"), 18, "wall.length_h: 2.5");
  CliRun r = run_fracsph("run " + write(d / "s.yaml", text).string() + " -j 2 --quiet --dir " + (d / "c").string());
  EXPECT_EQ(r.code, 1) << r.output;
  for (const auto& s : jobs_of(d / "c", "setup")) EXPECT_EQ(s.state, "failed") << s.reason;
  const auto runs = jobs_of(d / "c", "run");
  ASSERT_EQ(runs.size(), 4u);
  for (const auto& j : runs) {
    EXPECT_EQ(j.state, "failed");
    EXPECT_EQ(j.needs, "");
    EXPECT_EQ(j.attempts, 1);  // its own attempt
    EXPECT_NE(j.reason.find("wall.length_h"), std::string::npos) << j.reason;
  }
  fs::remove_all(d);
}
