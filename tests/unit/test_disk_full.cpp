// A full disk in the middle of a campaign: the coordinator stops with an error that says so,
// every result stored before stays, and once space is freed the resume ends with the very
// results of an uninterrupted campaign. Twice: through the fault seam (db/fault_seam.hpp: the
// store's and the result files' writes fail as with ENOSPC; runs everywhere), and on a real
// small file system (a tmpfs mounted for the test, filled up by a filler file; skipped where
// mounting is not allowed).
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include "campaign/store.hpp"
#include "tests/support/campaign_results.hpp"
#include "tests/support/run_fracsph.hpp"

namespace fs = std::filesystem;
using fracsph::campaign::Store;
using fracsph::testing::CliRun;
using fracsph::testing::run_fracsph;

namespace {

// 6 jobs of ~50 steps at 20 ms a step: ~3 s on two workers.
const char* kStudy =
    "study: full\nscene: test_fast\nstop: {end_time: 3.0}\nstep_delay: 0.02\n"
    "grid:\n  value: [1, 2, 3]\n  radius: [0.6, 0.7]\n";

using fracsph::testing::Results;
using fracsph::testing::results_of;

long long done_of(const fs::path& dir) {
  if (!fs::exists(dir / "campaign.db")) return 0;
  try {
    Store s((dir / "campaign.db").string(), true);
    return s.counts().by_state.at("done");
  } catch (const std::exception&) {
    return 0;  // not created yet
  }
}

// Runs the campaign in DIR with ENV until it stops by itself; FILL_DISK() is called once two
// jobs are done. Returns the run's exit code and output.
template <class F>
CliRun run_until_full(const std::string& study, const fs::path& dir, const std::string& env, F fill_disk) {
  std::atomic<bool> stop{false};
  std::thread watcher([&] {
    while (!stop && done_of(dir) < 2) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!stop) fill_disk();
  });
  const CliRun r = run_fracsph("run " + study + " -j 2 --quiet --checkpoint-every 5 --dir " + dir.string(), env);
  stop = true;
  watcher.join();
  return r;
}

// What must hold after the disk filled: an error that names the cause, the results stored before
// it kept (each equal to the uninterrupted run's), and, after space is freed, the resume ends
// with every job done and the uninterrupted run's results.
void expect_full_disk_then_resume(const CliRun& full, const fs::path& dir, const Results& expected,
                                  const std::string& study, const std::string& env,
                                  const std::function<void()>& free_space) {
  EXPECT_NE(full.code, 0) << full.output;
  EXPECT_NE(full.output.find("error: the disk holding " + dir.string() + " is full"), std::string::npos)
      << "the error does not say the disk is full:\n"
      << full.output;
  const Results before = results_of(dir);
  EXPECT_GE(before.size(), 2u);
  for (const auto& [job, values] : before) {
    ASSERT_TRUE(expected.count(job)) << job;
    EXPECT_EQ(values, expected.at(job)) << "job " << job << " stored before the disk filled";
  }
  free_space();
  const CliRun r = run_fracsph("run " + study + " -j 2 --quiet --checkpoint-every 5 --dir " + dir.string(), env);
  ASSERT_EQ(r.code, 0) << r.output;
  Store s((dir / "campaign.db").string(), true);
  const auto states = s.counts().by_state;
  EXPECT_EQ(states.at("done"), 6);
  EXPECT_EQ(states.at("failed") + states.at("pending") + states.at("running"), 0);
  EXPECT_EQ(results_of(dir), expected);
}

Results reference(const fs::path& d, const std::string& study) {
  const CliRun r = run_fracsph("run " + study + " -j 2 --quiet --dir " + (d / "ref").string());
  EXPECT_EQ(r.code, 0) << r.output;
  return results_of(d / "ref");
}

}  // namespace

// Through the seam, the two writers one at a time: the result files only (the store still takes
// writes, so the job must go back to pending rather than be failed) and the store only.
void seam_case(const std::string& target) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_disk_full", "seam_" + target);
  const std::string study = (d / "s.yaml").string();
  std::ofstream(study) << kStudy;
  const Results expected = reference(d, study);
  ASSERT_EQ(expected.size(), 6u);
  const fs::path flag = d / "disk_is_full", dir = d / "c";
  const std::string env = "FRACSPH_FAULT_DISK_FULL=" + flag.string();
  const CliRun full = run_until_full(study, dir, env, [&] {
    std::ofstream(flag.string() + ".tmp") << target << "\n";  // whole, then in place: never seen empty
    fs::rename(flag.string() + ".tmp", flag);
  });
  expect_full_disk_then_resume(full, dir, expected, study, env, [&] { fs::remove(flag); });
  fs::remove_all(d);
}

TEST(DiskFull, ResultFilesFullStopsTheCoordinatorAndTheResumeLosesNothing) { seam_case("results"); }
TEST(DiskFull, StoreFullStopsTheCoordinatorAndTheResumeLosesNothing) { seam_case("store"); }

TEST(DiskFull, RealSmallFileSystemFilledMidCampaign) {
  const fs::path d = fracsph::testing::scratch_dir("fracsph_disk_full", "tmpfs");
  const std::string study = (d / "s.yaml").string();
  std::ofstream(study) << kStudy;
  const Results expected = reference(d, study);
  ASSERT_EQ(expected.size(), 6u);
  const fs::path mnt = d / "fs";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=16m") != 0) {
    fs::remove_all(d);
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the fault-seam test covers the logic";
  }
  {
    struct Unmount {
      fs::path p;
      ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
    } unmount{mnt};
    const fs::path dir = mnt / "c", filler = mnt / "filler";
    const CliRun full = run_until_full(study, dir, "", [&] {
      std::ofstream out(filler, std::ios::binary);
      const std::string block(64 * 1024, 'x');
      while (out.write(block.data(), static_cast<std::streamsize>(block.size())) && out.flush()) {
      }
    });
    expect_full_disk_then_resume(full, dir, expected, study, "", [&] { fs::remove(filler); });
  }
  fs::remove_all(d);
}
